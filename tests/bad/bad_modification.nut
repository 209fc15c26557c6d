// error: tests/bad/bad_modification.nut:3:15: error: expected '=' or ':' in modification
class A { param k = 1; }
task t on A(k 2) { static; }
