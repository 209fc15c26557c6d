// error: tests/bad/unit_atan2.nut:2:48: error: the arguments of atan2() differ: m and m/s (m·s⁻¹)
class A { var x [m], v [m/s], y [rad]; rel y = atan2(x, v); }
