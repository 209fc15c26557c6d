// servoaxis.nut -- an electro-hydraulic position servo axis (docs/servoaxis.md):
// a 4/3 servo valve on a 21 MPa supply drives a 50/36 cylinder (its seals' friction rising
// with the pressures) moving a 200 kg slide through a compliant mount, against Coulomb friction and a
// viscous guide.  The operator's joystick commands a velocity: a
// progressive joystick curve (Lookup5), an acceleration limit
// (RateLimiter), an integrator to the position command and the stroke
// window (Limiter).  The position comes back through a linkage with play
// (BacklashBlock), a transducer (SecondOrderLag) and a filter
// (FirstOrderLag); the error passes a dead band (DeadZone, against hunting
// on the friction), a lead-lag compensator, the gain, scheduled on the
// position and the load pressure (Lookup2D), and the servo amplifier,
// saturating at the valve's rated current (Amplifier).
//
//   lever (Signal) -> Lookup5 -> RateLimiter -> Integrator -> Limiter -> Sum -> DeadZone -> LeadLag -> Gain
//        x Lookup2D(x, pL) -> Amplifier -> ServoValve43 u;  cyl.x -> BacklashBlock -> SecondOrderLag -> FirstOrderLag -> Sum
//   PressureSource -> P  ServoValve43  A -> Cylinder -> B;  T -> Tank;  rod (less SealFriction) -> Spring -> Mass -> Friction (ground), Damper (ground)
use "valves.nut";
use "actuators.nut";
use "sources.nut";
use "mechanics.nut";
use "hydraulics.nut";
use "control.nut";
use "signals.nut";

