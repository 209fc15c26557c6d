// error: tests/bad/unit_unknown.nut:2:26: error: unknown unit 'barr'
class A { param p = 210 [barr]; var x; rel x = p; }
