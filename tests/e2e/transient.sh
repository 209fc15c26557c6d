# Transient tasks against exact solutions.
. tests/lib.sh
D=tests/e2e/transient
exact='BEGIN { print exp(-2) }'
run_task $D/decay.nut rk4;         e1=$(csv_get $TEST_OUT/rk4.csv y -1)
run_task $D/decay.nut rk4half;     e2=$(csv_get $TEST_OUT/rk4half.csv y -1)
expect_near decay.rk4 "$e1" "$(awk -v OFMT=%.17g "$exact")" 1e-8
expect_true decay.rk4_last_row_at_t1 "$(csv_get $TEST_OUT/rk4.csv t -1) == 1"
expect_true decay.rk4_rows "$(wc -l <$TEST_OUT/rk4.csv) == 102"
# RK4 is 4th order: halving dt divides the error by about 16
ratio=$(awk -v OFMT=%.17g -v a="$e1" -v b="$e2" 'BEGIN { x = exp(-2); print (a - x)/(b - x) }')
expect_near decay.rk4_order "$ratio" 16 0.1
run_task $D/decay.nut dopri;       d1=$(csv_get $TEST_OUT/dopri.csv y -1)
run_task $D/decay.nut dopri_tight; d2=$(csv_get $TEST_OUT/dopri_tight.csv y -1)
expect_near decay.dopri_rtol4 "$d1" "$(awk -v OFMT=%.17g "$exact")" 1e-3
expect_near decay.dopri_rtol8 "$d2" "$(awk -v OFMT=%.17g "$exact")" 1e-7
expect_true decay.dopri_error_scales "$(awk -v OFMT=%.17g -v a="$d1" -v b="$d2" 'BEGIN{x=exp(-2); ea=a-x; eb=b-x; if(ea<0)ea=-ea; if(eb<0)eb=-eb; print (eb*100 < ea) ? 1 : 0}') == 1"
run_task $D/decay.nut cvode
expect_near decay.cvode "$(csv_get $TEST_OUT/cvode.csv y -1)" "$(awk -v OFMT=%.17g "$exact")" 1e-6

run_task $D/oscillator.nut undamped
expect_near osc.undamped_x "$(csv_get $TEST_OUT/undamped.csv x -1)" "$(awk -v OFMT=%.17g 'BEGIN{print cos(6)}')" 1e-9
expect_near osc.undamped_v "$(csv_get $TEST_OUT/undamped.csv v -1)" "$(awk -v OFMT=%.17g 'BEGIN{print -2*sin(6)}')" 1e-9
# damped: zeta = c/(2 sqrt(k m)) = 0.1, wd = 2 sqrt(1 - 0.01)
run_task $D/oscillator.nut damped
expect_near osc.damped "$(csv_get $TEST_OUT/damped.csv x -1)" "$(awk -v OFMT=%.17g 'BEGIN{z=0.1; w=2; wd=w*sqrt(1-z*z); t=3; print exp(-z*w*t)*(cos(wd*t)+z*w/wd*sin(wd*t))}')" 1e-7

erlang='BEGIN { s = 0; f = 1; for (k = 0; k < 10; k++) { if (k) f *= k; s += (T/0.1)^k/f } print 1 - s*exp(-T/0.1) }'
run_task $D/cascade.nut lag
expect_near cascade.x10 "$(csv_get $TEST_OUT/lag.csv 'x[10]' -1)" "$(awk -v OFMT=%.17g -v T=1 "$erlang")" 1e-7
expect_near cascade.x10_mid "$(csv_get $TEST_OUT/lag.csv 'x[10]' 11)" "$(awk -v OFMT=%.17g -v T=0.5 "$erlang")" 1e-7
expect_near cascade.x1 "$(csv_get $TEST_OUT/lag.csv 'x[1]' -1)" "$(awk -v OFMT=%.17g 'BEGIN{print 1-exp(-10)}')" 1e-9
run_task $D/cascade.nut lag_cvode
expect_near cascade.cvode "$(csv_get $TEST_OUT/lag_cvode.csv 'x[10]' -1)" "$(awk -v OFMT=%.17g -v T=1 "$erlang")" 1e-5

