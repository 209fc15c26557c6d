// error: tests/bad/unit_compare.nut:2:51: error: the sides of '>' differ: m and m/s (m·s⁻¹)
class A { var x [m], v [m/s], y [m]; rel y = if x > v then x else 0; }
