// control.nut -- control blocks: gain, sum, integrator, lags, lead-lag,
// limiter, dead zone, amplifier with saturation, PI and PID with
// anti-windup, a 1-D lookup table; a digital (sampled) PID.  Input u (or u1, u2), output y, both of
// the unit of the signal they carry.  The corners (limits, dead zone,
// table breakpoints) are smooth (smooth.nut), of width e in the unit of u.
use "ports.nut";
use "smooth.nut";

/// Gain: y = k*u.
class Gain {
  param k = 1 "gain [unit of y / unit of u]";
  var u "input", y "output";
  rel y = k*u;
}

/// Sum (difference with k2 = -1): y = k1*u1 + k2*u2.
class Sum {
  param k1 = 1 "weight of u1 [-]";
  param k2 = -1 "weight of u2 [-]; -1: the error u1 - u2";
  var u1 "first input", u2 "second input", y "output";
  rel y = k1*u1 + k2*u2;
}

/// Integrator: der(y) = k*u, y(0) = y0.
class Integrator {
  param k = 1 "gain [1/s]";
  param y0 = 0 "start value; start value";
  var u "input", y = y0 "output";
  rel der(y) = k*u;
}

/// First-order lag: T*der(y) + y = k*u.
class FirstOrderLag {
  param k = 1 "static gain [-]";
  param T = 0.1 "time constant [s]; generic placeholder";
  param y0 = 0 "start value";
  var u "input", y = y0 "output";
  rel T*der(y) = k*u - y;
}

/// Second-order lag: der(y) = yd, der(yd) = w^2*(k*u - y) - 2*z*w*yd.
class SecondOrderLag {
  param k = 1 "static gain [-]";
  param w = 10 "natural frequency [rad/s]; generic placeholder";
  param z = 0.7 "damping ratio [-]";
  param y0 = 0 "start value (at rest)";
  var u "input", y = y0 "output", yd = 0 "its rate";
  rel der(y) = yd;
  rel der(yd) = w^2*(k*u - y) - 2*z*w*yd;
}

/// Lead-lag: y/u = k*(T1*s + 1)/(T2*s + 1), state x with T2*der(x) = u - x:
///   y = k*(x + T1/T2*(u - x))  (T1 > T2: lead, T1 < T2: lag).
class LeadLag {
  param k = 1 "gain [-]";
  param T1 = 0.1 "numerator (lead) time constant [s]; generic placeholder";
  param T2 = 0.01 "denominator (lag) time constant [s]; generic placeholder";
  var u "input", x = 0 "state", y "output";
  rel T2*der(x) = u - x;
  rel y = k*(x + T1/T2*(u - x));
}

/// Limiter: y = u clamped to [lo, hi], corners rounded over e:
///   y = smin(smax(u, lo, e), hi, e).
class Limiter super Smooth {
  param lo = -1 "lower limit";
  param hi = 1 "upper limit";
  param e = 1e-3 "corner smoothing [unit of u]; regularisation";
  var u "input", y "output";
  rel y = smin(smax(u, lo, e), hi, e);
}

/// Dead zone: no output while |u| <= b, u -+ b outside, corners over e:
///   y = sp(u - b, e) - sp(-u - b, e).
class DeadZone super Smooth {
  param b = 0.1 "half width of the dead zone";
  param e = 1e-3 "corner smoothing [unit of u]; regularisation";
  var u "input", y "output";
  rel y = sp(u - b, e) - sp(-u - b, e);
}

/// Amplifier with saturation: y = k*u limited to +-ysat (smooth corners):
///   y = smin(smax(k*u, -ysat, e), ysat, e).
class Amplifier super Smooth {
  param k = 10 "gain [-]; generic placeholder";
  param ysat = 10 "output limit; generic placeholder (a +-10 V amplifier)";
  param e = 1e-3*ysat "corner smoothing; regularisation";
  var u "input", y "output";
  rel y = smin(smax(k*u, -ysat, e), ysat, e);
}

