// error: tests/bad/absurd_array_size.nut:4:9: error: an array size must be a whole number of at most 100000000, not 1000000000000
class A {
  param N = 1e12;
  var v[N];
}
