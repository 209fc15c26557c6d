// error: tests/bad/array_as_scalar.nut:2:45: error: 'v' is an array: give an index
class A { param N = 3; var v[N], x; rel x = v + 1; }
