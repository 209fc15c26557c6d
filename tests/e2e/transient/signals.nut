// A lag driven by each kind of signal, and der() of a given signal.
class Lag {
  param tau = 0.05;
  var y = 0, u;
  rel tau*der(y) = u - y;
}
task stepped on Lag { given u = step(0, 2, 0.3); find y, u; transient(t1 = 1, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12); }
// a given coordinate: its velocity is the derivative of the signal
class Crank {
  param r = 0.5;
  var fi, om, v;
  rel der(fi) = om;
  rel v = r*om;
}
task driven on Crank { given fi = sine(0.2, 2, 0, 0); find v; transient(t1 = 1, dt = 0.01, method = rk4); }
