// error: tests/bad/chained_comparison.nut:4:20: error: comparisons do not chain
class A {
  var x, y;
  rel y = if 0 < x < 1 then x else 0;
}
