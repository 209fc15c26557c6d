// Two sharp orifices in series between supply and tank.
// Exact: pm = (ka^2 ps + kb^2 pt)/(ka^2 + kb^2), Q = ka kb sqrt((ps - pt)/(ka^2 + kb^2)),
// k = Cd A sqrt(2/rho).
class Orifice {
  param Cd = 0.62, A = 1e-6, rho = 870;
  var p1, p2, Q;
  rel Q = Cd*A*sqrt(2/rho)*sqrt(p1 - p2);
}
class Series {
  var a: Orifice(A = 2e-6), b: Orifice;
  var ps, pm = 6e5, pt, Q = 1e-5;   // a start inside the whole sweep's range
  rel a.p1 = ps;
  rel a.p2 = pm;
  rel b.p1 = pm;
  rel b.p2 = pt;
  rel a.Q = Q;
  rel b.Q = Q;
}
task flow on Series {
  given ps = 21e6, pt = 0.3e6;
  find Q, pm;
  static;
}
task curve on Series {
  given ps = sweep(1e6, 21e6, 11), pt = 0.3e6;
  find Q, pm;
  static;
}
