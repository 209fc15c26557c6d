// error: tests/bad/fractional_array_size.nut:3:9: error: an array size must be a whole number, not 2.5
class A {
  var v[2.5];
}
