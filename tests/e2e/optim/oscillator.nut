// A damped oscillator: identification of two parameters, and tuning under an
// overshoot limit (tests/e2e/optim.sh).

/// x follows u through a second-order lag: natural frequency wn, damping zeta.
class Osc {
  param wn = 1 "natural frequency, rad/s", zeta = 0.1 "damping ratio";
  var u "input", x = 0 "output", v = 0 "velocity";
  rel der(x) = v;
  rel der(v) = wn^2*(u - x) - 2*zeta*wn*v;
}

/// wn and zeta from a measured step response (x and v).
task identify on Osc {
  given u = 1;
  find x, v;
  transient(t1 = 3, dt = 0.005, method = rk4);
  vary wn in [1, 20] = 4, zeta in [0.01, 0.9] = 0.3;
  fit x, v to "osc.csv";
  xtol = 1e-10;
}

/// The least integral square error with at most 5 % overshoot:
/// zeta = -ln(0.05)/sqrt(pi^2 + ln(0.05)^2).
task tune on Osc(wn = 10) {
  given u = 1;
  transient(t1 = 3, dt = 0.001, method = rk4);
  vary zeta in [0.1, 1.5] = 0.3;
  minimize integral((1 - x)^2);
  subject to max(x) <= 1.05;
  xtol = 1e-10;
}

/// Without the limit: zeta = 1/2.
task tune_free on Osc(wn = 10) {
  given u = 1;
  transient(t1 = 3, dt = 0.001, method = rk4);
  vary zeta in [0.1, 1.5] = 0.3;
  minimize integral((1 - x)^2);
  xtol = 1e-10;
}
