// A cylinder from the knowledge base (Piston, friction off) with its rod
// fixed rigidly to a load Mass: the piston's and the load's positions are
// both states, and one constraint ties them.  Constant chamber pressures:
// acceleration (A1*p1 - A2*p2)/(mpi + m), rod force m*a.
use "hydraulics.nut";
use "mechanics.nut";

class RodOnLoad {
  param A = 5.71e-3 "piston area [m2]", p1 = 2e6 "[Pa]", p2 = 1e6 "[Pa]";
  var pis: Piston(A1 = A, A2 = A, mpi = 8, cv = 0, Fcp = 0, kpp = 0, Fcr = 0, kpr = 0);
  var load: Mass(m = 100);
  var xp = 0 "piston position [m]", xl = 0.3 "load position [m]: 0.3 m of rod";
  rel der(xp) = pis.vpi;
  rel der(xl) = load.v;
  rel xl = xp + 0.3;
  rel pis.vcy = 0;
  rel pis.p1ch = p1;
  rel pis.p2ch = p2;
  rel load.F1 = pis.Fpir;
  rel load.F2 = 0;
}
task stroke on RodOnLoad { find xp, xl, pis.vpi, load.v, pis.Fpir; transient(t1 = 0.1, dt = 0.05); }
