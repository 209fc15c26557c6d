// error: tests/bad/unknown_start.nut:3:73: error: unknown start 'rest' (values, static, steady)
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = 1, dt = 0.5, method = rk4, start = rest); }
