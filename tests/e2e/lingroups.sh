# The differences of a linear task in column groups (runtime/linear.c): columns
# that share no row of [A; C] (the band or the sparse structure, the outputs'
# states) stepped together, each with its own step control; every entry against
# the closed form, and the right-hand sides counted against the groups.
. tests/lib.sh
D=tests/e2e/linear
# mtx_bad FILE AWK: the entries (i, j) of the Matrix Market array [A B; C D] that miss w,
# where AWK sets w from i, j (1-based): relative 1e-8, a zero to 1e-6 absolute
mtx_bad() { awk "/^%/ { next } !dims { rows = \$1; dims = 1; next } { k++; i = (k - 1) % rows + 1; j = int((k - 1)/rows) + 1; w = 0
  $2
  d = \$1 - w; if (d < 0) d = -d; if (!(d <= 1e-8*(w < 0 ? -w : w) + (w == 0)*1e-6)) bad++ } END { print bad + 0 }" "$1"; }
stat() { sed -n "s/^  $1 *//p" "$2"; }   # a --stats line's value

# an RC ladder of 300 segments (R = C = 1/300, 1/(RC) = 90000): C dv_k = (v_{k-1} - 2 v_k +
# v_{k+1})/R, the last -v_300 + v_299, v_0 = u; i1 = (u - v_1)/R.  A tridiagonal 90000,
# -180000, 90000 (last row 90000, -90000), B_1 = 90000, C(i1) = -300 e_1, D(i1) = 300,
# C(seg[150].v2) = e_150, C(seg[300].v2) = e_300
sh bench/gen.sh rcladder 300 | sed 's/  transient(t1 = 1, dt = 0.01, method = cvode);/  linear;/;
  s/  find seg\[1\].i1, seg\[[0-9]*\].v2;/  find seg[1].i1, seg[150].v2, seg[300].v2;/' >"$TEST_OUT/rc300.nut"
rc300='if (i <= 300 && j <= 300) { if (i == j) w = i == 300 ? -90000 : -180000; else if (i - j == 1 || j - i == 1) w = 90000 }
  if (i <= 300 && j == 301) w = i == 1 ? 90000 : 0
  if (i == 301) w = j == 1 ? -300 : j == 301 ? 300 : 0; if (i == 302) w = j == 150; if (i == 303) w = j == 300'
run_task "$TEST_OUT/rc300.nut" sim --differences --matrices "$TEST_OUT/rc300.mtx" --stats
how=$(stat "A, B, C, D" "$TEST_OUT/sim.err")
expect_grep rc300.grouped "A, B, C, D         by central differences, the 301 columns in [0-9]* groups" "$TEST_OUT/sim.err"
expect_true rc300.every_entry_1e-8 "$(mtx_bad "$TEST_OUT/rc300.mtx" "$rc300") == 0"
# the band (kl = ku = 1) gives 3 groups of states, the input its own: at most 24 right-hand sides
# a group (6 steps, 4 evaluations each) and the operating point's few (one column at a time: 301 x 8 at least)
groups=$(echo "$how" | sed -n 's/.* in \([0-9]*\) groups.*/\1/p')
rhs=$(stat "rhs evaluations" "$TEST_OUT/sim.err" | sed 's/ .*//')
expect_true rc300.four_groups "${groups:-0} == 4"
expect_true rc300.rhs_by_groups "${rhs:-1e9} <= 24 * ${groups:-0} + 30"

# the ring (groups.nut: no band, the sparse structure): A = c (T[i-1] - 2 T[i] + T[i+1]) - k T[i]
# around (c = 1e4, k = 2), B = e_1, C = (e_1; e_50), D = 0
ring='if (i <= 100 && j <= 100) { dj = i - j; if (dj < 0) dj = -dj; w = i == j ? -20002 : (dj == 1 || dj == 99) ? 1e4 : 0 }
  if (i <= 100 && j == 101) w = i == 1; if (i == 101) w = j == 1; if (i == 102) w = j == 50'
