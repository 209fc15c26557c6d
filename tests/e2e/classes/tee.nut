// The tee coupling IE: one pressure at its three ports, Q1 = Q2 + Q3; alone,
// and as the node of three laminar resistances (HLP22 at 40 degC).
use "hydraulics.nut";

/// The tee alone: the pressure on the left, the flows leaving right and at the branch.
task alone on Tee { given p1 = 7e6, Q2 = 3e-5, Q3 = -1e-5; find Q1, p2, p3; static; }

/// A supply ps feeding, through r1, a tee that drains through r2 to the tank
/// pt and through the branch r3 to a consumer at pc.
class TeeNet {
  var r1: LaminarResistance(l = 0.01), r2: LaminarResistance(l = 0.02), r3: LaminarResistance(l = 0.03, d = 0.6e-3);
  var ie: Tee;
  var ps "supply [Pa]", pt "tank [Pa]", pc "consumer [Pa]";
  rel r1.right = ie.left;
  rel ie.right = r2.left;
  rel ie.branch = r3.left;
  rel ps = r1.p1;
  rel pt = r2.p2;
  rel pc = r3.p2;
}
task net on TeeNet { given ps = 21e6, pt = 0.3e6, pc = 5e6; find ie.p1, ie.p2, ie.p3, ie.Q1, ie.Q2, ie.Q3; static; }
