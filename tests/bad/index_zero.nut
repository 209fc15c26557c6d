// error: tests/bad/index_zero.nut:5:9: error: index 0 out of range 1..3 of 'v'
class A {
  param N = 3;
  var v[N];
  rel v[0] = 1;
}
