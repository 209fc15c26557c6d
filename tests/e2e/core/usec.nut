// A C method from a file named with `use` (not the one beside this file).
use "csrc/laminar.c";
class Laminar {
  param R = 2e9;
  var p1, p2, Q;
  rel p1, p2, R -> Q { laminar_q };
}
task lam on Laminar { given p1 = 5e6, p2 = 1e6; find Q; static; }
