// error: tests/bad/unterminated_string.nut:3:10: error: unterminated string
task t on A {
  output "result.csv;
}
