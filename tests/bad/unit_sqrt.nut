// error: tests/bad/unit_sqrt.nut:2:56: error: left side is m3/s (m³·s⁻¹), right side kg^(1/2)·m^(5/2)·s⁻²
class A { var p [Pa], Q [m3/s]; param k = 1e-8 [m3/s]; rel Q = k*sqrt(p); }
