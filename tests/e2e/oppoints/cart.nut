// A cart on a spring and a damper, pushed by F: at rest x = F/k, v = 0.
class Cart {
  param m = 2, c = 3, k = 5, x0 = 0.1;
  var x = x0, v, F;
  rel der(x) = v;
  rel m*der(v) = F - c*v - k*x;
}
/// starts at equilibrium: holds x = F/k = 0.4 from t = 0
task rest on Cart { given F = 2; find x, v; transient(t1 = 1, dt = 0.25, start = static); }
/// from the start value x0 = 0.1 instead
task free on Cart { given F = 2; find x, v; transient(t1 = 1, dt = 0.25); }
