// error: tests/bad/bad_fun_param.nut:3:9: error: expected parameter name before '1'
class A {
  fun f(1) = 2;
}
