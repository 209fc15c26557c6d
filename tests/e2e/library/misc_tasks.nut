// Lines, mechanics, electrics and control blocks of the knowledge base in small
// tasks, against the closed forms written out in tests/e2e/library.sh.
use "drives.nut";
use "circuits.nut";
use "control.nut";
use "lines.nut";

/// A mass with end stops pushed at 50 N from rest: free, x = F*t^2/(2m), until the stop at 0.1 m.
task mass_push on MassStops(m = 2, x0 = 0.05) { given F1 = 50, F2 = 0; find x, v, Fst; transient(t1 = 0.2, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12); }
/// Lifted by a constant force: a = F/m - g.
task lift on GravityLoad(m = 10) { given F1 = 150; find v; transient(t1 = 1, dt = 0.25, method = rk4); }
task lift_static on GravityLoad(m = 10, theta = 0.5) { given v = 0; find F1; static; }
/// Lever and gear, statics and kinematics.
task lever on Lever(a1 = 0.1, a2 = 0.3) { given v1 = 0.2, F2 = 100; find v2, F1; static; }
task gear on Gear(i = 4) { given om1 = 100, T1 = 2; find om2, T2; static; }
task gear_back on Gear(i = 4) { given om2 = 25, T2 = 8; find om1, T1; static; }
task rack on RackPinion(r = 0.025) { given om1 = 40, F2 = 400; find v2, T1; static; }

/// A series RLC circuit switched onto 10 V: the underdamped step response.
class RLC {
  var src: VoltageSource(U0 = 10);
  var r: Resistor(R = 10);
  var l: Inductor(L = 10e-3);
  var c: Capacitor(C = 10e-6);
  var gnd: Ground;
  rel src.right = r.left;
  rel r.right = l.left;
  rel l.right = c.left;
  rel c.right = gnd.left;
}
task rlc on RLC { find c.uc, l.I; transient(t1 = 5e-3, dt = 1e-4, method = dopri5, rtol = 1e-10, atol = 1e-12); }
/// A divider with a node: 12 V over 1 k to a node, 2 k and 3 k to ground.
class Divider {
  var src: VoltageSource(U0 = 12);
  var r1: Resistor(R = 1e3);
  var n: ElecNode;
  var r2: Resistor(R = 2e3);
  var r3: Resistor(R = 3e3);
  var g2: Ground;
  var g3: Ground;
  rel src.right = r1.left;
  rel r1.right = n.left;
  rel n.right = r2.left;
  rel n.branch = r3.left;
  rel r2.right = g2.left;
  rel r3.right = g3.left;
}
task divider on Divider { find n.U1, r2.I, r3.I; static; }
/// Diode curve.
task diode on Diode { given U1 = sweep(-1, 2, 7), U2 = 0; find I; static; }
/// DC motor: steady speed at 24 V and 0.2 N*m; the speed the torque allows (static).
task motor_static on DCMotor { given U1 = 24, U2 = 0, T = 0.2; find om, I; static; }
task motor_start on DCMotor(La = 1e-6) { given U1 = 24, U2 = 0, T = 0; find om, I; transient(t1 = 0.05, dt = 1e-3, method = cvode, rtol = 1e-9, atol = 1e-12); }

/// Control blocks: step responses and curves.
task lag1 on FirstOrderLag(k = 2, T = 0.5) { given u = 1; find y; transient(t1 = 2, dt = 0.1, method = dopri5, rtol = 1e-10, atol = 1e-12); }
task lag2 on SecondOrderLag(w = 10, z = 0.3) { given u = 1; find y; transient(t1 = 1, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12); }
task leadlag on LeadLag(k = 1, T1 = 0.2, T2 = 0.05) { given u = 1; find y; transient(t1 = 0.3, dt = 0.05, method = dopri5, rtol = 1e-10, atol = 1e-12); }
task integ on Integrator(k = 3) { given u = 2; find y; transient(t1 = 1, dt = 0.5, method = rk4); }
task limiter on Limiter(lo = -1, hi = 2) { given u = sweep(-3, 4, 8); find y; static; }
task deadzone on DeadZone(b = 0.5) { given u = sweep(-2, 2, 9); find y; static; }
task amp on Amplifier(k = 10, ysat = 10) { given u = sweep(-2, 2, 9); find y; static; }
task lookup on Lookup5(x1 = 0, x2 = 1, x3 = 2, x4 = 4, x5 = 8, y1 = 0, y2 = 2, y3 = 3, y4 = 3, y5 = -1) { given u = sweep(-1, 9, 21); find y; static; }
/// PI with anti-windup against an integrator plant saturating: the integral pulled back.
class PIloop {
  var c: PI(kp = 2, ki = 5, lo = -1, hi = 1, Tt = 0.1);
  var p: Integrator(k = 1);
  rel c.r = 3;
  rel c.ym = p.y;
  rel p.u = c.y;
}
task piloop on PIloop { find p.y, c.y, c.xi; transient(t1 = 6, dt = 0.05, method = dopri5, rtol = 1e-9, atol = 1e-12); }

/// Lines: lumped and distributed, closed at the right, the left end raised smoothly by 0.02 MPa.
class ClosedPipe super Element {
  param N = 20, l = 10, d = 20e-3, p0 = 10e6, dp = 0.02e6, Tr = 0.014;
  var oil: HLP22;
  var line: DistributedLine(oil = oil, N = N, l = l, d = d, lambda = 0, p0 = p0);
  rel line.p1 = p0 + dp*(if time < Tr then 0.5*(1 - cos(pi*time/Tr)) else 1);
  rel line.Q2 = 0;
}
task ring20 on ClosedPipe { find line.p2; transient(t1 = 0.5, dt = 1e-4, method = rk4); }
task ring5 on ClosedPipe(N = 5) { find line.p2; transient(t1 = 0.5, dt = 1e-4, method = rk4); }
class ClosedLumped super Element {
  param l = 10, d = 20e-3, p0 = 10e6, dp = 0.02e6;
  var oil: HLP22;
  var line: LumpedLine(oil = oil, l = l, d = d, lambda = 0, p0 = p0);
  rel line.p1 = p0 + dp;
  rel line.Q2 = 0;
}
task ring_lumped on ClosedLumped { find line.p2; transient(t1 = 0.5, dt = 1e-4, method = rk4); }
/// The same loop without anti-windup (Tt huge): the integral winds up while the output is limited.
task piloop_windup on PIloop(c.Tt = 1e9) { find p.y, c.y, c.xi; transient(t1 = 6, dt = 0.05, method = dopri5, rtol = 1e-9, atol = 1e-12); }
