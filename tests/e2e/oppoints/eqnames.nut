// Loops without a solution: the failure names the equations by file:line
// and text, never by the solver's slot number ("equation #1").
class NoRoot {
  var x = 1, y = 2, z;
  rel x + y = z;
  rel x*x + y*y = -1 + 0*z;   // no real x, y
}
task circle on NoRoot { given z = 1; find x, y; static; }

class Disjoint {
  var p = 5, q;
  param K = 1;
  rel q = K*sqrt(p - 10);   // needs p >= 10
  rel q = sqrt(3 - p);      // needs p <= 3
}
task disjoint on Disjoint { find p, q; static; }

// the same loop by KINSOL and by the sparse Newton (KLU): their own words
// name the relation too
task circle_kinsol on NoRoot { given z = 1; find x, y; static(loops = kinsol); }
task circle_sparse on NoRoot { given z = 1; find x, y; static(loops = sparse); }

// a linear task without an operating point: der(x) = x^2 + 1 + u is never 0
class Rise {
  var x = 1, u;
  rel der(x) = x*x + 1 + u;
}
task rise on Rise { given u = 0; find x; linear(at = static); }

// a component's loop without a solution: the advice says where its start
// value goes (its class, or the task's modification)
class Tangent { var y = 0.5, z, s; rel y + z = s; rel y*y + z*z = 0.3; }
class Holder { var b: Tangent; rel b.s = 1; }
task dotted on Holder { find b.y; static; }

// x = exp(x + s) has no fixed point: Wegstein's failure names the tear
class Runaway { var x = 1, y, s; rel x = exp(y); rel y = x + s; }
task runaway on Runaway { given s = 0.3; find x, y; static(loops = wegstein); }
