// The sine method with an input whose time derivatives enter the model: a
// mass m on a spring k and a damper, whose position x is given and the
// force F found, F = m der(v) + damper(v) + k x with v = der(x).  With x =
// x0 + a sin(wt) given, v and der(v) are a w cos(wt) and -a w^2 sin(wt).
//   Linear damper c v:      F/x = k - m w^2 + j c w  (exact at every a)
//   Quadratic damper q v|v|: its first harmonic for v = V cos(wt) is
//     (8/(3 pi)) q V^2 cos(wt), so F/x = k - m w^2 + j (8/(3 pi)) q a w^2
//     (the describing function; at rest the damper's slope is 0, so the
//     linear model has k - m w^2 only).
class Msd {
  param m = 2, c = 3, k = 800;
  var x = 0.01, v = 0, F;
  rel der(x) = v;
  rel F = m*der(v) + c*v + k*x;
}
class Quad {
  param m = 2, q = 50, k = 800;
  var x = 0.01, v = 0, F;
  rel der(x) = v;
  rel F = m*der(v) + q*v*abs(v) + k*x;
}
// resonance sqrt(k/m)/(2 pi) = 3.183 Hz
task lin on Msd { given x = 0.01; find F; frequency(f1 = 1, f2 = 10, n = 9); }
task sine on Msd { given x = 0.01; find F; frequency(f1 = 1, f2 = 10, n = 9, method = sine, amplitude = 1e-4); }
task qlin on Quad { given x = 0.01; find F; frequency(f1 = 1, f2 = 10, n = 5); }
task qsine on Quad { given x = 0.01; find F; frequency(f1 = 1, f2 = 10, n = 5, method = sine, amplitude = 0.01); }
