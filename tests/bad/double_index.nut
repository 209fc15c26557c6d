// error: tests/bad/double_index.nut:4:11: error: only one index per name is allowed
class A {
  var p[3];
  rel p[1][2] = 0;
}
