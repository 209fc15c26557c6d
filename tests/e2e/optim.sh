# Optimisation and identification (NLopt): every optimum against a closed
# form computed here, the synthetic measurements made here with the exact
# solutions (awk), never with nutc.
. tests/lib.sh
D=tests/e2e/optim
O=$TEST_OUT/optim
mkdir -p "$O"

# run_opt FILE TASK NAME [args...]: the result CSV in $O/NAME.csv, stderr in $O/NAME.err
run_opt() {
  f=$1; t=$2; n=$3; shift 3
  "$NUTC" run "$f" -t "$t" "$@" >"$O/$n.csv" 2>"$O/$n.err"
}

# ---- identification: a first-order lag's time constant -----------------------------------
awk 'BEGIN { print "t,y"; for (i = 0; i <= 100; i++) { t = 0.02*i; printf "%.17g,%.17g\n", t, 1 - exp(-t/0.37) } }' >"$O/lag_data.csv"
run_opt $D/lag.nut identify lag --data "$O/lag_data.csv" --trace "$O/lag_trace.csv" --response "$O/lag_resp.csv" --plot "$O/lag.svg"
expect_grep lag.header "^tau,objective$" "$O/lag.csv"
expect_near lag.tau "$(csv_get "$O/lag.csv" tau)" 0.37 1e-4
expect_near lag.tau_tight "$(csv_get "$O/lag.csv" tau)" 0.37 1e-7
expect_true lag.objective_zero "$(csv_get "$O/lag.csv" objective) < 1e-12"
expect_grep lag.result_in_words "bobyqa: converged: the varied values changed by less than xtol (NLopt XTOL_REACHED)" "$O/lag.err"
expect_grep lag.trace_header "^simulation,tau,objective,gradient,failed$" "$O/lag_trace.csv"
sims=$(sed -n 's/.* \([0-9][0-9]*\) simulations.*/\1/p' "$O/lag.err")
expect_true lag.trace_every_simulation "$(($(wc -l <"$O/lag_trace.csv") - 1)) == ${sims:-0} && ${sims:-0} > 3"
expect_grep lag.response_header "^t,y$" "$O/lag_resp.csv"
expect_near lag.response_final "$(csv_get "$O/lag_resp.csv" y -1)" "$(awk 'BEGIN { printf "%.17g", 1 - exp(-2/0.37) }')" 1e-7
expect_grep lag.plot_data "y (data)" "$O/lag.svg"
expect_grep lag.plot_model "y (model)" "$O/lag.svg"
# the data's span must be simulated
run_opt $D/lag.nut identify lag_short --data "$O/lag_data.csv" --t1 1.5
expect_true lag.short_run_fails "$? == 1"
expect_grep lag.short_run_message "time 1.52 of the data is outside the simulated range \[0, 1.5\]; set t1" "$O/lag_short.err"
awk 'BEGIN { print "t,z"; print "0,0"; print "1,1" }' >"$O/wrong.csv"
run_opt $D/lag.nut identify lag_column --data "$O/wrong.csv"
expect_grep lag.missing_column "wrong.csv:1: no column 'y'; the columns are: t, z" "$O/lag_column.err"

# ---- with noise: uniform in [-a, a] from a fixed Park-Miller sequence -------------------
awk 'BEGIN { tau = 0.37; a = 0.02; s = 12345; print "t,y"
  for (i = 0; i <= 100; i++) { t = 0.02*i; s = (16807*s) % 2147483647
    printf "%.17g,%.17g\n", t, 1 - exp(-t/tau) + a*(2*s/2147483647 - 1) } }' >"$O/noisy_data.csv"
