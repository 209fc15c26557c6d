# Big regular models: C loops for regular runs, big loops solved whole by
# sparse Newton.  References are computed here, independently of nutc.
. tests/lib.sh
D=tests/e2e/scale

# CascadedFirstOrder, N = 2000, tau = 1/N: x[N](1) = P(N, N), the Erlang CDF
run_task $D/cascade.nut lags
erlang=$(awk 'BEGIN { N = 2000; s = 0; lf = 0
  for (k = 0; k < N; k++) { if (k > 0) lf += log(k); s += exp(-N + k*log(N) - lf) }
  printf "%.15g", 1 - s }')
expect_near scale.cascade_erlang "$(csv_get $TEST_OUT/lags.csv 'x[2000]' -1)" "$erlang" 1e-8
expect_near scale.cascade_first "$(csv_get $TEST_OUT/lags.csv 'x[1]' -1)" 1 0 1e-12
# the 2000 lags are one C loop, not 2000 statements
"$NUTC" emit $D/cascade.nut -o $TEST_OUT/cascade.c
steps=$(awk '/^static int steps/ { on = 1 } on { n++ } on && /^}/ { print n; exit }' $TEST_OUT/cascade.c)
expect_true scale.cascade_steps_are_a_loop "$steps < 30"
expect_grep scale.cascade_loop_text "for (int k = 0; k < 1999; k++)" $TEST_OUT/cascade.c

