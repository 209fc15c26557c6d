// A chamber between two square-root orifices: supply ps -> K -> p -> K2 -> tank.
//   V/E der(p) = K sqrt(ps - p) - K2 sqrt(p)
// At rest K^2 (ps - p0) = K2^2 p0; linearised: a first-order lag whose pole
// and gain hold the orifices' slopes at p0 (tests/e2e/linear.sh works them out).
class Lag {
  param K = 2e-8, K2 = 1e-8, V = 1e-4, E = 1.5e9;
  var ps, p = 5e6, Qin, Qout;
  rel Qin = K*sqrt(ps - p);
  rel Qout = K2*sqrt(p);
  rel V/E*der(p) = Qin - Qout;
}
task lagpoles on Lag { given ps = 10e6; find p, Qin; linear(inputs = (ps)); }
task lagbode on Lag { given ps = 10e6; find p; frequency(f1 = 0.1, f2 = 100, n = 13); }
task lagsine on Lag { given ps = 10e6; find p; frequency(f1 = 0.3, f2 = 30, n = 5, method = sine, amplitude = 1e4); }
