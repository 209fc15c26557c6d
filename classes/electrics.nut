// electrics.nut -- flight control computer, torque motor, position sensor.
use "ports.nut";
use "mechanics.nut";

/// Input stage of the flight control computer: the control input voltage
/// Uin from the (auto)pilot draws the control input current Iin = Uin/Rin.
class InputStage super ElecTwoPort {
  param Rin = 10e3 [Ohm] "input resistance [Ohm]; assumption";
  rel I1 = U1/Rin;
}

/// Flight control computer (servo amplifier of the position loop):
///   eU = Uin - Uf - Ud                         error voltage [V]
///   Ue = Usat*tanh(Ka*eU/Usat)                 smooth output saturation
///   Ud = Kdp*(pL - pLf) + Kdv*vr               damper voltage
///   der(pLf) = (pL - pLf)/tdp                  (pL = p1ch - p2ch)
/// The damper voltage is a dynamic (high-passed) load-pressure feedback,
/// which damps the load resonance and vanishes in statics and steady-state
/// motion, plus an optional rate term Kdv*vr (the paper's fbetSt uses vr).
class FlightControlComputer super Element {
  param Rin = 10e3 [Ohm] "input resistance [Ohm]; assumption";
  param Ka = 10 [V/V] "amplifier gain [V/V]; aileron model: Kf*Rc/Ks = 1 A/m * 1000 Ohm/(100 V/m) (docs/aileron.md)";
  param Usat = 8 [V] "output voltage limit [V]; aileron model: Rc * rated 8 mA (PHYSICS.md)";
  param Kdp = 3e-7 [V/Pa] "dynamic pressure feedback gain [V/Pa]; aileron model choice: 3 mm/MPa at Ks = 100 V/m (docs/aileron.md)";
  param tdp = 0.2 [s] "time constant of the pressure high-pass [s]; aileron model choice (docs/aileron.md)";
  param Kdv = 0 [V*s/m] "rate feedback gain [V*s/m]; off (the paper's fbetSt(vr) input kept)";
  var inp: InputStage(Rin = Rin);
  var Uin [V] "control input voltage [V]", Iin [A] "control input current [A]";
  var Uf [V] "position feedback voltage [V]", Ud [V] "damper voltage [V]", eU [V] "error voltage [V]";
  var Ue [V] "output voltage to the torque motor [V]";
  var pL [Pa] "load pressure p1ch - p2ch [Pa]", pLf = 0 [Pa] "low-passed load pressure [Pa]", vr [m/s] "rod velocity [m/s]";
  rel inp.U1 = Uin;
  rel inp.I1 = Iin;
  rel der(pLf) = (pL - pLf)/tdp;
  rel Ud = Kdp*(pL - pLf) + Kdv*vr;
  rel eU = Uin - Uf - Ud;
  rel Ue = Usat*tanh(Ka*eU/Usat);
}

/// Torque motor coil: Lc*der(Ie) = Ue - Rc*Ie - Kb*ome.  With Kb = 0 the
/// back-emf is neglected (a current-feedback servo amplifier cancels it).
class Coil super Element {
  param Rc = 1000 [Ohm] "coil resistance [Ohm]; aileron model choice: 8 V at the rated 8 mA (PHYSICS.md, Moog 30 class)";
  param Lc = 0.5 [H] "coil inductance [H]; assumption (L/R = 0.5 ms)";
  param Kb = 0 [V*s/rad] "back-emf constant [V*s/rad]; 0: neglected (current-feedback amplifier)";
  var Ue [V] "coil voltage [V]", Ie = 0 [A] "coil current [A]", ome [rad/s] "armature angular velocity [rad/s]";
  rel Lc*der(Ie) = Ue - Rc*Ie - Kb*ome;
}

