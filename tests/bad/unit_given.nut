// error: tests/bad/unit_given.nut:3:28: error: 'p' is in Pa (kg·m⁻¹·s⁻²), the value given it m3/s (m³·s⁻¹)
class A { var p [Pa], y [Pa]; rel y = 2*p; }
task t on A { given p = 2 [m3/s]; find y; static; }
