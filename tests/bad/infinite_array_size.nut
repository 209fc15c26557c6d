// error: tests/bad/infinite_array_size.nut:2:32: error: an array size must be a whole number, not inf
class A { param N = 1/0; var v[N]; }
