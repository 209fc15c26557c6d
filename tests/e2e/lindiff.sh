# Exact derivatives of linear tasks (compiler/lindiff.c: forward mode through
# the plan, the implicit-function theorem through loops) against closed
# forms, and against the differences (--differences) on the aileron.
. tests/lib.sh
D=tests/e2e/linear
# mtx_at FILE I J: entry (I, J) of the Matrix Market array [A B; C D] (1-based; column-major)
mtx_at() { awk -v i="$2" -v j="$3" '/^%/ { next } !dims { rows = $1; dims = 1; next } { k++ } k == (j - 1)*rows + i { print; exit }' "$1"; }
exact_line() { expect_grep "$1.exact" "A, B, C, D *exact: the compiler's derivatives" "$TEST_OUT/$2.err"; }

# mass-spring-damper (m 2, c 3, k 800): A = [0 1; -k/m -c/m], B = [0; 1/m], C = [1 0], D = 0
run_task $D/msd.nut poles --matrices "$TEST_OUT/msd.mtx"
exact_line msd poles
M=$TEST_OUT/msd.mtx
expect_near msd.A11 "$(mtx_at $M 1 1)" 0 0 1e-300
expect_near msd.A12 "$(mtx_at $M 1 2)" 1 1e-15
expect_near msd.A21 "$(mtx_at $M 2 1)" -400 1e-15
expect_near msd.A22 "$(mtx_at $M 2 2)" -1.5 1e-15
expect_near msd.B2 "$(mtx_at $M 2 3)" 0.5 1e-15
expect_near msd.C1 "$(mtx_at $M 3 1)" 1 1e-15
expect_near msd.D "$(mtx_at $M 3 3)" 0 0 1e-300

# the chamber between square-root orifices, linearised by hand at p0 = K^2 ps/(K^2 + K2^2):
# A = -E/V (K/(2 sqrt(ps - p0)) + K2/(2 sqrt(p0))), B = E/V K/(2 sqrt(ps - p0));
# Qin = K sqrt(ps - p): C = -K/(2 sqrt(ps - p0)), D = K/(2 sqrt(ps - p0))
lag='BEGIN { K = 2e-8; K2 = 1e-8; V = 1e-4; E = 1.5e9; ps = 10e6; p0 = K*K*ps/(K*K + K2*K2); s = K/(2*sqrt(ps - p0))
  a = E/V*(s + K2/(2*sqrt(p0))); b = E/V*s }'
lagv() { awk -v OFMT=%.17g "$lag END { print $1 }" </dev/null; }
run_task $D/lag.nut lagpoles --matrices "$TEST_OUT/lag.mtx"
exact_line lag lagpoles
M=$TEST_OUT/lag.mtx
expect_near lag.A "$(mtx_at $M 1 1)" "$(lagv -a)" 1e-12
expect_near lag.B "$(mtx_at $M 1 2)" "$(lagv b)" 1e-12
expect_near lag.C_p "$(mtx_at $M 2 1)" 1 1e-15
expect_near lag.C_Qin "$(mtx_at $M 3 1)" "$(lagv -s)" 1e-12
expect_near lag.D_Qin "$(mtx_at $M 3 2)" "$(lagv s)" 1e-12

