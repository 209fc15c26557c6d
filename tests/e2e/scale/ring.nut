// Heat conduction around a ring of N = 3000 nodes, heated at node 1: stiff,
// so CVODE.  T[N] and T[1] are neighbours, so the Jacobian's band is the
// whole matrix (half widths N-1), but each derivative reads three states:
// the plan's structure has 3N entries and CVODE factorises it with KLU.
class Ring {
  param N = 3000, a = 1, L = 1, q = 1;
  param c = a*(N/L)^2;
  var T[N] = 0;
  rel der(T[1]) = c*(T[N] - 2*T[1] + T[2]) + q;
  for i in 2 .. N-1 { rel der(T[i]) = c*(T[i-1] - 2*T[i] + T[i+1]); }
  rel der(T[N]) = c*(T[N-1] - 2*T[N] + T[1]);
}
task heat on Ring {
  find T[1], T[1500];
  transient(t1 = 0.1, dt = 0.05, method = cvode, rtol = 1e-10, atol = 1e-14);
}
