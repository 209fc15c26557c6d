// A relation written in C (method.c beside this file) and a method with a
// subtask: the runtime's Wegstein iteration finds x = cos(x).
class Valve {
  param k = 2e-8;
  var p1, p2, Q;
  rel p1, p2 -> Q { orifice_q };
}
class Fixpoint {
  var x, g, x0, xs;
  rel g = cos(x);
  rel [x -> g], x0 -> xs { wegstein };
}
task valve on Valve {
  given p1 = 4e6, p2 = 1e6;
  find Q;
  static;
}
task dottie on Fixpoint {
  given x0 = 1;
  find xs;
  static;
}

// A C method with a subtask: integrate(f, a, b) by Simpson's rule, f being
// the plan nutc made for [x -> y] from the relation y = x^2.
class Area {
  var x, y, a, b, I;
  rel y = x^2;
  rel [x -> y], a, b -> I { simpson };
}
task area on Area { given a = 1, b = 4; find I; static; }
