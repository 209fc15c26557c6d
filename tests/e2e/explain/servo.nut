// The servo valve's slit resistors of the aileron paper (Tables 4-6): one
// slit, and slits in pairs joined to a cylinder chamber by a tee.  The
// forms nutc names must be the paper's (tests/e2e/explain.sh).
/// A servo-valve slit: the flow through a sharp edge whose opening u + s*z
/// follows the spool position z (u: underlap, s = +1 or -1), and the flow
/// force on the spool.
class Slit {
  param K = 2.77e-4, kf = 4e-3, u = 1e-4, s = 1;
  var pa, pb, Q, F, z;
  rel Q = K*(u + s*z)*sqrt(pa - pb);
  rel F = kf*(u + s*z)*(pa - pb);
}
/// Spool port on the right (RS1, RS3).
class SlitR super Slit { alias port1 = (pa, Q), port2 = (pb, Q), port4 = (F, z); }
/// Spool port on the left (RS2, RS4).
class SlitL super Slit { alias port1 = (pa, Q), port2 = (pb, Q), port3 = (F, z); }

/// Tee coupling IE with its branch on the right: Q1 = Q2 + Q3.
class TeeR { var p, Q1, Q2, Q3; alias port1 = (p, Q1), port2 = (p, Q2), port4 = (p, Q3); rel Q1 = Q2 + Q3; }
/// Tee coupling with its branch on the left: Q3 = Q1 + Q2.
class TeeL { var p, Q1, Q2, Q3; alias port1 = (p, Q1), port2 = (p, Q2), port3 = (p, Q3); rel Q3 = Q1 + Q2; }

/// RS1 (pp to chamber 1) and RS3 (chamber 1 to tank) joined by a tee.
class Pair13 {
  var rs1: SlitR(s = 1), rs3: SlitR(s = -1), ie: TeeR;
  var F;
  rel rs1.port2 = ie.port1;
  rel ie.port4 = rs3.port1;
  rel rs3.z = rs1.z;
  rel F = rs1.F + rs3.F;
  alias port1 = (rs1.pa, rs1.Q), port2 = (ie.p, ie.Q2), port4 = (rs3.pb, rs3.Q), port6 = (F, rs1.z);
}
/// RS2 (pp to chamber 2) and RS4 (chamber 2 to tank), the tee's branch to the left.
class Pair24 {
  var rs2: SlitL(s = -1), rs4: SlitL(s = 1), ie: TeeL;
  var F;
  rel rs2.port2 = ie.port3;
  rel ie.port2 = rs4.port1;
  rel rs4.z = rs2.z;
  rel F = rs2.F + rs4.F;
  alias port1 = (ie.p, ie.Q1), port2 = (rs4.pb, rs4.Q), port3 = (rs2.pa, rs2.Q), port5 = (F, rs2.z);
}
// Table 4: one slit (RS1, RS3 with the spool port on the right; RS2, RS4 on the left)
task rs1_g on SlitR { given z = 0, pa = 10e6, Q = 5e-5; find pb, F; static; }
task rs1_y on SlitR { given z = 0, pa = 10e6, pb = 4e6; find Q, F; static; }
task rs3_h on SlitR(s = -1) { given z = 0, pb = 0, Q = 5e-5; find pa, F; static; }
task rs3_y on SlitR(s = -1) { given z = 0, pa = 4e6, pb = 0; find Q, F; static; }
task rs2_g on SlitL(s = -1) { given z = 0, pa = 10e6, Q = 5e-5; find pb, F; static; }
task rs2_y on SlitL(s = -1) { given z = 0, pa = 10e6, pb = 4e6; find Q, F; static; }
task rs4_h on SlitL { given z = 0, pb = 0, Q = 5e-5; find pa, F; static; }
task rs4_y on SlitL { given z = 0, pa = 4e6, pb = 0; find Q, F; static; }
// Tables 5 and 6: the pairs; PQ: the chamber flow given, QQ: the chamber pressure given
task pq13 on Pair13 { given rs1.z = 0, rs1.pa = 10e6, rs3.pb = 0, ie.Q2 = 1e-5; find ie.p, F; static; }
task qq13 on Pair13 { given rs1.z = 0, rs1.pa = 10e6, rs3.pb = 0, ie.p = 6e6; find ie.Q2, F; static; }
task pq24 on Pair24 { given rs2.z = 0, rs2.pa = 10e6, rs4.pb = 0, ie.Q1 = 1e-5; find ie.p, F; static; }
task qq24 on Pair24 { given rs2.z = 0, rs2.pa = 10e6, rs4.pb = 0, ie.p = 6e6; find ie.Q1, F; static; }

// The whole valve: both pairs on one spool, supply and tank shared.
class Valve {
  var p13: Pair13, p24: Pair24;
  var pp, pt, z, Q1ch, Q2ch, p1ch, p2ch, F;
  rel pp = p13.rs1.pa; rel pp = p24.rs2.pa;
  rel pt = p13.rs3.pb; rel pt = p24.rs4.pb;
  rel z = p13.rs1.z; rel z = p24.rs2.z;
  rel Q1ch = p13.ie.Q2; rel Q2ch = p24.ie.Q1;
  rel p1ch = p13.ie.p; rel p2ch = p24.ie.p;
  rel F = p13.F + p24.F;
}
task blocked on Valve { given pp = 10e6, pt = 0, z = 2e-5, Q1ch = 0, Q2ch = 0; find p1ch, p2ch, F; static; }
