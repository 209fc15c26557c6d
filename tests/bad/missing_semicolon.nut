// error: tests/bad/missing_semicolon.nut:4:3: error: expected ';' after declaration
class A {
  param x = 1
  var y;
}
