// error: tests/bad/unknown_function.nut:4:11: error: unknown function 'frobnicate'
class A {
  var x;
  rel x = frobnicate(2);
}
