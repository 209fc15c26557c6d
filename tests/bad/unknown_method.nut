// error: tests/bad/unknown_method.nut:3:50: error: unknown method 'euler42' (rk4, dopri5, cvode, twolevel)
class A { var x = 1; rel der(x) = -x; }
task t on A { find x; transient(t1 = 1, method = euler42); }
