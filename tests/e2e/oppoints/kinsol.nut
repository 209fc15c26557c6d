// An orifice with a laminar leak beside it passing a given flow, a loop
// over the drop solved by KINSOL (loops = kinsol) from a start 100 times
// too far: the full Newton step lands at a negative drop, where sqrt is
// not a number, and KINSOL's line search shortens it (the residual
// function reports the point as a recoverable failure).
// Qo = K*sqrt(dp), Ql = G*dp, Q = Qo + Ql: with s = sqrt(dp),
// G*s^2 + K*s - Q = 0.
class Leaky {
  param K = 2e-8, G = 1e-12;
  var p1, p2, dp = 4e8, Qo, Ql, Q;
  rel dp = p1 - p2;
  rel Qo = K*sqrt(dp);
  rel Ql = G*dp;
  rel Q = Qo + Ql;
}
task far on Leaky { given p1 = 1e7, Q = 4.4e-5; find p2, Qo; static(loops = kinsol); }