run_task $D/groups.nut ring --differences --matrices "$TEST_OUT/ring.mtx" --stats
expect_grep ring.grouped "A, B, C, D         by central differences, the 101 columns in [0-9]* groups" "$TEST_OUT/ring.err"
expect_true ring.every_entry_1e-8 "$(mtx_bad "$TEST_OUT/ring.mtx" "$ring") == 0"
groups=$(stat "A, B, C, D" "$TEST_OUT/ring.err" | sed -n 's/.* in \([0-9]*\) groups.*/\1/p')
rhs=$(stat "rhs evaluations" "$TEST_OUT/ring.err" | sed 's/ .*//')
expect_true ring.few_groups "${groups:-0} >= 4 && ${groups:-0} <= 6"
expect_true ring.rhs_by_groups "${rhs:-1e9} <= 24 * ${groups:-0} + 30"
# the same exactly, in groups too
run_task $D/groups.nut ring --matrices "$TEST_OUT/ringx.mtx"
expect_grep ring.exact_groups "exact: the compiler's derivatives, the states' 100 columns in [0-9]* groups" "$TEST_OUT/ring.err"
expect_true ring.exact_every_entry "$(mtx_bad "$TEST_OUT/ringx.mtx" "$ring") == 0"

# mixed: the cascade's first half exact, the C method's inputs x[100] .. x[199] by differences in
# groups; x[1..100] = u = 4, x[i] = sqrt(x[i-1]) beyond, A[i][i-1] = 1/(2 sqrt(x[i-1]) tau)
run_task $D/groups.nut mixed --matrices "$TEST_OUT/mixed.mtx" --stats
expect_grep mixed.which "101 of 201 columns exact, the others by central differences (in 2 groups, " "$TEST_OUT/mixed.err"
mixed='if (i <= 200 && j <= 200) { if (i == j) w = -10; else if (i - j == 1) w = i <= 100 ? 10 : 10/(2*sqrt(x[j])) }
  if (i <= 200 && j == 201) w = i == 1 ? 10 : 0; if (i == 201) w = j == 1; if (i == 202) w = j == 150'
mixed="if (!xs) { for (q = 1; q <= 100; q++) x[q] = 4; for (q = 101; q <= 200; q++) x[q] = sqrt(x[q - 1]); xs = 1 }
  $mixed"
expect_true mixed.every_entry_1e-8 "$(mtx_bad "$TEST_OUT/mixed.mtx" "$mixed") == 0"
# the plan says where the differences go, and names the C method once (not per instance of its `for`)
"$NUTC" plan $D/groups.nut -t mixed >"$TEST_OUT/mixed.plan" 2>&1
expect_grep mixed.plan_groups "differences (and --differences) go in column groups that share no row of A and C: the band (1 below, 0 above the diagonal)" "$TEST_OUT/mixed.plan"
expect_grep mixed.plan_once "; by differences: the C method root_of (tests/e2e/linear/groups.nut:28)$" "$TEST_OUT/mixed.plan"
"$NUTC" plan examples/aileron/linear.nut -t poles >"$TEST_OUT/ail.plan" 2>&1
expect_grep aileron.plan_by_columns "differences (and --differences) go column by column: A has no band narrower than itself" "$TEST_OUT/ail.plan"
# no derivative at the point (sqrt at 0): an error that names the entry, not a NaN in C
want="edge: error: the linear model has no derivative of y by x at the operating point (x = 0): its differences are not a number at any step (from 1e-2 of its magnitude down)"
expect_error edge.no_derivative "$want, nor is the compiler's derivative; a square root or a power at the edge of its domain? move the operating point (the given or the start values)" \
  "$NUTC" run $D/groups.nut -t edge
expect_error edge.no_derivative_differences "$want; a square root or a power at the edge of its domain? move the operating point (the given or the start values)" \
  "$NUTC" run $D/groups.nut -t edge --differences
# at = steady, a held state left out: the groups by the active states' numbers
held='if (i <= 30 && j <= 30) { if (i == j) w = -1/(0.1*i); else if (i - j == 1) w = 1/(0.1*i) }
  if (i <= 30 && j == 31) w = i == 1 ? 10 : 0; if (i == 31) w = j == 1; if (i == 32) w = j == 30'
run_task $D/groups.nut held --differences --matrices "$TEST_OUT/held.mtx" --stats
expect_grep held.grouped "A, B, C, D         by central differences, the 31 columns in [0-9]* groups" "$TEST_OUT/held.err"
expect_grep held.states "^% states: x\[1\] x\[2\] " "$TEST_OUT/held.mtx"
expect_true held.every_entry_1e-8 "$(mtx_bad "$TEST_OUT/held.mtx" "$held") == 0"
