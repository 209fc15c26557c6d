// ScalableTestSuite CascadedFirstOrder: N lags in a row after a unit step;
// the last is the Erlang chain 1 - sum_{k<N} (t/tau)^k/k! exp(-t/tau).
class Cascade {
  param N = 10, tau = 0.1;
  var x[N] = 0;
  var u;
  rel tau*der(x[1]) = u - x[1];
  for i in 2 .. N { rel tau*der(x[i]) = x[i-1] - x[i]; }
}
task lag on Cascade {
  given u = 1;
  find x[10], x[1];
  transient(t1 = 1, dt = 0.05, method = dopri5, rtol = 1e-10, atol = 1e-13);
}
task lag_cvode on Cascade {
  given u = 1;
  find x[10];
  transient(t1 = 1, dt = 0.05, method = cvode, rtol = 1e-9, atol = 1e-12);
}
