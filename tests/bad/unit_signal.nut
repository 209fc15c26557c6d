// error: tests/bad/unit_signal.nut:2:70: error: the time of step() must be in s, not m
class A { param a = 1 [m], t0 = 2 [m]; var x [m]; rel x = step(0, a, t0); }
