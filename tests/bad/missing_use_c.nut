// error: tests/bad/missing_use_c.nut:3:7: error: cannot find 'no_such_file.c' (looked beside this file, along NUTPATH and among nutc's classes)
class A {
  use "no_such_file.c";
}
