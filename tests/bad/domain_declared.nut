// error: tests/bad/domain_declared.nut:2:74: error: port 'left' is declared rotational, but its variables are (Pa (kg·m⁻¹·s⁻²), m3/s (m³·s⁻¹)), a hydraulic port
class Hyd { var p [Pa] "pressure", Q [m3/s] "flow"; alias left = (p, Q) [rotational]; }
