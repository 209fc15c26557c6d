# Poles at the origin (runtime/linear.c, write_poles; LAPACK dgeevx's error
# bounds) and operating points that are not unique (nearest_point: the
# point the model settles at, what it conserves kept), against closed forms.
. tests/lib.sh
D=tests/e2e/linear

# two tanks, nothing in or out: poles 0 and -(rho g / R)(1/A1 + 1/A2)
run_task $D/origin.nut tanks
expect_grep origin.tanks.note "the operating point is not unique (the Jacobian of the derivatives has rank 1 of 2)" "$TEST_OUT/tanks.err"
expect_grep origin.tanks.zero "1 pole at the origin" "$TEST_OUT/tanks.err"
expect_true origin.tanks.stable "$(grep -c UNSTABLE "$TEST_OUT/tanks.err") == 0"
expect_near origin.tanks.pole "$(csv_get "$TEST_OUT/tanks.csv" re 2)" "$(awk -v OFMT=%.17g 'BEGIN { print -870*9.81/3.1e4*(1/0.7 + 1/1.3) }')" 1e-9
expect_near origin.tanks.zero_re "$(csv_get "$TEST_OUT/tanks.csv" re 1)" 0 0 1e-12

# the level-dependent flow: the point conserves A1 h1 + A2 h2 from the start (1.2, 0.4),
# h = 1.36/2 = 0.68, and the pole is -2 K h (1/A1 + 1/A2)
run_task $D/origin.nut leveltanks
expect_near origin.level.pole "$(csv_get "$TEST_OUT/leveltanks.csv" re 2)" "$(awk -v OFMT=%.17g 'BEGIN { h = (0.7*1.2 + 1.3*0.4)/2; print -2*0.05*h*(1/0.7 + 1/1.3) }')" 1e-9

# the valve at null: the chambers' pressure sum is free (a pole at 0), not unstable
run_task $D/origin.nut nullservo
expect_grep origin.null.zero "1 pole at the origin" "$TEST_OUT/nullservo.err"
expect_true origin.null.stable "$(grep -c UNSTABLE "$TEST_OUT/nullservo.err") == 0"

# 1e-6 1/s beside -1e4 1/s (a triangular A: the poles are its diagonal) stays unstable
run_task $D/origin.nut slow
expect_grep origin.slow.unstable "UNSTABLE: 1 pole in the right half-plane" "$TEST_OUT/slow.err"
expect_true origin.slow.nozero "$(grep -c 'at the origin' "$TEST_OUT/slow.err") == 0"
expect_near origin.slow.pole "$(csv_get "$TEST_OUT/slow.csv" re 1)" 1e-6 1e-9

# the cascade's poles are -10/i, i = 1 .. 30 (the diagonal of a triangular A): none at the origin
run_task $D/origin.nut cascade
expect_true origin.cascade.none_at_origin "$(grep -c 'at the origin' "$TEST_OUT/cascade.err") == 0"
expect_true origin.cascade.poles "$(awk -F, 'NR > 1 { i = NR - 1; want = -10/(31 - i); d = $1 - want; if (d < 0) d = -d; if (d > 1e-9*10/(31 - i) || $2 != 0) bad++ } END { print bad + 0 }' "$TEST_OUT/cascade.csv") == 0"
