# Operating points of models written the plain way (Q = K*sqrt(p1 - p2),
# start values missing or on the wrong side), against closed forms worked
# out by hand.  An orifice passes Q = K*sqrt(dp), K = Cd*A*sqrt(2/rho), so
# conductances in parallel add (K_bc = K_b + K_c) and in series the drops
# add: ps - pt = Q^2*(1/Ka^2 + 1/Kbc^2 + 1/Kd^2).
. tests/lib.sh
D=tests/e2e/oppoints
K='function K(A) { return 0.62*A*sqrt(2/870) }'
NET="$K"'
function flow(ps, pt,   ka, kbc, kd) { ka = K(3e-6); kbc = K(1e-6) + K(2e-6); kd = K(4e-6)
  return sqrt((ps - pt)/(1/ka^2 + 1/kbc^2 + 1/kd^2)) }
function n1(ps, pt) { return ps - flow(ps, pt)^2/K(3e-6)^2 }
function n2(ps, pt) { return pt + flow(ps, pt)^2/K(4e-6)^2 }'

# 1. the network without start values: every unknown starts at 0, where
# sqrt(0 - pt) is not a number
run_task $D/network.nut net
expect_near network.Q "$(csv_get $TEST_OUT/net.csv Q)" "$(awk -v OFMT=%.17g "$NET"' BEGIN { print flow(21e6, 0.3e6) }')" 1e-8
expect_near network.n1 "$(csv_get $TEST_OUT/net.csv a.p2)" "$(awk -v OFMT=%.17g "$NET"' BEGIN { print n1(21e6, 0.3e6) }')" 1e-8
expect_near network.n2 "$(csv_get $TEST_OUT/net.csv d.p1)" "$(awk -v OFMT=%.17g "$NET"' BEGIN { print n2(21e6, 0.3e6) }')" 1e-8

# every row of a sweep against the closed form: the largest relative error
sweep_error() {  # CSV, then awk code defining q(ps), a(ps), b(ps) for columns 2, 3, 4
  awk -F, "$2"' NR > 1 { for (c = 2; c <= NF; c++) { w = c == 2 ? q($1) : c == 3 ? a($1) : b($1)
      d = ($c - w)/w; if (d < 0) d = -d; if (!($c ~ /^[-+0-9.eE]+$/)) d = 1; if (d > m) m = d } n++ }
    END { if (n == 0) m = 1; printf "%.3g\n", m }' "$1"
}

# 2. the sweep upwards from 0.5 MPa, start values 12 and 6 MPa above it
run_task $D/sweeps.nut up
expect_true sweep_up.rows "$(wc -l <$TEST_OUT/up.csv) == 41"
expect_true sweep_up.closed_form "$(sweep_error $TEST_OUT/up.csv "$NET"' function q(p) { return flow(p, 0.3e6) }
  function a(p) { return n1(p, 0.3e6) } function b(p) { return n2(p, 0.3e6) }') <= 1e-8"
# and downwards to 10 kPa above the tank
run_task $D/sweeps.nut down
expect_true sweep_down.rows "$(wc -l <$TEST_OUT/down.csv) == 41"
expect_true sweep_down.closed_form "$(sweep_error $TEST_OUT/down.csv "$NET"' function q(p) { return flow(p, 0.3e6) }
  function a(p) { return n1(p, 0.3e6) } function b(p) { return n2(p, 0.3e6) }') <= 1e-8"

# 4. the divider swept from 1 MPa with its middle pressure starting at 10 MPa:
# pm = (ka^2 ps + kb^2 pt)/(ka^2 + kb^2), Q = ka kb sqrt((ps - pt)/(ka^2 + kb^2))
run_task $D/sweeps.nut divider
expect_true divider.rows "$(wc -l <$TEST_OUT/divider.csv) == 22"
expect_true divider.closed_form "$(sweep_error $TEST_OUT/divider.csv "$K"' function q(p) { return K(2e-6)*K(1e-6)*sqrt((p - 0.3e6)/(K(2e-6)^2 + K(1e-6)^2)) }
  function a(p) { return (K(2e-6)^2*p + K(1e-6)^2*0.3e6)/(K(2e-6)^2 + K(1e-6)^2) } function b(p) { return 0 }' | head -1) <= 1e-8"

