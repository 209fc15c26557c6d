// A stiff scalar: y' = -L (y - cos t) - sin t, y(0) = 1; the solution is cos t.
class Stiff {
  param L = 1000;
  var y = 1;
  rel der(y) = -L*(y - cos(time)) - sin(time);
}
task bdf on Stiff { find y; transient(t1 = 2, dt = 0.1, method = cvode, rtol = 1e-8, atol = 1e-10); }
task explicit on Stiff { find y; transient(t1 = 2, dt = 0.01, method = rk4); }
