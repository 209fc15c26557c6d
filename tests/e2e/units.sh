# Units: values written in units are converted to SI by UDUNITS-2 (against
# hand-computed SI values), a given in bar gives the numbers of the same
# given in Pa, and what is wrong with a unit is an error at it.
. tests/lib.sh
D=tests/e2e/units

"$NUTC" run $D/convert.nut -t show --params >$TEST_OUT/units.params 2>$TEST_OUT/units.err
param() { awk -v n="$1" '$1 == n { print $3 }' $TEST_OUT/units.params; }
expect_near units.bar "$(param pp)" 2.1e7 1e-15             # 210 bar = 210*10^5 Pa
expect_near units.cSt "$(param nu)" 4.6e-5 1e-15            # 46 cSt = 46*10^-6 m2/s
expect_near units.L_per_min "$(param Qn)" 1e-3 1e-15        # 60 L/min = 60*10^-3 m3 / 60 s
expect_near units.degC "$(param T0)" 293.15 1e-15           # 20 degC = 293.15 K
expect_near units.rpm "$(param n)" "$(awk -v OFMT=%.17g 'BEGIN{print 3000*2*atan2(0,-1)/60}')" 1e-15
expect_near units.mm2 "$(param A)" 1e-6 1e-15
expect_near units.negative_mm "$(param d)" -2.5e-3 1e-15
expect_near units.expression "$(param k)" 2e-6 1e-15        # 2*A in m2: no conversion

run_task $D/convert.nut show
expect_near units.var_with_unit "$(csv_get $TEST_OUT/show.csv p)" 2.1e7 1e-15
expect_near units.array_with_unit "$(csv_get $TEST_OUT/show.csv 'pa[2]')" 4.2e7 1e-15

# given ps = 200 [bar] and given ps = 20e6: the same CSV, byte for byte
run_task $D/convert.nut bar && run_task $D/convert.nut pa
if cmp -s $TEST_OUT/bar.csv $TEST_OUT/pa.csv; then echo "PASS units.bar_equals_pa"; else echo "FAIL units.bar_equals_pa"; cat $TEST_OUT/bar.csv $TEST_OUT/pa.csv; fi
# a flow in L/min, an area in mm2 through a modification: the orifice law by hand
run_task $D/convert.nut mix
expect_near units.mix_p2 "$(csv_get $TEST_OUT/mix.csv p2)" "$(awk -v OFMT=%.17g 'BEGIN{k=0.62*1e-6*sqrt(2/870); q=1e-4; print 20e6-(q/k)^2}')" 1e-12

