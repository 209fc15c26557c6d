// A cylinder from the knowledge base held still against a spring: supply ->
// SharpOrifice -> Chamber, whose wall (the piston, area A) pushes a Mass
// against a Spring.  At rest nothing flows, so the orifice drops nothing:
// p = ps, Q = 0, and the spring carries the piston force: dx = ps*A/c.
// The chamber starts from its class default p0 = 0, far from the answer.
use "hydraulics.nut";
class HeldCylinder {
  param A = 2e-3 "piston area [m2]";
  var oil: Liquid;
  var o: SharpOrifice(oil = oil, d = 1e-3);
  var ch: Chamber(oil = oil, V0 = 1e-4, Aw = A, sgn = 1);
  var load: Mass(m = 10);
  var k: Spring(c = 1e6);
  var ps, v;
  rel o.p1 = ps;
  rel o.right = ch.left;
  rel ch.Q2 = 0;
  rel ch.xw = k.dx;
  rel ch.vw = v;
  rel load.v1 = v;
  rel load.F1 = A*ch.p;
  rel load.F2 = k.F1;
  rel k.v1 = v;
  rel k.v2 = 0;
}
task held on HeldCylinder {
  given ps = 21e6;
  find ch.p, o.Q, k.dx;
  static;
}
