// sample(e, T): zero-order holds, unit delays and difference equations,
// against the sequences tests/e2e/sampled.sh computes by hand.

/// A discrete integrator x_k = x_(k-1) + T*u_k (u = 1, T = 0.1, x_(-1) = 0):
/// x_k = (k + 1)*T, held between the instants.
class DInt {
  var u, x;
  rel x = sample(x + 0.1*u, 0.1);
}
task dint on DInt { given u = 1; find x; transient(t1 = 0.5, dt = 0.05, method = rk4); }

/// A zero-order hold of a ramp and its unit delay: h_k = u(t_k), d_k = h_(k-1)
/// (h_(-1) = 5, the start value of h's sample: what d takes at t0).
class Hold {
  var u, h, d;
  rel h = sample(u, 0.25, 5);
  rel d = sample(h, 0.25);
}
task hold on Hold { given u = ramp(0, 1, 0, 1); find u, h, d; transient(t1 = 1, dt = 0.125, method = dopri5); }

/// A digital PI at T = 10 ms on a continuous first-order plant tau*y' = -y + K*u:
///   e_k = r - y(t_k),  xi_k = xi_(k-1) + ki*T*e_k,  u_k = kp*e_k + xi_k  (held);
/// at the instants y follows the plant's exact discretisation under a hold,
/// y_(k+1) = a*y_k + K*(1 - a)*u_k, a = exp(-T/tau).
class DigitalLoop {
  param T = 0.01, tau = 0.05, K = 2, kp = 1.5, ki = 20, r = 1;
  var y = 0, u, xi, e;
  rel tau*der(y) = -y + K*u;
  rel e = r - y;
  rel xi = sample(xi + ki*T*e, T);
  rel u = sample(kp*e + xi + ki*T*e, T);
}
task loop_rk4 on DigitalLoop { find y, u; transient(t1 = 0.3, dt = 0.01, method = rk4); }
task loop_dopri5 on DigitalLoop { find y, u; transient(t1 = 0.3, dt = 0.01, method = dopri5, rtol = 1e-10, atol = 1e-12); }
task loop_cvode on DigitalLoop { find y, u; transient(t1 = 0.3, dt = 0.01, method = cvode, rtol = 1e-10, atol = 1e-12); }
task loop_twolevel on DigitalLoop { find y, u; transient(t1 = 0.3, dt = 0.01, method = twolevel); }
/// The output grid off the instants (dt = 7 ms, T = 10 ms): still exact where a row meets an instant.
task loop_offgrid on DigitalLoop { find y, u; transient(t1 = 0.35, dt = 0.007, method = dopri5, rtol = 1e-10, atol = 1e-12); }
/// In a static task sample(e, T) is e: the discrete integrator's equilibrium
/// xi = xi + ki*T*e holds where e = 0, so y = r and u = r/K.
task loop_static on DigitalLoop { find y, u, e; static; }
