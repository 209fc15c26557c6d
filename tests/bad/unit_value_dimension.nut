// error: tests/bad/unit_value_dimension.nut:2:27: error: a value in m3/s (m³·s⁻¹) for a quantity declared in Pa (kg·m⁻¹·s⁻²)
class A { var p [Pa] = 2 [m3/s]; rel p = 1; }
