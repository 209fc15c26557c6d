// error: tests/bad/builtin_arity.nut:4:11: error: sqrt() takes 1 argument, not 2
class A {
  var x;
  rel x = sqrt(1, 2);
}
