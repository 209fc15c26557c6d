// m x'' + c x' + k x = 0 with x(0) = 1, x'(0) = 0.
class Oscillator {
  param m = 1, c = 0, k = 4;
  var x = 1, v = 0;
  rel der(x) = v;
  rel m*der(v) = -c*v - k*x;
}
task undamped on Oscillator { find x, v; transient(t1 = 3, dt = 0.001, method = rk4); }
task damped on Oscillator(c = 0.4) { find x; transient(t1 = 3, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12); }
