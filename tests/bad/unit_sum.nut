// error: tests/bad/unit_sum.nut:2:48: error: the terms of '+' differ: m/s (m·s⁻¹) and m
class A { var x [m], v [m/s], y [m]; rel y = v + x; }
