// The chamber between an orifice and a C method (leak.c: leak_q, Qout =
// 1e-8 sqrt(p)): der(p) = E/V (K sqrt(ps - p) - 1e-8 sqrt(p)).
use "leak.c";
class Leak {
  param K = 2e-8, V = 1e-4, E = 1.5e9;
  var ps, p = 5e6, Qin, Qout;
  rel Qin = K*sqrt(ps - p);
  rel p -> Qout { leak_q };
  rel V/E*der(p) = Qin - Qout;
}
task fill on Leak { given ps = step(10e6, 12e6, 0.5); find p, Qin; transient(t1 = 1, dt = 1e-4, method = rk4); }
