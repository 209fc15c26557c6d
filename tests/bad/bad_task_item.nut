// error: tests/bad/bad_task_item.nut:4:3: error: expected a task item (given, find, static, steady, transient, linear, frequency, output, plot, vary, minimize, subject to, fit or name = value) before 'compute'
class A { var x; }
task t on A {
  compute x;
}
