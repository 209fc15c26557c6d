// error: tests/bad/given_connected.nut:3:28: error: 'y' is given, but it is connected to 'x', given already (at line 3, col 21)
class A { var x, y, z; rel x = y; rel z = 2*x; }
task t on A { given x = 1, y = 2; find z; static; }
