// error: tests/bad/use_inside_class_nut.nut:3:7: error: only a C file can be used inside a class
class A {
  use "other.nut";
}
