// error: tests/bad/find_twice.nut:3:39: error: 'x' is in 'find' twice (first at line 3, col 33)
class A { var x, y, u; rel y = 2*x; rel x = u + 1; }
task f on A { given u = 1; find x, y, x; static; }
