// A volume filled through one orifice and drained through another: the
// volume elastance takes the Z form, both orifices the Y form.
class Orifice {
  param K = 2e-8;
  var p1, p2, Q;
  alias left = (p1, Q), right = (p2, Q);
  rel Q = K*sqrt(p1 - p2);
}
class Volume {
  param E = 1.5e9, V = 1e-4;
  var p = 0, Q1, Q2;
  alias left = (p, Q1), right = (p, Q2);
  rel der(p) = E/V*(Q1 - Q2);
}
class Circuit {
  var c: Volume, a: Orifice, b: Orifice(K = 1e-8);
  var ps, pt;
  rel a.right = c.left;
  rel c.right = b.left;
  rel ps = a.p1;
  rel pt = b.p2;
}
task fill on Circuit { given ps = 10e6, pt = 0; find c.p, a.Q; transient(t1 = 0.05, dt = 1e-5); }
