// error: tests/bad/fractional_array_size.nut:3:9: error: an array size must be a whole number of at most 100000000, not 2.5
class A {
  var v[2.5];
}
