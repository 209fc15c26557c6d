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
