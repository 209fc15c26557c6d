# A value that is not a number names what its relation read (compiler/operands.c):
# the valve law sqrt(ps - p1) fails because p1 passed ps, and the message must
# show both, with p1 >= ps (a step that collapses at the edge: p1 just past ps), the parameter Kv in SI (2e-8: its unit has a square root),
# and the hint from the function the relation applies.
. tests/lib.sh
D=tests/e2e/transient
for t in push push_dopri; do
  "$NUTC" run $D/valve_nan.nut -t $t -o "$TEST_OUT/$t.csv" 2>"$TEST_OUT/$t.err"; st=$?
  expect_true operands.$t.status "$st == 1"
  msg=$(grep "error:" "$TEST_OUT/$t.err")
  expect_grep operands.$t.relation "valve_nan.nut:10 (Q1 = Kv\*u\*sqrt(ps - p1)) gave a value that is not a number" "$TEST_OUT/$t.err"
  expect_grep operands.$t.hint "(a square root of a negative number?) (at t = " "$TEST_OUT/$t.err"
  ps=$(echo "$msg" | sed -n 's/.* ps = \([^,( ]*\).*/\1/p')
  p1=$(echo "$msg" | sed -n 's/.* p1 = \([^,( ]*\).*/\1/p')
  kv=$(echo "$msg" | sed -n 's/.* Kv = \([^,( ]*\).*/\1/p')
  expect_near operands.$t.ps "$ps" 1e7 1e-6
  expect_near operands.$t.Kv "$kv" 2e-8 1e-6
  expect_true operands.$t.p1_above_ps "\"$p1\" ~ /^[0-9.e+]+$/ && $p1 >= $ps"
done
