// error: tests/bad/unit_power_fraction.nut:3:24: error: unit 'Pa^0.3': a power must be a whole number of twelfths (1/2, 1/3, 0.25, ...)
// 0.3 is no multiple of 1/12: the dimension could not be kept exact
class W { param a = 1 [Pa^0.3]; var x; rel x = a; }
task w on W { find x; static; }
