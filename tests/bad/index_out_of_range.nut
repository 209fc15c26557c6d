// error: tests/bad/index_out_of_range.nut:5:9: error: index 4 out of range 1..3 of 'v'
class A {
  param N = 3;
  var v[N];
  rel v[4] = 1;
}
