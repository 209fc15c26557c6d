// hst.nut -- a hydrostatic transmission (docs/hst.md): a variable pump
// driven at constant speed feeds a fixed motor in a closed loop; a charge
// pump keeps the low-pressure side filled through a check valve, its relief
// valve setting the charge pressure; a relief valve protects the
// high-pressure side; a flushing orifice bleeds the loop to the tank (the
// units' case drain, which pumps.nut does not model), so that the charge
// flow renews the loop's oil and the low side stays at charge pressure.  The motor drives an inertia against a load torque.
//
//   VariablePump --> HP volume --> Motor --> LP volume (Volume4) --> VariablePump
//                      | branch                ^ in3   | out4: flushing orifice -> Tank
//                  ReliefValve -> Tank    CheckValve <-- charge volume <-- charge Pump <-- SuctionTank
//                                                            | branch
//                                                       charge ReliefValve -> Tank
use "valves.nut";
use "pumps.nut";
use "sources.nut";
use "mechanics.nut";
use "hydraulics.nut";
use "control.nut";

/// Pump 28 cm3/rev at 1500 rpm (displacement fraction eps an input), motor
/// 40 cm3/rev, HP relief 35 MPa, charge pump 5 cm3/rev with a 2 MPa relief,
/// load inertia 0.5 kg*m2 with a load torque TL.
class HST super Element {
  param n_rpm = 1500 "drive speed [rpm]";
  var oil: HLP46(T = 50);
  var pump: VariablePump(Vg = 28e-6, Cl = 2e-12);
  var hp: Volume3(oil = oil, V = 0.5e-3, p0 = 2e6) "high-pressure side: ports and hose";
  var hprelief: ReliefValve(oil = oil, pset = 35e6, ds = 6e-3, k = 2e5, m = 0.02, b = 40);
  var hpTank: Tank;
  var motor: Motor(Vg = 40e-6, Cl = 2e-12);
  var lp: Volume4(oil = oil, V = 0.5e-3, p0 = 2e6) "low-pressure side";
  var suction: SuctionTank;
  var cpump: Pump(Vg = 5e-6, Cl = 1e-12) "charge pump";
  var cv: Volume3(oil = oil, V = 0.1e-3, p0 = 2e6) "charge pump outlet";
  var crelief: ReliefValveStatic(oil = oil, pcrack = 2e6, dpo = 0.3e6, Amax = 10e-6) "charge relief";
  var cTank: Tank;
  var check: CheckValve(oil = oil, pcrack = 0.05e6, dpo = 0.2e6, Amax = 20e-6);
  var flush: SharpOrifice(oil = oil, d = 0.8e-3) "flushing orifice: the loop's leakage to the case";
  var flushTank: Tank;
  var load: Inertia(J = 0.5);
  var eps "pump displacement fraction [-]", TL "load torque [N*m]";
  rel pump.eps = eps;
  rel pump.om = n_rpm*2*pi/60;
  rel cpump.om = n_rpm*2*pi/60;
  rel pump.right = hp.left;
  rel hp.branch = hprelief.left;
  rel hprelief.right = hpTank.left;
  rel hp.right = motor.left;
  rel motor.right = lp.left;
  rel lp.right = pump.left;
  rel lp.out4 = flush.left;
  rel flush.right = flushTank.left;
  rel suction.right = cpump.left;
  rel cpump.right = cv.left;
  rel cv.branch = crelief.left;
  rel crelief.right = cTank.left;
  rel cv.right = check.left;
  rel check.right = lp.in3;
  rel motor.shaft = load.left;
  rel load.T2 = TL;
}

/// Start-up: the swash plate from 0 to full in 2 s against 50 N*m, then a
/// load step to 150 N*m at 3 s.
task drive on HST {
  given eps = ramp(0.2, 2.2, 0, 1), TL = step(50, 150, 3);
  find load.om, hp.p, lp.p, hprelief.Q, check.Q, pump.T;
  transient(t1 = 4, dt = 5e-3, method = cvode, rtol = 1e-7, atol = 1e-10);
}

/// The operating point at half displacement and 100 N*m: motor speed,
/// pressures, the charge flow that makes up the leakage.
task point on HST(hp.p0 = 10e6) {
  given eps = 0.5, TL = 100;
  find load.om, hp.p, lp.p, check.Q, pump.T, motor.Q, pump.Q, hprelief.Q;
  static;
}

/// The operating point the start-up ends in: full displacement, 150 N*m.
task point_full on HST(hp.p0 = 20e6) {
  given eps = 1, TL = 150;
  find load.om, hp.p, lp.p, pump.T, hprelief.Q;
  static;
}

/// The transmission with a speed governor: a PI controller (control.nut)
/// sets the pump's displacement so that the motor holds the speed om_set
/// whatever the load torque (its output limited to the swash plate's
/// range 0 ... 1, with anti-windup).
class HSTSpeed super HST {
  param om_set = 60 [rad/s] "speed set point [rad/s]; 573 rpm";
  var ctl: PI(kp = 0.02, ki = 0.2, Tt = 0.1, lo = 0, hi = 1) "speed governor: 0.02 per rad/s, integral time 0.1 s";
  rel ctl.r = om_set;
  rel ctl.ym = load.om;
  rel eps = ctl.y;
}

/// Holding 60 rad/s against 100 N*m: the integral leaves no error.
task speed_hold on HSTSpeed(hp.p0 = 10e6) {
  given TL = 100;
  find load.om, eps, hp.p, lp.p, ctl.xi, hprelief.Q;
  static;
}

/// Started at rest against 50 N*m, then a load step to 150 N*m at 1.5 s:
/// the governor brings the speed back.
task speed_step on HSTSpeed {
  given TL = step(50, 150, 1.5);
  find load.om, eps, hp.p, ctl.err;
  transient(t1 = 3, dt = 5e-3, method = cvode, rtol = 1e-7, atol = 1e-10);
  plot load.om [rad/s];
  plot eps;
}
