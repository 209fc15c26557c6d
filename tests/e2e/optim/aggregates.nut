// The aggregates over a run, each in an objective whose optimum is known
// (tests/e2e/optim.sh).

class Lag {
  param tau = 1 "time constant, s", target = 0.9;
  var u, y = 0;
  rel tau*der(y) = u - y;
}

/// y(2) - y(0) = 0.9: tau = 2/ln(10).
task final_initial on Lag {
  given u = 1;
  transient(t1 = 2, dt = 0.01, method = rk4);
  vary tau in [0.05, 5] = 1;
  minimize (final(y) - initial(y) - target)^2;
  xtol = 1e-12;
}

/// The same with max and min (y rises from 0), and max(..) of two arguments.
task max_min on Lag {
  given u = 1;
  transient(t1 = 2, dt = 0.01, method = rk4);
  vary tau in [0.05, 5] = 1;
  minimize (max(max(y), 0.1) - min(y) - target)^2;
  xtol = 1e-12;
}

/// A bare variable is its final value.
task bare on Lag {
  given u = 1;
  transient(t1 = 2, dt = 0.01, method = rk4);
  vary tau in [0.05, 5] = 1;
  minimize (y - target)^2;
  xtol = 1e-12;
}

/// mean(y) over [0, 2] = 1/2: tau (1 - exp(-2/tau)) = 1.
task mean_half on Lag {
  given u = 1;
  transient(t1 = 2, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12);
  vary tau in [0.05, 5] = 1;
  minimize (mean(y) - 0.5)^2;
  xtol = 1e-12;
}

class Orifice {
  param Cd = 0.6, A = 1e-5, rho = 870, I0 = 0;
  var dp, Q;
  rel Q = Cd*A*sqrt(2/rho*dp);
}

/// The integral over a sweep is a trapezoid over its points.
task sweep_integral on Orifice {
  given dp = sweep(1e5, 1e7, 11);
  find Q;
  static;
  vary Cd in [0.1, 1] = 0.5;
  minimize (integral(Q)/I0 - 1)^2;
  xtol = 1e-12;
}