/// Electromechanical transducer (torque motor) with armature/flapper and the
/// feedback spring to the spool (force feedback, PHYSICS.md):
///   Td = Kt*Ie + Km*fie                            (Km: magnetic spring, > 0 destabilising)
///   Fw = Kw*((r + b)*fie + zsp)                    (feedback spring force)
///   Ja*der(ome) = Td - Kat*fie - Ba*ome + r*Fhd - (r + b)*Fw - Tstop
///   der(fie) = ome,  h = r*fie                     (flapper shift at the nozzles)
/// Tstop: elastic stops at flapper travel +-hmax (BacklashLaw).
class TorqueMotor super Element {
  param Kt = 6.0 [N*m/A] "torque constant [N*m/A]; aileron model, derived: rated 8 mA -> spool 0.68 mm (docs/aileron.md)";
  param Km = 8 [N*m/rad] "magnetic spring [N*m/rad]; aileron model choice: net armature stiffness Kat - Km = 8 (docs/aileron.md)";
  param Kat = 16 [N*m/rad] "armature pivot (flexure tube) stiffness [N*m/rad]; aileron model choice (docs/aileron.md)";
  param Ja = 2e-7 [kg*m2] "armature and flapper inertia [kg*m2]; aileron model choice: armature ~1 kHz (docs/aileron.md)";
  param Ba = 1.2e-3 [N*m*s/rad] "armature damping [N*m*s/rad]; aileron model choice: zeta ~0.4 (docs/aileron.md)";
  param r = 8.5e-3 [m] "pivot to nozzle axis [m]; aileron model choice (docs/aileron.md)";
  param b = 15e-3 [m] "nozzle axis to feedback spring ball [m]; aileron model choice (docs/aileron.md)";
  param Kw = 3000 [N/m] "feedback spring stiffness [N/m]; aileron model choice: spool loop ~85 Hz (docs/aileron.md)";
  param hmax = 30.5e-6 [m] "flapper travel to the stops [m]; PHYSICS.md";
  param kstop = 200 [N*m/rad] "stop stiffness [N*m/rad]; assumption (12x the pivot stiffness Kat)";
  param dstop = 2e-3 [N*m*s/rad] "stop damping [N*m*s/rad]; assumption";
  param Rc = 1000 [Ohm] "coil resistance [Ohm]; as Coil";
  param Lc = 0.5 [H] "coil inductance [H]; as Coil";
  param Kb = 0 [V*s/rad] "back-emf constant [V*s/rad]; as Coil";
  var coil: Coil(Rc = Rc, Lc = Lc, Kb = Kb);
  var stop: BacklashLaw(b = 2*hmax/r, c = kstop, d = dstop, cgap = 0);
  var Ue [V] "coil voltage [V]", Ie [A] "coil current (the paper's Ie) [A]";
  var fie = 0 [rad] "armature angle (the paper's fie) [rad]", ome = 0 [rad/s] "armature angular velocity [rad/s]";
  var h [m] "flapper shift at the nozzles [m]", zsp [m] "spool shift [m]";
  var Fhd [N] "jet force on the flapper, +h [N]", Fw [N] "feedback spring force [N]", Td [N*m] "magnetic torque [N*m]";
  rel coil.Ue = Ue;
  rel coil.Ie = Ie;
  rel coil.ome = ome;
  rel Td = Kt*Ie + Km*fie;
  rel Fw = Kw*((r + b)*fie + zsp);
  rel Ja*der(ome) = Td - Kat*fie - Ba*ome + r*Fhd - (r + b)*Fw - stop.F(fie, ome);
  rel der(fie) = ome;
  rel h = r*fie;
}

/// Position sensor (LVDT with demodulator): gain Ks and a second-order
/// filter (PHYSICS.md: 310 rad/s, zeta 0.5):
///   der(xf) = vf,  der(vf) = wf^2*(x - xf) - 2*zf*wf*vf,  Uf = Ks*xf.
class PositionSensor super Element {
  param Ks = 100 [V/m] "sensor gain [V/m]; +-6 V over +-60 mm";
  param wf = 310 [rad/s] "filter natural frequency [rad/s]; PHYSICS.md";
  param zf = 0.5 [-] "filter damping ratio [-]; PHYSICS.md";
  var x [m] "measured displacement [m]", xf = 0 [m] "filtered displacement [m]", vf = 0 [m/s] "its rate [m/s]";
  var Uf [V] "feedback voltage [V]";
  rel der(xf) = vf;
  rel der(vf) = wf^2*(x - xf) - 2*zf*wf*vf;
  rel Uf = Ks*xf;
}
