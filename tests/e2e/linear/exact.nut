// Exact derivatives of linear tasks (compiler/lindiff.c) against closed forms.
//
// A relation the planner solves numerically (1-D Newton): z + c z^3 = x,
// der(x) = u - z.  At rest z = u, dz/dx = 1/(1 + 3 c u^2): A = -1/7, B = 1,
// C(z) = 1/7, D(z) = 0 for c = 0.5, u = 2.
class Solve1 {
  param c = 0.5;
  var x = 1, u, z = 1;
  rel z + c*z^3 = x;
  rel der(x) = u - z;
}
task solve1 on Solve1 { given u = 2; find z; linear; }

// The chamber between two orifices of lag.nut, with the outlet's flow from
// a C method (exact.c: leak_q, K2 sqrt(p)): the compiler cannot differentiate
// it, so the state's column goes by differences, the supply's exactly.
class Leak {
  param K = 2e-8, V = 1e-4, E = 1.5e9;
  var ps, p = 5e6, Qin, Qout;
  rel Qin = K*sqrt(ps - p);
  rel p -> Qout { leak_q };
  rel V/E*der(p) = Qin - Qout;
}
task leak on Leak { given ps = 10e6; find p, Qin; linear(inputs = (ps)); }

// A derived parameter of the input and an output in a unit: the given
// number enters through g = 3*u (computed once from the input), the
// output y = 2 x is found in kilo-units.  der(x) = g - x: A = -1, B = 3,
// C = 2/1000, D = 0.
class Units {
  var x = 0, u, y [m];
  rel der(x) = 3*u - x;
  rel y = 2*x;
}
task units on Units { given u = 1; find y [km]; linear; }
