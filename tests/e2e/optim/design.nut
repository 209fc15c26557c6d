// Static design problems with closed-form optima (tests/e2e/optim.sh).

/// An open-top cylindrical tank: radius r, height h.
class Tank {
  param r = 1 "radius, m", h = 1 "height, m";
  param pi = 3.141592653589793;
  var V "volume, m^3", S "sheet area, m^2";
  rel V = pi*r^2*h;
  rel S = pi*r^2 + 2*pi*r*h;
}

/// The least sheet for at least 2 m^3: r = h = (2/pi)^(1/3).
task tank on Tank {
  find V, S;
  static;
  vary r in [0.1, 5] = 1, h in [0.1, 5] = 2;
  minimize S;
  subject to V >= 2;
  algorithm = cobyla;
  xtol = 1e-12;
}

/// The same with the volume as an equality, by SLSQP (finite-difference gradients).
task tank_eq on Tank {
  find V, S;
  static;
  vary r in [0.1, 5] = 1, h in [0.1, 5] = 2;
  minimize S;
  subject to V == 2;
  algorithm = slsqp;
  xtol = 1e-12;
}

/// Rosenbrock's valley: the minimum 0 at a = b = 1.
class Valley {
  param a = 0, b = 0;
  var f;
  rel f = (1 - a)^2 + 100*(b - a^2)^2;
}

task valley on Valley {
  find f;
  static;
  vary a in [-2, 2] = -1.2, b in [-2, 2] = 1;
  minimize f;
  xtol = 1e-12;
  maxeval = 5000;
}

/// y = sqrt(x - 1) fails below x = 1: the global search probes there.
class Root {
  param x = 2;
  var y;
  rel y = sqrt(x - 1);
}

task root_error on Root {
  find y;
  static;
  vary x in [0, 3] = 2;
  minimize (y - 0.5)^2;
  algorithm = direct;
  maxeval = 300;
}

task root_penalty on Root {
  find y;
  static;
  vary x in [0, 3] = 2;
  minimize (y - 0.5)^2;
  algorithm = direct;
  maxeval = 300;
  on_failure = penalty;
}

/// An orifice's characteristic curve: Cd from measured flows.
class Orifice {
  param Cd = 0.6 "discharge coefficient", A = 1e-5 "area, m^2", rho = 870 "density, kg/m^3";
  var dp "pressure drop, Pa", Q "flow, m^3/s";
  rel Q = Cd*A*sqrt(2/rho*dp);
}

task curve on Orifice {
  given dp = sweep(1e5, 1e7, 11);
  find Q;
  static;
  vary Cd in [0.1, 1] = 0.5;
  fit Q to "orifice.csv";
  xtol = 1e-12;
}

/// Steady motion of a mass on a spring and a damper: F = c v + k x, x held.
class MassDamper {
  param m = 2, c = 3, k = 5;
  var x = 0.1, v, F;
  rel der(x) = v;
  rel m*der(v) = F - c*v - k*x;
}

/// The speed at which the drive needs F = 4: v = (4 - k x)/c = 7/6.
task speed on MassDamper {
  given v = 0.5;
  find F;
  steady;
  vary v in [0, 2];
  minimize (F - 4)^2;
  xtol = 1e-12;
}
