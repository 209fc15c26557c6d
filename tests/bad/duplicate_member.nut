// error: tests/bad/duplicate_member.nut:2:24: error: duplicate declaration of 'x' in class 'A'
class A { var x; param x = 2; }
