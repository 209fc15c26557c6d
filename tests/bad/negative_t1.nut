// error: tests/bad/negative_t1.nut:3:38: error: t1 (-1) must be greater than t0 (0)
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = -1); }
