// error: tests/bad/index_not_constant.nut:2:46: error: expected a constant expression (numbers and parameters only)
class A { param N = 3; var v[N], x, y; rel v[x] = y; }
