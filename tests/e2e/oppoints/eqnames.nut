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
