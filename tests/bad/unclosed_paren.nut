// error: tests/bad/unclosed_paren.nut:4:17: error: expected ')' to close '('
class A {
  var a, b, x;
  rel x = (a + b;
}