# Oscillator network, N = 100: the node balance is one loop of 100 unknowns.
"$NUTC" plan $D/oscnet.nut -t swing >$TEST_OUT/oscnet.plan
expect_grep scale.oscnet_whole_loop "loop 1 over 100 unknowns .*sparse" $TEST_OUT/oscnet.plan
# reference: RK4 of the same equations with the nodes by the Thomas algorithm
ref=$(awk '
function deriv(xx, vv, dx, dv,   i, cp, dp, den) {
  cp[1] = -kc/(2*kc + k); dp[1] = k*xx[1]/(2*kc + k)
  for (i = 2; i <= N; i++) { den = 2*kc + k + kc*cp[i-1]; cp[i] = -kc/den; dp[i] = (k*xx[i] + kc*dp[i-1])/den }
  Y[N] = dp[N]
  for (i = N - 1; i >= 1; i--) Y[i] = dp[i] - cp[i]*Y[i+1]
  for (i = 1; i <= N; i++) { dx[i] = vv[i]; dv[i] = (k*(Y[i] - xx[i]) + (i == 1 ? F0 : 0))/m }
}
BEGIN {
  N = 100; m = 1; k = 2; kc = 1; F0 = 1; h = 0.01
  for (i = 1; i <= N; i++) { x[i] = 0; v[i] = 0 }
  for (s = 0; s < 100; s++) {
    deriv(x, v, ax, av)
    for (i = 1; i <= N; i++) { tx[i] = x[i] + h/2*ax[i]; tv[i] = v[i] + h/2*av[i] }
    deriv(tx, tv, bx, bv)
    for (i = 1; i <= N; i++) { tx[i] = x[i] + h/2*bx[i]; tv[i] = v[i] + h/2*bv[i] }
    deriv(tx, tv, cx, cv)
    for (i = 1; i <= N; i++) { tx[i] = x[i] + h*cx[i]; tv[i] = v[i] + h*cv[i] }
    deriv(tx, tv, ex, ev)
    for (i = 1; i <= N; i++) { x[i] += h/6*(ax[i] + 2*bx[i] + 2*cx[i] + ex[i]); v[i] += h/6*(av[i] + 2*bv[i] + 2*cv[i] + ev[i]) }
  }
  deriv(x, v, ax, av)
  printf "%.17g %.17g %.17g", x[1], Y[1], x[5] }')
run_task $D/oscnet.nut swing
set -- $ref
expect_near scale.oscnet_x1 "$(csv_get $TEST_OUT/swing.csv 'x[1]' -1)" "$1" 1e-10
expect_near scale.oscnet_y1 "$(csv_get $TEST_OUT/swing.csv 'y[1]' -1)" "$2" 1e-10
expect_near scale.oscnet_x5 "$(csv_get $TEST_OUT/swing.csv 'x[5]' -1)" "$3" 1e-9
# the same loop solved whole by KINSOL with KLU (loops = kinsol): the same reference
"$NUTC" plan $D/oscnet.nut -t swing_kinsol >$TEST_OUT/oscnet_kinsol.plan
expect_grep scale.oscnet_kinsol_whole "loop 1 over 100 unknowns .*kinsol (sparse, KLU)" $TEST_OUT/oscnet_kinsol.plan
run_task $D/oscnet.nut swing_kinsol
expect_near scale.oscnet_kinsol_x1 "$(csv_get $TEST_OUT/swing_kinsol.csv 'x[1]' -1)" "$1" 1e-10
expect_near scale.oscnet_kinsol_y1 "$(csv_get $TEST_OUT/swing_kinsol.csv 'y[1]' -1)" "$2" 1e-10
expect_near scale.oscnet_kinsol_x5 "$(csv_get $TEST_OUT/swing_kinsol.csv 'x[5]' -1)" "$3" 1e-9
run_task $D/oscnet.nut rest_kinsol
expect_near scale.oscnet_kinsol_rest_y50 "$(csv_get $TEST_OUT/rest_kinsol.csv 'y[50]')" "$(awk 'BEGIN{printf "%.17g", 1/(1 + 1/100)*51/100}')" 1e-12
# static equilibrium: N+1 springs kc between the walls, F0 at node 1:
# y[1] = F0/(kc + kc/N), y[i] = y[1] (N+1-i)/N, x[1] = y[1] + F0/k
run_task $D/oscnet.nut rest
expect_near scale.oscnet_rest_y1 "$(csv_get $TEST_OUT/rest.csv 'y[1]')" "$(awk 'BEGIN{printf "%.17g", 1/(1 + 1/100)}')" 1e-12
expect_near scale.oscnet_rest_y50 "$(csv_get $TEST_OUT/rest.csv 'y[50]')" "$(awk 'BEGIN{printf "%.17g", 1/(1 + 1/100)*51/100}')" 1e-12
expect_near scale.oscnet_rest_x1 "$(csv_get $TEST_OUT/rest.csv 'x[1]')" "$(awk 'BEGIN{printf "%.17g", 1/(1 + 1/100) + 0.5}')" 1e-12

# 1-D heat conduction, 400 nodes, CVODE with a band Jacobian (half width 1
# from the plan's structure) against the rod's series solution
# T(x, t) = 1 - sum 4/((2n+1) pi) sin(q x) exp(-q^2 t), q = (2n+1) pi/2
"$NUTC" emit $D/heat.nut -o $TEST_OUT/heat.c
expect_grep scale.heat_band ".band = 1, .band_ml = 1, .band_mu = 1," $TEST_OUT/heat.c
run_task $D/heat.nut warm
series() { awk -v x="$1" 'BEGIN { pi = atan2(0, -1); t = 0.1; s = 0
  for (n = 0; n < 200; n++) { q = (2*n + 1)*pi/2; s += 4/((2*n + 1)*pi)*sin(q*x)*exp(-q*q*t) }
  printf "%.15g", 1 - s }'; }
expect_near scale.heat_middle "$(csv_get $TEST_OUT/warm.csv 'T[200]' -1)" "$(series 0.5)" 1e-4
expect_near scale.heat_end "$(csv_get $TEST_OUT/warm.csv 'T[400]' -1)" "$(series 1)" 2e-4
# the same rod through KLU (the band given to it as a sparse structure):
# the same answer by a second linear solver
run_task $D/heat.nut warm --jacobian sparse --stats
expect_grep scale.heat_sparse_used "linear solver      sparse (KLU), 3 right-hand sides" $TEST_OUT/warm.err
expect_near scale.heat_sparse_middle "$(csv_get $TEST_OUT/warm.csv 'T[200]' -1)" "$(series 0.5)" 1e-4
expect_status scale.jacobian_unknown 2 "$NUTC" run $D/heat.nut -t warm --jacobian banded
expect_grep scale.jacobian_unknown_msg "unknown kind 'banded' (auto, dense, band, sparse)" $TEST_OUT/last.err
expect_status scale.jacobian_needs_cvode 2 "$NUTC" run $D/heat.nut -t warm --method rk4 --jacobian dense
expect_grep scale.jacobian_needs_cvode_msg "is a setting of method cvode" $TEST_OUT/last.err

# Heat conduction around a ring of 3000 nodes, heated at node 1: no band,
# so the plan's sparse structure (3 entries per row) goes to KLU.  The
# columns fall into 3 groups that share no row (columns j, j+1, j+2 meet in
# a row; 3 divides N), so a Jacobian costs 3 right-hand sides, not 3000.
# Reference: the circulant's eigenvectors,
#   T_i(t) = q t/N + sum_k q/N cos(2 pi k (i-1)/N) (1 - exp(-l_k t))/l_k,
#   l_k = 2 c (1 - cos(2 pi k/N)), c = N^2.
"$NUTC" emit $D/ring.nut -o $TEST_OUT/ring_sim.c
expect_grep scale.ring_sparse_structure "static const nrt_sparsity jac_S = {3000, 9000," $TEST_OUT/ring_sim.c
# column 1: rows 1, 2 and 3000 (0-based 0, 1, 2999); columns 2 on: rows
# j-1, j, j+1, one C loop filling the table when the simulator starts
expect_grep scale.ring_first_column "jac_rowind\[2\] = 2999;" $TEST_OUT/ring_sim.c
expect_grep scale.ring_columns_loop "jac_rowind\[3 + 3\*k\] = 0 + k;" $TEST_OUT/ring_sim.c
expect_true scale.ring_c_small "$(wc -c <$TEST_OUT/ring_sim.c) < 40000"
# the oscillator network's loop couples every state with every other: no sparse structure
"$NUTC" emit $D/oscnet.nut -t swing -o $TEST_OUT/oscnet_sim.c
expect_true scale.oscnet_dense_structure "$(grep -c jac_S $TEST_OUT/oscnet_sim.c) == 0"
run_task $D/ring.nut heat --stats
expect_grep scale.ring_klu "linear solver      sparse (KLU), 3 right-hand sides per Jacobian" $TEST_OUT/heat.err
# a right Jacobian: CVODE's Newton converges in about one iteration a step
# (a wrong one, a column misplaced or a step mis-scaled, takes several or fails)
iters=$(awk '/Newton iterations/ { print $3 }' $TEST_OUT/heat.err)
steps=$(awk '$1 == "steps" { print $2 }' $TEST_OUT/heat.err)
expect_true scale.ring_newton_per_step "$iters <= 1.5 * $steps && $steps > 50"
ring() { awk -v i="$1" 'BEGIN { pi = atan2(0, -1); N = 3000; c = N*N; t = 0.1; s = t/N
  for (k = 1; k < N; k++) { l = 2*c*(1 - cos(2*pi*k/N)); s += cos(2*pi*k*(i-1)/N)*(1 - exp(-l*t))/l/N }
  printf "%.15g", s }'; }
expect_near scale.ring_T1 "$(csv_get $TEST_OUT/heat.csv 'T[1]' -1)" "$(ring 1)" 1e-7
expect_near scale.ring_T1500 "$(csv_get $TEST_OUT/heat.csv 'T[1500]' -1)" "$(ring 1500)" 1e-7

# Heat on a square plate, a mesh of 40 x 40 nodes held at 0 on the edge,
# heated evenly: the band is 81 wide with five entries a row, so KLU.
# Reference: the discrete Laplacian's sine modes,
#   U(I, J, t) = sum_kl (2/h)^2 sin(k pi I/h) sin(l pi J/h) q S_k S_l (1 - exp(-L t))/L,
#   h = M + 1, S_k = sum_I sin(k pi I/h), L = c (4 - 2 cos(k pi/h) - 2 cos(l pi/h)).
"$NUTC" emit $D/plate.nut -o $TEST_OUT/plate_sim.c
expect_grep scale.plate_sparse_structure "static const nrt_sparsity jac_S = {1600, 7840," $TEST_OUT/plate_sim.c
run_task $D/plate.nut warm --stats
expect_grep scale.plate_klu "linear solver      sparse (KLU)" $TEST_OUT/warm.err
plate() { awk -v I="$1" -v J="$2" 'BEGIN { pi = atan2(0, -1); M = 40; h = M + 1; c = h*h; t = 0.05; q = 1
  for (k = 1; k <= M; k++) { S[k] = 0; for (i = 1; i <= M; i++) S[k] += sin(k*pi*i/h) }
  s = 0
  for (k = 1; k <= M; k++) for (l = 1; l <= M; l++) {
    L = c*(4 - 2*cos(k*pi/h) - 2*cos(l*pi/h))
    s += (2/h)^2 * sin(k*pi*I/h)*sin(l*pi*J/h) * q*S[k]*S[l] * (1 - exp(-L*t))/L }
  printf "%.15g", s }'; }
expect_near scale.plate_corner "$(csv_get $TEST_OUT/warm.csv 'U[44]' -1)" "$(plate 1 1)" 1e-7
expect_near scale.plate_middle "$(csv_get $TEST_OUT/warm.csv 'U[861]' -1)" "$(plate 20 20)" 1e-7

# A ladder of 300 segments has 604 parameters: their names and defaults are
# filled in by C loops when the simulator starts, not written out as tables.
"$NUTC" emit $D/ladder300.nut -o $TEST_OUT/ladder300.c
expect_grep scale.params_init_loop 'put_text_(param_names, param_names_text_, &param_names_used_, 3 + 2\*k, "seg\[%d\].R", 1 + k);' $TEST_OUT/ladder300.c
expect_true scale.params_init_small "$(wc -c <$TEST_OUT/ladder300.c) < 40000"
"$NUTC" build $D/ladder300.nut -o $TEST_OUT/ladder300
$TEST_OUT/ladder300 --params >$TEST_OUT/ladder300.params
# every name once, in order, each segment's R = Rtot/N and C = Ctot/N (both 1/300)
awk 'BEGIN { print "N"; print "Rtot"; print "Ctot"; for (k = 1; k <= 300; k++) printf "seg[%d].R\nseg[%d].C\n", k, k; print "u" }' >$TEST_OUT/ladder300.want
awk '{ print $1 }' $TEST_OUT/ladder300.params >$TEST_OUT/ladder300.got
if cmp -s $TEST_OUT/ladder300.want $TEST_OUT/ladder300.got; then echo "PASS scale.params_names"
else echo "FAIL scale.params_names: --params lists other names than N, Rtot, Ctot, seg[k].R, seg[k].C, u"; fi
expect_near scale.params_seg300_C "$(awk '$1 == "seg[300].C" { print $3 }' $TEST_OUT/ladder300.params)" "$(awk 'BEGIN { printf "%.17g", 1/300 }')" 1e-15
$TEST_OUT/ladder300 -p 'seg[150].R=2.5' --params >$TEST_OUT/ladder300.p
expect_near scale.params_set "$(awk '$1 == "seg[150].R" { print $3 }' $TEST_OUT/ladder300.p)" 2.5 0
# The ladder's steps divide by each segment's R and C through reciprocals
# computed once per parameter change (derive), and the currents and the
# derivatives they feed are one fused loop.  At t = 0 every v is 0, so
# seg[1].i1 = u/R1: 1/(1/300) by default, 1/2.5 with -p seg[1].R=2.5 (the
# reciprocal recomputed from the new value).
expect_grep scale.recip_hoisted "P\[605 + 2\*k\] = (1.0 / P\[5 + 2\*k\]);" $TEST_OUT/ladder300.c
expect_grep scale.fused_loop "ydot\[1 + k\] = ((carry1 - next1) \* P\[608 + 2\*k\])" $TEST_OUT/ladder300.c
# the current a segment passes on is kept in a local (carry1) from one k to
# the next, not read back from V; V still gets it (outputs, diagnosis); so is
# the state the next k reads again (carry2: y[2 + k], then y[1 + k+1])
expect_grep scale.carry_start "double carry1 = V\[4\];  /\* seg\[1\].i2, then what the k before stored in V\[8 + 4\*k\] \*/" $TEST_OUT/ladder300.c
expect_grep scale.carry_load "double carry2 = y\[1\];  /\* then y\[2 + k\] of the k before \*/" $TEST_OUT/ladder300.c
expect_grep scale.carry_stored "double next1 = V\[8 + 4\*k\] = ((carry2 - next2) \* P\[607 + 2\*k\]);" $TEST_OUT/ladder300.c
$TEST_OUT/ladder300 -o $TEST_OUT/ladder300.csv
expect_near scale.recip_default "$(csv_get $TEST_OUT/ladder300.csv 'seg[1].i1' 1)" 300 1e-12
$TEST_OUT/ladder300 -p 'seg[1].R=2.5' -o $TEST_OUT/ladder300p.csv
expect_near scale.recip_after_p "$(csv_get $TEST_OUT/ladder300p.csv 'seg[1].i1' 1)" 0.4 1e-15

# The carried current against a second method: a ladder of 40 segments, two
# of them changed (seg[7].R = 2.5/40, seg[13].C = 0.2), by RK4 through the
# loop that keeps each current in a local, and by RK4 written in awk
# (i_k = (v_k-1 - v_k)/R_k, v_0 = u = 1, i_41 = 0, C_k v_k' = i_k - i_k+1):
# the voltages before, at and after the changed segments and the currents
# the loop stores into V (seg[20].i1 = seg[19].i2) at t = 0.02.
sed -e 's/N = 300/N = 40/' -e 's/seg\[300\]\.v2;/seg[6].v2, seg[7].v2, seg[13].v2, seg[14].v2, seg[20].i1, seg[40].v2;/' \
  -e 's/t1 = 1, dt = 0.01, method = cvode/t1 = 0.02, dt = 0.0002, method = rk4/' $D/ladder300.nut >$TEST_OUT/ladder40.nut
"$NUTC" run $TEST_OUT/ladder40.nut -p 'seg[7].R=0.0625' -p 'seg[13].C=0.2' -o $TEST_OUT/ladder40.csv 2>$TEST_OUT/ladder40.err
ladder40() { awk -v want="$1" 'function f(v, d,   k, i, j) {
    for (k = 1; k <= N; k++) { i[k] = ((k == 1 ? 1 : v[k - 1]) - v[k]) / R[k] }
    for (k = 1; k <= N; k++) { j = k < N ? i[k + 1] : 0; d[k] = (i[k] - j) / C[k] }
    I20 = i[20] }
  BEGIN { N = 40; for (k = 1; k <= N; k++) { R[k] = 1/N; C[k] = 1/N; v[k] = 0 }
    R[7] = 0.0625; C[13] = 0.2; h = 0.0002
    for (s = 0; s < 100; s++) {
      f(v, a); for (k = 1; k <= N; k++) w[k] = v[k] + h/2*a[k]
      f(w, b); for (k = 1; k <= N; k++) w[k] = v[k] + h/2*b[k]
      f(w, c); for (k = 1; k <= N; k++) w[k] = v[k] + h*c[k]
      f(w, d); for (k = 1; k <= N; k++) v[k] += h/6*(a[k] + 2*b[k] + 2*c[k] + d[k]) }
    f(v, a)
    printf "%.17g", want == "i20" ? I20 : v[want] }'; }
for k in 6 7 13 14 40; do
  expect_near scale.carry_rk4_v$k "$(csv_get $TEST_OUT/ladder40.csv "seg[$k].v2" -1)" "$(ladder40 $k)" 1e-9 1e-12
done
expect_near scale.carry_rk4_i20 "$(csv_get $TEST_OUT/ladder40.csv 'seg[20].i1' -1)" "$(ladder40 i20)" 1e-9 1e-12

# 600 scalar lags, each its own line and time constant: more than 512
# messages, so the relations' names are written by C loops when a message
# is first asked for.  t550 = 0 makes der(x550) infinite: the message must
# name that relation, its line and its text.
awk 'BEGIN { print "class Lags {"; print "  var u;"
  for (k = 1; k <= 600; k++) printf "  param t%d = %s;\n  var x%d = 0;\n", k, k == 550 ? 0 : 1, k
  print "  rel der(x1) = (u - x1)/t1;"
  for (k = 2; k <= 600; k++) printf "  rel der(x%d) = (x%d - x%d)/t%d;\n", k, k - 1, k, k
  print "}"; print "task lags on Lags { given u = 1; find x600; transient(t1 = 0.1, dt = 0.05, method = rk4); }" }' >$TEST_OUT/lags600.nut
