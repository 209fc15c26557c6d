// error: tests/bad/unit_der.nut:2:29: error: left side is m/s (m·s⁻¹), right side N (kg·m·s⁻²)
class A { var x [m], F [N]; rel der(x) = F; }
