// error: tests/bad/bad_rel_no_eq.nut:4:9: error: expected '=' or '->' in relation
class A {
  var a, b;
  rel a b;
}
