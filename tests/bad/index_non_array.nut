// error: tests/bad/index_non_array.nut:2:22: error: 'x' is not an array
class A { var x; rel x[2] = 1; }
