// error: tests/bad/unit_number.nut:2:18: error: a unit cannot be a number ('3'); an array size goes right after the name, without a blank: x[3]
class A { var x [3]; rel x = 1; }
