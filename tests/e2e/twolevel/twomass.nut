// Two masses joined by a spring, three subsystems (a, b, s) plus the
// connections.  The stretch r = b.x - a.x swings at w = sqrt(k (1/ma + 1/mb)):
// r = 0.1 cos(w t), and the centre of mass stays at rest.
class Mass {
  param m = 1;
  var x = 0, v = 0, F;
  rel der(x) = v;
  rel m*der(v) = F;
}
class Spring {
  param k = 100;
  var x1, x2, F;
  rel F = k*(x2 - x1);
}
class TwoMass {
  var a: Mass(m = 1), b: Mass(m = 2, x = 0.1), s: Spring;
  var r;
  rel s.x1 = a.x;
  rel s.x2 = b.x;
  rel a.F = s.F;
  rel b.F = -s.F;
  rel r = b.x - a.x;
}
task mono on TwoMass { find r, a.x; transient(t1 = 1, dt = 1e-3, method = rk4); }
task split on TwoMass { find r, a.x; transient(t1 = 1, dt = 1e-3, method = twolevel); }
task coarse on TwoMass { find r, a.x; transient(t1 = 1, dt = 2.5e-2, method = twolevel); }
