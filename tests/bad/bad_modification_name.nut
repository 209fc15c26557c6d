// error: tests/bad/bad_modification_name.nut:3:20: error: class 'B' has no member 'nope' to modify
class B { param k = 1; var y; rel y = k; }
class A { var b: B(nope = 3); }