# 3. the cylinder held still against a spring, its chamber starting at 0:
# nothing flows, so p = ps and the spring carries ps*A: dx = 21e6*2e-3/1e6
run_task $D/cylinder.nut held
expect_near cylinder.p "$(csv_get $TEST_OUT/held.csv ch.p)" 21e6 1e-8
expect_near cylinder.Q "$(csv_get $TEST_OUT/held.csv o.Q)" 0 0 1e-15
expect_near cylinder.dx "$(csv_get $TEST_OUT/held.csv k.dx)" 0.042 1e-8

# a loop without a real solution: the unknowns by name, the relation by
# file:line and text, the last iterate, what to try
run_task $D/nosolution.nut none
expect_status nosolution.status 1 "$NUTC" run $D/nosolution.nut -t none
expect_grep nosolution.names "none: error: loop 1 over x ($D/nosolution.nut:5): no solution found" $TEST_OUT/none.err
expect_grep nosolution.iterate "last iterate: x = " $TEST_OUT/none.err
expect_grep nosolution.relation "residual of $D/nosolution.nut:5: y + x + 1 = 0 is " $TEST_OUT/none.err
expect_grep nosolution.advice "try: give a start value near the answer: var x = \.\.\." $TEST_OUT/none.err
# with sqrt continued beyond its domain, x*|x| + x + 1 = 0 has x = (1 - sqrt(5))/2 = -0.618034: outside it
expect_grep nosolution.outside "the solution is x = -0.618034, outside it: the equations may have no solution" $TEST_OUT/none.err

# sqrt solved backwards: p2 = p1 - (Q/K)^2 where Q >= 0 (1e7 - (1e-5/1e-8)^2);
# a negative Q has no p2 (it used to give the same 9e6 silently)
run_task $D/inverse.nut drop
expect_near inverse.drop "$(csv_get $TEST_OUT/drop.csv p2)" 9e6 1e-15
expect_status inverse.reverse 1 "$NUTC" run $D/inverse.nut -t reverse
expect_grep inverse.reverse.words "reverse: error: $D/inverse.nut:6 (Q = K\*sqrt(p1 - p2)) gave a value that is not a number" $TEST_OUT/last.err

# a Monte Carlo study of 80 orifices in series (one sparse loop of 80
# unknowns) on 2 threads: every row against p[i] = ps - i*(ps - pt)/80,
# Q = K*sqrt((ps - pt)/80), and the same bytes as on one thread (each
# worker has its own loop workspace)
run_task $D/chain.nut mc --jobs 2
"$NUTC" run $D/chain.nut -t mc --jobs 1 >$TEST_OUT/mc1.csv 2>/dev/null
expect_true chain.rows "$(grep -c . $TEST_OUT/mc.csv) == 41"
expect_true chain.closed_form "$(awk -F, 'NR > 1 { ps = $2; K = $3; d = (ps - 1e5)/80
    e[1] = ps - d; e[2] = ps - 40*d; e[3] = ps - 79*d; e[4] = K*sqrt(d)
    for (c = 1; c <= 4; c++) { x = ($(3 + c) - e[c])/e[c]; if (x < 0) x = -x; if (!($(3 + c) ~ /^[-+0-9.eE]+$/)) x = 1; if (x > m) m = x } n++ }
    END { if (n != 40) m = 1; printf "%.3g", m }' $TEST_OUT/mc.csv) <= 1e-10"
if cmp -s $TEST_OUT/mc.csv $TEST_OUT/mc1.csv; then echo "PASS chain.threads_same"; else echo "FAIL chain.threads_same: 2 threads differ from 1"; fi

