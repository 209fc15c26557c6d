// y' = -k y, y(0) = 1: y = exp(-k t).
class Decay {
  param k = 2;
  var y = 1;
  rel der(y) = -k*y;
}
task rk4 on Decay { find y; transient(t1 = 1, dt = 0.01, method = rk4); }
task rk4half on Decay { find y; transient(t1 = 1, dt = 0.005, method = rk4); }
task dopri on Decay { find y; transient(t1 = 1, dt = 0.1, method = dopri5, rtol = 1e-4, atol = 1e-12); }
task dopri_tight on Decay { find y; transient(t1 = 1, dt = 0.1, method = dopri5, rtol = 1e-8, atol = 1e-14); }
task cvode on Decay { find y; transient(t1 = 1, dt = 0.1, method = cvode, rtol = 1e-8, atol = 1e-12); }
