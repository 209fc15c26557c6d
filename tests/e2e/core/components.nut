// Shared components and class choice (DESIGN.md): one liquid for the whole
// drive, each element evaluating it at its own pressure.
class Liquid {
  param T = 40, air = 0.005, rho15 = 870;
  param alfa = (4 + 0.1*T)*1e-4;
  fun E(p) = 1/(1/(14*p + 1.84e9) + air/(p + 1e5));
  fun rho(p) = rho15/(1 + alfa*(T - 15))*(1 + p/E(p));
}
class HLP22 super Liquid { param rho15 = 872; }
class MIL5606 super Liquid { param rho15 = 860; }
class Probe {
  var oil: Liquid;
  var p, E, rho;
  rel E = oil.E(p);
  rel rho = oil.rho(p);
}
class Drive {
  var oil: HLP22(T = 40);
  var a: Probe(oil = oil), b: Probe(oil = oil);
  var own: Probe;        // unbound: its own Liquid with defaults
}
task warm on Drive {
  given a.p = 1e7, b.p = 0, own.p = 1e7;
  find a.rho, b.E, own.rho;
  static;
}
task cold on Drive(oil: MIL5606(T = -20)) {
  given a.p = 1e7, b.p = 0, own.p = 1e7;
  find a.rho, b.E, own.rho;
  static;
}
