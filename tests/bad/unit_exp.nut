// error: tests/bad/unit_exp.nut:2:41: error: the argument of exp() must be dimensionless (or in radians), not m
class A { var x [m], y [-]; rel y = exp(x); }
