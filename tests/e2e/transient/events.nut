// A switch in the right-hand side: x' = 1 below 1, 0.2 above.  From 0.123
// the switch is at t* = 0.877, then x = 1 + 0.2 (t - t*).
class Switch {
  var x = 0.123;
  rel der(x) = if x < 1 then 1 else 0.2;
}
task rk4 on Switch { find x; transient(t1 = 2, dt = 0.01, method = rk4); }
task dopri on Switch { find x; transient(t1 = 2, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12); }
task cvode on Switch { find x; transient(t1 = 2, dt = 0.01, method = cvode, rtol = 1e-10, atol = 1e-12); }
