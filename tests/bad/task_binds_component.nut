// error: tests/bad/task_binds_component.nut:6:18: error: a component can only be bound inside a class (a task's class choice keeps the bindings of the declaration: choose the class alone, or change the binding in the class)
class O { param c = 1; var x; rel x = c; }
class U { var oil: O; var y; rel y = oil.x; }
class V super U { }
class A { var o: O; var u: U(oil = o); }
task t on A(u: V(oil = o)) { find u.y; static; }
