// error: tests/bad/tiny_dt.nut:3:46: error: dt = 1e-300 gives 1e+300 output rows; the limit is 1e15
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = 1, dt = 1e-300); }
