// error: tests/bad/negative_dt.nut:3:46: error: 'dt' must be positive, not -0.1
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = 1, dt = -0.1); }
