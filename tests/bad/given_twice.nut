// error: tests/bad/given_twice.nut:3:28: error: 'x' is given twice (first at line 3, col 21)
class A { var x, y; rel y = 2*x; }
task t on A { given x = 1, x = 2; find y; static; }
