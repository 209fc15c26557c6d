// A mass on a spring and a damper, driven by F.
class MassDamper {
  param m = 2, c = 3, k = 5;
  var x = 0.1, v, F;
  rel der(x) = v;
  rel m*der(v) = F - c*v - k*x;
}
// Steady motion at v: x is held at its start value and moves at v,
// every other derivative is 0: F = c v + k x.
task moving on MassDamper {
  given v = 0.5;
  find F, x;
  steady;
}
// Static: everything at rest, x = F/k.
task rest on MassDamper {
  given F = 2;
  find x, v;
  static;
}
