// error: tests/bad/find_unknown.nut:3:20: error: unknown name 'y' in class 'A'
class A { var x; rel x = 1; }
task t on A { find y; static; }
