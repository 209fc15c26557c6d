// liftcircuit.nut -- a fixed pump with a relief valve driving a
// double-acting cylinder through a proportional 4/3 valve against a
// lifted load (docs/liftcircuit.md).  The elements are the knowledge
// base's (classes/valves.nut, pumps.nut, actuators.nut, sources.nut,
// drives.nut); nothing here but the circuit and its numbers.
//
//   PowerUnit: SuctionTank -> Pump -> supply volume --(branch)--> ReliefValve -> Tank
//                                           |
//                                           P     4/3 valve     A -> cylinder chamber A
//                                           T <-                B <- cylinder chamber B
//   Tank <- T;  cylinder rod -> GravityLoad (1000 kg lifted vertically)
use "valves.nut";
use "pumps.nut";
use "actuators.nut";
use "sources.nut";
use "drives.nut";

/// Power unit: a fixed pump at n_rpm drawing from the tank into a supply
/// volume, a relief valve from it back to the tank.  Its right port is the
/// supply (the pressure line to the valve).
class PowerUnit super Element {
  param n_rpm = 1500 "pump speed [rpm]; a 4-pole motor at 50 Hz";
  param pset = 16e6 "relief valve setting [Pa]";
  param p0 = 5.5e6 "start pressure of the supply [Pa]; start value";
  var oil: Liquid;
  var suction: SuctionTank;
  var pump: Pump(Vg = 10e-6, Cl = 1e-12) "10 cm3/rev";
  var supply: Volume3(oil = oil, V = 0.5e-3, p0 = p0) "pump outlet, hose and valve block";
  var relief: ReliefValve(oil = oil, pset = pset, ds = 5e-3, k = 1e5, m = 0.015, b = 30);
  var reliefTank: Tank;
  var om "pump shaft speed [rad/s]";
  alias right = supply.right "supply port";
  rel pump.om = om;
  rel om = n_rpm*2*pi/60;
  rel suction.right = pump.left;
  rel pump.right = supply.left;
  rel supply.branch = relief.left;
  rel relief.right = reliefTank.left;
}

/// The lift circuit.  Pump 10 cm3/rev at 1500 rpm (25 L/min less its
/// leakage), relief set to 16 MPa, cylinder 50/28 x 300 mm lifting 1000 kg
/// (5.0 MPa on the piston side to hold), valve NG6 class, return 0.3 MPa.
class LiftCircuit super Element {
  param m = 1000 "lifted mass [kg]";
  param pret = 0.3e6 "return (tank line) pressure [Pa]; PHYSICS.md 0.3-0.6 MPa";
  param x0 = 0.02 "start position of the piston [m]";
  var oil: HLP46(T = 50) "ISO VG 46 at 50 degC: a typical industrial circuit";
  var unit: PowerUnit(oil = oil);
  var valve: ProportionalValve43(oil = oil, w = 6e-3, xmax = 1e-3);
  var cyl: Cylinder(oil = oil, D = 50e-3, d = 28e-3, s = 0.3, x0 = x0, pA0 = 5.5e6, pB0 = 0.3e6, bv = 3000);
  var tank: Tank(pT = pret);
  var load: GravityLoad(m = m, b = 0);
  var u "valve command [-]";
  rel valve.u = u;
  rel unit.right = valve.P;
  rel valve.A = cyl.left;
  rel cyl.right = valve.B;
  rel valve.T = tank.left;
  rel cyl.rod = load.left;
}

/// Lift, hold, lower: the valve opened fully at 0.1 s, centred at 1.1 s,
/// reversed to 60 % at 1.6 s and centred at 2.6 s.  The pump's excess flow
/// goes over the relief valve while the valve is centred.
task cycle on LiftCircuit {
  given u = pulse(0, 1, 0.1, 1.0, 0) - pulse(0, 0.6, 1.6, 1.0, 0);
  find cyl.x, cyl.v, unit.supply.p, cyl.pA, cyl.pB, unit.relief.Q, unit.pump.T;
  transient(t1 = 3, dt = 2e-3, method = cvode, rtol = 1e-7, atol = 1e-10);
}

/// Lifting at a steady 0.1 m/s: the valve command that gives it, the
/// pressures, what goes over the relief valve, the pump's drive torque.
task lift_steady on LiftCircuit(u = 0.7) {
  given load.v = 0.1;
  find u, unit.supply.p, cyl.pA, cyl.pB, unit.relief.Q, valve.QA, valve.QP, unit.pump.Q, unit.pump.T;
  steady;
}

/// The power unit's characteristic: the supply pressure over the flow the
/// circuit takes (0: the valve centred, all the pump's flow over the
/// relief valve at its override), static.  (The whole circuit with the
/// valve centred has no static state: the closed edges' leakage lets the
/// piston creep.)
task unit_curve on PowerUnit(oil: HLP46(T = 50), relief.x = 1e-4, p0 = 16.5e6) {
  given supply.Q2 = sweep(0, 2.4e-4, 13);
  find supply.p, relief.Q, relief.x, pump.Q, pump.T;
  static;
}

/// The valve command over the lifting speed (steady states of a sweep of
/// speeds, each solved for its command): the valve's flow gain curve, up
/// to where the pump's flow is used up and the relief valve closes.
task speed_curve on LiftCircuit(u = 0.7) {
  given cyl.v = sweep(0.01, 0.11, 11);
  find u, unit.supply.p, unit.relief.Q;
  steady;
}
