// Harmonic oscillator network (bench/gen.sh oscnet, with the force on the
// first mass): mass i hangs by a spring k from the massless node y[i]; the
// nodes are a chain of springs kc between two walls, so their positions are
// one algebraic loop of N = 100 unknowns, solved whole by sparse Newton.
class OscNet {
  param N = 100, m = 1, k = 2, kc = 1;
  var x[N] = 0, v[N] = 0, y[N];
  var F0;
  rel der(x[1]) = v[1];
  rel m*der(v[1]) = k*(y[1] - x[1]) + F0;
  rel kc*(0 - y[1]) + kc*(y[2] - y[1]) + k*(x[1] - y[1]) = 0;
  for i in 2 .. N-1 {
    rel der(x[i]) = v[i];
    rel m*der(v[i]) = k*(y[i] - x[i]);
    rel kc*(y[i-1] - y[i]) + kc*(y[i+1] - y[i]) + k*(x[i] - y[i]) = 0;
  }
  rel der(x[N]) = v[N];
  rel m*der(v[N]) = k*(y[N] - x[N]);
  rel kc*(y[N-1] - y[N]) + kc*(0 - y[N]) + k*(x[N] - y[N]) = 0;
}
task swing on OscNet {
  given F0 = 1;
  find x[1], y[1], x[5];
  transient(t1 = 1, dt = 0.01, method = rk4);
}
task rest on OscNet {
  given F0 = 1;
  find x[1], y[1], y[50];
  static;
}
// the same, the node loop solved whole by KINSOL with KLU
task swing_kinsol on OscNet {
  given F0 = 1;
  find x[1], y[1], x[5];
  transient(t1 = 1, dt = 0.01, method = rk4, loops = kinsol);
}
task rest_kinsol on OscNet {
  given F0 = 1;
  find x[1], y[1], y[50];
  static(loops = kinsol);
}
