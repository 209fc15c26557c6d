// checks.nut -- tasks for tests/e2e/aileron.sh: the aileron EHPCS of
// examples/aileron/aileron.nut (the very same classes), asked other
// questions whose answers can be checked against each other or against
// hand formulas.  Variants are modifications of the task, never copies of
// element models.
use "../../../examples/aileron/aileron.nut";

/// Static point (Table 1, row 1) with the flows needed for the balances.
task static_point on Ehpcs {
  given fi = 0.02, Uin = 0, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt, p1ch, p2ch, zsp, xs, Q1ch, Q2ch, pis.Q5, nfsp.Q1nf, nfsp.Q8nf, rs.Qp, rs.Qt;
  static;
}

/// A transient held at constant inputs: the static torque as the load
/// (-p T=...), Uin = 0; it must settle to the static point.
task hold on Ehpcs {
  given T = 0, Uin = 0, pp = 21e6, pt = 0.3e6;
  find fi, p1ch, p2ch, Qp, Qt, zsp, xs;
  transient(t1 = 12, dt = 1e-2, method = cvode);
}

/// Steady-state motion (Table 1, row 2) at a given angle and command,
/// reached by continuation in om from 0.01 rad/s (the last row: om = 0.05).
task steady_curve on Ehpcs {
  given om = sweep(0.01, 0.05, 5), fi = 0, Uin = 2, pp = 21e6, pt = 0.3e6;
  find T, p1ch, p2ch, Q1ch, Q2ch, pis.Q5, pis.vrel, cm.fic, Qp, Qt;
  steady;
}

/// A constant-velocity transient: the surface driven at om = 0.05 rad/s, the
/// command following the angle (Uin = 2 V + Ks*r*fi) so that the valve
/// opening stays the same and the motion becomes steady.
task drive on Ehpcs {
  given om = 0.05, Uin = ramp(0, 5, 2, 5.875), pp = 21e6, pt = 0.3e6;
  find T, fi, Uin, p1ch, p2ch, Qp, Qt;
  transient(t1 = 5, dt = 1e-2, method = cvode);
}

/// The hydraulic resonance alone: linkage, mount and torsion made stiff,
/// the backlashes closed, every friction off, the position loop and the
/// pressure feedback open (Kf = 0, Kdp = 0), the piston orifice shut: a
/// torque step on the surface rings the oil springs of both chambers
/// against the piston, the crank and the surface.
task knock on Ehpcs(par.kr = 1e11, par.kfix = 1e11, par.ca = 2.4e9, par.bl = 1e-7, par.bfix = 1e-9,
                    par.Fcp = 0, par.kpp = 0, par.Fcr = 0, par.kpr = 0, par.cv = 0,
                    par.Tfc = 0, par.Tfbrk = 0, par.Tfv = 0, par.Kf = 0, par.Kdp = 0, par.d5 = 1e-6) {
  given T = step(0, 1000, 0.005), Uin = 0, pp = 21e6, pt = 0.3e6;
  find p1ch, p2ch, fi, xs;
  transient(t1 = 0.15, dt = 1e-5, method = rk4);
}

/// The other halves of the characteristics: negative angles, and motion in
/// the negative direction (for "no NaN across the sweeps").
task static_neg on Ehpcs {
  given fi = sweep(-0.0025, -0.1, 40), Uin = 0, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt, p1ch, p2ch, zsp, xs;
  static;
}
task steady_neg on Ehpcs {
  given om = sweep(-0.01, -0.4, 40), Uin = -2, pp = 21e6, pt = 0.3e6;
  find T, Iin, Qp, Qt, p1ch, p2ch, zsp;
  steady;
}

/// The servo valve's main stage alone (the paper's rsvFS, Table 7): the
/// subsystem class Rs of the model between given pressures.
class ValveBench {
  var par: AileronParams;
  var oil: MIL5606(T = 40);
  var rs: Rs(par = par, oil = oil);
  var zsp "spool shift [m]", pp "supply [Pa]", pt "return [Pa]";
  var p1ch "chamber 1 [Pa]", p2ch "chamber 2 [Pa]", Q1ch "into chamber 1 [m3/s]", Q2ch "out of chamber 2 [m3/s]";
  var Qp "supply flow [m3/s]", Qt "return flow [m3/s]", Fz "flow force [N]";
  rel rs.zsp = zsp;
  rel rs.pp = pp;
  rel rs.pt = pt;
  rel rs.p1ch = p1ch;
  rel rs.p2ch = p2ch;
  rel rs.Q1ch = Q1ch;
  rel rs.Q2ch = Q2ch;
  rel Qp = rs.Qp;
  rel Qt = rs.Qt;
  rel Fz = rs.Fz;
}

/// Flow characteristic at no load: both chambers at the mean pressure.
task valve_flow on ValveBench {
  given zsp = sweep(-300e-6, 300e-6, 1201), pp = 21e6, pt = 0.3e6, p1ch = 10.65e6, p2ch = 10.65e6;
  find Q1ch, Q2ch, Qp, Qt, Fz;
  static;
}

/// Pressure characteristic with blocked ports.
task valve_pressure on ValveBench {
  given zsp = sweep(-50e-6, 50e-6, 201), pp = 21e6, pt = 0.3e6, Q1ch = 0, Q2ch = 0;
  find p1ch, p2ch, Qp, Qt, Fz;
  static;
}

/// The flow characteristic near null (for docs/aileron.md's figure).
task valve_flow_null on ValveBench {
  given zsp = sweep(-20e-6, 20e-6, 81), pp = 21e6, pt = 0.3e6, p1ch = 10.65e6, p2ch = 10.65e6;
  find Q1ch, Q2ch, Qp, Qt, Fz;
  static;
}

/// Point 9171 of examples/aileron/montecarlo.nut's tolerance study, its
/// drawn values as plain numbers, by the study's Dormand-Prince and by RK4
/// at a step 50 times below the output step.  Started at rest, the run met
/// a backlash surface along a motionless Euler line and carried the state
/// past the command step: the surface moved 6 ms late and fi at t1 came out
/// 9 % low (0.03511 against 0.03857 rad), in 8 of the study's 10^4 points.
task mc_point on Ehpcs {
  given T = 0, Uin = step(0, 1, 0.01), pp = 21e6, pt = 0.3e6;
  given par.z1 = -4.1969730934940692 [um], par.z2 = -2.9964303401392272 [um],
        par.z3 = -4.6136839890357892 [um], par.z4 = -2.7786225280739001 [um];
  given par.Fcp = 256.13190487193083 [N], par.Tfc = 13.043300173429039 [N*m];
  given oil.T = 24.829596816569136, oil.air = 0.0069375422428419719;
  find fi, Qp;
  transient(t1 = 0.15, dt = 1e-3, method = dopri5, start = static);
}

task mc_point_rk4 on Ehpcs {
  given T = 0, Uin = step(0, 1, 0.01), pp = 21e6, pt = 0.3e6;
  given par.z1 = -4.1969730934940692 [um], par.z2 = -2.9964303401392272 [um],
        par.z3 = -4.6136839890357892 [um], par.z4 = -2.7786225280739001 [um];
  given par.Fcp = 256.13190487193083 [N], par.Tfc = 13.043300173429039 [N*m];
  given oil.T = 24.829596816569136, oil.air = 0.0069375422428419719;
  find fi, Qp;
  transient(t1 = 0.15, dt = 2e-5, method = rk4, start = static);
}