# transient(..., start = static): the cart at rest under F = 2: x = F/k = 0.4,
# v = 0 from the first row to the last; from its start value it moves
run_task $D/cart.nut rest
expect_near cart.rest.x0 "$(csv_get $TEST_OUT/rest.csv x 1)" 0.4 1e-12
expect_near cart.rest.x_end "$(csv_get $TEST_OUT/rest.csv x -1)" 0.4 1e-12
expect_near cart.rest.v_end "$(csv_get $TEST_OUT/rest.csv v -1)" 0 0 1e-12
run_task $D/cart.nut free
expect_near cart.free.x0 "$(csv_get $TEST_OUT/free.csv x 1)" 0.1 1e-15
run_task $D/cart.nut free --start static
expect_near cart.option.x_end "$(csv_get $TEST_OUT/free.csv x -1)" 0.4 1e-12
expect_status cart.option_unknown 2 "$NUTC" run $D/cart.nut -t free --start rest
expect_grep cart.option_unknown.words "free: error: --start: unknown start 'rest' (values, static, steady)" $TEST_OUT/last.err

# a start value that is not a number, named with where it is written
expect_status badstart.status 1 "$NUTC" run $D/badstart.nut -t drain
expect_grep badstart.words "drain: error: start value of y is not a number ($D/badstart.nut:4)" $TEST_OUT/last.err

# sweeps by continuation (valve.nut: pm = ps/5 at every point, closed form)
for t in up down; do
  run_task $D/valve.nut $t --stats
  expect_true sweep.$t.rows "$(grep -c . $TEST_OUT/$t.csv) == 4"
  for i in 1 2 3; do
    expect_near sweep.$t.pm$i "$(csv_get $TEST_OUT/$t.csv pm $i)" "$(awk -v p="$(csv_get $TEST_OUT/$t.csv ps $i)" 'BEGIN { printf "%.17g", p/5 }')" 1e-12
  done
  expect_true sweep.$t.continued "$(sed -n 's/^  points *//p' $TEST_OUT/$t.err) > 3"   # more solves than points
done
expect_near sweep.up.first_row_first "$(csv_get $TEST_OUT/up.csv ps 1)" 1e4 0   # written in the sweep's order
expect_near sweep.down.Q_last "$(csv_get $TEST_OUT/down.csv Q 3)" "$(awk 'BEGIN { printf "%.17g", 2e-7*sqrt(2000) }')" 1e-12
# the up sweep's first point alone, from the start values, has no solution the loop can find
expect_status sweep.low_alone_fails 1 "$NUTC" run $D/valve.nut -t low
expect_grep sweep.low_method_words "a C method could not compute at some of the points tried: method valve ($D/valve.nut:9) returned status 1" $TEST_OUT/last.err
# a method that refuses a trial point is a step too far, as a NaN is: the loop steps back
run_task $D/valve.nut wide
expect_near sweep.method_domain "$(csv_get $TEST_OUT/wide.csv pm)" 2000 1e-12

# start = static without an equilibrium: a failure in the model's words,
# not the start values kept silently
expect_status rest.none.status 1 "$NUTC" run $D/rest.nut -t none
expect_grep rest.none.words "none: error: start = static: no state where every derivative is zero was found: no solution found" $TEST_OUT/last.err
expect_grep rest.none.relation "residual of der(x) is " $TEST_OUT/last.err
expect_grep rest.none.advice "or start from the start values (--start values)" $TEST_OUT/last.err
expect_status rest.edge.status 1 "$NUTC" run $D/rest.nut -t edge
expect_grep rest.edge.named "edge: error: start = static: the derivatives' Jacobian at the start values failed: residual is NaN/Inf on both sides of x = 0; give the states start values" $TEST_OUT/last.err
# a state that cannot come to rest keeps its start value, and a note says so
run_task $D/rest.nut drift
expect_near rest.drift.x0 "$(csv_get $TEST_OUT/drift.csv x 1)" 0.4 1e-12
expect_near rest.drift.v0 "$(csv_get $TEST_OUT/drift.csv v 1)" 0 0 1e-12
expect_near rest.drift.s0 "$(csv_get $TEST_OUT/drift.csv s 1)" 0 0 0
expect_near rest.drift.s_end "$(csv_get $TEST_OUT/drift.csv s -1)" 0.5 1e-12
expect_grep rest.drift.note "drift: note: start = static: s keeps its start value 0 (its derivative depends on no state: it cannot come to rest)" $TEST_OUT/drift.err

