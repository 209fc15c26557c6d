// Valves of classes/valves.nut in static tasks, against the laws written out in
// tests/e2e/library.sh.
use "valves.nut";
use "hydraulics.nut";

/// Check valve: the flow at 1 MPa (fully open), inside the opening band, below cracking.
task check_open on CheckValve(oil: HLP22) { given p1 = 1.3e6, p2 = 0.3e6; find Q, A; static; }
task check_band on CheckValve(oil: HLP22) { given p1 = 0.55e6, p2 = 0.3e6; find Q, A; static; }
task check_shut on CheckValve(oil: HLP22) { given p1 = 0.3e6, p2 = 0.35e6; find Q, A; static; }
/// Check valve in the H form: the inlet pressure that passes 1e-4 m3/s (Newton from p1 = 0.6 MPa:
/// from 0, below cracking, the slope is the leakage's and the first step overshoots).
task check_inverse on CheckValve(oil: HLP22, p1 = 0.6e6) { given Q1 = 1e-4, p2 = 0.3e6; find p1; static; }
/// Relief valve, the poppet balanced: a sweep of the inlet pressure through the set pressure.
task relief_sweep on ReliefValve(oil: HLP22) { given p1 = sweep(19e6, 23e6, 9), p2 = 0.2e6; find Q, x; static; }
/// Relief valve in the H form: the pressure at which it passes 30 L/min.
task relief_inverse on ReliefValve(oil: HLP22) { given Q1 = 5e-4, p2 = 0.2e6; find p1, x; static; }
/// Relief valve step: 22 MPa applied to a seated poppet, the lift rings into balance.
task relief_step on ReliefValve(oil: HLP22) {
  given p1 = 22e6, p2 = 0.2e6;
  find x, Q;
  transient(t1 = 0.02, dt = 1e-5, method = dopri5, rtol = 1e-9, atol = 1e-14);
}
/// Reducing valve: open, in the band, closed.
task reduce_sweep on ReducingValve(oil: HLP22) { given p1 = 20e6, p2 = sweep(4e6, 5.2e6, 7); find Q; static; }
/// Reducing valve feeding a fixed orifice to tank: a supply sweep, the outlet held in the band.
class ReducedLoad {
  var oil: HLP22;
  var prv: ReducingValve(oil = oil);
  var load: SharpOrifice(oil = oil, d = 1.5e-3);
  rel prv.right = load.left;
}
task reduce_load on ReducedLoad { given prv.p1 = sweep(8e6, 30e6, 12), load.p2 = 0; find prv.p2, prv.Q; static; }
/// Flow control: a sweep of the drop, the flow held at Qset above dpc.
task fcv_sweep on FlowControlValve(oil: HLP22) { given p1 = sweep(1e6, 20e6, 20), p2 = 0; find Q; static; }
task fcv_low on FlowControlValve(oil: HLP22) { given p1 = 0.3e6, p2 = 0; find Q; static; }
/// 4/3 valve, closed centre: shifted, centred, shifted back.
task dcv_plus on DirectionalValve43(oil: HLP22) { given xv = 0.5e-3, pP = 20e6, pT = 0.3e6, pA = 12e6, pB = 4e6; find QP, QA, QB, QT, QPA, QBT, QPB, QAT; static; }
task dcv_minus on DirectionalValve43(oil: HLP22) { given xv = -0.5e-3, pP = 20e6, pT = 0.3e6, pA = 12e6, pB = 4e6; find QP, QA, QB, QT, QPA, QAT, QPB, QBT; static; }
task dcv_centre on DirectionalValve43(oil: HLP22) { given xv = 0, pP = 20e6, pT = 0.3e6, pA = 12e6, pB = 4e6; find QP, QA, QB, QT; static; }
/// Tandem centre: P to T open at centre, closing at 0.2 mm.
task dcv_tandem on DirectionalValve43(oil: HLP22, wPT = 4e-3) { given xv = sweep(0, 0.3e-3, 4), pP = 5e6, pT = 0, pA = 2e6, pB = 2e6; find QPT, QP, QT; static; }
/// A blocked cylinder port: with A and B closed off (QA = QB = 0) the port pressures settle between the edges' leakages.
task dcv_blocked on DirectionalValve43(oil: HLP22, uPA = -5e-6, uBT = -5e-6, uPB = -5e-6, uAT = -5e-6) { given xv = 0, pP = 20e6, pT = 0, QA = 0, QB = 0; find pA, pB, QP; static; }
