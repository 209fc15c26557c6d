// error: tests/bad/domain_unknown.nut:2:74: error: unknown port domain 'pneumatic' (hydraulic, translational, rotational, electrical, thermal or signal)
class Hyd { var p [Pa] "pressure", Q [m3/s] "flow"; alias left = (p, Q) [pneumatic]; }
