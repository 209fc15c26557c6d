// error: tests/bad/task_item_typo.nut:3:38: error: expected a task item (given, find, static, steady, transient, linear, frequency, output, plot, vary, minimize, subject to, fit or name = value) before 'transiant'; did you mean 'transient'?
class Lag { param tau = 1; var x = 0, u; rel tau*der(x) = u - x; }
task s on Lag { given u = 1; find x; transiant(t1 = 1); }
