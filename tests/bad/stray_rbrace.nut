// error: tests/bad/stray_rbrace.nut:3:1: error: expected 'class', 'task' or 'use' before '}'
class A { var x; }
}
