// error: tests/bad/param_unknown.nut:2:21: error: unknown name 'zz' in class 'A'
class A { param a = zz + 1; var x; rel x = a; }
