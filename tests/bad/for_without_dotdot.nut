// error: tests/bad/for_without_dotdot.nut:4:14: error: expected '..' in 'for' range
class A {
  var p[3];
  for i in 1 to 2 { rel p[i] = 0; }
}
