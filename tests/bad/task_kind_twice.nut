// error: tests/bad/task_kind_twice.nut:6:3: error: task kind already given
class A { var x; }
task t on A {
  find x;
  static;
  transient(t1 = 1);
}
