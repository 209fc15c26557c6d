// error: tests/bad/unit_on_component.nut:3:18: error: a component has no unit (its variables have): 'b' is a B
class B { var y; rel y = 1; }
class A { var b [m]: B; }
