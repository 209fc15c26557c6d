// error: tests/bad/given_twice.nut:3:28: error: 'x' is given twice
class A { var x, y; rel y = 2*x; }
task t on A { given x = 1, x = 2; find y; static; }
