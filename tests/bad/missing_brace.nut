// error: tests/bad/missing_brace.nut:4:9: error: expected '}' before end of file, to close the '{' of line 2
class A {
  param x = 1;
  var y;
