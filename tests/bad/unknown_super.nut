// error: tests/bad/unknown_super.nut:2:15: error: unknown class 'Nowhere'
class A super Nowhere {
  var x;
}
