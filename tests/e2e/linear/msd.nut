// A mass on a spring and a damper, driven by a force F:
//   m x'' + c x' + k x = F,  H(s) = X/F = 1/(m s^2 + c s + k)
class MSD {
  param m = 2, c = 3, k = 800;
  var x = 0, v = 0, F;
  rel der(x) = v;
  rel m*der(v) = F - c*v - k*x;
}
task poles on MSD { given F = 10; find x; linear; }
task bode on MSD { given F = 10; find x, v; frequency(f1 = 0.1, f2 = 100, n = 31); }
task sine on MSD { given F = 10; find x; frequency(f1 = 0.5, f2 = 20, n = 7, method = sine, amplitude = 0.01); }
