// A mass creeping from rest (x = a t^2/2, far below the absolute
// tolerance) crosses an event surface (x = xs at t = sqrt(2 xs/a) = 0.0447 s)
// just before a command step at 0.05 s that drives an independent lag y.
// Dopri5's trial to the step time is rejected for the switch in its later
// stages; along the Euler line from rest the state does not move, so the
// line never reaches the surface.  The run must neither carry the state
// along that line past the command step (the lag started 40 ms late) nor
// let the event disturb y: y = 1 - exp(-(t - 0.05)/tau) after the step.
class Creep {
  param a = 1e-9, xs = 1e-12, tau = 0.01;
  var x = 0, v = 0, y = 0, z = 0, u, k;
  rel der(x) = v;
  rel der(v) = a;
  rel k = if x > xs then 1 else 0;
  rel tau*der(z) = k - z;
  rel tau*der(y) = u - y;
}

task creep on Creep {
  given u = step(0, 1, 0.05);
  find y, k;
  transient(t1 = 0.1, dt = 0.01, method = dopri5);
}

task creep_rk4 on Creep {
  given u = step(0, 1, 0.05);
  find y, k;
  transient(t1 = 0.1, dt = 1e-3, method = rk4);
}