# an algebraic loop (z1 + z2 = x, z2 = c z1^3; der(x) = u - z1), by the implicit-function
# theorem: dz1/dx = 1/(1 + 3 c u^2) = 1/7, so A = -1/7, B = 1, C(z1) = 1/7, C(x) = 1, D = 0
run_task $D/loop.nut looppoles --matrices "$TEST_OUT/loop.mtx"
exact_line loop looppoles
M=$TEST_OUT/loop.mtx
expect_near loop.A "$(mtx_at $M 1 1)" "$(awk -v OFMT=%.17g 'BEGIN { print -1/7 }')" 1e-14
expect_near loop.B "$(mtx_at $M 1 2)" 1 1e-15
expect_near loop.C_z1 "$(mtx_at $M 2 1)" "$(awk -v OFMT=%.17g 'BEGIN { print 1/7 }')" 1e-14
expect_near loop.C_x "$(mtx_at $M 3 1)" 1 1e-15
expect_near loop.D_z1 "$(mtx_at $M 2 2)" 0 0 1e-300
# the same relation solved numerically (1-D Newton), not as a loop: z + c z^3 = x
run_task $D/exact.nut solve1 --matrices "$TEST_OUT/solve1.mtx"
exact_line solve1 solve1
expect_near solve1.A "$(mtx_at $TEST_OUT/solve1.mtx 1 1)" "$(awk -v OFMT=%.17g 'BEGIN { print -1/7 }')" 1e-14
expect_near solve1.C "$(mtx_at $TEST_OUT/solve1.mtx 2 1)" "$(awk -v OFMT=%.17g 'BEGIN { print 1/7 }')" 1e-14
# an input entering through a value computed once from it (3 u), an output in km: B = 3, C = 2/1000
run_task $D/exact.nut units --matrices "$TEST_OUT/units.mtx"
exact_line units units
expect_near units.A "$(mtx_at $TEST_OUT/units.mtx 1 1)" -1 1e-15
expect_near units.B "$(mtx_at $TEST_OUT/units.mtx 1 2)" 3 1e-15
expect_near units.C "$(mtx_at $TEST_OUT/units.mtx 2 1)" 0.002 1e-15

# a C method (the outlet orifice, exact.c): the state's column by differences, the
# supply's exact; the output says which and why
run_task $D/exact.nut leak --matrices "$TEST_OUT/leak.mtx"
expect_grep leak.mixed "1 of 2 columns exact, the others by central differences" "$TEST_OUT/leak.err"
expect_grep leak.why "the C method leak_q (tests/e2e/linear/exact.nut:21)" "$TEST_OUT/leak.err"
expect_near leak.A_differences "$(mtx_at $TEST_OUT/leak.mtx 1 1)" "$(lagv -a)" 1e-9
expect_near leak.B_exact "$(mtx_at $TEST_OUT/leak.mtx 1 2)" "$(lagv b)" 1e-12
"$NUTC" plan $D/exact.nut -t leak >"$TEST_OUT/leak.plan" 2>&1
expect_grep leak.plan_says "A, B, C, D exact .*; by differences: the C method leak_q" "$TEST_OUT/leak.plan"

# an RC ladder of 5 segments (R = C = 1/5): C dv_k = (v_{k-1} - 2 v_k + v_{k+1})/R, the last
# -v_5 + v_4; v_0 = u; i1 = (u - v_1)/R: A tridiagonal 25, -50, 25 (last row 25, -25), B_1 = 25,
# C = [-5 0 ...], D = 5
sh bench/gen.sh rcladder 5 | sed 's/  transient(t1 = 1, dt = 0.01, method = cvode);/  linear;/;
  s/  find seg\[1\].i1, seg\[[0-9]*\].v2;/  find seg[1].i1;/' >"$TEST_OUT/rc5.nut"
run_task "$TEST_OUT/rc5.nut" sim --matrices "$TEST_OUT/rc5.mtx"
exact_line rc5 sim
bad=$(awk '/^%/ { next } !dims { rows = $1; dims = 1; next } { k++; i = (k - 1) % rows + 1; j = int((k - 1)/rows) + 1
  w = 0; if (i <= 5 && j <= 5) { if (i == j) w = i == 5 ? -25 : -50; else if (i - j == 1 || j - i == 1) w = 25 }
  if (i <= 5 && j == 6) w = i == 1 ? 25 : 0; if (i == 6) w = j == 1 ? -5 : j == 6 ? 5 : 0
  d = $1 - w; if (d < 0) d = -d; if (d > 1e-13*(w < 0 ? -w : w) + 1e-300) bad++ } END { print bad + 0 }' "$TEST_OUT/rc5.mtx")
expect_true rc5.every_entry_exact "$bad == 0"