"$NUTC" emit $TEST_OUT/lags600.nut -o $TEST_OUT/lags600_sim.c
expect_grep scale.messages_loop 'put_text_(rel_msgs, rel_msgs_text_, &rel_msgs_used_, .* + k, ".*lags600.nut:%d (der(x%d) = (x%d - x%d)/t%d)", ' $TEST_OUT/lags600_sim.c
"$NUTC" run $TEST_OUT/lags600.nut -o $TEST_OUT/lags600.csv 2>$TEST_OUT/lags600.err
line=$(grep -n 'rel der(x550) ' $TEST_OUT/lags600.nut | cut -d: -f1)
expect_grep scale.messages_name_550 "lags600.nut:$line (der(x550) = (x549 - x550)/t550) gave a value that is not a number" $TEST_OUT/lags600.err

# The SciMLBenchmarks RC circuit (bench/gen.sh rccircuit and rcplain, N = 40,
# 0.005 s of RK4 at dt = 2e-6): a `for` whose index is a value ((1/k)*i[k],
# k*w[k]) and the same circuit unrolled with its own numbers and start
# values v_k = k in each line.  Both are C loops computing the numbers from
# the loop variable, and both match RK4 of w' = -M w + e_1 u written here
# (M_kk = k^2 (2k+1), N^3 at k = N, M_k,k+1 = M_k+1,k = -k (k+1)^2).
rcref=$(awk 'function f(w, d,   k) {
    for (k = 1; k <= N; k++) d[k] = -M[k] * w[k] - (k > 1 ? E[k-1] * w[k-1] : 0) - (k < N ? E[k] * w[k+1] : 0)
    d[1] += sin(2 * pi * 10 * tt) }
  BEGIN { N = 40; pi = 3.141592653589793; h = 2e-6
    for (k = 1; k <= N; k++) { M[k] = k < N ? k*k*(2*k + 1) : N*N*N; E[k] = -k*(k + 1)*(k + 1); w[k] = 1 }
    for (s = 0; s < 2500; s++) { t = s * h
      tt = t; f(w, a); for (k = 1; k <= N; k++) x[k] = w[k] + h/2*a[k]
      tt = t + h/2; f(x, b); for (k = 1; k <= N; k++) x[k] = w[k] + h/2*b[k]
      f(x, c); for (k = 1; k <= N; k++) x[k] = w[k] + h*c[k]
      tt = t + h; f(x, e); for (k = 1; k <= N; k++) w[k] += h/6*(a[k] + 2*b[k] + 2*c[k] + e[k]) }
    printf "%.17g %.17g %.17g", w[1], w[20], w[40] }')
