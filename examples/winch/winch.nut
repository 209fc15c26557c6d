// winch.nut -- a hydraulic hoist winch (docs/winch.md): an electric motor
// starts a fixed pump (case-drained) that feeds, through a hose, a
// case-drained fixed motor; the motor turns a planetary gearbox through an
// elastic shaft, the gearbox the rope drum (bearing friction, windage); the
// rope runs over a two-part reeving (a lever of ratio 2) to the hook, which
// rests on the ground and is stopped at the top by the hook block's limit.
// A spring-applied, pressure-released holding brake acts on the drum.  A
// relief valve protects the pump; the motor's case drains through a
// restriction that sets its case pressure.
//
//   Step (drive speed) -> DrainedPump <- SuctionTank;  pump -> supply (Volume3) --branch--> ReliefValveStatic -> Tank
//   supply -> hose (Elastance) -> DrainedMotor -> Tank;  motor drain -> PistonOrifice -> Tank;  pump drain -> Tank
//   motor shaft -> TorsionSpring -> Gear -> drum (Inertia) -> RackPinion (rope) -> SpringDamper (rope) -> Backlash (shackle) -> Lever (reeving) -> MassStops (hook)
//   drum: RotFriction, RotDamper, HoldingBrake (released by the hose pressure)
use "pumps.nut";
use "valves.nut";
use "sources.nut";
use "hydraulics.nut";
use "mechanics.nut";
use "drives.nut";
use "signals.nut";

/// A spring-applied holding brake released by pressure: its friction
/// torque Tb while the release pressure p is below prel, falling to none
/// over dprel above it (smooth), opposing the drum's rotation (tanh over
/// om0, so that a held drum creeps slowly instead of sticking).
class HoldingBrake super RotTwoPort, Smooth {
  param Tb = 3000 [N*m] "brake torque, applied [N*m]; assumption (4 times the load's torque on the drum)";
  param prel = 2e6 [Pa] "release pressure: the brake starts to lift [Pa]; assumption";
  param dprel = 1e6 [Pa] "pressure rise to full release [Pa]; assumption";
  param om0 = 0.01 [rad/s] "angular velocity over which the torque reverses [rad/s]; regularisation";
  var p [Pa] "release pressure [Pa]", s [-] "release (1: free) [-]";
  rel s = sclamp((p - prel)/dprel, 0.02);
  rel T1 = Tb*(1 - s)*tanh(om1/om0);
}

/// The winch.  Pump 16 cm3/rev at 1500 rpm (24 L/min), relief 20 MPa;
/// motor 50 cm3/rev; shaft 2e4 N*m/rad; gearbox 20:1; drum 0.15 m radius,
/// 2 kg*m2; rope 1e6 N/m with 1e4 N*s/m; 2-part reeving; hook and load 1000 kg, lifted
/// from the ground to the top limit at 0.5 m.
class Winch super Element {
  param m = 1000 [kg] "hook and load [kg]";
  param n_rpm = 1500 "drive speed [rpm]";
  var oil: HLP46(T = 50);
  var drive: Step(v0 = 0, v1 = n_rpm*2*pi/60, at = 0.05) "the electric motor started direct on line (its run-up neglected)";
  var suction: SuctionTank;
  var pump: DrainedPump(Vg = 16e-6, Cl = 1e-12, Ce = 0.5e-12) "fixed pump, 16 cm3/rev";
  var pumpDrain: Tank;
  var supply: Volume3(oil = oil, V = 0.3e-3) "pump outlet and valve block";
  var relief: ReliefValveStatic(oil = oil, pcrack = 20e6, dpo = 1e6, Amax = 10e-6);
  var reliefTank: Tank;
  var hose: Elastance(oil = oil, V = 0.4e-3) "hose to the winch, 0.4 L";
  var motor: DrainedMotor(Vg = 50e-6, Cl = 1e-12, Ce = 1e-12) "fixed motor, 50 cm3/rev";
  var motorTank: Tank;
  var caseLine: PistonOrifice(oil = oil, d = 1e-3) "case drain restriction";
  var caseTank: Tank;
  var shaft: TorsionSpring(c = 2e4, d = 2) "motor shaft and coupling";
  var gear: Gear(i = 20) "planetary gearbox";
  var drum: Inertia(J = 2) "rope drum";
  var bearing: RotFriction(Tc = 20, ombrk = 0.05) "drum bearings";
  var windage: RotDamper(d = 5) "drum's churning and seals";
  var brake: HoldingBrake "holding brake";
  var rope: RackPinion(r = 0.15) "rope on the drum";
  var stretch: SpringDamper(c = 1e6, d = 1e4) "the rope: its stiffness, and the damping of the rope and the jib (assumption)";
  var shackle: Backlash(b = 2e-3, c = 1e8, d = 1e4) "the rope's end in its shackle: 2 mm play";
  var reeving: Lever(a1 = 2, a2 = 1) "two-part reeving: the hook at half the rope's speed, twice its force";
  var hook: MassStops(m = m, xmin = 0, xmax = 0.5, kst = 1e7, dst = 2e4, x0 = -m*9.80665/1e7) "hook and load, on the ground at the start";
  rel pump.om = drive.y;
  rel suction.right = pump.left;
  rel pump.drain = pumpDrain.left;
  rel pump.right = supply.left;
  rel supply.branch = relief.left;
  rel relief.right = reliefTank.left;
  rel supply.right = hose.left;
  rel hose.right = motor.left;
  rel motor.right = motorTank.left;
  rel motor.drain = caseLine.left;
  rel caseLine.right = caseTank.left;
  rel motor.shaft = shaft.left;
  rel shaft.right = gear.left;
  rel gear.right = drum.left;
  rel rope.om1 = drum.om;
  rel bearing.om1 = drum.om;
  rel bearing.om2 = 0;
  rel windage.om1 = drum.om;
  rel windage.om2 = 0;
  rel brake.om1 = drum.om;
  rel brake.p = hose.p;
  rel drum.T2 = rope.T1 + bearing.T1 + windage.T1 + brake.T1;
  rel rope.right = stretch.left;
  rel stretch.right = shackle.left;
  rel shackle.right = reeving.left;
  rel reeving.right = hook.left;
  rel hook.F2 = m*g;
}

/// Start the pump at 0.05 s: the brake releases, the rope takes the load,
/// the hook lifts off and rises at a steady speed to the top limit
/// (about 3 s), where the motor stalls and the relief valve takes the
/// pump's flow.
task hoist on Winch {
  find hook.x, hook.v, drum.om, hose.p, supply.p, relief.Q, motor.om, motor.QD, motor.pD, shaft.dfi, stretch.dx, shackle.dx, brake.s, pump.Q2;
  transient(t1 = 4, dt = 1e-3, method = cvode, rtol = 1e-7, atol = 1e-10);
  plot hook.x [m];
  plot hose.p [MPa];
}

/// Stalled against the top limit with the pump running: the relief
/// valve's pressure, the motor's stall torque and the force with which the
/// hook block pulls on its limit.
task stall on Winch(drive.at = -1, hook.x0 = 0.5) {
  find hose.p, relief.Q, motor.Tm, hook.Fst, hook.x, motor.pD, shaft.dfi, stretch.dx;
  static;
}
