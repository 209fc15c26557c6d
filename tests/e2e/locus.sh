# A linear task as a study (runtime/study.c: each point's poles; a sweep's
# crossing of the imaginary axis refined between its bracketing points),
# against closed forms, and the aileron's against single linear tasks.
. tests/lib.sh
D=tests/e2e/linear

# s^3 + 3 s^2 + 2 s + K: stable for K < 6 (Routh), poles +-j sqrt(2) at K = 6
run_task $D/locus.nut locus
expect_true locus.rows "$(wc -l <"$TEST_OUT/locus.csv") == 12"
expect_true locus.routh "$(awk -F, 'NR > 1 { if (($2 < 0) != ($1 < 6) || ($6 == 2) != ($1 > 6)) bad++ } END { print bad + 0 }' "$TEST_OUT/locus.csv") == 0"
K=$(sed -n 's/.*crosses into the right half-plane at K = \([^ ]*\) .*/\1/p' "$TEST_OUT/locus.err")
expect_near locus.crossing "$K" 6 1e-9
expect_near locus.crossing_hz "$(sed -n 's/.*, at \([^ ]*\) Hz$/\1/p' "$TEST_OUT/locus.err")" "$(awk -v OFMT=%.17g 'BEGIN { print sqrt(2)/(8*atan2(1, 1)) }')" 1e-5
# K = 2.5: the rightmost pole against the cubic's complex pair, by Newton on
# s^3 + 3 s^2 + 2 s + 2.5 from the real root (deflated to a quadratic)
pair=$(awk 'BEGIN { K = 2.5; r = -3; for (i = 0; i < 100; i++) r -= (r^3 + 3*r^2 + 2*r + K)/(3*r^2 + 6*r + 2)
  b = 3 + r; c = K/(-r); printf "%.17g", -b/2 }')   # s^2 + b s + c = (s^3 + ...)/(s - r)
expect_near locus.re_at_2_5 "$(csv_get "$TEST_OUT/locus.csv" re_max 3)" "$pair" 1e-10

# a mass-spring-damper with a random damper: per row re = -c/2m, zeta = c/(2 sqrt(k m)), fn = sqrt(k/m)/2pi
run_task $D/locus.nut spread
expect_true spread.rows "$(wc -l <"$TEST_OUT/spread.csv") == 21"
expect_true spread.closed_form "$(awk -F, 'NR > 1 { c = $2; e1 = $3 + c/4; e2 = $5 - c/80; e3 = $4 - 20/(8*atan2(1, 1))
  m = e1 < 0 ? -e1 : e1; if (m > 1e-12*c) bad++; m = e2 < 0 ? -e2 : e2; if (m > 1e-13) bad++
  m = e3 < 0 ? -e3 : e3; if (m > 1e-12) bad++ } END { print bad + 0 }' "$TEST_OUT/spread.csv") == 0"

# the aileron: Kf where the spool pair crosses; a linear task just below it is stable, just above unstable
run_task examples/aileron/locus.nut kf_locus
Kf=$(sed -n 's/.*crosses into the right half-plane at par.Kf = \([^ ]*\) .*/\1/p' "$TEST_OUT/kf_locus.err")
expect_true aileron.locus.bracket "\"$Kf\" ~ /^[0-9.]+$/ && $Kf > 15 && $Kf < 16"
lo=$(awk -v k="$Kf" 'BEGIN { printf "%.10g", k*(1 - 1e-4) }'); hi=$(awk -v k="$Kf" 'BEGIN { printf "%.10g", k*(1 + 1e-4) }')
"$NUTC" run examples/aileron/linear.nut -t poles -p par.Kf=$lo >/dev/null 2>"$TEST_OUT/below.err"
"$NUTC" run examples/aileron/linear.nut -t poles -p par.Kf=$hi >/dev/null 2>"$TEST_OUT/above.err"
expect_true aileron.locus.below_stable "$(grep -c UNSTABLE "$TEST_OUT/below.err") == 0"
expect_grep aileron.locus.above_unstable "UNSTABLE: 2 poles in the right half-plane" "$TEST_OUT/above.err"
