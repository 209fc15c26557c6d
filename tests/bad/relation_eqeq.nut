// error: tests/bad/relation_eqeq.nut:3:27: error: a relation is an equation with one '=' ('==' compares, in a condition): rel a = b;
// '==' where a relation wants '='
class A { var x, y; rel y == 2*x; }
task s on A { given x = 1; find y; static; }
