// Optimisation tasks that must be refused, each with its message (tests/e2e/optim.sh).

class Tank {
  param r = 1, h = 1, pi = 3.141592653589793;
  param n = 3;
  var V, S, x[n];
  rel V = pi*r^2*h;
  rel S = pi*r^2 + 2*pi*r*h;
  for i in 1 .. n { rel x[i] = i*r; }
}

task constraint_bobyqa on Tank {
  find S; static;
  vary r in [0.1, 5] = 1, h in [0.1, 5] = 2;
  minimize S;
  subject to V >= 2;
  algorithm = bobyqa;
}

task equality_mma on Tank {
  find S; static;
  vary r in [0.1, 5] = 1, h in [0.1, 5] = 2;
  minimize S;
  subject to V == 2;
  algorithm = mma;
}

task vary_variable on Tank {
  find S; static;
  vary V in [0, 1];
  minimize S;
}

task vary_structural on Tank {
  find S; static;
  vary n in [1, 5];
  minimize S;
}

task bad_bounds on Tank {
  find S; static;
  vary r in [5, 0.1];
  minimize S;
}

task start_outside on Tank {
  find S; static;
  vary r in [0.1, 5] = 7;
  minimize S;
}

task nothing_to_minimize on Tank {
  find S; static;
  vary r in [0.1, 5];
}

task nothing_varied on Tank {
  find S; static;
  minimize S;
}

task unknown_algorithm on Tank {
  find S; static;
  vary r in [0.1, 5];
  minimize S;
  algorithm = newton;
}

task integral_static on Tank {
  find S; static;
  vary r in [0.1, 5];
  minimize integral(S);
}

task not_a_comparison on Tank {
  find S; static;
  vary r in [0.1, 5];
  minimize S;
  subject to V - 2;
}

task fit_static on Tank {
  find S; static;
  vary r in [0.1, 5];
  fit S to "tank.csv";
}

class Lag {
  param tau = 1;
  var u, y = 0;
  rel tau*der(y) = u - y;
}

task nested on Lag {
  given u = 1;
  transient(t1 = 1);
  vary tau in [0.1, 2];
  minimize max(integral(y));
}

task unknown_setting on Lag {
  given u = 1;
  transient(t1 = 1);
  vary tau in [0.1, 2];
  minimize final(y);
  tolerance = 3;
}

task vary_signal on Lag {
  given u = step(0, 1, 0.1);
  transient(t1 = 1);
  vary u in [0, 1];
  minimize final(y);
}
