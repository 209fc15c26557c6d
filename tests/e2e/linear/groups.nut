// Column groups of the differences (runtime/linear.c; tests/e2e/lingroups.sh).
//
// A ring of N = 100 nodes that conducts heat (c = 1e4 between neighbours,
// T[N] and T[1] neighbours: no band, the sparse structure m->jac) and loses
// it to the ambient (k = 2), heated by q at node 1.  A = c (ring Laplacian)
// - k I, B = e_1; C the rows e_1 and e_50.
class Ring {
  param N = 100, c = 1e4, k = 2;
  var T[N] = 0, q;
  rel der(T[1]) = c*(T[N] - 2*T[1] + T[2]) - k*T[1] + q;
  for i in 2 .. N-1 { rel der(T[i]) = c*(T[i-1] - 2*T[i] + T[i+1]) - k*T[i]; }
  rel der(T[N]) = c*(T[N-1] - 2*T[N] + T[1]) - k*T[N];
}
task ring on Ring { given q = 1; find T[1], T[50]; linear; }

// A cascade of N = 200 lags (tau = 0.1, a band: kl = 1, ku = 0) whose second
// half is driven through a C method (groups.c: root_of, w = sqrt(a)): the
// first half's columns are exact, the columns of x[100] .. x[199] (the C
// method's inputs) go by differences.  At rest x[1..100] = u and
// x[i] = sqrt(x[i-1]) beyond: A[i][i-1] = 1/(2 sqrt(x[i-1]) tau).
class Cascade {
  param N = 200, tau = 0.1;
  var x[N] = 1, w[100] = 1;
  var u;
  rel tau*der(x[1]) = u - x[1];
  for i in 2 .. 100 { rel tau*der(x[i]) = x[i-1] - x[i]; }
  for i in 101 .. N {
    rel x[i-1] -> w[i-100] { root_of };
    rel tau*der(x[i]) = w[i-100] - x[i];
  }
}
task mixed on Cascade { given u = 4; find x[1], x[150]; linear; }

// An output with no derivative at the operating point: y = sqrt(x) at x = 0
// (the compiler's derivative is infinite times 0, the differences' left
// step a square root of a negative number): an error naming y and x.
class Edge {
  var x = 0, u, y;
  rel der(x) = u - x;
  rel y = sqrt(x);
}
task edge on Edge { given u = 0; find y; linear; }

// at = steady with a held state (s moves at v = 2, left out): the active
// states' structure is the band's, by their own numbers.  A[i][i] =
// -1/(0.1 i), A[i][i-1] = 1/(0.1 i), B = 10 e_1; C(x[1]) = e_1, C(y) = e_30
// (y = x[30] + s, s held).
class Held {
  param N = 30, v = 2;
  var s = 0, x[N] = 0, u, y;
  rel der(s) = v;
  rel 0.1*der(x[1]) = u - x[1];
  for i in 2 .. N { rel (0.1*i)*der(x[i]) = x[i-1] - x[i]; }
  rel y = x[N] + s;
}
task held on Held { given u = 1; find x[1], y; linear(at = steady); }
