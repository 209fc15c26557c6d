// error: tests/bad/missing_use.nut:2:5: error: cannot find 'no_such_file.nut' (looked beside this file, along NUTPATH and among nutc's classes)
use "no_such_file.nut";
class A { }
