// error: tests/bad/unit_power_sides.nut:5:3: error: left side is m^3/s (m³·s⁻¹), right side kg^(1/2)·m^(5/2)·s⁻²
// a flow coefficient without its Pa^-0.5: the unit check sees the square root's half powers
class U { param a = 2 [m^3/s];
  var x [m^3/s], y [Pa];
  rel x = a*sqrt(y);
}
task t on U { given y = 4; find x; static; }
