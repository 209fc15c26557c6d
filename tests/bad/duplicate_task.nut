// error: tests/bad/duplicate_task.nut:4:6: error: duplicate task 't'
class A { var x; }
task t on A { find x; static; }
task t on A { find x; steady; }
