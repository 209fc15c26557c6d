// error: tests/bad/for_past_end.nut:2:60: error: index 4 out of range 1..3 of 'v'
class A { param N = 3; var v[N]; for i in 1 .. N+1 { rel v[i] = i; } }
