// error: tests/bad/unknown_signal.nut:3:25: error: unknown function 'wobble'
class A { var u, y; rel y = 2*u; }
task t on A { given u = wobble(1, 2); find y; static; }
