// A switch in the right-hand side: x' = 1 below 1, 0.2 above.  From 0.123
// the switch is at t* = 0.877, then x = 1 + 0.2 (t - t*).
class Switch {
  var x = 0.123;
  rel der(x) = if x < 1 then 1 else 0.2;
}
task rk4 on Switch { find x; transient(t1 = 2, dt = 0.01, method = rk4); }
task dopri on Switch { find x; transient(t1 = 2, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12); }
task cvode on Switch { find x; transient(t1 = 2, dt = 0.01, method = cvode, rtol = 1e-10, atol = 1e-12); }
// At an everyday tolerance Dormand–Prince must still switch where it should,
// and cheaply: the trial that straddles the switch aims its successor at the
// surface instead of shrinking blindly (19 rejected trials before, 1 now).
task dopri_loose on Switch { find x; transient(t1 = 2, dt = 0.01, method = dopri5, rtol = 1e-6, atol = 1e-9); }

// A relay on a nonlinear oscillator: u = -sign(x), five switches in 10 s at
// times no formula gives; the reference is CVODE's root finding at rtol 1e-10.
class Relay {
  var x = 1;
  var v = 0;
  var u;
  rel u = if x > 0 then -1 else 1;
  rel der(x) = v;
  rel der(v) = u - 0.1*v - 0.5*sin(x);
}
task relay_ref on Relay { find x, v; transient(t1 = 10, dt = 0.01, method = cvode, rtol = 1e-10, atol = 1e-12); }
task relay_tight on Relay { find x, v; transient(t1 = 10, dt = 0.01, method = dopri5, rtol = 1e-8, atol = 1e-10); }
task relay_loose on Relay { find x, v; transient(t1 = 10, dt = 0.01, method = dopri5, rtol = 1e-5, atol = 1e-7); }

// A relay on x + 0.3 v without hysteresis: the state reaches the line
// x + 0.3 v = 0 and slides along it, switching ever faster (chattering).
// The run must stop, name the switch, and keep the CSV up to there.
class Sliding {
  var x = 1;
  var v = 0;
  var u;
  rel u = if x + 0.3*v > 0 then -1 else 1;
  rel der(x) = v;
  rel der(v) = u - 0.2*v - sin(x);
}
task slide_dopri on Sliding { find x, v; transient(t1 = 10, dt = 0.01, method = dopri5); }
task slide_cvode on Sliding { find x, v; transient(t1 = 10, dt = 0.01, method = cvode); }
