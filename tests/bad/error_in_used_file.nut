// error: tests/bad/inc/broken.nut:2:13: error: expected expression before ';'
use "inc/broken.nut";
class A { }
