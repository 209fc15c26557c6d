// error: tests/bad/unknown_variable.nut:4:11: error: unknown name 'y' in class 'A'
class A {
  var x;
  rel x = y + 1;
}
