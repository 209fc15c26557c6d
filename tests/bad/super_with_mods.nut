// error: tests/bad/super_with_mods.nut:2:16: error: a superclass cannot take modifications
class A super B(x = 1) { }
