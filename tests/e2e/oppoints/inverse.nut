// An orifice solved backwards: Q = K*sqrt(p1 - p2) for p2 is
// p2 = p1 - (Q/K)^2 only where Q >= 0; no p2 gives a negative Q.
class Orifice {
  param K = 1e-8;
  var p1, p2, Q;
  rel Q = K*sqrt(p1 - p2);
}
task drop on Orifice { given p1 = 1e7, Q = 1e-5; find p2; static; }
task reverse on Orifice { given p1 = 1e7, Q = -1e-5; find p2; static; }
