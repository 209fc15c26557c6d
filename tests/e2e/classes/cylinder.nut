// A cylinder (the knowledge base's Piston, friction off) driving a mass, with
// its two chambers as volume elastances (Chamber: volume V0 + sgn*A*x, the
// dead volume included in V0) closed at their ports: the hydraulic spring.
// Sizes from PHYSICS.md: A = 5.71e-3 m2, stroke 0.12 m, dead volume 17 % of
// the swept volume, the aileron inertia reflected to the rod (177/0.155^2 kg);
// the piston 20 mm off centre, so that the chamber volumes differ.
use "hydraulics.nut";

class HydraulicSpring {
  param A = 5.71e-3 "piston area [m2]; PHYSICS.md";
  param stroke = 0.12 "stroke [m]; PHYSICS.md";
  param V0 = 0.17*A*stroke + A*stroke/2 "chamber volume at mid stroke [m3]; dead volume 17 % of swept, PHYSICS.md";
  param x0 = 0.02 "piston position [m] (0: mid stroke)";
  param pm = 10.65e6 "operating pressure [Pa]: half the supply";
  param dp0 = 2e3 "initial pressure difference [Pa]: a small disturbance (0.02 % of pm)";
  var oil: HLP22;
  var pis: Piston(A1 = A, A2 = A, mpi = 8, cv = 0, Fcp = 0, kpp = 0, Fcr = 0, kpr = 0);
  var load: Mass(m = 177/0.155^2);
  var cha: Chamber(oil = oil, V0 = V0, Aw = A, sgn = 1, p0 = pm + dp0/2) "chamber 1: grows with x";
  var chb: Chamber(oil = oil, V0 = V0, Aw = A, sgn = -1, p0 = pm - dp0/2) "chamber 2: shrinks with x";
  var x = x0 "piston position [m]", dp "pressure difference [Pa]";
  rel der(x) = pis.vpi;
  rel pis.vcy = 0;
  rel pis.p1ch = cha.p;
  rel pis.p2ch = chb.p;
  rel cha.xw = x;
  rel chb.xw = x;
  rel cha.vw = pis.vpi;
  rel chb.vw = pis.vpi;
  rel cha.Q1 = 0;
  rel cha.Q2 = 0;
  rel chb.Q1 = 0;
  rel chb.Q2 = 0;
  rel load.v1 = pis.vpi;
  rel load.F1 = pis.Fpir;
  rel load.F2 = 0;
  rel dp = cha.p - chb.p;
}

/// Ten periods of the free oscillation from a small pressure disturbance.
task ring on HydraulicSpring {
  find pis.vpi, dp, x;
  transient(t1 = 0.4, dt = 5e-5, method = rk4);
}
