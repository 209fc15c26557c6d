// error: tests/bad/unit_power.nut:2:38: error: m raised to 1.7 has no dimension
class A { var x [m], y [m]; rel y = x^1.7; }
