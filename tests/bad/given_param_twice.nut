// error: tests/bad/given_param_twice.nut:3:35: error: 'K' is given twice (first at line 3, col 28)
class A { param K = 1; var x, u; rel x = K*u; }
task g on A { given u = 1, K = 2, K = 3; find x; static; }
