// Pumps, motors, cylinders, accumulators, sources and volumes of the
// knowledge base in small tasks, against the laws written out in
// tests/e2e/library.sh.
use "pumps.nut";
use "actuators.nut";
use "sources.nut";
use "mechanics.nut";
use "hydraulics.nut";

/// Pump at 1500 rpm against 20 MPa from a tank at 0.
task pump_point on Pump { given om = 157.07963267948966, p1 = 0, p2 = 20e6; find Q, Qth, T, Tth, Tl; static; }
/// Variable pump: the flow over the swash-plate fraction, over centre included.
task pump_eps on VariablePump { given om = 157.07963267948966, p1 = 0.2e6, p2 = 10e6, eps = sweep(-1, 1, 5); find Q, T; static; }
/// Motor at 1000 rpm: 20 MPa in, 0.5 MPa out.
task motor_point on Motor { given om = 104.71975511965977, p1 = 20e6, p2 = 0.5e6; find Q, Tm, Tth; static; }
/// Motor, the flow given (a flow source) and the load torque: speed and inlet pressure.
task motor_inverse on Motor(om = 50) { given Q1 = 5e-4, p2 = 0.5e6, Tm = 60; find om, p1; static; }

/// Double-acting cylinder in steady motion: v given, the flows and the force.
task cyl_steady on Cylinder(x0 = 0.05) { given v = 0.1, pA = 10e6, pB = 2e6; find QA, QB, F, x; steady; }
/// At rest mid-stroke: the force from the pressures.
task cyl_static on Cylinder { given x = 0.1, pA = 10e6, pB = 2e6; find F, QA, QB; static; }
/// Pushed into the end stop: the overtravel from the stop's stiffness (Newton from the
/// stop: from mid-stroke the stop force has no slope).
task cyl_stop on Cylinder(x0 = 0.2) { given F = 1e3, pA = 10e6, pB = 0; find x, Fst; static; }

/// A cylinder fed with a constant flow, rod side to tank, lifting a mass:
/// it runs out at Qs/AA and stops at the end of its stroke.  The rod side
/// drains through an orifice (a chamber straight on the tank would be a
/// state held by an ideal pressure: over-determined).
class CylRig {
  param Qs = 2e-4, m = 100, Fload = 5e3;
  var oil: HLP22;
  var src: FlowSource(Qs = Qs);
  var cyl: Cylinder(oil = oil, x0 = 0.02, pA0 = 2.5e6, bv = 2e4);
  var orf: SharpOrifice(oil = oil, d = 4e-3);
  var tank: Tank;
  var load: Mass(m = m);
  rel src.right = cyl.left;
  rel cyl.right = orf.left;
  rel orf.right = tank.left;
  rel cyl.rod = load.left;
  rel load.F2 = Fload;
}
task cyl_run on CylRig { find cyl.x, cyl.v, cyl.pA, cyl.pB, cyl.Fst; transient(t1 = 2, dt = 1e-2, method = cvode, rtol = 1e-8, atol = 1e-12); }

/// Single-acting cylinder at rest: the spring and the preload.
task sac_static on SingleActingCylinder { given pA = 0.3e6, F = 0; find x; static; }
/// ... and against its stop.
task sac_stop on SingleActingCylinder(x0 = 0.1) { given pA = 2e6, F = 0; find x; static; }

/// Accumulator charged by a constant flow, isothermal: p*Vgas = const.
class AccRig {
  param Qs = 1e-5;
  var src: FlowSource(Qs = Qs);
  var acc: Accumulator(n = 1, V0 = 1e-3, p0 = 5e6, pst = 6e6);
  rel src.right = acc.left;
}
task acc_charge on AccRig { find acc.p1, acc.Vo; transient(t1 = 40, dt = 1, method = dopri5, rtol = 1e-10, atol = 1e-14); }
/// Accumulator, adiabatic, at a given pressure: the oil volume it holds.
task acc_static on Accumulator(n = 1.4, V0 = 4e-3, p0 = 9e6) { given p1 = sweep(10e6, 30e6, 5); find Vo; static; }
/// Emptied below its pre-charge: a stiff fall, Vo hardly below 0.
task acc_empty on Accumulator(n = 1.4, V0 = 4e-3, p0 = 9e6) { given p1 = 4e6; find Vo; static; }

/// A closed volume filled at a constant flow (no air: E = Af*p + Bf exactly).
class Fill {
  var oil: HLP22(air = 0);
  var src: FlowSource(Qs = 1e-6);
  var vol: Volume3(oil = oil, V = 1e-4);
  rel src.right = vol.left;
  rel vol.Q2 = 0;
  rel vol.Q3 = 0;
}
task fill on Fill { find vol.p; transient(t1 = 1, dt = 0.1, method = dopri5, rtol = 1e-10, atol = 1e-6); }
/// A pressure sensor's lag on a step (a source at 10 MPa).
task sensor_lag on PressureSensor { given p1 = 10e6; find y; transient(t1 = 5e-3, dt = 5e-4, method = rk4); }
