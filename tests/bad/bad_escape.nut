// error: tests/bad/bad_escape.nut:2:24: error: unknown escape sequence '\q'
task t on A { output "a\qb.csv"; }
