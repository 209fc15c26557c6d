// error: tests/bad/unknown_loop_solver.nut:3:38: error: unknown loop solver 'magic' (newton, wegstein, kinsol, sparse)
class A { var x; rel x = 1; }
task t on A { find x; static(loops = magic); }
