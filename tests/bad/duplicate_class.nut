// error: tests/bad/duplicate_class.nut:4:7: error: duplicate class 'A'
class A { param x = 1; }
class B { }
class A { param y = 2; }
