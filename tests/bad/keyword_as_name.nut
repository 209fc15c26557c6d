// error: tests/bad/keyword_as_name.nut:3:7: error: expected variable name, but 'output' is a keyword
class A {
  var output;
}
