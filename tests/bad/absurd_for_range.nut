// error: tests/bad/absurd_for_range.nut:4:17: error: a loop bound is 1000000000000000; the limit is 100000000
class A {
  var x;
  for i in 1 .. 1e15 { rel x = i; }
}
