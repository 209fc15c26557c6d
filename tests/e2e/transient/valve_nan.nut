// A valve-controlled cylinder pushed harder than its supply can hold:
// F = 20 kN on A = 1e-3 m^2 needs p1 - p2 = 20 MPa > ps = 10 MPa, so the
// chamber's pressure p1 rises past ps and sqrt(ps - p1) has no value.  The
// message must show the values the relation read, p1 above ps among them.
class Axis {
  param m = 50 [kg], A = 1e-3 [m^2], V0 = 2e-4 [m^3], E = 1.4e9 [Pa];
  param ps = 10e6 [Pa], pt = 0 [Pa], Kv = 2e-8 [m^3/(s*Pa^0.5)], Kp = 200 [1/m], b = 2000 [N*s/m];
  var x = 0 [m], v = 0 [m/s], p1 = 5e6 [Pa], p2 = 5e6 [Pa], xr [m], u [1], Q1 [m^3/s], Q2 [m^3/s], F [N];
  rel u = Kp*(xr - x);
  rel Q1 = Kv*u*sqrt(ps - p1);
  rel Q2 = Kv*u*sqrt(p2 - pt);
  rel der(x) = v;
  rel m*der(v) = (p1 - p2)*A - b*v - F;
  rel V0/E*der(p1) = Q1 - A*v;
  rel V0/E*der(p2) = A*v - Q2;
}
task push on Axis { given xr = 0.05, F = 20000; find x, p1, p2; transient(t1 = 0.5, dt = 1e-4); }
task push_dopri on Axis { given xr = 0.05, F = 20000; find x, p1, p2; transient(t1 = 0.5, dt = 1e-4, method = dopri5); }
