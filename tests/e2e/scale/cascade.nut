// CascadedFirstOrder (ScalableTestSuite) with N = 2000 lags of tau = T/N:
// x[N](T) is the Erlang distribution's P(N, N) = 1 - sum_{k<N} e^-N N^k/k!.
class Cascade {
  param N = 2000, T = 1;
  param tau = T/N;
  var x[N] = 0;
  var u;
  rel tau*der(x[1]) = u - x[1];
  for i in 2 .. N { rel tau*der(x[i]) = x[i-1] - x[i]; }
}
task lags on Cascade {
  given u = 1;
  find x[2000], x[1];
  transient(t1 = 1, dt = 0.25, method = dopri5, rtol = 1e-10, atol = 1e-13);
}
