// error: tests/bad/t1_before_t0.nut:3:46: error: t1 (1) must be greater than t0 (2)
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t0 = 2, t1 = 1); }
