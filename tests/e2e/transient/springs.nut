// Two masses joined by three springs in a row through two massless nodes:
// the node positions are an algebraic loop inside the right-hand side.
// The chain acts as one spring k/3: x1 = cos(w t), x2 = -cos(w t), w = sqrt(2 k / (3 m)).
class Chain {
  param m = 1, k = 6;
  var x1 = 1, v1 = 0, x2 = -1, v2 = 0, n1, n2, F;
  rel der(x1) = v1;
  rel der(x2) = v2;
  rel F = k*(x1 - n1);
  rel k*(n1 - n2) = F;
  rel k*(n2 - x2) = F;
  rel m*der(v1) = -F;
  rel m*der(v2) = F;
}
task swing on Chain { find x1, x2, F; transient(t1 = 2, dt = 0.001, method = rk4); }