set -- $rcref
run_task $D/rccircuit.nut rc
expect_near scale.rccircuit_w1 "$(csv_get $TEST_OUT/rc.csv 'w[1]' -1)" "$1" 1e-9
expect_near scale.rccircuit_w20 "$(csv_get $TEST_OUT/rc.csv 'w[20]' -1)" "$2" 1e-9
expect_near scale.rccircuit_w40 "$(csv_get $TEST_OUT/rc.csv 'w[40]' -1)" "$3" 1e-9
run_task $D/rcplain.nut rc
expect_near scale.rcplain_v1 "$(csv_get $TEST_OUT/rc.csv 'v1' -1)" "$1" 1e-9
expect_near scale.rcplain_v20 "$(csv_get $TEST_OUT/rc.csv 'v20' -1)" "$(awk -v w="$2" 'BEGIN { printf "%.17g", 20*w }')" 1e-9
expect_near scale.rcplain_v40 "$(csv_get $TEST_OUT/rc.csv 'v40' -1)" "$(awk -v w="$3" 'BEGIN { printf "%.17g", 40*w }')" 1e-9
"$NUTC" emit $D/rccircuit.nut -o $TEST_OUT/rccircuit.c
"$NUTC" emit $D/rcplain.nut -o $TEST_OUT/rcplain.c
expect_grep scale.rccircuit_index_as_value "V\[42 + k\] = ((((double)(2 + k) \* carry2) - ((double)(3 + k) \* next2)) / (1.0 / (3 + k)));" $TEST_OUT/rccircuit.c
expect_grep scale.rcplain_start_loop "V\[1 + 2\*k\] = (double)(1 + k);" $TEST_OUT/rcplain.c
for m in rccircuit rcplain; do
  steps=$(awk '/^static int steps/ { on = 1 } on { n++ } on && /^}/ { print n; exit }' $TEST_OUT/$m.c)
  expect_true scale.${m}_steps_are_loops "$steps < 50"
done
