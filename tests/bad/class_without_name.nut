// error: tests/bad/class_without_name.nut:2:7: error: expected class name before '{'
class { var x; }
