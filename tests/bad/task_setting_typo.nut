// error: tests/bad/task_setting_typo.nut:3:57: error: unknown setting 'mthod' (the optimiser's: algorithm, xtol, ftol, maxeval, maxtime, on_failure, penalty, fdstep; a kind's go in its parentheses: transient(...)); did you mean 'method'?
class Lag { param tau = 1; var x = 0, u; rel tau*der(x) = u - x; }
task s on Lag { given u = 1; find x; transient(t1 = 1); mthod = rk4; }
