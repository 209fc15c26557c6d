# The sine method on inputs whose time derivatives enter the model (a given
# coordinate: x given, v = der(x) and der(v) found from it), against closed
# forms; and the aileron's dynamic stiffness fi -> T by both methods.
. tests/lib.sh
D=tests/e2e/linear
PI=3.141592653589793

# mass-spring-damper with x given, F = m der(v) + c v + k x (m 2, c 3, k 800):
# F/x = k - m w^2 + j c w, 1 to 10 Hz around the resonance at 3.18 Hz.
# check_fx CSV RTOL PHASE-TOL-DEG 'awk: re = ...; im = ...' : rows off the closed form
check_fx() {
  awk -F, -v r="$2" -v p="$3" -v pi=$PI "NR > 1 { w = 2*pi*\$1; $4"'
    M = sqrt(re*re + im*im); P = atan2(im, re)*180/pi
    e = ($2 - M)/M; if (e < 0) e = -e; if (!(e <= r)) bad++
    e = $3 - P; if (e < 0) e = -e; if (!(e <= p)) bad++ } END { print bad + 0 }' "$1"
}
msd='re = 800 - 2*w*w; im = 3*w'
run_task $D/givensine.nut lin
expect_grep msd.lin_header "^f,mag(F/x),phase(F/x)$" "$TEST_OUT/lin.csv"
expect_true msd.lin_rows "$(wc -l <"$TEST_OUT/lin.csv") == 10"
expect_true msd.linear_closed_form_1e-8 "$(check_fx "$TEST_OUT/lin.csv" 1e-8 1e-6 "$msd") == 0"
# the sine method at a small amplitude (1e-4 m): the model is linear, so only
# the integration and the Fourier integral stand between it and the closed form
run_task $D/givensine.nut sine --stats
expect_true msd.sine_closed_form_1e-2 "$(check_fx "$TEST_OUT/sine.csv" 1e-2 0.5 "$msd") == 0"
expect_true msd.sine_closed_form_1e-6 "$(check_fx "$TEST_OUT/sine.csv" 1e-6 1e-4 "$msd") == 0"
expect_grep msd.sine_ran "sine method: amplitude 0.0001" "$TEST_OUT/sine.err"

# a quadratic damper q v|v| (q 50): at rest its slope is 0, so the linear
# model has F/x = k - m w^2 alone; driven at x = x0 + a sin(wt) (a 0.01 m),
# v = a w cos(wt) and the first harmonic of q v|v| is (8/(3 pi)) q (a w)^2
# cos(wt): F/x = k - m w^2 + j (8/(3 pi)) q a w^2, the describing function
run_task $D/givensine.nut qlin
expect_true quad.linear_no_damping_1e-8 "$(check_fx "$TEST_OUT/qlin.csv" 1e-8 1e-6 're = 800 - 2*w*w; im = 0') == 0"
run_task $D/givensine.nut qsine
expect_true quad.describing_function_1e-4 "$(check_fx "$TEST_OUT/qsine.csv" 1e-4 1e-2 're = 800 - 2*w*w; im = 8/(3*pi)*50*0.01*w*w') == 0"
# ... and at four times the amplitude four times the damping term
run_task $D/givensine.nut qsine --amplitude 0.04
expect_true quad.describing_function_a4_1e-4 "$(check_fx "$TEST_OUT/qsine.csv" 1e-4 1e-2 're = 800 - 2*w*w; im = 8/(3*pi)*50*0.04*w*w') == 0"

# a state behind the given coordinate (given.nut: a spring k and a damper c2
# in series behind the mass): F/x = m s^2 + k0 + k c2 s/(c2 s + k) by sine
sed 's/task stiff on Drive { given x = 0.01; find F; frequency(f1 = 0.1, f2 = 100, n = 13); }/task stiff on Drive { given x = 0.01; find F; frequency(f1 = 0.5, f2 = 20, n = 5, method = sine, amplitude = 1e-4); }/' \
  $D/given.nut >"$TEST_OUT/gsine.nut"
run_task "$TEST_OUT/gsine.nut" stiff
expect_true given.sine_closed_form_1e-4 "$(check_fx "$TEST_OUT/stiff.csv" 1e-4 1e-2 'dr = 800; di = 40*w; ni = 32000*w
  d = dr*dr + di*di; re = 400 - 2*w*w + ni*di/d; im = ni*dr/d') == 0"
# nutc check agrees with nutc run: nothing to refuse
expect_status given.sine_check_ok 0 "$NUTC" check "$TEST_OUT/gsine.nut"

# beyond the derivatives followed (4): a located error, the same from check and run
printf 'class C {\n  var x = 0, v1 = 0, v2 = 0, v3 = 0, v4 = 0, F;\n  rel der(x) = v1;\n  rel der(v1) = v2;\n  rel der(v2) = v3;\n  rel der(v3) = v4;\n  rel F = der(v4) + x;\n}\ntask t on C { given x = 1; find F; frequency(f1 = 1, f2 = 2, n = 2, method = sine, amplitude = 0.1); }\n' >"$TEST_OUT/order5.nut"
want="$TEST_OUT/order5.nut:7:11: error: der(v4) is the time derivative of order 5 of the input x, and a linear or frequency task follows an input's derivatives up to order 4"
expect_error order5.run "$want" "$NUTC" run "$TEST_OUT/order5.nut"
expect_error order5.check "$want" "$NUTC" check "$TEST_OUT/order5.nut"

# the aileron's dynamic stiffness fi -> T (examples/aileron/linear.nut): by
# sine runs of the nonlinear model at 1e-6 rad against the linear model
# (task stiffness, at the sine task's frequencies), within 1 %
A=examples/aileron/linear.nut
sed 's|^use "aileron.nut";|use "'"$PWD"'/examples/aileron/aileron.nut";|
  s|  frequency(f1 = 0.05, f2 = 200, n = 60, inputs = (fi));|  frequency(f1 = 1, f2 = 20, n = 4, inputs = (fi));|' $A >"$TEST_OUT/ails.nut"
run_task "$TEST_OUT/ails.nut" stiffness
run_task $A stiffness_sine_small
expect_true aileron.stiffness_rows "$(wc -l <"$TEST_OUT/stiffness.csv") == 5 && $(wc -l <"$TEST_OUT/stiffness_sine_small.csv") == 5"
bad=$(paste -d, "$TEST_OUT/stiffness.csv" "$TEST_OUT/stiffness_sine_small.csv" | awk -F, 'NR > 1 {
  e = ($5 - $2)/$2; if (e < 0) e = -e; if (!(e <= 1e-2) || $1 != $4) bad++
  e = $6 - $3; if (e < 0) e = -e; if (!(e <= 0.57)) bad++ } END { print bad + 0 }')
expect_true aileron.stiffness_sine_vs_linear_1e-2 "$bad == 0"