# the aileron: exact against the differences (estimated error ~1e-7), column by column
# relative to the column's largest entry
A=examples/aileron/linear.nut
run_task $A poles --matrices "$TEST_OUT/ail_exact.mtx" --stats
exact_line aileron poles
run_task $A poles --differences --matrices "$TEST_OUT/ail_fd.mtx" --stats
expect_grep aileron.differences "A, B, C, D         by central differences" "$TEST_OUT/poles.err"
bad=$(paste "$TEST_OUT/ail_exact.mtx" "$TEST_OUT/ail_fd.mtx" | awk '/^%/ { next } !dims { rows = $1; dims = 1; next }
  { k++; j = int((k - 1)/rows); a = $1 < 0 ? -$1 : $1; if (a > big[j]) big[j] = a; d = $1 - $2; if (d < 0) d = -d; if (d > diff[j]) diff[j] = d }
  END { for (j in big) if (diff[j] > 1e-6*big[j]) n++; print n + 0 }')
expect_true aileron.exact_vs_differences_1e-6 "$bad == 0"

# an input whose time derivatives enter the model (given.nut: the end x of a mass given, the force
# found): F/x = m s^2 + k0 + k c2 s/(c2 s + k) (m 2, k0 400, k 800, c2 40), and the inverse task
# x/F at the same point (x0 = F/k0 = 0.01) its reciprocal
closed='function fx(f) { w = 2*3.141592653589793*f; dr = 800; di = 40*w; nr = 0; ni = 32000*w
  d = dr*dr + di*di; re = 400 - 2*w*w + (nr*dr + ni*di)/d; im = (ni*dr - nr*di)/d
  M = sqrt(re*re + im*im); P = atan2(im, re)*180/3.141592653589793 }'
run_task $D/given.nut stiff
expect_grep given.header "^f,mag(F/x),phase(F/x)$" "$TEST_OUT/stiff.csv"
bad=$(awk -F, "$closed"' NR > 1 { fx($1); e = ($2 - M)/M; if (e < 0) e = -e; if (e > 1e-10) bad++
  e = $3 - P; if (e < 0) e = -e; if (e > 1e-8) bad++ } END { print bad + 0 }' "$TEST_OUT/stiff.csv")
expect_true given.stiffness_closed_form_1e-10 "$bad == 0"
run_task $D/given.nut comp
bad=$(awk -F, "$closed"' NR > 1 { fx($1); e = ($2 - 1/M)*M; if (e < 0) e = -e; if (e > 1e-10) bad++
  e = $3 + P; if (e < 0) e = -e; if (e > 1e-8) bad++ } END { print bad + 0 }' "$TEST_OUT/comp.csv")
expect_true given.inverse_task_closed_form_1e-10 "$bad == 0"
# the blocks: A = -k/c2, B = k/c2, C = -k, D = k + k0, D_1 = 0 (no damper on x), D_2 = m
run_task $D/given.nut stiffpoles --matrices "$TEST_OUT/given.mtx"
M=$TEST_OUT/given.mtx
expect_near given.A "$(mtx_at $M 1 1)" -20 1e-15
expect_near given.B "$(mtx_at $M 1 2)" 20 1e-15
expect_near given.C "$(mtx_at $M 2 1)" -800 1e-15
expect_near given.D0 "$(mtx_at $M 2 2)" 1200 1e-15
expect_near given.D1 "$(mtx_at $M 2 3)" 0 0 1e-300
expect_near given.D2 "$(mtx_at $M 2 4)" 2 1e-15
expect_grep given.names "^% inputs: x d^1(x)/dt^1 d^2(x)/dt^2$" "$M"
"$NUTC" plan $D/given.nut -t stiff >"$TEST_OUT/given.plan" 2>&1
expect_grep given.plan_says "the inputs' time derivatives enter .*der(v) (d^2 x/dt^2)" "$TEST_OUT/given.plan"
# what cannot follow them says so: differences of the input (the sine method does: givensine.sh)
run_task $D/given.nut stiff --differences
expect_grep given.no_differences "error: the inputs' time derivatives enter the model .*run without --differences" "$TEST_OUT/stiff.err"

