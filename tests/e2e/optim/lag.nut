// Identification of a first-order lag (tests/e2e/optim.sh writes the data).

/// y follows K*u with the time constant tau.
class Lag {
  param tau = 1 "time constant, s", K = 1 "gain";
  var u "input", y = 0 "output";
  rel tau*der(y) = K*u - y;
}

/// The time constant from a measured step response.
task identify on Lag {
  given u = 1;
  find y;
  transient(t1 = 2, dt = 0.01, method = rk4);
  vary tau in [0.05, 5] = 1;
  fit y to "lag.csv";
  xtol = 1e-10;
}
