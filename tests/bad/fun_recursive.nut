// error: tests/bad/fun_recursive.nut:2:22: error: function 'f' calls itself too deeply (limit 100)
class A { fun f(u) = f(u) + 1; var x; rel x = f(2); }