run_opt $D/lag.nut identify noisy --data "$O/noisy_data.csv"
# the expected error: sigma/sqrt(sum (dy/dtau)^2), sigma = a/sqrt(3)
se=$(awk 'BEGIN { tau = 0.37; sig = 0.02/sqrt(3); for (i = 0; i <= 100; i++) { t = 0.02*i; d = t/tau^2*exp(-t/tau); ss += d*d }; printf "%.17g", sig/sqrt(ss) }')
expect_near noisy.tau_within_3se "$(csv_get "$O/noisy.csv" tau)" 0.37 0 "$(awk -v s="$se" 'BEGIN { print 3*s }')"
expect_true noisy.not_exact "$(csv_get "$O/noisy.csv" tau) != 0.37"
reported=$(sed -n 's/.*tau +- \([0-9.e+-]*\).*/\1/p' "$O/noisy.err")
expect_near noisy.reported_standard_error "${reported:-nan}" "$se" 0.25
# the rms residual is the noise's sigma
rms=$(sed -n 's/.*fit y: rms residual \([0-9.e+-]*\) .*/\1/p' "$O/noisy.err")
expect_near noisy.rms_residual "${rms:-nan}" "$(awk 'BEGIN { print 0.02/sqrt(3) }')" 0.15

# ---- two parameters of a damped oscillator, two measured columns ------------------------
awk 'BEGIN { w = 6; z = 0.15; r = sqrt(1 - z*z); wd = w*r; print "t,x,v"
  for (i = 0; i <= 150; i++) { t = 0.02*i; e = exp(-z*w*t)
    printf "%.17g,%.17g,%.17g\n", t, 1 - e*(cos(wd*t) + z/r*sin(wd*t)), w/r*e*sin(wd*t) } }' >"$O/osc_data.csv"
run_opt $D/oscillator.nut identify osc --data "$O/osc_data.csv"
expect_near osc.wn "$(csv_get "$O/osc.csv" wn)" 6 1e-6
expect_near osc.zeta "$(csv_get "$O/osc.csv" zeta)" 0.15 1e-6
for a in neldermead sbplx cobyla; do
  run_opt $D/oscillator.nut identify osc_$a --data "$O/osc_data.csv" --algorithm $a
  expect_near osc.$a.wn "$(csv_get "$O/osc_$a.csv" wn)" 6 1e-5
  expect_near osc.$a.zeta "$(csv_get "$O/osc_$a.csv" zeta)" 0.15 1e-5
done

# ---- tuning with an overshoot limit: ISE = (1 + 4 zeta^2)/(4 zeta wn) ----------------------
run_opt $D/oscillator.nut tune_free tune_free
expect_near tune.free_zeta "$(csv_get "$O/tune_free.csv" zeta)" 0.5 1e-6
expect_near tune.free_ise "$(csv_get "$O/tune_free.csv" objective)" 0.1 1e-6
run_opt $D/oscillator.nut tune tune
zeta=$(awk 'BEGIN { l = log(0.05); printf "%.17g", -l/sqrt(atan2(0, -1)^2 + l*l) }')
expect_near tune.zeta_at_5_percent "$(csv_get "$O/tune.csv" zeta)" "$zeta" 1e-5
expect_near tune.ise "$(csv_get "$O/tune.csv" objective)" "$(awk -v z="$zeta" 'BEGIN { printf "%.17g", (1 + 4*z*z)/(40*z) }')" 1e-5
expect_grep tune.constraint_active "subject to max(x) <= 1.05: active" "$O/tune.err"
run_opt $D/oscillator.nut tune tune_bobyqa --algorithm bobyqa
expect_true tune.algorithm_without_constraints "$? == 2"
expect_grep tune.algorithm_named "algorithm 'bobyqa' cannot handle inequality constraints ('subject to'); use cobyla, slsqp, mma, isres" "$O/tune_bobyqa.err"

