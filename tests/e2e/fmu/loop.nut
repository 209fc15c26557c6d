// An algebraic loop: z1 and z2 follow from x only together (z1 + z2 = x,
// z2 = c z1^3), der(x) = u - z1, u the FMU's input.
class Loop {
  param c = 0.5;
  var x = 1.5, u, z1 = 1, z2;
  rel z1 + z2 = x;
  rel z2 = c*z1^3;
  rel der(x) = u - z1;
}
task settle on Loop { given u = step(0, 2, 0.5); find z1, z2; transient(t1 = 1, dt = 1e-3, method = rk4); }
