// error: tests/bad/invalid_number.nut:3:13: error: invalid number '12abc'
class A {
  param x = 12abc;
}
