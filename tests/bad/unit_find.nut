// error: tests/bad/unit_find.nut:3:42: error: 'y' is Pa (kg·m⁻¹·s⁻²): it cannot be found in L/min (m³·s⁻¹)
class A { var p [Pa], y [Pa]; rel y = 2*p; }
task t on A { given p = 2 [bar]; find y [L/min]; static; }
