// The signal classes of signals.nut against the built-in signals and their
// closed forms, and a signal chosen by class choice.
use "signals.nut";
use "mechanics.nut";

/// A measured input: the table signal as a subclass.
class Measured super Signal { rel y = table("signal_input.csv"); }

/// Every signal class beside the built-in of the same name.
class AllSignals {
  var st: Step(v0 = 1, v1 = 3, at = 0.25);
  var ra: Ramp(t0 = 0.2, t1 = 0.6, v0 = -1, v1 = 2);
  var si: Sine(amp = 2, f = 3, phase = 0.5, offset = 1);
  var pu: Pulse(low = 0.5, high = 4, t_on = 0.1, width = 0.05, period = 0.2);
  var one: Pulse(high = 2, t_on = 0.3, width = 0.2);
  var tb: Measured;
  var co: Constant(c = 7);
  var bst, bra, bsi, bpu, bone, btb;
  rel bst = step(1, 3, 0.25);
  rel bra = ramp(0.2, 0.6, -1, 2);
  rel bsi = sine(2, 3, 0.5, 1);
  rel bpu = pulse(0.5, 4, 0.1, 0.05, 0.2);
  rel bone = pulse(0, 2, 0.3, 0.2);
  rel btb = table("signal_input.csv");
}
task all on AllSignals {
  find st.y, bst, ra.y, bra, si.y, bsi, pu.y, bpu, one.y, bone, tb.y, btb, co.y;
  transient(t1 = 1, dt = 0.0125, method = rk4);
}

/// A mass pushed by a force signal, chosen per task: v(t) = integral of F/m.
class Pushed {
  var u: Signal;
  var body: Mass(m = 2);
  rel body.F1 = u.y;
  rel body.F2 = 0;
}
/// A force pulse of 4 N for 0.1 s from t = 0.0123 (off the output grid):
/// the edges are located as events, so v(t) = 2*(t - 0.0123) during the
/// pulse and 0.2 m/s after it.  RK4 (exact on piecewise-linear v) and CVODE.
task pushed_rk4 on Pushed(u: Pulse(high = 4, t_on = 0.0123, width = 0.1)) {
  find body.v;
  transient(t1 = 0.5, dt = 0.05, method = rk4);
}
task pushed_cvode on Pushed(u: Pulse(high = 4, t_on = 0.0123, width = 0.1)) {
  find body.v;
  transient(t1 = 0.5, dt = 0.05, method = cvode, rtol = 1e-8, atol = 1e-12);
}
/// A ramp force 0 -> 6 N over 0.3 s, by RK4: v = 5*t^2, then 0.45 + 3*(t - 0.3).
task ramped on Pushed(u: Ramp(t1 = 0.3, v1 = 6)) {
  find body.v;
  transient(t1 = 0.5, dt = 0.01, method = rk4);
}
