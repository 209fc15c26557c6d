// error: tests/bad/domain_tuple_swapped.nut:2:94: error: joins 'left', a hydraulic port (pressure, volumetric flow) to 'the tuple', a hydraulic port (pressure, volumetric flow) with potential and flow swapped
class Hyd { var p [Pa] "pressure", Q [m3/s] "flow", p2 [Pa], Q2 [m3/s]; alias left = (p, Q); rel left = (Q2, p2); }