# ---- static design with a constraint: r = h = (V/pi)^(1/3), S = 3 pi r^2 ------------------
r=$(awk 'BEGIN { printf "%.17g", (2/atan2(0, -1))^(1/3) }')
run_opt $D/design.nut tank tank
expect_grep tank.header "^r,h,objective$" "$O/tank.csv"
expect_near tank.r "$(csv_get "$O/tank.csv" r)" "$r" 1e-6
expect_near tank.h "$(csv_get "$O/tank.csv" h)" "$r" 1e-6
expect_near tank.S "$(csv_get "$O/tank.csv" objective)" "$(awk -v r="$r" 'BEGIN { printf "%.17g", 3*atan2(0, -1)*r*r }')" 1e-9
run_opt $D/design.nut tank_eq tank_eq
expect_near tank_eq.slsqp_r "$(csv_get "$O/tank_eq.csv" r)" "$r" 1e-6
expect_near tank_eq.slsqp_h "$(csv_get "$O/tank_eq.csv" h)" "$r" 1e-6
expect_grep tank_eq.holds "subject to V == 2: holds" "$O/tank_eq.err"
for a in isres; do
  run_opt $D/design.nut tank tank_$a --algorithm $a --maxeval 20000
  expect_near tank.$a.r "$(csv_get "$O/tank_$a.csv" r)" "$r" 1e-2
done
run_opt $D/design.nut tank tank_out -p r=9
expect_true tank.start_outside_bounds "$? == 2"
expect_grep tank.start_outside_message "r=9 is outside the bounds \[0.1, 5\]" "$O/tank_out.err"
run_opt $D/design.nut tank tank_p -p r=0.5
expect_near tank.start_from_p "$(csv_get "$O/tank_p.csv" r)" "$r" 1e-6
expect_grep tank.start_from_p_used "(start 7.0685" "$O/tank_p.err"

# ---- a steady task: F = c v + k x with x held at 0.1 ---------------------------------------
run_opt $D/design.nut speed speed
expect_near steady.speed "$(csv_get "$O/speed.csv" v)" "$(awk 'BEGIN { printf "%.17g", 3.5/3 }')" 1e-9

# ---- Rosenbrock's valley, by every local algorithm: the minimum at (1, 1) ----------------
for a in bobyqa neldermead sbplx lbfgs slsqp; do
  run_opt $D/design.nut valley valley_$a --algorithm $a
  expect_near valley.$a.a "$(csv_get "$O/valley_$a.csv" a)" 1 1e-5
  expect_near valley.$a.b "$(csv_get "$O/valley_$a.csv" b)" 1 1e-5
done
for a in crs direct; do
  run_opt $D/design.nut valley valley_$a --algorithm $a --maxeval 3000
  expect_near valley.$a.a "$(csv_get "$O/valley_$a.csv" a)" 1 3e-2
done
run_opt $D/design.nut valley valley_short --maxeval 10
expect_grep valley.maxeval_in_words "stopped after maxeval evaluations, not converged (NLopt MAXEVAL_REACHED)" "$O/valley_short.err"

# ---- a failing simulation: an error, or a penalty ----------------------------------------
run_opt $D/design.nut root_error root_error
expect_true failure.is_an_error "$? == 1"
expect_grep failure.message "a simulation failed at x = 0.5: .*y = sqrt(x - 1)" "$O/root_error.err"
run_opt $D/design.nut root_penalty root_penalty
expect_near failure.penalty_optimum "$(csv_get "$O/root_penalty.csv" x)" 1.25 1e-6
expect_grep failure.penalties_reported "some failed: penalties" "$O/root_penalty.err"

# ---- a characteristic curve (a sweep) fitted -----------------------------------------------
awk 'BEGIN { print "dp,Q"; for (i = 0; i <= 10; i++) { dp = 1e5 + (1e7 - 1e5)*i/10
  printf "%.17g,%.17g\n", dp, 0.62*1e-5*sqrt(2/870*dp) } }' >"$O/orifice_data.csv"
run_opt $D/design.nut curve curve --data "$O/orifice_data.csv"
expect_near sweep.Cd "$(csv_get "$O/curve.csv" Cd)" 0.62 1e-9

# ---- each aggregate: y(t) = 1 - exp(-t/tau) on [0, 2] -------------------------------------
tau=$(awk 'BEGIN { printf "%.17g", 2/log(10) }')
for t in final_initial max_min bare; do
  run_opt $D/aggregates.nut $t agg_$t
  expect_near aggregates.$t "$(csv_get "$O/agg_$t.csv" tau)" "$tau" 1e-8
