// A mass on a spring and a damper, driven by the FMU's input F:
//   der(x) = v, m der(v) = F - c v - Fs, Fs = k x
class MSD {
  param m = 1.7, c = 0.3, k = 812.5;
  var x = 0.01, v = 0.2, F, Fs;
  rel der(x) = v;
  rel m*der(v) = F - c*v - Fs;
  rel Fs = k*x;
}
task push on MSD { given F = step(0, 10, 0.5); find x, Fs; transient(t1 = 1, dt = 1e-3, method = rk4); }
