// error: tests/bad/domain_join.nut:7:3: error: joins 'm.right', a translational port (force, velocity) to 'h.left', a hydraulic port (pressure, volumetric flow)
class Hyd { var p [Pa] "pressure", Q [m3/s] "flow"; alias left = (p, Q); param k = 1e-9 [m3/s/Pa]; rel Q = k*p; }
class Mech { var F [N] "force", v [m/s] "velocity"; alias right = (F, v); }
class Sys {
  var h: Hyd;
  var m: Mech;
  rel m.right = h.left;
}
