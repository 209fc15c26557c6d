// start = static where not every state can come to rest.
// NoRest: der(x) = -x^2 - 1 is never zero: no equilibrium.
// Drift: a spring-damper at rest at x = F/k = 0.4, v = 0, and a counter s
// growing at a given rate: der(s) = 0.5 depends on no state, so s cannot
// come to rest and keeps its start value, 0 (then s = 0.5*t).
class NoRest {
  var x = 0.5;
  rel der(x) = -x^2 - 1;
}
class Drift {
  param F = 2, k = 5, c = 1;
  var x = 0.1, v = 0, s = 0;
  rel der(x) = v;
  rel der(v) = F - k*x - c*v;
  rel der(s) = 0.5;
}
task none on NoRest { find x; transient(t1 = 1, dt = 0.1, start = static); }
task drift on Drift { find x, v, s; transient(t1 = 1, dt = 0.5, start = static); }

// the derivative defined at the start value only (sqrt(-x^2) at x = 0):
// the differences fail on both sides, named by the state
class Edge { var x = 0, u; rel der(x) = sqrt(-x*x) + u; }
task edge on Edge { given u = 0; find x; transient(t1 = 1, start = static); }
