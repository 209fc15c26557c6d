// A turbulent orifice solved for its outlet pressure: p2 = p1 - rho/2*(Q/(Cd*A))^2.
class Orifice {
  param Cd = 0.62, A = 1e-6, rho = 870;
  var p1, p2, Q;
  rel Q = Cd*A*sqrt(2/rho)*sqrt(p1 - p2);
}
task flow on Orifice { given p1 = 21e6, Q = 1e-4; find p2; static; }
