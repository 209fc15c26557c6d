// error: tests/bad/unterminated_comment.nut:3:17: error: unterminated comment
class A {
  param x = 1;  /* this comment
  never ends
}
