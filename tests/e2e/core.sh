# Compiler core end to end: static and steady tasks against closed forms.
. tests/lib.sh
D=tests/e2e/core

run_task $D/triangle.nut sides
expect_near triangle.c "$(csv_get $TEST_OUT/sides.csv c)" "$(awk -v OFMT=%.17g 'BEGIN{print sqrt(13)}')" 1e-12
expect_near triangle.S "$(csv_get $TEST_OUT/sides.csv S)" "$(awk -v OFMT=%.17g 'BEGIN{print 3*4*sin(atan2(0,-1)/3)/2}')" 1e-12
# alpha from the law of sines, beta from the angle sum
alpha=$(awk -v OFMT=%.17g 'BEGIN{pi=atan2(0,-1); s=3*sin(pi/3)/sqrt(13); print atan2(s, sqrt(1-s*s))}')
expect_near triangle.alpha "$(csv_get $TEST_OUT/sides.csv alpha)" "$alpha" 1e-9
expect_near triangle.beta "$(csv_get $TEST_OUT/sides.csv beta)" "$(awk -v OFMT=%.17g -v a=$alpha 'BEGIN{print atan2(0,-1)*2/3 - a}')" 1e-9
"$NUTC" plan $D/triangle.nut -t sides >$TEST_OUT/triangle.plan
expect_grep triangle.loop "loop 1 over 2 unknowns (beta, alpha): newton on 1 tear variable: alpha" $TEST_OUT/triangle.plan
run_task $D/triangle.nut angle
expect_near triangle.gamma "$(csv_get $TEST_OUT/angle.csv gamma)" "$(awk -v OFMT=%.17g 'BEGIN{print atan2(1,0)}')" 1e-12
expect_near triangle.S_right "$(csv_get $TEST_OUT/angle.csv S)" 6 1e-12

run_task $D/orifices.nut flow
k='ka=0.62*2e-6*sqrt(2/870); kb=0.62*1e-6*sqrt(2/870); ps=21e6; pt=0.3e6'
expect_near orifices.Q "$(csv_get $TEST_OUT/flow.csv Q)" "$(awk -v OFMT=%.17g "BEGIN{$k; print ka*kb*sqrt((ps-pt)/(ka^2+kb^2))}")" 1e-10
expect_near orifices.pm "$(csv_get $TEST_OUT/flow.csv pm)" "$(awk -v OFMT=%.17g "BEGIN{$k; print (ka^2*ps+kb^2*pt)/(ka^2+kb^2)}")" 1e-10
run_task $D/orifices.nut curve
expect_true orifices.sweep_rows "$(wc -l <$TEST_OUT/curve.csv) == 12"
expect_grep orifices.sweep_header "^ps,Q,pm$" $TEST_OUT/curve.csv
expect_near orifices.sweep_point5 "$(csv_get $TEST_OUT/curve.csv Q 5)" "$(awk -v OFMT=%.17g "BEGIN{$k; ps=9e6; print ka*kb*sqrt((ps-pt)/(ka^2+kb^2))}")" 1e-10
expect_near orifices.sweep_ps5 "$(csv_get $TEST_OUT/curve.csv ps 5)" 9e6 1e-15

run_task $D/method.nut valve
expect_near method.c_function "$(csv_get $TEST_OUT/valve.csv Q)" "$(awk -v OFMT=%.17g 'BEGIN{print 2e-8*sqrt(3e6)}')" 1e-14
run_task $D/method.nut valve -p p1=1e5
expect_grep method.status_names_relation "method orifice_q (.*method.nut:6) returned status 3" $TEST_OUT/valve.err
run_task $D/method.nut dottie
expect_near method.wegstein_subtask "$(csv_get $TEST_OUT/dottie.csv xs)" 0.7390851332151607 1e-9

run_task $D/steady.nut moving
expect_near steady.F "$(csv_get $TEST_OUT/moving.csv F)" 2.0 1e-12
expect_near steady.x_held "$(csv_get $TEST_OUT/moving.csv x)" 0.1 1e-15
run_task $D/steady.nut rest
expect_near static.x "$(csv_get $TEST_OUT/rest.csv x)" 0.4 1e-12
expect_near static.v "$(csv_get $TEST_OUT/rest.csv v)" 0 0 1e-15

run_task $D/chain.nut far
expect_near chain.value "$(csv_get $TEST_OUT/far.csv 'x[100000]')" 3 0
"$NUTC" plan $D/chain.nut >$TEST_OUT/chain.plan
expect_grep chain.one_variable "variables: 1 (100000 before merging connections)" $TEST_OUT/chain.plan
expect_grep chain.one_step "plan: *1 step, 0 algebraic loops" $TEST_OUT/chain.plan

# shared liquid: a and b see the drive's oil; own has its own default Liquid
E='function E(p) { return 1/(1/(14*p + 1.84e9) + 0.005/(p + 1e5)) }
   function rho(r15, T, p) { return r15/(1 + (4 + 0.1*T)*1e-4*(T - 15))*(1 + p/E(p)) }'
run_task $D/components.nut warm
expect_near components.bound_rho "$(csv_get $TEST_OUT/warm.csv a.rho)" "$(awk -v OFMT=%.17g "$E"' BEGIN { print rho(872, 40, 1e7) }')" 1e-13
expect_near components.bound_E "$(csv_get $TEST_OUT/warm.csv b.E)" "$(awk -v OFMT=%.17g "$E"' BEGIN { print E(0) }')" 1e-13
expect_near components.unbound "$(csv_get $TEST_OUT/warm.csv own.rho)" "$(awk -v OFMT=%.17g "$E"' BEGIN { print rho(870, 40, 1e7) }')" 1e-13
run_task $D/components.nut cold
expect_near components.class_choice "$(csv_get $TEST_OUT/cold.csv a.rho)" "$(awk -v OFMT=%.17g "$E"' BEGIN { print rho(860, -20, 1e7) }')" 1e-13
expect_near components.choice_not_leaking "$(csv_get $TEST_OUT/cold.csv own.rho)" "$(awk -v OFMT=%.17g "$E"' BEGIN { print rho(870, 40, 1e7) }')" 1e-13

run_task $D/usec.nut lam
expect_near method.use_c_file "$(csv_get $TEST_OUT/lam.csv Q)" 2e-3 1e-15

# loops = wegstein: the loop iterated as x = G(x); the same answer as Newton's
run_task $D/wegstein_loop.nut fixed
run_task $D/wegstein_loop.nut newton
expect_near wegstein.loop_x "$(csv_get $TEST_OUT/fixed.csv x -1)" "$(csv_get $TEST_OUT/newton.csv x -1)" 1e-9
"$NUTC" plan $D/wegstein_loop.nut -t tri >$TEST_OUT/wtri.plan
expect_grep wegstein.plan_says_so "wegstein on 1 tear variable: alpha" $TEST_OUT/wtri.plan
run_task $D/wegstein_loop.nut tri
expect_near wegstein.static_loop "$(csv_get $TEST_OUT/tri.csv alpha)" "$alpha" 1e-9

run_task $D/method.nut area
expect_near method.c_subtask "$(csv_get $TEST_OUT/area.csv I)" 21 1e-13
