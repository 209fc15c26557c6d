// error: tests/bad/unit_start_value.nut:2:46: error: 'x' is declared in m, but its value is N*s/m (kg·s⁻¹)
class A { param c = 100 [N*s/m]; var x [m] = c; rel der(x) = 0; }
