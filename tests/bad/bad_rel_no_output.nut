// error: tests/bad/bad_rel_no_output.nut:4:12: error: expected a variable name in a method's output list before '{'
class A {
  var a, b;
  rel a -> { f };
}
