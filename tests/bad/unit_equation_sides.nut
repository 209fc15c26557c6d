// error: tests/bad/unit_equation_sides.nut:2:57: error: left side is Pa (kg·m⁻¹·s⁻²), right side m3/s (m³·s⁻¹)
class A { var p1 [Pa] "left pressure", Q [m3/s] "flow"; rel p1 = Q; }
