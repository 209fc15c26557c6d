// error: tests/bad/non_ascii.nut:3:8: error: invalid character '\xc3'
class A {
  var pé;
}
