// error: tests/bad/invalid_char.nut:3:16: error: invalid character '$'
class A {
  param cost = $5;
}