# the aileron's compliance T -> fi at 1e-5 Hz against the nonlinear model's own static
# sensitivity (the operating point at T = -+0.01 N m, central difference): the frequency
# response of a badly scaled A by its balanced Hessenberg form
x0fi() { awk '/^% operating point x0:/ { print $5 }' "$1"; }
run_task $A poles -p T=-0.01 --matrices "$TEST_OUT/ailm.mtx"
run_task $A poles -p T=0.01 --matrices "$TEST_OUT/ailp.mtx"
sens=$(awk -v a="$(x0fi "$TEST_OUT/ailm.mtx")" -v b="$(x0fi "$TEST_OUT/ailp.mtx")" 'BEGIN { printf "%.17g", (b - a)/0.02 }')
sed 's/  frequency(f1 = 0.05, f2 = 200, n = 60, inputs = (Uin, T));/  frequency(f1 = 1e-5, f2 = 200, n = 25, inputs = (T));/' $A >"$TEST_OUT/ailc.nut"
sed -i 's|^use "aileron.nut";|use "'"$PWD"'/examples/aileron/aileron.nut";|' "$TEST_OUT/ailc.nut"
run_task "$TEST_OUT/ailc.nut" bode
expect_near aileron.compliance_dc "$(csv_get "$TEST_OUT/bode.csv" 'mag(fi/T)' 1)" "${sens#-}" 1e-4
# fi -> T with fi given at the same point: the reciprocal of T -> fi at every frequency
fi0=$(awk '/^% operating point x0:/ { print $5 }' "$TEST_OUT/ail_exact.mtx")
sed 's/  frequency(f1 = 0.05, f2 = 200, n = 60, inputs = (fi));/  frequency(f1 = 1e-5, f2 = 200, n = 25, inputs = (fi));/' "$TEST_OUT/ailc.nut" >"$TEST_OUT/ails.nut"
run_task "$TEST_OUT/ails.nut" stiffness -p fi="$fi0" --stats
exact_line aileron.stiffness stiffness
bad=$(paste -d, "$TEST_OUT/stiffness.csv" "$TEST_OUT/bode.csv" | awk -F, 'NR > 1 { e = $2*$5 - 1; if (e < 0) e = -e; if (e > 1e-6) bad++
  p = ($3 + $6)/360; p -= int(p + (p < 0 ? -0.5 : 0.5)); if (p < 0) p = -p; if (p*360 > 1e-5) bad++ } END { print bad + (NR != 26) }')
expect_true aileron.stiffness_times_compliance_1 "$bad == 0"

# column groups: an RC ladder of 40 segments (1/(RC) = 1600), its band (kl = ku = 1) and its
# outputs' states known: the 40 state columns in 3 passes, every entry against the closed form
sh bench/gen.sh rcladder 40 | sed 's/  transient(t1 = 1, dt = 0.01, method = cvode);/  linear;/;
  s/  find seg\[1\].i1, seg\[[0-9]*\].v2;/  find seg[1].i1, seg[20].v2, seg[40].v2;/' >"$TEST_OUT/rc40.nut"
run_task "$TEST_OUT/rc40.nut" sim --matrices "$TEST_OUT/rc40.mtx" --stats
expect_grep rc40.groups "exact: the compiler's derivatives, the states' 40 columns in 3 groups" "$TEST_OUT/sim.err"
bad=$(awk '/^%/ { next } !dims { rows = $1; dims = 1; next } { k++; i = (k - 1) % rows + 1; j = int((k - 1)/rows) + 1
  w = 0; if (i <= 40 && j <= 40) { if (i == j) w = i == 40 ? -1600 : -3200; else if (i - j == 1 || j - i == 1) w = 1600 }
  if (i <= 40 && j == 41) w = i == 1 ? 1600 : 0
  if (i == 41) w = j == 1 ? -40 : j == 41 ? 40 : 0; if (i == 42) w = j == 20; if (i == 43) w = j == 40
  d = $1 - w; if (d < 0) d = -d; if (d > 1e-13*(w < 0 ? -w : w) + 1e-300) bad++ } END { print bad + 0 }' "$TEST_OUT/rc40.mtx")
expect_true rc40.every_entry_exact "$bad == 0"
