// error: tests/bad/control_char.nut:3:15: error: invalid character '\x07'
class A {
  param x = 1;
}
