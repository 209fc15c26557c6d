// error: tests/bad/unit_empty.nut:2:23: error: empty unit
class A { param p = 2 [ ]; var x; rel x = p; }