/// PID controller with a filtered derivative, output limits and
/// anti-windup by back-calculation (Astrom & Hagglund, "Advanced PID
/// control", 2006, sec. 3.5): the error e = r - ym,
///   v = kp*e + xi + kd*(e - xd)/Tf,   Tf*der(xd) = e - xd,
///   y = smin(smax(v, lo, ee), hi, ee),
///   der(xi) = ki*e + (y - v)/Tt
/// (while the output is limited, the integrator is pulled back at the rate
/// (y - v)/Tt instead of winding up).  kd = 0 is a PI controller.
class PID super Smooth {
  param kp = 1 "proportional gain";
  param ki = 1 "integral gain [1/s]";
  param kd = 0 "derivative gain [s]; 0: PI";
  param Tf = 1e-3 "derivative filter time constant [s]";
  param Tt = 0.1 "anti-windup tracking time constant [s]; Astrom & Hagglund: ~sqrt(Ti*Td), Ti for a PI";
  param lo = -10 "lower output limit";
  param hi = 10 "upper output limit";
  param ee = 1e-3*(hi - lo) "corner smoothing of the limits; regularisation";
  var r "reference", ym "measurement", err "error r - ym", v "unlimited output", y "output";
  var xi = 0 "integral state", xd = 0 "derivative filter state";
  rel err = r - ym;
  rel Tf*der(xd) = err - xd;
  rel v = kp*err + xi + kd*(err - xd)/Tf;
  rel y = smin(smax(v, lo, ee), hi, ee);
  rel der(xi) = ki*err + (y - v)/Tt;
}

/// PI controller: PID with kd = 0.
class PI super PID {
  param kd = 0 "derivative gain [s]; 0";
}

/// 1-D lookup table of five points (x1 < ... < x5), linear between them and
/// constant outside, the breakpoints rounded over e (a fraction of each
/// interval):  y = y1 + sum_k (y(k+1) - yk)*sclamp((u - xk)/(x(k+1) - xk), e).
/// At a breakpoint the rounding moves y by e/2 times (the step after it
/// minus the step before it: y(k+1) - yk - (yk - y(k-1))); between them by
/// a tail of order e^2.
/// More points: a subclass with more terms.
class Lookup5 super Smooth {
  param x1 = 0, x2 = 1, x3 = 2, x4 = 3, x5 = 4 "breakpoints";
  param y1 = 0, y2 = 1, y3 = 2, y4 = 3, y5 = 4 "values at the breakpoints";
  param e = 1e-3 "corner smoothing, fraction of each interval [-]; regularisation";
  var u "input", y "output";
  fun seg(a, b, ya, yb) = (yb - ya)*sclamp((u - a)/(b - a), e);
  rel y = y1 + seg(x1, x2, y1, y2) + seg(x2, x3, y2, y3) + seg(x3, x4, y3, y4) + seg(x4, x5, y4, y5);
}

/// Digital PID controller of sample period T (a control computer's loop):
/// at each instant t_k the error e_k = r - ym_k is sampled and
///   d_k  = (Tf*d_(k-1) - kd*(ym_k - ym_(k-1)))/(Tf + T)        (filtered derivative of the
///          measurement, backward Euler: no kick when the reference steps)
///   xi_k = xi_(k-1) + T*(ki*e_k + (y_(k-1) - v_(k-1))/Tt)      (integral, back-calculation anti-windup)
///   v_k  = kp*e_k + xi_k + d_k,   y = smin(smax(v, lo, ee), hi, ee)
/// held until the next instant (sample(), language.md "Sampled relations").
/// The first instant is t0, with ym_(-1) = d_(-1) = xi_(-1) = v_(-1) = 0.
/// The smoothed limits leave y - v ~ ee^2/(4*(hi - v)) inside them, which
/// the back-calculation turns into an offset of the error of about
/// (v - y)/(Tt*ki): 1e-10 of the range at the default ee.
class DigitalPID super Smooth {
  param T = 1e-3 "sample period [s]; 1 kHz";
  param kp = 1 "proportional gain";
  param ki = 0 "integral gain [1/s]; 0: none";
  param kd = 0 "derivative gain [s]; 0: none";
  param Tf = 10*T "derivative filter time constant [s]; ten samples";
  param Tt = 0.1 "anti-windup tracking time constant [s]";
  param lo = -10 "lower output limit";
  param hi = 10 "upper output limit";
  param ee = 1e-5*(hi - lo) "corner smoothing of the limits; regularisation";
  var r "reference", ym "measurement", err "error r - ym (continuous)";
  var yh "measurement held since the last instant (ym_(k-1) inside a sample())", d "derivative part", xi "integral part";
  var v "unlimited output, held", y "output, held";
  rel err = r - ym;
  rel yh = sample(ym, T);
  rel d = sample((Tf*d - kd*(ym - yh))/(Tf + T), T);
  rel xi = sample(xi + T*(ki*err + (y - v)/Tt), T);
  rel v = sample(kp*err + xi + T*(ki*err + (y - v)/Tt) + (Tf*d - kd*(ym - yh))/(Tf + T), T);
  rel y = smin(smax(v, lo, ee), hi, ee);
}