done
run_opt $D/aggregates.nut mean_half agg_mean
tau=$(awk 'BEGIN { lo = 0.1; hi = 5; for (k = 0; k < 200; k++) { m = (lo + hi)/2; if (m*(1 - exp(-2/m)) > 1) hi = m; else lo = m }; printf "%.17g", m }')
expect_near aggregates.mean "$(csv_get "$O/agg_mean.csv" tau)" "$tau" 1e-8
# a sweep's integral is the trapezoid over its points (linear in Cd: exactly 0.62 back)
I0=$(awk 'BEGIN { for (i = 0; i <= 10; i++) { dp = 1e5 + (1e7 - 1e5)*i/10; q = 0.62*1e-5*sqrt(2/870*dp)
  if (i) s += 0.5*(dp - pd)*(q + qp); pd = dp; qp = q }; printf "%.17g", s }')
run_opt $D/aggregates.nut sweep_integral agg_sweep -p I0="$I0"
expect_near aggregates.sweep_trapezoid "$(csv_get "$O/agg_sweep.csv" Cd)" 0.62 1e-12
"$NUTC" plan $D/oscillator.nut -t tune >"$O/tune.plan" 2>&1
expect_grep aggregates.integral_is_a_state "der(integral((1 - x) ^ 2)) := (1 - x)^2" "$O/tune.plan"

# ---- what the compiler refuses -----------------------------------------------------------
E=$D/errors.nut
refuse() {  # refuse NAME TASK MESSAGE
  "$NUTC" build $E -t "$2" -o "$O/never" >/dev/null 2>"$O/$2.err"; s=$?
  if [ $s -eq 1 ] && grep -qF -- "$3" "$O/$2.err"; then echo "PASS errors.$1"
  else echo "FAIL errors.$1: status $s, want 1 and '$3'"; head -3 "$O/$2.err"; fi
}
refuse constraint_needs_capable_algorithm constraint_bobyqa "errors.nut:17:15: error: algorithm 'bobyqa' cannot handle inequality constraints ('subject to'); use cobyla, slsqp, mma, isres"
refuse equality_needs_capable_algorithm equality_mma "algorithm 'mma' cannot handle equality constraints ('subject to'); use cobyla, slsqp, isres"
refuse vary_of_a_variable vary_variable "errors.nut:30:8: error: 'V' is a variable, not a parameter"
refuse vary_of_a_size vary_structural "'n' sets a size or an index"
refuse bad_bounds bad_bounds "errors.nut:42:14: error: bad bounds for 'r': the lower bound 5 must be below the upper bound 0.1"
refuse start_outside start_outside "the start value 7 of 'r' is outside its bounds [0.1, 5]"
refuse nothing_to_minimize nothing_to_minimize "varies parameters but has nothing to minimize"
refuse nothing_varied nothing_varied "optimises nothing: say which parameters to change"
refuse unknown_algorithm unknown_algorithm "unknown algorithm 'newton' (bobyqa, cobyla"
refuse integral_of_a_point integral_static "integral() needs a run over time or a sweep"
refuse constraint_comparison not_a_comparison "a constraint is a comparison"
refuse fit_of_a_point fit_static "fit needs a transient task or a sweep"
refuse nested_aggregates nested "aggregates do not nest"
refuse unknown_setting unknown_setting "unknown setting 'tolerance'"
refuse vary_of_a_signal vary_signal "'u' is given a signal or an expression"
"$NUTC" run $D/lag.nut -t identify --trace "$O/x.csv" --bogus >/dev/null 2>"$O/bogus.err"
expect_grep options.unknown "unknown option '--bogus'" "$O/bogus.err"
"$NUTC" run tests/e2e/core/triangle.nut -t sides --trace "$O/x.csv" >/dev/null 2>"$O/notopt.err"
expect_grep options.trace_needs_vary "--trace is an option of optimisation tasks" "$O/notopt.err"
