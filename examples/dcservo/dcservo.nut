// dcservo.nut -- a DC-motor position servo with a digital PID at 1 kHz
// (docs/dcservo.md): the controller (classes/control.nut DigitalPID)
// samples the load angle every millisecond and holds the motor voltage; a
// permanent-magnet DC motor (circuits.nut) drives a load inertia through
// a 10:1 gear (drives.nut, mechanics.nut).
use "control.nut";
use "circuits.nut";
use "drives.nut";
use "mechanics.nut";

/// The servo: 24 V amplifier (the PID's limits), motor 1 Ohm / 1 mH /
/// 0.05 N*m/A with a 1e-4 kg*m2 rotor, gear 10:1, load 0.01 kg*m2 with
/// viscous friction 0.02 N*m*s/rad and a load torque Tl.  The load's inertia
/// is reflected to the motor shaft (J = 1e-4 + 0.01/10^2): the gear is rigid,
/// so the motor's and the load's speeds are one state, not two.
class DCServo super Element {
  param T = 1e-3 "controller sample period [s]; 1 kHz";
  param kp = 40 "proportional gain [V/rad]";
  param ki = 200 "integral gain [V/(rad*s)]";
  param kd = 1.2 "derivative gain [V*s/rad]";
  param Usup = 24 "amplifier supply: the output limit [V]";
  param bl = 0.02 [N*m*s/rad] "the load's viscous friction";
  var pid: DigitalPID(T = T, kp = kp, ki = ki, kd = kd, Tf = 2e-3, Tt = 0.005, lo = -Usup, hi = Usup);
  var motor: DCMotor(Ra = 1, La = 1e-3, k = 0.05, J = 1e-4 + 0.01/10^2, b = 1e-5) "rotor and reflected load";
  var gear: Gear(i = 10);
  var phi = 0 "load angle [rad]", r "angle reference [rad]", Tl "load torque [N*m]";
  rel pid.r = r;
  rel pid.ym = phi;
  rel motor.U1 = pid.y;
  rel motor.U2 = 0;
  rel motor.shaft = gear.left;
  rel gear.T2 = bl*gear.om2 + Tl;   // the load's friction and torque
  rel der(phi) = gear.om2;
}

/// A 1 rad step of the reference at 10 ms, then a 0.5 N*m load torque at 0.6 s.
task step on DCServo {
  given r = step(0, 1, 0.01), Tl = step(0, 0.5, 0.6);
  find phi, pid.y, motor.I, gear.om2;
  transient(t1 = 1, dt = 1e-3, method = dopri5, rtol = 1e-8, atol = 1e-10);
}
/// The same with CVODE.
task step_cvode on DCServo {
  given r = step(0, 1, 0.01), Tl = step(0, 0.5, 0.6);
  find phi, pid.y, motor.I, gear.om2;
  transient(t1 = 1, dt = 1e-3, method = cvode, rtol = 1e-8, atol = 1e-10);
}
/// Holding 0.3 rad against a 0.5 N*m load torque: the integral removes the
/// error, the motor carries Tl/i.
task hold on DCServo {
  given r = 0.3, Tl = 0.5;
  find phi, motor.I, pid.y, pid.xi;
  static;
}
