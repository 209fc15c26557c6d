// error: tests/bad/unit_param_value.nut:2:39: error: 'k' is declared in N*s (kg·m·s⁻¹), but its value is N*s/m (kg·s⁻¹)
class A { param c = 100 [N*s/m], k = 3*c [N*s]; var x; rel x = k; }
