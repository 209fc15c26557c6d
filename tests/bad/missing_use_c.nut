// error: tests/bad/missing_use_c.nut:3:7: error: cannot find 'no_such_file.c'
class A {
  use "no_such_file.c";
}
