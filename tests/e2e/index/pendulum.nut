// A pendulum in Cartesian coordinates: a point mass on a rigid massless rod,
// the rod force lam*L per unit of position (lam "per metre"), index 3: the
// constraint x^2 + y^2 = L^2 ties the two positions, and nutc differentiates
// it twice.  Released at rest 60 degrees from the bottom (y up, pivot at 0).
class Pendulum {
  param m = 1 "mass [kg]", L = 1 "rod length [m]", g = 9.81 "gravity [m/s2]";
  param th0 = 1.0471975511965976 "start angle from the bottom [rad]: 60 degrees";
  var x = L*sin(th0) "[m]", y = -L*cos(th0) "[m]", vx = 0 "[m/s]", vy = 0 "[m/s]";
  var lam "rod force / (m*L) per unit of position [1/s2]", E "energy [J]", r "rod length kept [m]";
  rel der(x) = vx;
  rel der(y) = vy;
  rel m*der(vx) = -lam*x;
  rel m*der(vy) = -lam*y - m*g;
  rel x^2 + y^2 = L^2;
  rel E = m/2*(vx^2 + vy^2) + m*g*y;
  rel r = sqrt(x^2 + y^2);
}
/// ten periods (T = 2.1529 s for 60 degrees)
task swing on Pendulum {
  find x, y, vx, vy, lam, E, r;
  transient(t1 = 22, dt = 0.001, method = cvode, rtol = 1e-10, atol = 1e-12);
}
/// the same at a looser tolerance
task loose on Pendulum {
  find x, y, E, r;
  transient(t1 = 22, dt = 0.01, method = cvode, rtol = 1e-8, atol = 1e-10);
}
