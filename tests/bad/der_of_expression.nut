// error: tests/bad/der_of_expression.nut:2:29: error: der() takes one variable
class A { var x = 1, y; rel der(x + 1) = -x; }
