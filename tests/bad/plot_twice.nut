// error: tests/bad/plot_twice.nut:3:57: error: 'x' is plotted twice (first at line 3, col 54)
class Lag { var x = 0, u; rel der(x) = u - x; }
task s on Lag { given u = 1; find x; transient; plot x, x; }
