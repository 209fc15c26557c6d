// waterhammer.nut -- a long pressure line closed fast at its end (docs/waterhammer.md):
// a 5 MPa supply feeds 20 m of 10 mm steel tube (FDDistributedLine: 20
// segments with the frequency-dependent friction of laminar flow) ending in
// a valve (VariableOrifice) that passes 14 L/min and is shut in 2 ms, much
// faster than the line's round trip 2L/c (28 ms).  The pressure at the
// valve jumps by Joukowsky's rho*c*v0 and rings at the quarter-wave period
// 4L/c, damped by the friction; the same line with steady friction only
// (DistributedLine) rings longer.  A LiquidProbe gives the oil's E and rho
// at the supply pressure, which the wave speed is made of.
use "lines.nut";
use "hydraulics.nut";
use "sources.nut";
use "signals.nut";
use "liquids.nut";

/// The line.  HLP46 at 40 degC without undissolved air (so the wave speed
/// is the liquid's and the wall's), 10 x 1.5 mm steel tube (Ewall = 3e10 Pa),
/// laminar (Re ~ 600): lambda = 0.  The valve's area: open A0 until t_c,
/// shut over dt_c by a Ramp (to Amin, its leakage).
class WaterHammer super Element {
  param ps = 5e6 [Pa] "supply pressure [Pa]";
  param L = 20 [m] "line length [m]";
  param d = 10e-3 [m] "inner diameter [m]";
  param A0 = 4e-6 [m2] "valve area, open [m2]";
  param t_c = 0.3 [s] "start of the closure [s]", dt_c = 2e-3 [s] "closing time [s]";
  var oil: HLP46(air = 0) "ISO VG 46 at 40 degC, no undissolved air";
  var probe: LiquidProbe(oil = oil) "E, rho and nu at the supply pressure";
  var supply: PressureSource(ps = ps);
  var line: FDDistributedLine(oil = oil, N = 20, l = L, d = d, lambda = 0, Ewall = 3e10, p0 = ps) "the pressure line";
  var valve: VariableOrifice(oil = oil) "the valve at the line's end";
  var closing: Ramp(t0 = t_c, t1 = t_c + dt_c, v0 = A0, v1 = 0) "the valve's area over time";
  var tank: Tank;
  var pv [Pa] "pressure at the valve [Pa]";
  rel supply.right = line.left;
  rel line.right = valve.left;
  rel valve.right = tank.left;
  rel valve.Av = closing.y;
  rel pv = line.p2;
  rel probe.p = ps;
}

/// Open from rest (the flow starts up and settles), shut at 0.3 s.
task hammer on WaterHammer {
  find pv, line.Q1, line.Q2, valve.Q, probe.E, probe.rho;
  transient(t1 = 0.5, dt = 1e-4, method = cvode, rtol = 1e-7, atol = 1e-9);
  plot pv [MPa];
}

/// The same line with steady friction only.
task hammer_steady on WaterHammer(line: DistributedLine) {
  find pv, line.Q1, line.Q2, valve.Q;
  transient(t1 = 0.5, dt = 1e-4, method = cvode, rtol = 1e-7, atol = 1e-9);
  plot pv [MPa];
}

/// The same line filled with an aircraft phosphate-ester fluid (Skydrol,
/// no air), steady friction: its higher density and lower viscosity.  (The
/// line's law stays laminar, lambda = 0, though at Re ~ 2600 the real flow
/// would be transitional: this task is about the wave speed.)
task hammer_skydrol on WaterHammer(line: DistributedLine, oil: Skydrol) {
  find pv, line.Q2, valve.Q, probe.E, probe.rho;
  transient(t1 = 0.5, dt = 1e-4, method = cvode, rtol = 1e-7, atol = 1e-9);
}
