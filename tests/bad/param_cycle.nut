// error: tests/bad/param_cycle.nut:2:17: error: parameter 'a' depends on itself
class A { param a = b + 1, b = a * 2; var x; rel x = a; }
task t on A { find x; static; }
