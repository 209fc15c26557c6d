// error: tests/bad/negative_array_size.nut:4:9: error: array size of 'v' must be at least 1, not -2
class A {
  param N = -2;
  var v[N];
}
