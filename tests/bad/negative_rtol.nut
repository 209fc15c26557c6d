// error: tests/bad/negative_rtol.nut:3:48: error: 'rtol' must be positive, not -1e-06
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = 1, rtol = -1e-6); }
