// error: tests/bad/param_of_time.nut:2:28: error: parameter 'a' must be computed from numbers and parameters only
class A { var y; param a = time + 1; rel y = a; }
task t on A { find y; transient(t1 = 1); }
