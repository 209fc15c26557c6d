// error: tests/bad/input_twice.nut:3:58: error: 'u' is listed twice in 'inputs' (first at line 3, col 55)
class Lag { var x, y, u; rel der(x) = u - x; rel y = 2*x; }
task i on Lag { given u = 1; find y; linear(inputs = (u, u)); }
