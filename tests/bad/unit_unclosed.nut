// error: tests/bad/unit_unclosed.nut:2:23: error: expected ']' to close the unit
class A { param p = 2 [bar; var x; rel x = p; }
