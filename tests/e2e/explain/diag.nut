// Broken tasks, one for each kind of structural diagnosis.
class Free { var a, b, c; rel c = a + b; }
task under on Free { given a = 1; find c; static; }
task over on Free { given a = 1, b = 2, c = 4; find c; static; }

// three equations for two unknowns, none solvable alone
class Three {
  var x, y, z, w;
  rel x + y = 3;
  rel x - y = 1;
  rel x*y = 2;
  rel z = w + 1;
}
task three on Three { find x; static; }
task mixed on Three { find z; static; }

// a goal in no relation, a goal only in a condition
class Lonely { var u, v, k; rel v = if k > 0 then 1 else 2; }
task nowhere on Lonely { find u; static; }
task condition on Lonely { given v = 1; find k; static; }

// a subtask that cannot be planned: g does not follow from x
class Fix { var x, g, w, x0, xs; rel g = cos(w); rel [x -> g], x0 -> xs { wegstein }; }
task subtask on Fix { given x0 = 1; find xs; static; }

// two states tied by w2 = 2*w1, but der(w2) = 3*der(w1): differentiating does not help
class Gear {
  param J1 = 1, J2 = 2;
  var w1 = 0, w2 = 0, T;
  rel J1*der(w1) = T;
  rel J2*der(w2) = 6*T;
  rel w2 = 2*w1;
}
task index on Gear { given T = 1; find w1; transient(t1 = 1); }

// one equation for two derivatives
class Sum { var x = 0, y = 0, u; rel der(x) + der(y) = u; }
task ders on Sum { given u = 1; find x; transient(t1 = 1); }

// an integrator at rest: der(x) = u holds x nowhere
class Integrator { var x = 0, u; rel der(x) = u; }
task atrest on Integrator { given u = 1; find x; static; }