/// The axis.  Servo valve 40 L/min at 7 MPa (w = 30 mm/mm, critical
/// centre, 100 Hz spool), cylinder 50/36 x 300 mm, slide 200 kg on a
/// 2e7 N/m mount, 300 N friction, 2e4 N*s/m viscous drag; joystick full scale
/// 0.1 m/s, 1 m/s2 acceleration limit; loop gain kp = 35 /m (velocity gain
/// about 20 /s).
class ServoAxis super Element {
  param ps = 21e6 [Pa] "supply pressure [Pa]";
  param Vmax = 0.1 [m/s] "joystick full-scale speed [m/s]";
  param kp = 35 [1/m] "position gain: rated current per metre of error [1/m]";
  param x0 = 0.05 [m] "start position [m]";
  var oil: HLP46(T = 50) "ISO VG 46 at 50 degC";
  var supply: PressureSource(ps = ps);
  var valve: ServoValve43(oil = oil, w = 0.03, xmax = 0.4e-3, lap = 0) "servo valve, 40 L/min at 7 MPa";
  var tank: Tank;
  var cyl: Cylinder(oil = oil, D = 50e-3, d = 36e-3, s = 0.3, x0 = x0, pA0 = 4e6, pB0 = 8.3e6, bv = 500);
  var seal: SealFriction(Fc0 = 100, kp = 1e-5, fbr = 1, vbrk = 0.02) "piston and rod seals: Coulomb friction rising with the sealed pressures, no breakaway peak (an assumption: the slideway carries the Stribeck effect; with one, the axis stick-slips at creep speed and CVODE takes a million steps)";
  var mount: Spring(c = 2e7) "rod eye and mount compliance";
  var slide: Mass(m = 200) "slide and tool";
  var fric: Friction(Fc = 300, vbrk = 0.005) "slideway friction (Stribeck)";
  var guide: Damper(d = 2e4) "viscous drag of the guide and the seals (assumption; it damps the slide on its mount)";
  var lever: Signal "the joystick lever, -1 ... 1";
  var curve: Lookup5(x1 = -1, x2 = -0.5, x3 = 0, x4 = 0.5, x5 = 1, y1 = -Vmax, y2 = -0.25*Vmax, y3 = 0, y4 = 0.25*Vmax, y5 = Vmax) "progressive joystick curve";
  var accel: RateLimiter(r = 1) "acceleration limit: 1 m/s2";
  var integ: Integrator(y0 = x0) "velocity to position command";
  var window: Limiter(lo = 0.02, hi = 0.28, e = 1e-4) "stroke window [m]";
  var play: BacklashBlock(b = 0.5e-3, y0 = x0 - 0.25e-3, e = 1e-6) "feedback linkage play, 0.5 mm";
  var sensor: SecondOrderLag(w = 2*pi*300, z = 0.7, y0 = x0 - 0.25e-3) "position transducer, 300 Hz";
  var filter: FirstOrderLag(T = 1e-3, y0 = x0 - 0.25e-3) "anti-alias filter, 1 ms";
  var err: Sum "position error";
  var band: DeadZone(b = 0.1e-3, e = 1e-6) "dead band, 0.1 mm";
  var comp: LeadLag(T1 = 0.02, T2 = 0.005) "lead-lag compensator";
  var gain: Gain(k = kp);
  var sched: Lookup2D(x1 = 0, x2 = 0.15, x3 = 0.3, y1 = -20e6, y2 = 0, y3 = 20e6,
                      z11 = 0.7, z12 = 0.8, z13 = 0.9, z21 = 0.9, z22 = 1.0, z23 = 1.1, z31 = 1.1, z32 = 1.2, z33 = 1.3) "gain schedule over position and load pressure (assumption)";
  var amp: Amplifier(k = 1, ysat = 1) "servo amplifier, rated current";
  rel curve.u = lever.y;
  rel accel.u = curve.y;
  rel integ.u = accel.y;
  rel window.u = integ.y;
  rel play.u = cyl.x;
  rel sensor.u = play.y;
  rel filter.u = sensor.y;
  rel err.u1 = window.y;
  rel err.u2 = filter.y;
  rel band.u = err.y;
  rel comp.u = band.y;
  rel gain.u = comp.y;
  rel sched.u1 = filter.y;
  rel sched.u2 = cyl.pA - cyl.AB/cyl.AA*cyl.pB;
  rel amp.u = sched.z*gain.y;
  rel valve.u = amp.y;
  rel supply.right = valve.P;
  rel valve.A = cyl.left;
  rel cyl.right = valve.B;
  rel valve.T = tank.left;
  rel mount.v1 = cyl.v;
  rel mount.F1 = cyl.F - seal.F;
  rel seal.v = cyl.v;
  rel seal.pa = cyl.pA;
  rel seal.pb = cyl.pB;
  rel mount.right = slide.left;
  rel slide.F2 = fric.F1 + guide.F1;
  rel fric.v1 = slide.v;
  rel fric.v2 = 0;
  rel guide.v1 = slide.v;
  rel guide.v2 = 0;
}

/// Full lever out for 1 s, then full lever in for 1 s: the slide runs out
/// at 0.1 m/s and back.
task track on ServoAxis(lever: Pulse(low = -1, high = 1, t_on = 0, width = 1)) {
  find cyl.x, slide.v, window.y, filter.y, err.y, amp.y, cyl.pA, cyl.pB, sched.z, valve.xv;
  transient(t1 = 2, dt = 1e-3, method = cvode, rtol = 1e-8, atol = 1e-12);
  plot cyl.x [mm], window.y [mm];
  plot err.y [mm];
}

/// Half lever out: the joystick curve's knee, 0.025 m/s.
task creep on ServoAxis(lever: Constant(c = 0.5)) {
  find cyl.x, slide.v, window.y, filter.y, err.y, amp.y, cyl.pA, cyl.pB, sched.z, valve.xv;
  transient(t1 = 1, dt = 1e-3, method = cvode, rtol = 1e-8, atol = 1e-12);
}

/// The lever waved at 1 Hz inside the joystick curve's first segment
/// (amplitude 0.4): the command is a sine of velocity, the position
/// command its integral.
task wave on ServoAxis(lever: Sine(amp = 0.4, f = 1)) {
  find cyl.x, window.y, filter.y, err.y, amp.y;
  transient(t1 = 2, dt = 1e-3, method = cvode, rtol = 1e-8, atol = 1e-12);
  plot cyl.x [mm], window.y [mm];
}
