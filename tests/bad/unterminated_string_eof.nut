// error: tests/bad/unterminated_string_eof.nut:2:22: error: unterminated string
task t on A { output "x