// error: tests/bad/recursive_component.nut:2:7: error: component cycle: class 'A' contains itself (at 'inner')
class A {
  var x;
  var inner: A;
}