/// Rate limiter: y follows u, but no faster than r up or f down.  A fast
/// lag (T, small against the times of interest) whose rate is limited
/// smoothly (smin, smax over e*r):
///   der(y) = smin(smax((u - y)/T, -f, e*f), r, e*r).
/// A step of u is a ramp of slope r (within the corner tail
/// e^2*r^2/(4*((u - y)/T - r))), ending in the lag's exp(-t/T); an input
/// slower than the limits is followed with the lag T*du/dt.
class RateLimiter super Smooth {
  param r = 1 "largest rising rate [unit of u/s]; generic placeholder";
  param f = r "largest falling rate, positive [unit of u/s]; r";
  param T = 1e-3 [s] "time constant of the tracking lag [s]; regularisation";
  param e = 1e-3 [-] "corner smoothing, fraction of the rate [-]; regularisation";
  param y0 = 0 "start value";
  var u "input", y = y0 "output";
  rel der(y) = smin(smax((u - y)/T, -f, e*f), r, e*r);
}

/// Backlash (play) block: the output stays put until the input has moved
/// through the play b, then follows it b/2 behind (the hysteresis of gear
/// play, a lever's slack, a valve poppet's friction):
///   T*der(y) = sp(u - y - b/2, e) - sp(y - u - b/2, e).
/// Rising, y = u - b/2 (plus the lag T*du/dt); falling, y = u + b/2;
/// between, y holds.  T is small against the times of interest; e is
/// kept far smaller than T times the input's rate, since after a reversal
/// the smoothing lets y creep on by about e^2/(4*T*d) per second, d its
/// distance inside the play (0.002 of b at the top of a sine of amplitude
/// 5*b and 1 Hz with e = 1e-3*b, T = 1e-4 s; 1e-6 of b at the defaults).
/// A transient block: in a static task y is undetermined within the play
/// (the smoothing makes it u).
class BacklashBlock super Smooth {
  param b = 0.1 "play (full width) [unit of u]; generic placeholder";
  param T = 1e-3 [s] "time constant of the tracking lag [s]; regularisation";
  param e = 1e-5*b "corner smoothing [unit of u]; regularisation (see the creep above)";
  param y0 = 0 "start value";
  var u "input", y = y0 "output";
  rel T*der(y) = sp(u - y - b/2, e) - sp(y - u - b/2, e);
}

/// 2-D lookup table on a 3 x 3 grid (x1 < x2 < x3 along u1, y1 < y2 < y3
/// along u2, values zij at (xi, yj)), bilinear in each cell and constant
/// outside the grid.  Written with the hat functions of the 1-D table
/// (Lookup5): along u1 with w1 = sclamp((u1 - x1)/(x2 - x1), e), w2 =
/// sclamp((u1 - x2)/(x3 - x2), e), the hats h1 = 1 - w1, h2 = w1 - w2,
/// h3 = w2 (likewise g1, g2, g3 along u2), and
///   z = sum_ij zij*hi*gj
/// -- exactly the bilinear interpolation of the cell (u1, u2) is in, the
/// breakpoints rounded over e (a fraction of each interval; at a breakpoint
/// the value moves by about e/2 of the neighbouring steps).
/// More points: a subclass with more hats.
class Lookup2D super Smooth {
  param x1 = 0, x2 = 1, x3 = 2 "breakpoints along u1";
  param y1 = 0, y2 = 1, y3 = 2 "breakpoints along u2";
  param z11 = 0, z12 = 0, z13 = 0 "values at (x1, y1), (x1, y2), (x1, y3)";
  param z21 = 0, z22 = 1, z23 = 2 "values at (x2, y1), (x2, y2), (x2, y3)";
  param z31 = 0, z32 = 2, z33 = 4 "values at (x3, y1), (x3, y2), (x3, y3); the defaults: z = u1*u2 on the grid";
  param e = 1e-4 [-] "corner smoothing, fraction of each interval [-]; regularisation";
  var u1 "first input", u2 "second input", z "output";
  var h1 [-], h2 [-], h3 [-] "weights along u1 [-]";
  var g1 [-], g2 [-], g3 [-] "weights along u2 [-]";
  rel h1 = 1 - sclamp((u1 - x1)/(x2 - x1), e);
  rel h2 = sclamp((u1 - x1)/(x2 - x1), e) - sclamp((u1 - x2)/(x3 - x2), e);
  rel h3 = sclamp((u1 - x2)/(x3 - x2), e);
  rel g1 = 1 - sclamp((u2 - y1)/(y2 - y1), e);
  rel g2 = sclamp((u2 - y1)/(y2 - y1), e) - sclamp((u2 - y2)/(y3 - y2), e);
  rel g3 = sclamp((u2 - y2)/(y3 - y2), e);
  rel z = (z11*g1 + z12*g2 + z13*g3)*h1 + (z21*g1 + z22*g2 + z23*g3)*h2 + (z31*g1 + z32*g2 + z33*g3)*h3;
}
