// error: tests/bad/number_out_of_range.nut:3:15: error: number out of range
class A {
  param big = 1e999;
}
