// Fuzzer find (a leak in emit_fx_c): a parameter-only part of an objective,
// sqrt(target*target), was written as a cached P[] slot that was never
// computed; the optimum came out at the range's end. y(2) - y(0) = target
// gives tau = 2/ln(10).
class Lag {
  param tau = 1, target = 0.9;
  var u, y = 0;
  rel tau*der(y) = u - y;
}

task fi on Lag {
  given u = 1;
  transient(t1 = 2, dt = 0.01, method = rk4);
  vary tau in [0.05, 5] = 1;
  minimize (final(y) - initial(y) - sqrt(target*target))^2;
  xtol = 1e-12;
}
