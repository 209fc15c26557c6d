// error: tests/bad/missing_brace_for.nut:6:2: error: expected '}' before end of file, to close the '{' of line 2
class A {
  var p[3];
  for i in 1 .. 2 {
    rel p[i] = p[i+1];
}
