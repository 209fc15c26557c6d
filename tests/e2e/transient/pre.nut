// pre(x): the value at the previous accepted step (the paper's x01).
// x = t, so pre(x) lags by one step of RK4: w = t - dt after the first step.
class Clock {
  var x = 0, w;
  rel der(x) = 1;
  rel w = pre(x);
}
task lagged on Clock { find x, w; transient(t1 = 0.5, dt = 0.01, method = rk4); }
