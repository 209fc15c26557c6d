# What a newcomer meets first (docs/cli.md, docs/classes.md): an option
# written last without its value, and a lifting circuit of the library's
# classes (pump, relief valve, proportional 4/3 valve, cylinder, gravity
# load) checked against its mass and force balances.
. tests/lib.sh
D=tests/e2e/newcomer

# an option that takes a value, given none: say what it takes
expect_error newcomer.why "nutc: error: '--why' takes a variable's name: --why NAME" "$NUTC" plan $D/lift.nut -t raise --why
expect_error newcomer.t "nutc: error: '-t' takes a task's name: -t TASK" "$NUTC" plan $D/lift.nut -t
expect_error newcomer.run_t "nutc: error: '-t' takes a task's name: -t TASK" "$NUTC" run $D/lift.nut -t
expect_error newcomer.o "nutc: error: '-o' takes a file's name: -o FILE" "$NUTC" view $D/lift.nut -o
expect_error newcomer.port "nutc: error: unknown option '--port' for 'plan' (see nutc --help)" "$NUTC" plan $D/lift.nut --port

# lifting 2000 kg at full command: the pump's 10 cm3/rev at 157.08 rad/s
# (2.5e-4 m3/s less its leakage Cl*p) fills chamber A (AA = pi*0.063^2/4)
# and the rod's force AA*pA - AB*pB carries m*g plus the friction bv*v
run_task $D/lift.nut raise
C=$TEST_OUT/raise.csv
v=$(csv_get "$C" cyl.v -1); p=$(csv_get "$C" node.p -1)
pA=$(csv_get "$C" cyl.pA -1); pB=$(csv_get "$C" cyl.pB -1)
expect_near newcomer.lift.flow "$v" "$(awk -v p="$p" -v OFMT=%.17g 'BEGIN { pi = 3.141592653589793; print (10e-6*157.08/(2*pi) - 2e-12*p)/(pi*0.063^2/4) }')" 2e-3
expect_near newcomer.lift.force "$(awk -v a="$pA" -v b="$pB" -v OFMT=%.17g 'BEGIN { pi = 3.141592653589793; print pi*0.063^2/4*a - pi*(0.063^2 - 0.036^2)/4*b }')" \
  "$(awk -v v="$v" -v OFMT=%.17g 'BEGIN { print 2000*9.80665 + 1000*v }')" 2e-3
expect_true newcomer.lift.relief_shut "$(csv_get "$C" relief.Q -1) < 1e-7 && $p < 16e6"

# the valve closed in mid-stroke: the load creeps down through the edges'
# leakage (v < 0 at 10 s), so linear finds no operating point and must not
# advise a start value: it says the position moves and what holds it
run_task $D/lift.nut creep
expect_true newcomer.creep.down "$(csv_get "$TEST_OUT/creep.csv" cyl.v -1) < -1e-6"
run_task $D/lift.nut poles
expect_true newcomer.poles.fails "$? == 1"
expect_grep newcomer.poles.drifts "cyl.x moves at rest, nothing holds it" "$TEST_OUT/poles.err"
expect_true newcomer.poles.no_start_advice "$(grep -c 'start value near the answer' "$TEST_OUT/poles.err") == 0"

# held on the stop: relief.Q = Vg*om/2pi - Cl*p (the rest leaks), pA = pB
# (symmetric closed edges) near p/2, and the stop (1e9 N/m) carries
# m*g - (AA - AB)*pA: x = -that/kst
run_task $D/lift.nut hold
H=$TEST_OUT/hold.csv
p=$(csv_get "$H" node.p); pA=$(csv_get "$H" cyl.pA)
expect_near newcomer.hold.relief "$(csv_get "$H" relief.Q)" "$(awk -v p="$p" -v OFMT=%.17g 'BEGIN { print 10e-6*157.08/(2*3.141592653589793) - 2e-12*p }')" 1e-4
expect_near newcomer.hold.half "$pA" "$(awk -v p="$p" 'BEGIN { print p/2 }')" 5e-3
expect_near newcomer.hold.equal "$(csv_get "$H" cyl.pB)" "$pA" 1e-9
expect_near newcomer.hold.stop "$(csv_get "$H" cyl.x)" "$(awk -v a="$pA" -v OFMT=%.17g 'BEGIN { print -(2000*9.80665 - 3.141592653589793*0.036^2/4*a)/1e9 }')" 5e-3

# a valve-controlled motor under a PI speed loop, at rest in speed: the
# integral action holds 100 rad/s, the motor takes Q = Vg*om/2pi + Cl*dp and
# its drop carries the load and Wilson's losses, Vg*dp/2pi*(1 - Cf) =
# TL + Tc*tanh(om/om0) + Cv*om (Tth > 0 here, so |Tth| = Tth)
run_task $D/motor.nut load_sweep
M=$TEST_OUT/load_sweep.csv
for r in 1 2 3; do
  tl=$(csv_get "$M" TL $r); om=$(csv_get "$M" shaft.om $r)
  dp=$(awk -v a="$(csv_get "$M" lineA.p $r)" -v b="$(csv_get "$M" lineB.p $r)" -v OFMT=%.17g 'BEGIN { print a - b }')
  expect_near newcomer.motor.speed$r "$om" 100 1e-5
  expect_near newcomer.motor.flow$r "$(csv_get "$M" motor.Q $r)" "$(awk -v om="$om" -v dp="$dp" -v OFMT=%.17g 'BEGIN { print 20e-6*om/(2*3.141592653589793) + 2e-12*dp }')" 1e-9
  expect_near newcomer.motor.torque$r "$dp" "$(awk -v tl="$tl" -v om="$om" -v OFMT=%.17g 'BEGIN { e = exp(2*om); print 2*3.141592653589793*(tl + 0.5*(e - 1)/(e + 1) + 2e-3*om)/(20e-6*(1 - 0.04)) }')" 1e-4
done

# the linear task started near the static point: its operating point (Newton
# on rhs = 0) is the static task's (its loops' solver) to 1e-9, every pole
# in the left half-plane
run_task $D/motor.nut poles --matrices "$TEST_OUT/poles.mtx"
x0=$(grep '^% operating point x0:' "$TEST_OUT/poles.mtx")
expect_near newcomer.motor.point_pA "$(echo "$x0" | awk '{ print $5 }')" "$(csv_get "$M" lineA.p 2)" 1e-9
expect_near newcomer.motor.point_pB "$(echo "$x0" | awk '{ print $6 }')" "$(csv_get "$M" lineB.p 2)" 1e-9
expect_true newcomer.motor.stable "$(grep -c UNSTABLE "$TEST_OUT/poles.err") == 0 && $(awk -F, 'NR > 1 && $1 >= 0' "$TEST_OUT/poles.csv" | wc -l) == 0 && $(wc -l <"$TEST_OUT/poles.csv") == 8"

# the equilibrium solve's failure reads whole: "no solution found (a homotopy ...", never "(;"
"$NUTC" run tests/e2e/newcomer/motor.nut -t settle -o /dev/null 2>"$TEST_OUT/settle.err"
expect_grep newcomer.settle.words "no solution found (a homotopy from the start values reached only" "$TEST_OUT/settle.err"
expect_true newcomer.settle.no_empty_part "$(grep -c 'found (;' "$TEST_OUT/settle.err") == 0"
