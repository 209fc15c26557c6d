// error: tests/bad/unknown_setting.nut:3:41: error: unknown transient setting 'speed' (t0, t1, dt, method, rtol, atol, start, loops)
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = 1, speed = 3); }
