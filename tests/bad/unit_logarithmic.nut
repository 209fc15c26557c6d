// error: tests/bad/unit_logarithmic.nut:2:24: error: unit 'lg(re 1 mW)': a logarithmic unit cannot be converted to SI by a scale
class A { param p = 2 [lg(re 1 mW)]; var x; rel x = p; }