# the knowledge base and the aileron declare their units and check clean
for f in classes/*.nut examples/aileron/*.nut; do
  if "$NUTC" check "$f" >$TEST_OUT/units.check 2>&1 && ! grep -q 'error' $TEST_OUT/units.check; then echo "PASS units.clean.$(basename $f)"
  else echo "FAIL units.clean.$(basename $f)"; head -5 $TEST_OUT/units.check; fi
done
n=$(grep -c '^ *\(var\|param\) .*\[[^]]*\] "' classes/hydraulics.nut)
expect_true units.kb_declared "$n > 40"
# a unit mistake in a knowledge-base class is found where it is written: the
# orifice law with its density where its pressure should be
sed 's|rel rho = rhom(p1, p2);|rel rho = p1;|' classes/hydraulics.nut >$TEST_OUT/hydraulics.nut
cp classes/ports.nut classes/liquids.nut classes/mechanics.nut $TEST_OUT/
line=$(grep -n 'rel rho = p1;' $TEST_OUT/hydraulics.nut | cut -d: -f1)
"$NUTC" check $TEST_OUT/hydraulics.nut >/dev/null 2>$TEST_OUT/units.kb.err
expect_grep units.kb_mistake_located "hydraulics.nut:$line:3: error: left side is kg/m3 (kg·m⁻³), right side Pa (kg·m⁻¹·s⁻²)" $TEST_OUT/units.kb.err

# --units=strict: what declares no unit is named (and not checked)
printf 'class S { param k = 2; var x [m], y; rel y = k*x; }\n' >$TEST_OUT/strict.nut
"$NUTC" check --units=strict $TEST_OUT/strict.nut >/dev/null 2>$TEST_OUT/strict.err
expect_grep units.strict_param "strict.nut:1:17: warning: 'k' has no declared unit" $TEST_OUT/strict.err
expect_grep units.strict_var "strict.nut:1:35: warning: 'y' has no declared unit" $TEST_OUT/strict.err
"$NUTC" check $TEST_OUT/strict.nut >$TEST_OUT/nostrict.out 2>&1
expect_true units.quiet_without_strict "$(grep -c warning $TEST_OUT/nostrict.out) == 0"

# port domains: a knowledge-base mass joined to a hydraulic resistance is an
# error at the joining relation, with both ports' declarations quoted
"$NUTC" check $D/wrongjoin.nut >/dev/null 2>$TEST_OUT/wrongjoin.err
expect_grep units.domain_join_line "wrongjoin.nut:7:3: error: joins 'mass.right', a translational port (force, velocity) to 'res.left', a hydraulic port (pressure, volumetric flow)" $TEST_OUT/wrongjoin.err
expect_grep units.domain_join_quotes_mass "ports.nut:$(grep -n 'class TransFourPort' classes/ports.nut | cut -d: -f1 | awk '{print $1 + 4}'):[0-9]*: note: 'right' is declared here: (N (kg·m·s⁻²), m/s (m·s⁻¹))" $TEST_OUT/wrongjoin.err
expect_grep units.domain_join_quotes_resistance "note: 'left' is declared here: (Pa (kg·m⁻¹·s⁻²), m3/s (m³·s⁻¹))" $TEST_OUT/wrongjoin.err

# units on output: find p [bar] is the same run as find p, shown in bar
UO=$D/output.nut
run_task $UO shown; run_task $UO si
expect_near units.out_bar "$(csv_get $TEST_OUT/shown.csv p -1)" "$(awk -v p="$(csv_get $TEST_OUT/si.csv p -1)" 'BEGIN { printf "%.17g", p/1e5 }')" 1e-15
expect_near units.out_L_per_min "$(csv_get $TEST_OUT/shown.csv Q -1)" "$(awk -v q="$(csv_get $TEST_OUT/si.csv Q -1)" 'BEGIN { printf "%.17g", q*60000 }')" 1e-14
expect_near units.out_closed_form "$(csv_get $TEST_OUT/shown.csv p -1)" "$(awk 'BEGIN { printf "%.17g", 100*exp(-1/0.2) }')" 1e-6
expect_near units.out_degC "$(csv_get $TEST_OUT/shown.csv T -1)" 20 1e-13        # 293.15 K shown in degC
expect_near units.out_kelvin "$(csv_get $TEST_OUT/si.csv T -1)" 293.15 1e-15
expect_true units.out_header_is_the_name "\"$(head -1 $TEST_OUT/shown.csv)\" == \"t,p,Q,T\""
# plot p [bar]: the CSV stays SI, the curve and its axis are in bar (100 bar at t = 0)
"$NUTC" run $UO -t plotted --plot $TEST_OUT/plotted.svg >$TEST_OUT/plotted.csv 2>&1
expect_near units.plot_keeps_csv_si "$(csv_get $TEST_OUT/plotted.csv p 1)" 1e7 1e-15
expect_grep units.plot_axis_bar '>p \[bar\]<' $TEST_OUT/plotted.svg
expect_grep units.plot_axis_L_per_min '>Q \[L/min\]<' $TEST_OUT/plotted.svg
expect_grep units.plot_ticks_in_bar '>100<' $TEST_OUT/plotted.svg
# a sweep given in bar has its column in bar; Q = Cd*A*sqrt(2/rho*ps) in L/min
run_task $UO curve
expect_near units.sweep_column_bar "$(csv_get $TEST_OUT/curve.csv ps 2)" 150 1e-15
expect_near units.sweep_Q "$(csv_get $TEST_OUT/curve.csv Q 3)" "$(awk 'BEGIN { printf "%.17g", 0.62e-6*sqrt(2/870*200e5)*60000 }')" 1e-12
# the plan names the units
"$NUTC" plan $UO -t shown >$TEST_OUT/units.plan
expect_grep units.plan_find_units 'find:      p \[bar\], Q \[L/min\], T \[degC\]' $TEST_OUT/units.plan
"$NUTC" plan $UO -t point >$TEST_OUT/units.plan2
expect_grep units.plan_given_units 'given:     ps \[bar\], p2 \[bar\]' $TEST_OUT/units.plan2

# -p in units: nutc run converts any unit (UDUNITS-2), the simulator its parameter's own
run_task $UO point -p ps=2.1e7; cp $TEST_OUT/point.csv $TEST_OUT/point.si
run_task $UO point -p ps=210bar
if cmp -s $TEST_OUT/point.csv $TEST_OUT/point.si; then echo "PASS units.p_bar_equals_si"; else echo "FAIL units.p_bar_equals_si"; fi
run_task $UO point -p "ps=21 MPa"
if cmp -s $TEST_OUT/point.csv $TEST_OUT/point.si; then echo "PASS units.p_MPa_equals_si"; else echo "FAIL units.p_MPa_equals_si"; fi
run_task $UO point -p ps=3000psi    # 1 psi = 6894.757293168 Pa (lbf/in2)
expect_near units.p_psi "$(csv_get $TEST_OUT/point.csv Q)" "$(awk 'BEGIN { printf "%.17g", 0.62e-6*sqrt(2/870*3000*6894.757293168) }')" 1e-9
expect_error units.p_wrong_dimension "-p:1:6: error: a value in m (m) for ps, which is in bar (kg·m⁻¹·s⁻²)" "$NUTC" run $UO -t point -p ps=10m
expect_error units.p_unknown_unit "-p:1:6: error: unknown unit 'barr'" "$NUTC" run $UO -t point -p ps=10barr
"$NUTC" build $UO -t point -o $TEST_OUT/point.sim 2>$TEST_OUT/point.build
$TEST_OUT/point.sim -p ps=210bar >$TEST_OUT/point.csv 2>&1
if cmp -s $TEST_OUT/point.csv $TEST_OUT/point.si; then echo "PASS units.sim_p_own_unit"; else echo "FAIL units.sim_p_own_unit"; cat $TEST_OUT/point.csv; fi
expect_status units.sim_p_other_unit 2 $TEST_OUT/point.sim -p ps=3000psi
expect_grep units.sim_p_other_unit_says "is not a number in ps's unit, bar; give it in bar or in SI (nutc run -p converts other units)" $TEST_OUT/last.err
$TEST_OUT/point.sim --params >$TEST_OUT/point.params
expect_grep units.params_show_unit '^ps  = 20000000  (200 bar)$' $TEST_OUT/point.params
expect_grep units.params_si_unit '^A   = 1e-06 m2$' $TEST_OUT/point.params

# fractional powers (units/fractional.nut): Kv in m^3/(s*Pa^0.5) is SI already, so
# Q = 2e-8*sqrt(4e6) = 4e-5 m^3/s (UDUNITS-2 alone read Pa^0.5 as 5: 8e-6);
# Kl = 1.5 L/(min*bar^0.5) = 1.5e-3/60/sqrt(1e5) SI, shown in L/min: 1.5*sqrt(4e6/1e5) = 1.5*sqrt(40)
run_task tests/e2e/units/fractional.nut flow
expect_near units.fraction.Q "$(csv_get "$TEST_OUT/flow.csv" Q)" 4e-5 1e-15
expect_near units.fraction.Ql "$(csv_get "$TEST_OUT/flow.csv" Ql)" "$(awk -v OFMT=%.17g 'BEGIN { print 1.5*sqrt(40) }')" 1e-14
run_task tests/e2e/units/fractional.nut root
expect_near units.fraction.root "$(csv_get "$TEST_OUT/root.csv" x)" 3 1e-15
