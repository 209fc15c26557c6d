// error: tests/bad/setting_typo.nut:4:48: error: unknown transient setting 'methd' (t0, t1, dt, method, rtol, atol, start, loops); did you mean 'method'?
// The name is checked before its value (was: "unknown name 'rk4'").
class Lag { param tau = 1; var x = 0, u; rel tau*der(x) = u - x; }
task s on Lag { given u = 1; find x; transient(methd = rk4, t1 = 1); }
