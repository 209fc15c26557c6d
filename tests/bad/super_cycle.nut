// error: tests/bad/super_cycle.nut:2:7: error: inheritance cycle: A -> B -> C -> A
class A super B { var x; }
class B super C { var y; }
class C super A { var z; }
