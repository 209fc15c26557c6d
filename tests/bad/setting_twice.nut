// error: tests/bad/setting_twice.nut:6:51: error: 'dt' is set twice (first at line 6, col 23)
class Lag { param tau = 1e-3; var x = 0, u; rel tau*der(x) = u - x; }
task s on Lag {
  given u = 1;
  find x;
  transient(t1 = 0.6, dt = 0.05, method = dopri5, dt = 0.1);
}
