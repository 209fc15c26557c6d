// error: tests/bad/connect_mismatch.nut:6:3: error: cannot connect 'l' (2 variables) to 'r' (3 variables)
class A {
  var p1, q1, p2, q2, r2;
  alias l = (p1, q1);
  alias r = (p2, q2, r2);
  rel l = r;
}
