// error: tests/bad/fun_arity.nut:5:11: error: function 'sq' takes 1 argument, not 2
class A {
  fun sq(u) = u*u;
  var x;
  rel x = sq(1, 2);
}