# KINSOL (loops = kinsol) from a drop 100 times too big: the full Newton
# step leaves the domain of sqrt, the line search comes back; KINSOL alone
# (a few dozen residuals; the fallbacks would cost hundreds).
# G*s^2 + K*s - Q = 0, s = sqrt(dp): p2 = p1 - s^2, Qo = K*s
run_task $D/kinsol.nut far --stats
KS='BEGIN { K = 2e-8; G = 1e-12; Q = 4.4e-5; s = (-K + sqrt(K*K + 4*G*Q))/(2*G) }'
expect_near kinsol.domain.p2 "$(csv_get $TEST_OUT/far.csv p2)" "$(awk "$KS"' END { printf "%.17g", 1e7 - s*s }' /dev/null)" 1e-10
expect_near kinsol.domain.Qo "$(csv_get $TEST_OUT/far.csv Qo)" "$(awk "$KS"' END { printf "%.17g", K*s }' /dev/null)" 1e-10
expect_true kinsol.domain.alone "$(sed -n 's/^  loop residuals *\([0-9]*\) evaluations.*/\1/p' $TEST_OUT/far.err) <= 60"
# failures name the equations, not the solvers' slots
expect_status eqnames.circle 1 "$NUTC" run $D/eqnames.nut -t circle
expect_grep eqnames.circle_newton_named "largest in .*eqnames.nut:6: x\*x + y\*y = -1 + 0\*z, where it is" $TEST_OUT/last.err
expect_status eqnames.disjoint 1 "$NUTC" run $D/eqnames.nut -t disjoint
expect_grep eqnames.disjoint_nan_named "residual of .*eqnames.nut:1[34]: q = .* is NaN/Inf at the start point" $TEST_OUT/last.err
expect_true eqnames.no_slot_numbers "$(cat $TEST_OUT/last.err | grep -c 'equation #')  == 0"
expect_status eqnames.kinsol 1 "$NUTC" run $D/eqnames.nut -t circle_kinsol
expect_grep eqnames.kinsol_named "residual of .*eqnames.nut:6: x\*x + y\*y = -1 + 0\*z is" $TEST_OUT/last.err
expect_true eqnames.kinsol_no_slot_numbers "$(grep -c '#' $TEST_OUT/last.err) == 0"
expect_status eqnames.sparse 1 "$NUTC" run $D/eqnames.nut -t circle_sparse
expect_grep eqnames.sparse_named "sparse Newton did not converge .*largest in .*eqnames.nut:6: x\*x + y\*y = -1 + 0\*z, where it is" $TEST_OUT/last.err
expect_true eqnames.sparse_no_slot_numbers "$(grep -c '#' $TEST_OUT/last.err) == 0"
expect_status eqnames.dotted 1 "$NUTC" run $D/eqnames.nut -t dotted
expect_grep eqnames.dotted_advice "try: give a start value near the answer: var y = \.\.\. in the class of b, or the task's modification b\.y = \.\.\." $TEST_OUT/last.err
expect_status eqnames.wegstein 1 "$NUTC" run $D/eqnames.nut -t runaway
expect_grep eqnames.wegstein_named "loop 1 over x (.*eqnames.nut:[0-9]*): Wegstein: the next iterate of x is NaN/Inf" $TEST_OUT/last.err
# the operating point of a linear task: Newton names der(x), the state to start nearer
expect_status eqnames.rise 1 "$NUTC" run $D/eqnames.nut -t rise
expect_grep eqnames.rise_named "no operating point .*largest in der(x), where it is .*; give x a start value near the answer" $TEST_OUT/last.err
expect_true eqnames.rise_no_slot_numbers "$(grep -c '#' $TEST_OUT/last.err) == 0"
