// A force switched on and off at given times inside a relation: the
// impulse 4 N * 0.1 s on 2 kg gives v = 0.2 exactly; the switching times
// are stops of the integrator, so adaptive steps do not straddle them.
class Kick { var v = 0, F; rel F = if time < 0.0123 then 0 else (if time < 0.1123 then 4 else 0); rel 2*der(v) = F; }
task k on Kick { find v; transient(t1 = 0.2, dt = 0.01, method = dopri5, rtol = 1e-6); }
task k3 on Kick { find v; transient(t1 = 0.2, dt = 0.01, method = dopri5, rtol = 1e-3); }
