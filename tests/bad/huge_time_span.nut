// error: tests/bad/huge_time_span.nut:3:38: error: the time span t1 - t0 = 1e+308 - (-1e+308) is not a finite number
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = 1e308, t0 = -1e308); }
