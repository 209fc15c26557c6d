// error: tests/bad/domain_swapped.nut:2:59: error: port 'left' has its flow first: (m3/s (m³·s⁻¹), Pa (kg·m⁻¹·s⁻²)); a hydraulic port is (pressure, volumetric flow)
class Hyd { var p [Pa] "pressure", Q [m3/s] "flow"; alias left = (Q, p); }
