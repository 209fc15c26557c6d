// Poles at the origin, and a slow unstable pole that is not one.
//
// Two tanks joined by a line, nothing flowing in or out: every pair of
// equal levels is an operating point (the Jacobian of the derivatives is
// singular), the volume A1 h1 + A2 h2 is conserved, and one pole is 0.
class Tanks {
  param A1 = 0.7 [m^2], A2 = 1.3 [m^2], R = 3.1e4 [Pa*s/m^3], rho = 870 [kg/m^3], g = 9.81 [m/s^2];
  var h1 = 1.2 [m], h2 = 0.4 [m], Q [m^3/s], Qin [m^3/s];
  rel Q = rho*g*(h1 - h2)/R;
  rel A1*der(h1) = Qin - Q;
  rel A2*der(h2) = Q;
}
task tanks on Tanks { given Qin = 0; find h1; linear; }

// The same with a flow law whose slope depends on the level, 2 K h at
// h1 = h2 = h: the pole -2 K h (1/A1 + 1/A2) tells which point was taken.
class LevelTanks {
  param A1 = 0.7, A2 = 1.3, K = 0.05;
  var h1 = 1.2, h2 = 0.4, Q, Qin;
  rel Q = K*(h1^2 - h2^2);
  rel A1*der(h1) = Qin - Q;
  rel A2*der(h2) = Q;
}
task leveltanks on LevelTanks { given Qin = 0; find h1; linear; }

// A valve at null between the supply and a cylinder's two chambers: at rest
// its flow does not depend on the chambers' pressures, so their sum is free.
class NullServo {
  param m = 50, A = 1e-3, V0 = 2e-4, E = 1.4e9, ps = 10e6, pt = 0, Kv = 2e-8, Kp = 200, b = 2000;
  var x = 0, v = 0, p1 = 5e6, p2 = 5e6, xr, u, Q1, Q2, F;
  rel u = Kp*(xr - x);
  rel Q1 = Kv*u*sqrt(ps - p1);
  rel Q2 = Kv*u*sqrt(p2 - pt);
  rel der(x) = v;
  rel m*der(v) = (p1 - p2)*A - b*v - F;
  rel V0/E*der(p1) = Q1 - A*v;
  rel V0/E*der(p2) = A*v - Q2;
}
task nullservo on NullServo { given xr = 0.01, F = 1000; find x; linear(inputs = (xr, F)); }

// A slow unstable mode (1e-6 1/s) beside a fast stable one (-1e4 1/s):
// tiny against the fast one, but far above its error bound.
class Slow {
  param a = 1e-6, c = 1e4;
  var x = 0, z = 0, u;
  rel der(x) = a*x + u;
  rel der(z) = -c*z + x;
}
task slow on Slow { given u = 0; find z; linear; }

// A cascade of 30 lags, 0.1*i s each: A is triangular, its poles -10/i
// exactly on the diagonal, and far from normal (tiny condition numbers
// s_k, error bounds far above the poles): none of them is at the origin.
class Cascade {
  param N = 30;
  var x[N] = 1, u;
  rel 0.1*der(x[1]) = u - x[1];
  for i in 2 .. N { rel 0.1*i*der(x[i]) = x[i-1] - x[i]; }
}
task cascade on Cascade { given u = 1; find x[N]; linear; }
