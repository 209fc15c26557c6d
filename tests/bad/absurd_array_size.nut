// error: tests/bad/absurd_array_size.nut:4:9: error: an array size is 1000000000000; the limit is 10000000
class A {
  param N = 1e12;
  var v[N];
}