run_task $D/stiff.nut bdf
expect_near stiff.cvode "$(csv_get $TEST_OUT/bdf.csv y -1)" "$(awk -v OFMT=%.17g 'BEGIN{print cos(2)}')" 1e-6
# RK4 at dt = 0.01 on a mode of 1000 1/s (dt*|lambda| = 10): refused before the run, with
# the mode measured (|lambda| = L), the state and relation, and the stable dt (2.5/L)
expect_status stiff.rk4_unstable 1 "$NUTC" run $D/stiff.nut -t explicit
expect_grep stiff.rk4_step_refused "dt = 0.01 is too long for RK4 on this model: its fastest mode at t = 0 has |lambda| = 1e+03 1/s" $TEST_OUT/last.err
expect_grep stiff.rk4_step_names_state "it moves y most, whose rate is .*stiff.nut:5" $TEST_OUT/last.err
expect_grep stiff.rk4_step_advice "use dt <= 0.0025, or method = dopri5 or cvode" $TEST_OUT/last.err
# at dt = 0.002 (dt*|lambda| = 2) RK4 is stable: the run follows cos t
run_task $D/stiff.nut explicit --dt 0.002
expect_near stiff.rk4_stable_below_limit "$(csv_get $TEST_OUT/explicit.csv y -1)" "$(awk -v OFMT=%.17g 'BEGIN{print cos(2)}')" 1e-6
# without the check the run goes on until the state overflows, and says so
NUTC_RK4_STEP_CHECK=0 expect_status stiff.rk4_unchecked 1 "$NUTC" run $D/stiff.nut -t explicit
expect_grep stiff.rk4_names_nan "not a number" $TEST_OUT/last.err

run_task $D/springs.nut swing
expect_near springs.x1 "$(csv_get $TEST_OUT/swing.csv x1 -1)" "$(awk -v OFMT=%.17g 'BEGIN{print cos(2*2)}')" 1e-9
expect_near springs.x2 "$(csv_get $TEST_OUT/swing.csv x2 -1)" "$(awk -v OFMT=%.17g 'BEGIN{print -cos(2*2)}')" 1e-9
"$NUTC" plan $D/springs.nut >$TEST_OUT/springs.plan
expect_grep springs.loop_in_rhs "loop 1" $TEST_OUT/springs.plan

for m in rk4 dopri cvode; do
  run_task $D/events.nut $m
  expect_near events.$m "$(csv_get $TEST_OUT/$m.csv x -1)" "$(awk -v OFMT=%.17g 'BEGIN{print 1 + 0.2*(2 - 0.877)}')" 1e-8
done
run_task $D/events.nut dopri_loose --stats
expect_near events.dopri_loose "$(csv_get $TEST_OUT/dopri_loose.csv x -1)" "$(awk -v OFMT=%.17g 'BEGIN{print 1 + 0.2*(2 - 0.877)}')" 1e-9
expect_true events.dopri_loose_few_rejections "$(sed -n 's/.*rejected steps *//p' $TEST_OUT/dopri_loose.err) <= 3"
# the relay: Dormand-Prince against CVODE, each error within 10x its tolerance
run_task $D/events.nut relay_ref
ref=$(csv_get $TEST_OUT/relay_ref.csv x -1)
run_task $D/events.nut relay_tight
expect_near events.relay_dopri_rtol8 "$(csv_get $TEST_OUT/relay_tight.csv x -1)" "$ref" 0 1e-7
run_task $D/events.nut relay_loose
expect_near events.relay_dopri_rtol5 "$(csv_get $TEST_OUT/relay_loose.csv x -1)" "$ref" 0 1e-4
expect_true events.relay_five_switches "$(awk -F, 'NR > 2 && ($2 > 0) != (p > 0) { n++ } NR > 1 { p = $2 } END { print n + 0 }' $TEST_OUT/relay_ref.csv) == 5"
for m in dopri cvode; do
  expect_status events.chattering_$m 1 "$NUTC" run $D/events.nut -t slide_$m -o $TEST_OUT/slide_$m.csv
  expect_grep events.chattering_${m}_names_switch "chattering: the switch .*events.nut:[0-9]*: x + 0.3 \* v > 0 changed" $TEST_OUT/last.err
  expect_true events.chattering_${m}_csv_kept "$(wc -l <$TEST_OUT/slide_$m.csv) > 300"
done

