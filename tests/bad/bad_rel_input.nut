// error: tests/bad/bad_rel_input.nut:4:9: error: expected a variable name in a method's input list
class A {
  var a, b, c;
  rel a + b, c -> d { f };
}
