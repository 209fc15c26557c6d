// 1-D heat conduction on N = 400 nodes (bench/gen.sh heat): stiff, so CVODE;
// each derivative reads its neighbours only, so the plan's structure gives a
// band of half width 1 and CVODE factorises a band matrix.
class Rod {
  param N = 400, L = 1, a = 1;
  param c = a*(N/L)^2;
  var T[N] = 0;
  var Tw;
  rel der(T[1]) = c*(Tw - 2*T[1] + T[2]);
  for i in 2 .. N-1 { rel der(T[i]) = c*(T[i-1] - 2*T[i] + T[i+1]); }
  rel der(T[N]) = 2*c*(T[N-1] - T[N]);   // insulated end: mirror node
}
task warm on Rod {
  given Tw = 1;
  find T[200], T[400];
  transient(t1 = 0.1, dt = 0.05, method = cvode, rtol = 1e-9, atol = 1e-12);
}
