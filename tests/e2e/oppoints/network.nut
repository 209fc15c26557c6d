// A static orifice network written the plain way, without start values:
// supply -> a -> node 1 -> (b | c) -> node 2 -> d -> tank.
// Q = K*sqrt(p1 - p2) per orifice, K = Cd*A*sqrt(2/rho).
class Orifice {
  param Cd = 0.62, A = 1e-6, rho = 870;
  var p1, p2, Q;
  rel Q = Cd*A*sqrt(2/rho)*sqrt(p1 - p2);
}
class Network {
  var a: Orifice(A = 3e-6), b: Orifice(A = 1e-6), c: Orifice(A = 2e-6), d: Orifice(A = 4e-6);
  var ps, pt, Q;
  rel a.p1 = ps;
  rel b.p1 = a.p2;
  rel c.p1 = a.p2;
  rel b.p2 = d.p1;
  rel c.p2 = d.p1;
  rel d.p2 = pt;
  rel a.Q = b.Q + c.Q;
  rel d.Q = b.Q + c.Q;
  rel Q = a.Q;
}
task net on Network {
  given ps = 21e6, pt = 0.3e6;
  find Q, a.p2, d.p1;
  static;
}
