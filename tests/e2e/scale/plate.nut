// Heat conduction on a square plate, a mesh of M x M = 1600 nodes held at 0
// on the edge, heated evenly (q): stiff, so CVODE.  Node (i, j) is
// U[(i-1)*P + j] on a grid padded by the edge (P = M + 2).  A derivative
// reads its node and four neighbours, two of them a row away (M states, as
// the edge's values are no states): the band is 2M + 1 = 81 wide but holds
// five entries a row, so the plan's sparse structure goes to KLU.
class Plate {
  param M = 40, P = M + 2, q = 1;
  param c = (M + 1)^2;             // unit square: spacing 1/(M+1)
  var U[P*P] = 0;
  for i in 2 .. P-1 { for j in 2 .. P-1 {
    rel der(U[(i-1)*P + j]) = c*(U[(i-2)*P + j] + U[i*P + j] + U[(i-1)*P + j-1] + U[(i-1)*P + j+1]
                                 - 4*U[(i-1)*P + j]) + q;
  } }
  for j in 1 .. P { rel U[j] = 0; rel U[(P-1)*P + j] = 0; }     // bottom and top edges
  for i in 2 .. P-1 { rel U[(i-1)*P + 1] = 0; rel U[i*P] = 0; } // left and right edges
}
task warm on Plate {
  find U[44], U[861];              // interior nodes (1, 1), at a corner, and (20, 20), mid-plate
  transient(t1 = 0.05, dt = 0.025, method = cvode, rtol = 1e-10, atol = 1e-14);
}
