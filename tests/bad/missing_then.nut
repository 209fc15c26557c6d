// error: tests/bad/missing_then.nut:4:20: error: expected 'then' after the condition of 'if'
class A {
  var x, y;
  rel y = if x > 0 x else 0;
}
