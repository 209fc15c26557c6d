// error: tests/bad/task_unknown_class.nut:2:11: error: unknown class 'Nothing'
task t on Nothing { find x; static; }
