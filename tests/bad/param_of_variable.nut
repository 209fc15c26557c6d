// error: tests/bad/param_of_variable.nut:2:35: error: parameter 'a' must be computed from numbers and parameters only
class A { var x = 1, y; param a = x + 1; rel y = a; }
task t on A { find y; static; }
