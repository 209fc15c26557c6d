// Units on input: each value below is converted to SI once, at compile time,
// by UDUNITS-2; units.sh compares them with hand-computed SI values.
class Conv {
  param pp = 210 [bar] "supply pressure";
  param nu = 46 [cSt] "kinematic viscosity";
  param Qn = 60 [L/min] "nominal flow";
  param T0 [degC] = 20 "temperature";
  param n = 3000 [rpm] "speed";
  param A = 1 [mm2], d = -2.5 [mm];
  param k = 2*A [m2] "an expression in a unit";
  var p [Pa] = 1 [bar], pa[2] [Pa];
  var x;
  rel x = pp;
  rel p = pp; rel pa[1] = pp; rel pa[2] = 2*pp;
}
task show on Conv { find x, p, pa[2]; static; }

/// The orifice of the README with its supply pressure in bar and in Pa.
class Orifice {
  param Cd = 0.62, A = 1e-6 [m2], rho = 870 [kg/m3];
  var ps [Pa] "supply pressure", p2 [Pa] "downstream pressure", Q [m3/s] "flow";
  rel Q = Cd*A*sqrt(2/rho)*sqrt(ps - p2);
}
task bar on Orifice { given ps = 200 [bar], Q = 1e-4; find p2, Q; static; }
task pa on Orifice { given ps = 20e6, Q = 1e-4; find p2, Q; static; }
task mix on Orifice (A = 1 [mm2]) { given ps = 200e5 [Pa], Q = 6 [L/min]; find p2, Q; static; }
