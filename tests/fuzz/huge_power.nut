// Fuzzer find (UBSan): x^n with a huge n converted n to int before testing
// its size (emit.c power); the objective is (mean(y) - 5.5)^3.3e114.
class Lag {
  param tau = 1;
  var u, y = 0;
  rel tau*der(y) = u - y;
}

task mean_half on Lag {
  given u = 1;
  transient(t1 = 2, dt = 0.01, method = rk4);
  vary tau in [0.05, 5] = 1;
  minimize (mean(y) - 5.5)^3333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333333332;
}

class Power {
  var x, y;
  rel y = x^1e300 + x^(-1e300) + x^2147483648 + x^(-2147483649);
}

task power on Power { given x = 1; find y; static; }
