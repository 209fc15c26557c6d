// loadhold.nut -- a load-holding circuit (docs/loadhold.md): a 12 L/min
// supply protected by a relief valve with hysteresis drives a vertical
// cylinder through a float-centre 4/3 valve; a pilot-operated check valve
// in line A holds the load with the valve centred (the float centre
// drains both lines, so the check seats firmly) and is opened by the
// pressure of line B to lower it.  A shuttle valve picks the higher of the
// two line pressures to release a spring-applied rod lock (a single-acting
// cylinder) through a pressure-reducing valve; a bleed orifice drains the
// lock's line so that the lock applies as soon as both lines fall.
//
//   FlowSource -> supply (Volume3) --branch--> ReliefValveHyst -> Tank
//        | right: FlowSensor -> P   4/3 float centre   A -> line A (Volume3) -> PilotCheckValve -> cylinder A
//                                                      B <- line B (Volume3) <- cylinder B
//   line A, line B branches -> ShuttleValve -> ReducingValve -> lock line (Volume4) -> SingleActingCylinder -> Mass
//                                                   in3: PressureSensor; out4: LaminarResistance (bleed) -> Tank
use "valves.nut";
use "actuators.nut";
use "sources.nut";
use "drives.nut";
use "hydraulics.nut";
use "mechanics.nut";
use "control.nut";
use "signals.nut";

/// The circuit.  Cylinder 63/36 x 100 mm lifting 2000 kg (6.3 MPa on the
/// piston side to hold); relief opening at 12 MPa, reseating at 10 MPa;
/// the pilot check's pilot piston 3 times its seat; rod lock released
/// between 1.6 and 3.2 MPa, fed at most 4 MPa.  The valve's command is
/// lift (+1) from t_up for d_up, lower (-1) from t_dn for d_dn, its spool
/// following through a 20 ms lag.
class LoadHold super Element {
  param Qs = 2e-4 [m3/s] "supply flow [m3/s]; 12 L/min";
  param m = 2000 [kg] "lifted mass [kg]";
  param t_up = 0 [s] "start of the lift [s]", d_up = 1.8 [s] "its length [s]";
  param t_dn = 2.4 [s] "start of the lowering [s]", d_dn = 0.5 [s] "its length [s]";
  param x0 = 0.01 [m] "start position of the piston [m]";
  param pA0 = 6.3e6 [Pa] "start pressure under the piston [Pa]; about the holding pressure";
  var oil: HLP46(T = 50) "ISO VG 46 at 50 degC";
  var pump: FlowSource(Qs = Qs) "the pump, an ideal flow";
  var supply: Volume3(oil = oil, V = 1e-4, p0 = 11.8e6) "pump outlet and valve block, 0.1 L";
  var relief: ReliefValveHyst(oil = oil, pop = 16e6, pcl = 14e6, dpo = 1e6, Amax = 10e-6);
  var reliefTank: Tank;
  var fs: FlowSensor "flow to the valve";
  var valve: DirectionalValve43(oil = oil, w = 8e-3, xmax = 1e-3, uPA = 20e-6, uPB = 20e-6, uAT = -20e-6, uBT = -20e-6) "float centre: A and B to T";
  var valveTank: Tank;
  var up: Pulse(high = 1, t_on = t_up, width = d_up) "lift command";
  var down: Pulse(high = 1, t_on = t_dn, width = d_dn) "lower command";
  var spool: FirstOrderLag(T = 0.02) "solenoid and spool: 20 ms";
  var lineA: Volume3(oil = oil, V = 2e-5) "line A, 20 cm3";
  var throttle: SharpOrifice(oil = oil, d = 2e-3) "meter-out throttle: keeps line B pressurised while the load is lowered";
  var check: PilotCheckValve(oil = oil, phi = 3, pcrack = 0.1e6, Amax = 20e-6) "load-holding valve";
  var cyl: Cylinder(oil = oil, D = 63e-3, d = 36e-3, s = 0.1, x0 = x0, pA0 = pA0, bv = 2e4) "cylinder; its friction also damps the load on the oil column";
  var load: GravityLoad(m = m) "the lifted mass, vertical";
  var lineB: Volume3(oil = oil, V = 2e-5) "line B, 20 cm3";
  var shuttle: ShuttleValve(oil = oil, Amax = 2e-6) "the higher of lines A and B";
  var reducer: ReducingValve(oil = oil, pset = 4e6, dpb = 0.5e6, Amax = 2e-6) "lock release pressure, 4 MPa at most";
  var lockLine: Volume4(oil = oil, V = 1e-5) "lock line, 10 cm3";
  var lockSensor: PressureSensor "lock pressure transducer";
  var bleed: LaminarResistance(oil = oil, l = 10e-3, d = 0.3e-3) "bleed to the tank: the lock applies when the lines fall";
  var bleedTank: Tank;
  var lock: SingleActingCylinder(oil = oil, D = 20e-3, s = 5e-3, ks = 3.2e5, Fs0 = 500, bv = 200) "rod lock: spring-applied, released by pressure";
  var shoe: Mass(m = 0.2) "the lock's shoe";
  rel spool.u = up.y - down.y;
  rel valve.xv = 1e-3*spool.y;
  rel pump.right = supply.left;
  rel supply.branch = relief.left;
  rel relief.right = reliefTank.left;
  rel supply.right = fs.left;
  rel fs.right = valve.P;
  rel valve.T = valveTank.left;
  rel valve.A = lineA.left;
  rel lineA.right = throttle.left;
  rel throttle.right = check.left;
  rel check.right = cyl.left;
  rel check.pX = lineB.p;
  rel cyl.rod = load.left;
  rel cyl.right = lineB.left;
  rel lineB.right = valve.B;
  rel lineA.branch = shuttle.A;
  rel lineB.branch = shuttle.B;
  rel shuttle.C = reducer.left;
  rel reducer.right = lockLine.left;
  rel lockLine.in3 = lockSensor.left;
  rel lockLine.out4 = bleed.left;
  rel bleed.right = bleedTank.left;
  rel lockLine.right = lock.left;
  rel lock.rod = shoe.left;
  rel shoe.F2 = 0;
}

/// Lift to the top (the piston at its stop from about 1.5 s, the relief
/// valve then takes the whole flow), centre the valve at 1.8 s (the float
/// centre drains both lines, the lock applies), lower for 0.5 s from 2.4 s
/// (the supply falls below the relief's reseat pressure), then hold the
/// load half-way on the pilot check.  Only a transient task: with the
/// valve centred the circuit's rest (the lines drained through closed
/// edges' leakage, the relief's opening anywhere in its hysteresis) is no
/// unique static state.
task cycle on LoadHold {
  find cyl.x, cyl.v, supply.p, cyl.pA, lineA.p, lineB.p, lockLine.p, lockSensor.y, lock.x, relief.Q, relief.s, check.Q, shuttle.s, fs.y, reducer.Q, bleed.Q;
  transient(t1 = 4, dt = 2e-3, method = cvode, rtol = 1e-7, atol = 1e-10);
  plot cyl.x [mm], supply.p [MPa], cyl.pA [MPa], lineB.p [MPa], lockLine.p [MPa];
}
