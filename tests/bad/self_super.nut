// error: tests/bad/self_super.nut:2:7: error: inheritance cycle: class 'A' is its own super
class A super A { var x; }
