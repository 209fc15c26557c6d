// error: tests/bad/signal_arity.nut:3:25: error: step() takes 3 arguments, not 1
class A { var u, y = 0; rel der(y) = u - y; }
task t on A { given u = step(1); find y; transient(t1 = 1); }
