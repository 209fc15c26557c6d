// error: tests/bad/find_parameter.nut:3:36: error: 'K' is a parameter, known before the run (the model's value, a given's or -p's): find takes variables
class A { param K = 2; var x, u; rel x = K*u; }
task s on A { given u = 1; find x, K; static; }
