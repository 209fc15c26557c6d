// error: tests/bad/unknown_class.nut:3:10: error: unknown class 'Pipe'
class A {
  var p: Pipe;
}
