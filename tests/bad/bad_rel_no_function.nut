// error: tests/bad/bad_rel_no_function.nut:4:13: error: expected '{' before the method's function name
class A {
  var a, b;
  rel a -> b;
}
