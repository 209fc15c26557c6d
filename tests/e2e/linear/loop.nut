// An algebraic loop in the right-hand side: z1 and z2 follow from x only
// together (z1 + z2 = x, z2 = c z1^3), and der(x) = u - z1.  At rest
// z1 = u, so dz1/dx = 1/(1 + 3 c u^2) by the implicit-function theorem:
// the pole is -1/(1 + 3 c u^2) = -1/7 for c = 0.5, u = 2.
class Loop {
  param c = 0.5;
  var x = 1, u, z1 = 1, z2;
  rel z1 + z2 = x;
  rel z2 = c*z1^3;
  rel der(x) = u - z1;
}
task looppoles on Loop { given u = 2; find z1, x; linear; }
task loopbode on Loop { given u = 2; find z1; frequency(f1 = 0.001, f2 = 1, n = 7); }
