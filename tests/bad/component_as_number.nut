// error: tests/bad/component_as_number.nut:6:11: error: 'b' is a component, not a number
class B { var y; }
class A {
  var b: B;
  var x;
  rel x = b + 1;
}