run_task $D/signals.nut stepped
expect_near signals.step_before "$(csv_get $TEST_OUT/stepped.csv y 30)" 0 0 1e-15
expect_near signals.step_after "$(csv_get $TEST_OUT/stepped.csv y -1)" "$(awk -v OFMT=%.17g 'BEGIN{print 2*(1-exp(-0.7/0.05))}')" 1e-8
run_task $D/signals.nut driven
expect_near signals.der_of_given "$(csv_get $TEST_OUT/driven.csv v -1)" "$(awk -v OFMT=%.17g 'BEGIN{pi=atan2(0,-1); print 0.5*0.2*2*pi*2*cos(2*pi*2*1)}')" 1e-12

run_task $D/kick.nut k
expect_near kick.dopri5 "$(csv_get $TEST_OUT/k.csv v -1)" 0.2 1e-12
run_task $D/kick.nut k3
expect_near kick.dopri5_loose "$(csv_get $TEST_OUT/k3.csv v -1)" 0.2 1e-12
run_task $D/kick.nut k --method cvode
expect_near kick.cvode "$(csv_get $TEST_OUT/k.csv v -1)" 0.2 1e-8

run_task $D/pre.nut lagged
expect_near pre.first_step "$(csv_get $TEST_OUT/lagged.csv w 2)" 0 0 1e-15
expect_near pre.one_step_behind "$(csv_get $TEST_OUT/lagged.csv w -1)" 0.49 1e-12

R=$PWD
cd $TEST_OUT
expect_status failures.nan_status 1 "$NUTC" run "$R/$D/failures.nut" -t nan
expect_grep failures.nan_names_relation "failures.nut:5" last.err
expect_grep failures.nan_names_time "t = 1" last.err
expect_true failures.nan_csv_kept "$(grep -c . nan.csv) >= 11"
expect_status failures.noroot_status 1 "$NUTC" run "$R/$D/failures.nut" -t noroot
expect_grep failures.noroot_names_relation "failures.nut:10" last.err
expect_true failures.noroot_csv_kept "$(grep -c . noroot.csv) >= 6"
for m in dopri5 cvode; do
  expect_status failures.nan_$m 1 "$NUTC" run "$R/$D/failures.nut" -t nan --method $m
  expect_grep failures.nan_${m}_names_relation "failures.nut:5 (z = sqrt(y))" last.err
done
expect_status failures.noroot_cvode 1 "$NUTC" run "$R/$D/failures.nut" -t noroot --method cvode
expect_grep failures.noroot_cvode_names_relation "failures.nut:10" last.err
# a finite-time blow-up (x = 1/(1 - t)): the collapse is reported at the last accepted time,
# just before t = 1, naming the state that runs away and the relation that gives its rate;
# the rows before it are kept and follow the closed form
for m in dopri5 cvode; do
  expect_status failures.blowup_$m 1 "$NUTC" run "$R/$D/failures.nut" -t blowup --method $m
  expect_grep failures.blowup_${m}_collapse "step size collapsed at t = " last.err
  tc=$(sed -n 's/.*step size collapsed at t = \([0-9.e+-]*\) .*/\1/p' last.err)
  expect_near failures.blowup_${m}_time "$tc" 1 1e-4
  expect_grep failures.blowup_${m}_names_state "the fastest state there is x = " last.err
  expect_grep failures.blowup_${m}_names_relation "failures.nut:$(grep -n 'rel der(x) = y;' "$R/$D/failures.nut" | cut -d: -f1) (der(x) = y))" last.err
  expect_near failures.blowup_${m}_rows_closed_form "$(csv_get blowup.csv x 6)" 2 1e-4   # t = 0.5: 1/(1 - t), rtol 1e-6
done
expect_true failures.blowup_cvode_no_cvode_advice "$(grep -c 'try method = cvode' last.err) == 0"
cd "$R"

# an event surface met from rest just before a command step (creep.nut): the
# step is honoured at its time whatever the event does, by both integrators
for tn in "creep 100" "creep_rk4 1000"; do
  set -- $tn
  run_task $D/creep.nut $1
  for tt in 0.06 0.07 0.09; do
    row=$(awk -v t=$tt -v r=$2 'BEGIN { printf "%d", t*r + 1.5 }')
    expect_near transient.$1_step_on_time_$tt "$(csv_get $TEST_OUT/$1.csv y $row)" \
      "$(awk -v OFMT=%.17g -v t=$tt 'BEGIN { print 1 - exp(-(t - 0.05)/0.01) }')" 1e-5
  done
  expect_true transient.$1_switched "$(csv_get $TEST_OUT/$1.csv k -1) == 1"
done
