// error: tests/bad/unit_if_branches.nut:2:49: error: the branches of 'if' differ: m and m/s (m·s⁻¹)
class A { var x [m], v [m/s], y [m], c; rel y = if c > 0 then x else v; }
