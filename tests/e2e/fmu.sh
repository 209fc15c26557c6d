# nutc fmu: FMI 2.0 FMUs checked by an independent host (tests/e2e/fmu/host.c:
# dlopen, the standard's calling sequence, its own explicit Euler for Model
# Exchange), against nutc run of the same task (Co-Simulation, at matching
# steps) and against closed forms; modelDescription.xml by xmllint, its
# required attributes and its ModelStructure against the plan.
. tests/lib.sh
O=$TEST_OUT/fmu
rm -rf "$O"; mkdir -p "$O"
case $NUTC in /*) N=$NUTC ;; *) N=$(pwd)/$NUTC ;; esac
export NUTC_CACHE="$O/cache" TMPDIR="$O/tmp"
mkdir -p "$O/tmp"
H=$O/host
${CC:-cc} -std=c11 -O1 -D_POSIX_C_SOURCE=200809L ${NUTC_SIM_CFLAGS:-} -Iruntime -o "$H" tests/e2e/fmu/host.c -lzip -ldl -lm 2>"$O/host.err"
expect_true fmu.host_builds "$? == 0"

# unpack FMU DIR; md DIR XPATH: a string of its modelDescription.xml; vr DIR NAME
unpack() { rm -rf "$2"; mkdir -p "$2" && "$H" unpack "$1" "$2"; }
md() { xmllint --xpath "$2" "$1/modelDescription.xml" 2>/dev/null; }
vr() { md "$1" "string(//ScalarVariable[@name='$2']/@valueReference)"; }

# ---- a first-order lag of the knowledge base: y' = (k u - y)/T, u a step at 0.2 ----------
cat >"$O/lag.nut" <<'NUT'
use "control.nut";
task rise on FirstOrderLag(k = 2, T = 0.5) { given u = step(0, 3, 0.2); find y; transient(t1 = 1, dt = 1e-3, method = rk4); }
task hold on FirstOrderLag { given u = 1; find y; static; }
NUT
(cd "$O" && "$N" fmu lag.nut -t rise -o Lag.fmu 2>fmu.err)
expect_true fmu.lag_builds "$? == 0 && $(unzip_ok=0; [ -s "$O/Lag.fmu" ] && echo 1 || echo 0) == 1"
L=$O/lag
unpack "$O/Lag.fmu" "$L"
expect_true fmu.lag_unpacked "$([ -f "$L/binaries/linux64/Lag.so" ] && [ -f "$L/modelDescription.xml" ] && [ -f "$L/sources/model.c" ] && [ -f "$L/sources/fmi2.c" ] && [ -f "$L/sources/build.sh" ] && echo 1 || echo 0) == 1"
xmllint --noout "$L/modelDescription.xml" 2>"$O/xmllint.err"
expect_true fmu.xml_well_formed "$? == 0"
G=$(md "$L" 'string(/fmiModelDescription/@guid)')
# the required attributes (FMI 2.0, section 2.2)
expect_true fmu.xml_version "$(md "$L" 'count(/fmiModelDescription[@fmiVersion="2.0" and @modelName="rise" and string-length(@guid) > 10])') == 1"
expect_true fmu.xml_both_kinds "$(md "$L" 'count(/fmiModelDescription/ModelExchange[@modelIdentifier="Lag"])') == 1 && $(md "$L" 'count(/fmiModelDescription/CoSimulation[@modelIdentifier="Lag"])') == 1"
nsv=$(md "$L" 'count(//ModelVariables/ScalarVariable)')
expect_true fmu.xml_variables_whole "$(md "$L" 'count(//ModelVariables/ScalarVariable[@name and @valueReference and (Real or Integer)])') == $nsv && $nsv > 5"
expect_true fmu.xml_names_unique "$(md "$L" '//ScalarVariable/@name' | tr ' ' '\n' | grep -c .) == $(md "$L" '//ScalarVariable/@name' | tr ' ' '\n' | grep . | sort -u | wc -l)"
expect_true fmu.xml_real_refs_unique "$(md "$L" '//ScalarVariable[Real]/@valueReference' | tr ' ' '\n' | grep . | sort | uniq -d | wc -l) == 0"
# ModelStructure against the plan: one derivative per state, one output per find,
# each Derivatives entry a variable with derivative=, dependencies only on states and inputs
states=$("$N" plan "$O/lag.nut" -t rise | sed -n 's/^  states: *\([0-9]*\).*/\1/p')
expect_true fmu.structure_derivatives "$(md "$L" 'count(//ModelStructure/Derivatives/Unknown)') == $states && $states == 1"
expect_true fmu.structure_outputs "$(md "$L" 'count(//ModelStructure/Outputs/Unknown)') == 1"
iy=$(md "$L" 'count(//ScalarVariable[@name="y"]/preceding-sibling::ScalarVariable) + 1')
iu=$(md "$L" 'count(//ScalarVariable[@name="u"]/preceding-sibling::ScalarVariable) + 1')
id=$(md "$L" 'string(//ModelStructure/Derivatives/Unknown/@index)')
expect_true fmu.structure_derivative_index "$(md "$L" "count(//ModelVariables/ScalarVariable[$id]/Real[@derivative=$iy])") == 1"
expect_true fmu.structure_der_deps "\"$(md "$L" 'string(//ModelStructure/Derivatives/Unknown/@dependencies)')\" == \"$iy $iu\""
expect_true fmu.structure_output_deps "\"$(md "$L" 'string(//ModelStructure/Outputs/Unknown/@dependencies)')\" == \"$iy\""
expect_true fmu.xml_input "$(md "$L" 'count(//ScalarVariable[@name="u" and @causality="input"]/Real[@start="0"])') == 1"
expect_true fmu.xml_parameter "$(md "$L" 'count(//ScalarVariable[@name="T" and @causality="parameter" and @variability="tunable"]/Real[@start="0.5"])') == 1"
# only the FMI functions are visible
nm -D --defined-only "$L/binaries/linux64/Lag.so" | awk '$2 == "T" { print $3 }' >"$O/syms"
expect_true fmu.only_fmi2_exported "$(grep -vc '^fmi2' "$O/syms") == 0 && $(grep -c '^fmi2' "$O/syms") >= 40"

# Co-Simulation against nutc run, every step (1000), to 1e-9 relative
"$N" run "$O/lag.nut" -t rise >"$O/run.csv" 2>"$O/run.err"
"$H" "$L/binaries/linux64/Lag.so" "$G" cs 1 1e-3 "$(vr "$L" y)" >"$O/cs.csv" 2>"$O/cs.err"
expect_true fmu.cs_runs "$? == 0"
# the largest relative difference over matching rows (the header of run.csv
# skipped; near a zero crossing relative to 1e-4 of the column's largest value),
# the row count and the rows whose times differ
cmp_rows() { awk -F, 'NR == FNR { if (FNR > 1) { ref[FNR - 1] = $0; for (i = 2; i <= NF; i++) { a = $i < 0 ? -$i : $i; if (a > big[i]) big[i] = a } } next }
  { split(ref[FNR], r, ","); for (i = 2; i <= NF; i++) { d = $i - r[i]; if (d < 0) d = -d; s = r[i] < 0 ? -r[i] : r[i]; if (s < 1e-4 * big[i]) s = 1e-4 * big[i]; if (s > 0 && d / s > w) w = d / s }
    if ($1 - r[1] > 1e-12 || r[1] - $1 > 1e-12) bad++; n++ }
  END { printf "%d %d %.3g\n", n, bad, w }' "$1" "$2"; }
set -- $(cmp_rows "$O/run.csv" "$O/cs.csv")
expect_true fmu.cs_matches_run "$1 == 1001 && $2 == 0 && $3 <= 1e-9"
# an input the importer sets: u = 1 from the start, y(1) = 2*(1 - exp(-2))
"$H" "$L/binaries/linux64/Lag.so" "$G" cs 1 0.01 "$(vr "$L" y)" "$(vr "$L" u)=1" >"$O/cs_u.csv" 2>>"$O/cs.err"
expect_near fmu.cs_input_set "$(tail -1 "$O/cs_u.csv" | cut -d, -f2)" "$(awk 'BEGIN { printf "%.17g", 2*(1 - exp(-2)) }')" 1e-9

# Model Exchange, the host's own Euler: y(t) = 6 (1 - exp(-(t - 0.2)/0.5)) after the step
exact=$(awk 'BEGIN { printf "%.17g", 6*(1 - exp(-1.6)) }')
for h in 1e-3 5e-4; do
  "$H" "$L/binaries/linux64/Lag.so" "$G" me 1 $h 1 0 "$(vr "$L" y)" >"$O/me$h.csv" 2>"$O/me$h.err"
done
e1=$(tail -1 "$O/me1e-3.csv" | cut -d, -f2); e2=$(tail -1 "$O/me5e-4.csv" | cut -d, -f2)
expect_near fmu.me_euler_closed_form "$e2" "$exact" 1e-3
expect_true fmu.me_euler_first_order "$(awk -v a="$e1" -v b="$e2" -v x="$exact" 'BEGIN { r = (a - x)/(b - x); print (r > 1.9 && r < 2.1) }') == 1"
expect_true fmu.me_time_event "$(grep -c '^host: 1 events' "$O/me1e-3.err") == 1 && $(awk -F, '$1 > 0.1999 && $1 < 0.2001 { print $2 }' "$O/me1e-3.csv" | head -1) == 0"

# the standard's states, two instances, saved states, reset
"$H" "$L/binaries/linux64/Lag.so" "$G" protocol "$(vr "$L" T)" "$(vr "$L" y)" >"$O/protocol.out" 2>&1
cat "$O/protocol.out" | grep -E '^(PASS|FAIL) '
expect_true fmu.protocol_all "$(grep -c '^PASS ' "$O/protocol.out") == 14"

# ---- a state event: y switches when x = t crosses 0.5 (one event indicator) --------------
cat >"$O/switch.nut" <<'NUT'
class Switch {
  var x = 0, y;
  rel der(x) = 1;
  rel y = if x < 0.5 then 2 else 3;
}
task ramp on Switch { find x, y; transient(t1 = 1, dt = 0.01, method = rk4); }
NUT
(cd "$O" && "$N" fmu switch.nut -o Switch.fmu 2>switch.err)
W=$O/switch
unpack "$O/Switch.fmu" "$W"
expect_true fmu.event_indicators "$(md "$W" 'string(/fmiModelDescription/@numberOfEventIndicators)') == 1"
"$H" "$W/binaries/linux64/Switch.so" "$(md "$W" 'string(/fmiModelDescription/@guid)')" me 1 0.003 1 1 "$(vr "$W" x)" "$(vr "$W" y)" >"$O/switch.csv" 2>"$O/switch_me.err"
expect_true fmu.me_state_event "$(grep -c '^host: 1 events' "$O/switch_me.err") == 1"
expect_true fmu.me_switch_values "$(awk -F, '$1 < 0.499 && $3 != 2 { b++ } $1 > 0.501 && $3 != 3 { b++ } END { print b + 0 }' "$O/switch.csv") == 0"
expect_near fmu.me_switch_end "$(tail -1 "$O/switch.csv" | cut -d, -f2)" 1 1e-12

# a value that is not a number: fmi2DoStep fails, the logger names the relation and the time
cat >"$O/root.nut" <<'NUT'
class Root {
  var x = 0, y;
  rel der(x) = 1;
  rel y = sqrt(0.55 - x);
}
task past on Root { find y; transient(t1 = 1, dt = 0.01, method = rk4); }
NUT
(cd "$O" && "$N" fmu root.nut -o Root.fmu 2>root.err)
R=$O/root
unpack "$O/Root.fmu" "$R"
"$H" "$R/binaries/linux64/Root.so" "$(md "$R" 'string(/fmiModelDescription/@guid)')" cs 1 0.1 "$(vr "$R" y)" >"$O/root.csv" 2>"$O/root_cs.err"
expect_true fmu.cs_failure_status "$? == 1 && $(wc -l <"$O/root.csv") == 6"
expect_grep fmu.cs_failure_names_relation "fmi2DoStep returned 3: past: fmi2DoStep: root.nut:4 (y = sqrt(0.55 - x)) gave a value that is not a number" "$O/root_cs.err"

# ---- the aileron position step (the seed paper's Table 1 process), its first 50 ms ---------
(cd "$O" && "$N" fmu "$OLDPWD/examples/aileron/aileron.nut" -t step_fi -o Aileron.fmu 2>aileron.err)
expect_true fmu.aileron_builds "$? == 0"
A=$O/aileron
unpack "$O/Aileron.fmu" "$A"
xmllint --noout "$A/modelDescription.xml" 2>>"$O/xmllint.err"
expect_true fmu.aileron_xml "$? == 0"
astates=$("$N" plan examples/aileron/aileron.nut -t step_fi | sed -n 's/^  states: *\([0-9]*\).*/\1/p')
expect_true fmu.aileron_derivatives "$(md "$A" 'count(//ModelStructure/Derivatives/Unknown)') == $astates && $(md "$A" 'count(//Real[@derivative])') == $astates"
expect_true fmu.aileron_start_static "$(md "$A" 'count(//ScalarVariable[@initial="approx"])') == $astates"
# every dependency the index of a state (a variable some derivative= names) or of an input
nums() { tr -c '0-9' '\n' | grep . | sort -un; }
md "$A" '//Real/@derivative' | nums >"$O/known"
i=0; for c in $(md "$A" '//ModelVariables/ScalarVariable/@causality' | tr ' ' '\n' | grep . | sed 's/.*="\(.*\)"/\1/'); do
  i=$((i + 1)); [ "$c" = input ] && echo "$i"; done >>"$O/known"
md "$A" '//ModelStructure/*[self::Outputs or self::Derivatives]/Unknown/@dependencies' | nums >"$O/deps"
expect_true fmu.aileron_deps_states_inputs "$(sort -un "$O/known" | comm -13 - "$O/deps" | wc -l) == 0 && $(wc -l <"$O/deps") >= $astates"
GA=$(md "$A" 'string(/fmiModelDescription/@guid)')
"$N" run examples/aileron/aileron.nut -t step_fi --t1 0.05 -o "$O/aileron_run.csv" 2>"$O/aileron_run.err"
"$H" "$A/binaries/linux64/Aileron.so" "$GA" cs 0.05 1e-5 "$(vr "$A" fi)" "$(vr "$A" Iin)" "$(vr "$A" Qp)" "$(vr "$A" Qt)" >"$O/aileron_cs.csv" 2>"$O/aileron_cs.err"
set -- $(cmp_rows "$O/aileron_run.csv" "$O/aileron_cs.csv")
expect_true fmu.aileron_cs_matches_run "$1 == 5001 && $2 == 0 && $3 <= 1e-9"

# ---- the DC servo: a digital PID at 1 kHz (sample()), Dormand-Prince, a find that names a state's alias
(cd "$O" && "$N" fmu "$OLDPWD/examples/dcservo/dcservo.nut" -t step -o Servo.fmu 2>servo.err)
S=$O/servo
unpack "$O/Servo.fmu" "$S"
expect_true fmu.servo_alias_is_the_state "$(md "$S" 'count(//ScalarVariable[@name="motor.I" and @causality="output"]/following-sibling::ScalarVariable/Real[@derivative])') >= 1"
"$N" run examples/dcservo/dcservo.nut -t step -o "$O/servo_run.csv" 2>"$O/servo_run.err"
"$H" "$S/binaries/linux64/Servo.so" "$(md "$S" 'string(/fmiModelDescription/@guid)')" cs 1 1e-3 "$(vr "$S" phi)" "$(vr "$S" pid.y)" "$(vr "$S" motor.I)" "$(vr "$S" gear.om2)" >"$O/servo_cs.csv" 2>"$O/servo_cs.err"
set -- $(cmp_rows "$O/servo_run.csv" "$O/servo_cs.csv")
expect_true fmu.servo_cs_matches_run "$1 == 1001 && $2 == 0 && $3 <= 1e-9"

# ---- fmi2GetDirectionalDerivative (tests/e2e/fmu/jac.c: each known's column asked of the FMU,
# and central differences of fmi2GetReal from outside) against closed forms and the differences
J=$O/jac
${CC:-cc} -std=c11 -O1 -D_POSIX_C_SOURCE=200809L ${NUTC_SIM_CFLAGS:-} -Iruntime -o "$J" tests/e2e/fmu/jac.c -ldl -lm 2>"$O/jac.err"
expect_true fmu.jac_builds "$? == 0"
# jac_lists DIR: UNK the derivatives then the outputs, KN the states (VR@index in the state
# vector, the order of Derivatives) then the inputs, NX the states
jac_lists() {
  UNK=; KN=; NX=0
  for d in $(md "$1" '//ModelStructure/Derivatives/Unknown/@index' | tr -c '0-9' '\n' | grep .); do
    s=$(md "$1" "string(//ModelVariables/ScalarVariable[$d]/Real/@derivative)")
    UNK="$UNK${UNK:+,}$(md "$1" "string(//ModelVariables/ScalarVariable[$d]/@valueReference)")"
    KN="$KN${KN:+,}$(md "$1" "string(//ModelVariables/ScalarVariable[$s]/@valueReference)")@$NX"
    NX=$((NX + 1))
  done
  for o in $(md "$1" '//ModelStructure/Outputs/Unknown/@index' | tr -c '0-9' '\n' | grep .); do
    UNK="$UNK,$(md "$1" "string(//ModelVariables/ScalarVariable[$o]/@valueReference)")"
  done
  for i in $(md "$1" '//ModelVariables/ScalarVariable[@causality="input"]/@valueReference' | tr -c '0-9' '\n' | grep .); do
    KN="$KN,$i"
  done
}
# jac_entry FILE KIND I J: one entry of jac's output
jac_entry() { awk -v k="$2" -v i="$3" -v j="$4" '$1 == k && $2 == i && $3 == j { print $4 }' "$1"; }
# jac_worst FILE: the largest |exact - diff| relative to its column's largest exact entry
jac_worst() { awk '$1 == "exact" { e[$2 " " $3] = $4; a = $4 < 0 ? -$4 : $4; if (a > big[$3]) big[$3] = a }
  $1 == "diff" { d[$2 " " $3] = $4 }
  END { w = 0; for (k in e) { split(k, ij, " "); x = e[k] - d[k]; if (x < 0) x = -x; s = big[ij[2]]
    if (s > 0 && x / s > w) w = x / s; if (!(k in d)) w = 1 } printf "%.3g\n", w }' "$1"; }

# a mass-spring-damper, F the input: der(x) = v, der(v) = (F - c v - k x)/m, Fs = k x;
# A = [0 1; -k/m -c/m], B = [0; 1/m], C(Fs) = [k 0], D = 0, exact to 1e-14, at t = 0.31 (F follows
# its step at 0.5: held at its value while the FMU asks, and following the step again at 0.6);
# a parameter as a known is refused
(cd "$O" && "$N" fmu "$OLDPWD/tests/e2e/fmu/msd.nut" -t push -o Msd.fmu 2>msd.err)
M=$O/msd
unpack "$O/Msd.fmu" "$M"
expect_true fmu.dd_provided "$(md "$M" 'count(/fmiModelDescription/*[@providesDirectionalDerivative="true"])') == 2"
jac_lists "$M"
"$J" "$M/binaries/linux64/Msd.so" "$(md "$M" 'string(/fmiModelDescription/@guid)')" $NX 0.3 10 1e-3 "$UNK" "$KN" \
  --refuse "$(vr "$M" m)" --after 0.6 "$(vr "$M" F)" >"$O/msd.jac" 2>"$O/msd_jac.err"
expect_true fmu.dd_msd_runs "$? == 0 && $(grep -c '^exact' "$O/msd.jac") == 12"
expect_true fmu.dd_input_follows_its_signal_after "$(sed -n 's/^after //p' "$O/msd.jac") == 10"
expect_true fmu.dd_parameter_known_refused "$(sed -n 's/^refused //p' "$O/msd.jac") == 1 && $(grep -c 'known value reference [0-9]* is a parameter; the knowns are the states and the inputs' "$O/msd_jac.err") == 1"
# unknowns: der(x), der(v), then the outputs x (a state: its own seed) and Fs; knowns: x, v, F
awk -v CONVFMT=%.17g -v m=1.7 -v c=0.3 -v k=812.5 'BEGIN { split("0 1 0  " (-k/m) " " (-c/m) " " (1/m) "  1 0 0  " k " 0 0", w, " ")
    for (i = 0; i < 4; i++) for (j = 0; j < 3; j++) want[i " " j] = w[3 * i + j + 1] }
  $1 == "exact" { n++; x = want[$2 " " $3]; d = $4 - x; if (d < 0) d = -d; s = x < 0 ? -x : x
    if (d > 1e-14 * s) print "entry " $2 "," $3 ": " $4 ", want " x } END { if (n != 12) print "entries: " n }' "$O/msd.jac" >"$O/msd.bad"
expect_true fmu.dd_msd_closed_form_1e-14 "$(wc -l <"$O/msd.bad") == 0"

# an algebraic loop: z1 + z2 = x, z2 = c z1^3, der(x) = u - z1.  At x = 1.5, c = 0.5 the loop
# has z1 = 1; the implicit-function theorem by hand: dz1/dx = 1/(1 + 3 c z1^2) = 0.4,
# dz2/dx = 1 - dz1/dx = 0.6, d der(x)/dx = -0.4, d der(x)/du = 1
(cd "$O" && "$N" fmu "$OLDPWD/tests/e2e/fmu/loop.nut" -t settle -o Loop.fmu 2>loop.err)
P=$O/loop
unpack "$O/Loop.fmu" "$P"
jac_lists "$P"
GP=$(md "$P" 'string(/fmiModelDescription/@guid)')
"$J" "$P/binaries/linux64/Loop.so" "$GP" $NX 0 0 1e-3 "$UNK" "$KN" >"$O/loop.jac" 2>"$O/loop_jac.err"
expect_near fmu.dd_loop_dder_dx "$(jac_entry "$O/loop.jac" exact 0 0)" -0.4 1e-9
expect_near fmu.dd_loop_dz1_dx "$(jac_entry "$O/loop.jac" exact 1 0)" 0.4 1e-9
expect_near fmu.dd_loop_dz2_dx "$(jac_entry "$O/loop.jac" exact 2 0)" 0.6 1e-9
expect_near fmu.dd_loop_dder_du "$(jac_entry "$O/loop.jac" exact 0 1)" 1 1e-15
# ... and by hand at the FMU's own z1 (the loop solved to its tolerance): 1/(1 + 1.5 z1^2)
"$H" "$P/binaries/linux64/Loop.so" "$GP" cs 0.001 0.001 "$(vr "$P" z1)" >"$O/loop_z1.csv" 2>>"$O/loop_jac.err"
z1=$(head -1 "$O/loop_z1.csv" | cut -d, -f2)
expect_near fmu.dd_loop_ift_at_z1 "$(jac_entry "$O/loop.jac" exact 1 0)" "$(awk -v z="$z1" 'BEGIN { printf "%.17g", 1/(1 + 1.5*z*z) }')" 1e-14

# a C method (tests/e2e/fmu/leak.c: Qout = 1e-8 sqrt(p)) the compiler cannot differentiate:
# the state's column by the FMU's central differences, said through the logger; the supply's
# exactly.  d der(p)/dp = E/V (-K/(2 sqrt(ps - p)) - 1e-8/(2 sqrt p)), d der(p)/dps = E/V K/(2 sqrt(ps - p))
(cd "$O" && "$N" fmu "$OLDPWD/tests/e2e/fmu/leak.nut" -t fill -o Leak.fmu 2>leak.err)
K=$O/leak
unpack "$O/Leak.fmu" "$K"
jac_lists "$K"
GK=$(md "$K" 'string(/fmiModelDescription/@guid)')
"$J" "$K/binaries/linux64/Leak.so" "$GK" $NX 0 0 1e-3 "$UNK" "$KN" >"$O/leak.jac" 2>"$O/leak_jac.err"
expect_near fmu.dd_method_fallback_dp "$(jac_entry "$O/leak.jac" exact 0 0)" \
  "$(awk 'BEGIN { printf "%.17g", 1.5e9/1e-4*(-2e-8/(2*sqrt(5e6)) - 1e-8/(2*sqrt(5e6))) }')" 1e-8
expect_near fmu.dd_method_exact_dps "$(jac_entry "$O/leak.jac" exact 0 1)" \
  "$(awk 'BEGIN { printf "%.17g", 1.5e9/1e-4*2e-8/(2*sqrt(5e6)) }')" 1e-14
expect_grep fmu.dd_method_fallback_said "fmi2GetDirectionalDerivative: 1 of 3 unknowns by central differences (the C method leak_q (.*leak.nut:8))" "$O/leak_jac.err"
# and never a NaN handed out
expect_true fmu.dd_no_nan "$(cat "$O/msd.jac" "$O/loop.jac" "$O/leak.jac" | grep -ci nan) == 0"

# the aileron (20 states, the input Uin): 0.5 ms after the command step, 20 Euler steps of
# 0.1 us on, every column against the host's central differences (h = 1e-5 max(|x|, 1e-4))
jac_lists "$A"
"$J" "$A/binaries/linux64/Aileron.so" "$GA" $NX 0.0105 20 1e-7 "$UNK" "$KN" --rel 1e-5 --floor 1e-4 >"$O/aileron.jac" 2>"$O/aileron_jac.err"
expect_true fmu.dd_aileron_runs "$? == 0 && $(grep -c '^exact' "$O/aileron.jac") == $(((NX + 4) * (NX + 1)))"
expect_true fmu.dd_aileron_against_differences_1e-6 "$(jac_worst "$O/aileron.jac") <= 1e-6"
# every nonzero entry is one ModelStructure lists: the dependencies cover the Jacobian
echo "$UNK" | tr ',' '\n' >"$O/aileron.unk"; echo "$KN" | tr ',' '\n' | sed 's/@.*//' >"$O/aileron.kn"
md "$A" '//ModelVariables/ScalarVariable/@valueReference' | tr -c '0-9' '\n' | grep . >"$O/aileron.vrs"   # index -> value reference
for i in $(md "$A" '//ModelStructure/*[self::Outputs or self::Derivatives]/Unknown/@index' | tr -c '0-9' '\n' | grep .); do
  echo "$(md "$A" "string(//ModelVariables/ScalarVariable[$i]/@valueReference)") $(md "$A" "string(//ModelStructure/*/Unknown[@index=$i]/@dependencies)")"
done >"$O/aileron.deps"
uncovered=$(awk 'FILENAME ~ /unk$/ { u[FNR - 1] = $1; next } FILENAME ~ /kn$/ { kv[FNR - 1] = $1; next }
  FILENAME ~ /vrs$/ { vr[FNR] = $1; next }
  FILENAME ~ /deps$/ { for (i = 2; i <= NF; i++) dep[$1 " " vr[$i]] = 1; next }
  $1 == "exact" && $4 != 0 && !((u[$2] " " kv[$3]) in dep) { n++ } END { print n + 0 }' \
  "$O/aileron.unk" "$O/aileron.kn" "$O/aileron.vrs" "$O/aileron.deps" "$O/aileron.jac")
expect_true fmu.dd_aileron_structure_covers "$uncovered == 0"

# the DC servo's digital PID (pre(), sample()): its memory's relations by the FMU's differences,
# the rest exact; all against the host's differences (h = 1e-5 max(|x|, 1)) within 1e-6
jac_lists "$S"
"$J" "$S/binaries/linux64/Servo.so" "$(md "$S" 'string(/fmiModelDescription/@guid)')" $NX 0.0105 20 1e-5 "$UNK" "$KN" \
  --rel 1e-5 --floor 1 >"$O/servo.jac" 2>"$O/servo_jac.err"
expect_true fmu.dd_sampled_against_differences_1e-6 "$? == 0 && $(jac_worst "$O/servo.jac") <= 1e-6 && $(grep -ci nan "$O/servo.jac") == 0"
expect_grep fmu.dd_sampled_fallback_said "unknowns by central differences (pid.yh not differentiable (.*control.nut:164)" "$O/servo_jac.err"

# under valgrind: the loop's LU and the C method's differences
case "${NUTC_SIM_CFLAGS:-}" in *sanitize*) VG= ;; *) VG=$(command -v valgrind) ;; esac
if [ -n "$VG" ]; then
  VG="$VG --suppressions=tests/e2e/fmu/valgrind.supp"
  expect_status fmu.dd_valgrind_loop 0 $VG --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q \
    "$J" "$P/binaries/linux64/Loop.so" "$GP" 1 0 0 1e-3 1,2,3 0@0,4
  expect_status fmu.dd_valgrind_fallback 0 $VG --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q \
    "$J" "$K/binaries/linux64/Leak.so" "$GK" 1 0 0 1e-3 1,2 0@0,3
fi

# ---- what cannot be an FMU -------------------------------------------------------------------
expect_error fmu.static_task "$O/lag.nut:3:6: error: task 'hold' is a static task: nutc fmu exports transient tasks (transient(...)) as FMUs, whose states the importer integrates (Model Exchange) or steps (Co-Simulation)" \
  "$N" fmu "$O/lag.nut" -t hold -o "$O/Hold.fmu"
expect_error fmu.needs_out "nutc: error: fmu needs -o NAME.fmu" "$N" fmu "$O/lag.nut" -t rise
expect_error fmu.name_identifier "nutc: error: '$O/1st.fmu': the FMU's name '1st' is its modelIdentifier, which must be a C identifier (letters, digits, _)" \
  "$N" fmu "$O/lag.nut" -t rise -o "$O/1st.fmu"
expect_error fmu.name_suffix "nutc: error: fmu writes NAME.fmu: '$O/lag.zip' does not end in .fmu" "$N" fmu "$O/lag.nut" -t rise -o "$O/lag.zip"
# the work directories are gone, after a success and after an error
expect_true fmu.nothing_left "$(ls -A "$O/tmp" | wc -l) == 0"
