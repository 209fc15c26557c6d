// error: tests/bad/unit_fun.nut:2:69: error: left side is V (kg·m²·s⁻³·A⁻¹), right side kg·m²·s⁻³ (W)
class A { param R = 8 [Ohm]; var U [V], I [A]; fun drop(i) = R*i*i; rel U = drop(I); }
