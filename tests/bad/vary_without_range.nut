// error: tests/bad/vary_without_range.nut:4:13: error: expected '[' before the range of 'vary'
class A { param k = 1; var x; rel x = k; }
task t on A {
  vary k in 0, 10;
  minimize x;
}
