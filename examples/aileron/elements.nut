// elements.nut -- small tasks on single elements of the knowledge base, as
// checks of the classes before they are composed into the aileron EHPCS.
//   nutc run examples/aileron/elements.nut -t NAME
use "hydraulics.nut";
use "electrics.nut";

/// Sharp orifice through dp = 0: finite slope, odd in dp.
task orifice_through_zero on SharpOrifice(d = 0.25e-3, Cd = 0.8) {
  given p2 = 0, p1 = sweep(-2e4, 2e4, 9);
  find Q, pcr;
  static;
}

/// The same orifice, solved for the upstream pressure (G form).
task orifice_inverse on SharpOrifice(d = 0.25e-3, Cd = 0.8) {
  given p2 = 0.3e6, Q = 5.9e-6;
  find p1;
  static;
}

/// Servo slit: flow and flow force across overlap, edge and open slit.
task slit_z on ServoSlit {
  given p1 = 21e6, p2 = 10.65e6, z = sweep(-20e-6, 100e-6, 13);
  find Q, Fz, a, L, RL;
  static;
}

/// Servo slit, open: Q against pressure drop (Fp) through dp = 0.
task slit_dp on ServoSlit {
  given p2 = 10e6, z = 0.6e-3, p1 = sweep(9.99e6, 10.01e6, 5);
  find Q, Fz;
  static;
}

/// Nozzle-and-flapper valve: end pressures and jet force against flapper shift.
task pilot_h on NozzleFlapperValve(oil: MIL5606) {
  given p1 = 21e6, p2 = 0.3e6, z = 0, vz = 0, h = sweep(-20e-6, 20e-6, 9);
  find pa, pb, Fhd, Q1, Q2;
  static;
}

/// Torque motor, free spool end (zsp = 0) and no jet force: armature angle
/// against coil voltage (the stops act beyond +-hmax).
task torque_motor on TorqueMotor {
  given Ue = sweep(-8, 8, 9), zsp = 0, Fhd = 0;
  find Ie, fie, h, Fw;
  static;
}

/// A line's pressure drop at a given flow (no inertance in statics).
task line_dp on Line(l = 0.3, d = 8e-3) {
  given Q1 = sweep(0, 6e-4, 4), p2 = 0.3e6;   // (given Q: see docs/aileron.md, compiler notes)
  find p1, RL, RT, L;
  static;
}

/// Backlash law: force against deflection (weak stiffness inside the play).
class BacklashProbe {
  var bl: BacklashLaw(b = 1e-4, c = 1e7, d = 1e4);
  var x [m] "deflection [m]", v [m/s] "deflection rate [m/s]", F [N] "force [N]";
  rel F = bl.F(x, v);
}
task backlash_x on BacklashProbe {
  given v = 0, x = sweep(-1e-4, 1e-4, 9);
  find F;
  static;
}
/// ... and its inverse: the deflection under a force (Newton on a monotone law).
task backlash_inverse on BacklashProbe {
  given v = 0, F = -300;
  find x;
  static;
}
