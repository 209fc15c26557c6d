// error: tests/bad/expected_expression.nut:3:18: error: expected expression before ')'
class A {
  param x = (1 + );
}
