// signals.nut -- the disturbance inputs as classes: step, ramp, sine, pulse
// and (by a one-line subclass) table.  A task may give an input a signal
// directly (`given Uin = step(0, 5, 0.01)`); a class does the same inside a
// model, so that a subsystem carries its own disturbance and a task can swap
// it by class choice:
//   class Rig { var u: Signal; rel drive.Uin = u.y; ... }
//   task go on Rig(u: Step(v1 = 5, at = 0.01)) { ... }
// The switches are written as comparisons of `time`, so every integrator
// locates them as events (the built-in step() inside a relation is only a
// function of time).  Each class has the same edges as the built-in signal
// of its name (runtime/signal.c): a step has its new value at t = at.  The
// output y has the unit of whatever it drives.  A signal can drive an input
// that the plan computes from (a voltage, a force, a supply pressure); a
// given coordinate whose derivative is needed (a position) must still be a
// task's `given x = sine(...)`, which the planner differentiates.
use "ports.nut";

/// Signal base class: the output y, no relation of its own.  A component
/// declared as a Signal takes a subclass by class choice; left a Signal, y
/// is a variable the task must give or the plan reports undetermined.
class Signal super Element {
  var y "signal value [unit of the driven variable]";
}

/// The constant signal y = c (the null disturbance by default).
class Constant super Signal {
  param c = 0 "value [unit of y]; 0: no disturbance";
  rel y = c;
}

/// Step from v0 to v1 at time `at` (the built-in step(v0, v1, at); `to`
/// is a keyword, hence v0, v1 as in Ramp).  Defaults: the unit step at 0.
class Step super Signal {
  param v0 = 0 "value before the step [unit of y]";
  param v1 = 1 "value from the step on [unit of y]";
  param at = 0 [s] "time of the step [s]";
  rel y = if time < at then v0 else v1;
}

/// Ramp from v0 at t0 to v1 at t1, constant before and after (the built-in
/// ramp(t0, t1, v0, v1)); t1 <= t0 is a step at t0.  Defaults: 0 to 1
/// over the first second.
class Ramp super Signal {
  param t0 = 0 [s] "start of the ramp [s]";
  param t1 = 1 [s] "end of the ramp [s]";
  param v0 = 0 "value up to t0 [unit of y]";
  param v1 = 1 "value from t1 on [unit of y]";
  rel y = if time < t0 then v0 else (if time < t1 then v0 + (v1 - v0)*(time - t0)/(t1 - t0) else v1);
}

/// Sine y = offset + amp*sin(2*pi*f*time + phase) (the built-in
/// sine(amp, f, phase, offset)).  Defaults: the unit sine at 1 Hz.
class Sine super Signal {
  param amp = 1 "amplitude [unit of y]";
  param f = 1 [Hz] "frequency [Hz]";
  param phase = 0 [rad] "phase at t = 0 [rad]";
  param offset = 0 "mean value [unit of y]";
  rel y = offset + amp*sin(2*pi*f*time + phase);
}

/// Pulse: `high` on [t_on + k*period, t_on + k*period + width), `low`
/// otherwise; period <= 0 gives one pulse (the built-in pulse(low, high,
/// t_on, width, period)).  Defaults: one unit pulse of 0.1 s at 0.  The
/// edges are compared as times, t_on + k*period + width, as the built-in
/// does (a difference such as t - t_on - k*period would put an edge on
/// the output grid an ulp off).
class Pulse super Signal {
  param low = 0 "value outside the pulses [unit of y]";
  param high = 1 "value during a pulse [unit of y]";
  param t_on = 0 [s] "start of the first pulse [s]";
  param width = 0.1 [s] "pulse width [s]";
  param period = 0 [s] "repetition period [s]; <= 0: a single pulse";
  fun k0(t) = floor((t - t_on)/period);
  fun k(t) = if t_on + (k0(t) + 1)*period - t <= 1e-12*period then k0(t) + 1 else k0(t);
  fun fall(t) = if period > 0 then t_on + k(t)*period + width else t_on + width;
  rel y = if time < t_on then low else (if time < fall(time) then high else low);
}

// Table: a file name cannot be a parameter (parameters are numbers), so a
// tabulated signal is a subclass that names its file (a path relative to
// the file that holds the class; first column time, then the value):
//   /// The measured command of test 12.
//   class Command12 super Signal { rel y = table("command12.csv"); }
