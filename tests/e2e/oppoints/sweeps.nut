// Sweeps of the supply pressure, written the plain way.
// supply -> a -> node n1 -> (b | c) -> node n2 -> d -> tank, with start
// values of the node pressures above the sweep's first point (up) and
// followed downwards to just above the tank pressure (down).
class Orifice {
  param Cd = 0.62, A = 1e-6, rho = 870;
  var p1, p2, Q;
  rel Q = Cd*A*sqrt(2/rho)*sqrt(p1 - p2);
}
class Network {
  var a: Orifice(A = 3e-6), b: Orifice(A = 1e-6), c: Orifice(A = 2e-6), d: Orifice(A = 4e-6);
  var ps, pt, Q, n1 = 12e6, n2 = 6e6;
  rel a.p1 = ps;
  rel a.p2 = n1;
  rel b.p1 = n1;
  rel c.p1 = n1;
  rel b.p2 = n2;
  rel c.p2 = n2;
  rel d.p1 = n2;
  rel d.p2 = pt;
  rel a.Q = b.Q + c.Q;
  rel d.Q = b.Q + c.Q;
  rel Q = a.Q;
}
task up on Network {
  given ps = sweep(0.5e6, 21e6, 40), pt = 0.3e6;
  find Q, n1, n2;
  static;
}
task down on Network {
  given ps = sweep(21e6, 0.31e6, 40), pt = 0.3e6;
  find Q, n1, n2;
  static;
}

// Two orifices in series (a divider), the middle pressure starting at
// 10 MPa while the sweep starts at 1 MPa.
class Divider {
  var a: Orifice(A = 2e-6), b: Orifice;
  var ps, pm = 10e6, pt, Q;
  rel a.p1 = ps;
  rel a.p2 = pm;
  rel b.p1 = pm;
  rel b.p2 = pt;
  rel a.Q = Q;
  rel b.Q = Q;
}
task divider on Divider {
  given ps = sweep(1e6, 21e6, 21), pt = 0.3e6;
  find Q, pm;
  static;
}
