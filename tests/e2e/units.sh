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
