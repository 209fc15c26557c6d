// 80 equal orifices in series between a supply and a tank: one loop of
// more than 64 unknowns, solved whole by the sparse Newton.  Every drop is
// (ps - pt)/80: p[i] = ps - i*(ps - pt)/80, Q = K*sqrt((ps - pt)/80).
// A Monte Carlo study of it on threads: each worker its own workspace.
class Chain {
  param N = 80, K = 1e-8, ps = 1e7, pt = 1e5;
  var p[N - 1], q[N];
  rel q[1] = K*sqrt(ps - p[1]);
  for i in 2 .. N - 1 { rel q[i] = K*sqrt(p[i - 1] - p[i]); }
  rel q[N] = K*sqrt(p[N - 1] - pt);
  for i in 1 .. N - 1 { rel q[i] = q[i + 1]; }
}
task mc on Chain {
  given ps = uniform(2e6, 2e7), K = uniform(1e-9, 1e-7);
  find p[1], p[40], p[79], q[1];
  static;
  samples = 40;
}
