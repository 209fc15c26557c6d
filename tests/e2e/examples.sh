# The examples beyond the aileron (examples/*/), each task run and checked
# against an independent reference: a balance worked out here in awk from the
# elements' laws, a conservation law, a closed form.
. tests/lib.sh
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f tests/e2e/library/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
get() { csv_get "$TEST_OUT/$1.csv" "$2" "${3:-1}"; }

# ---- the lift circuit (examples/liftcircuit): pump 10 cm3/rev at 1500 rpm, relief 16 MPa (ds = 5 mm, k = 1e5),
#      cylinder 50/28 lifting 1000 kg, HLP46 at 50 degC with 0.5 % air
L=examples/liftcircuit/liftcircuit.nut
for t in unit_curve lift_steady speed_curve cycle; do run_task $L $t; done
U='BEGIN { hlp46(50, 0.005); As = PI*5e-3^2/4; om = 1500*2*PI/60; AA = PI*0.05^2/4; AB = PI*(0.05^2 - 0.028^2)/4 }
   function qpump(p) { return 10e-6*om/(2*PI) - 1e-12*p }
   function fx(x, dp) { return As*(dp - 16e6) - 1e5*x + 1e8*(sp(-x, 1e-7) - sp(x - 2e-3, 1e-7)) }
   function xbal(dp,   a, b, m, i) { a = -1e-3; b = 3e-3; for (i = 0; i < 200; i++) { m = (a + b)/2; if (fx(m, dp) > 0) a = m; else b = m }; return m }
   function qrel(p) { return qm(p, 0, 1e-12 + PI*5e-3*sp(xbal(p), 1e-7)) }
   function punit(qc,   a, b, m, i) { a = 16e6; b = 20e6; for (i = 0; i < 100; i++) { m = (a + b)/2; if (qrel(m) + qc < qpump(m)) a = m; else b = m }; return m }'
# the power unit: where the relief valve takes what the pump delivers and the circuit does not
expect_near lift.unit_override "$(get unit_curve supply.p)" "$(calc "$U"' BEGIN { print punit(0) }')" 1e-9
expect_near lift.unit_droop "$(get unit_curve supply.p 11)" "$(calc "$U"' BEGIN { print punit(2e-4) }')" 1e-9
# once the circuit takes more than the pump gives (2.4e-4 > 2.33e-4), the relief valve is shut
expect_true lift.unit_relief_shut "$(get unit_curve relief.Q -1) < 1e-8 && $(get unit_curve supply.p -1) < 16e6"
# lifting at 0.1 m/s: the valve's A flow fills the piston side (and its leak), the forces balance the load
# (bv = 3000), the pump's flow splits between the relief valve and the valve's P port
expect_near lift.steady_volume "$(get lift_steady valve.QA)" "$(calc "$U"' BEGIN { print AA*0.1 + 1e-14*('"$(get lift_steady cyl.pA) - $(get lift_steady cyl.pB)"') }')" 1e-12
# (the stops' tails at x = 0.02 m: 0.0125 N)
expect_near lift.steady_force "$(calc "$U"' BEGIN { x = 0.02; fst = 1e9*(sp(x - 0.3, 1e-6) - sp(-x, 1e-6)) + 1e5*0.1*(sstep(x - 0.3, 1e-6) + sstep(-x, 1e-6))
  print AA*'"$(get lift_steady cyl.pA)"' - AB*'"$(get lift_steady cyl.pB)"' - 3000*0.1 - fst }')" "$(calc 'BEGIN { print 1000*9.80665 }')" 1e-11
expect_near lift.steady_pump_split "$(get lift_steady unit.pump.Q)" "$(calc "BEGIN { print $(get lift_steady unit.relief.Q) + $(get lift_steady valve.QP) }")" 1e-12
expect_near lift.steady_supply "$(get lift_steady unit.supply.p)" "$(calc "$U"' BEGIN { print punit('"$(get lift_steady valve.QP)"') }')" 1e-9
# the command over the speed rises, and meets the single steady point at 0.1 m/s
calc 'NR > 2 && !($2 > u) { bad = bad " " $1 } NR > 1 { u = $2 } END { if (bad == "") print "PASS lift.speed_curve_rises"; else print "FAIL lift.speed_curve_rises: not above the previous at" bad }' $TEST_OUT/speed_curve.csv
expect_near lift.speed_curve_meets_steady "$(get speed_curve u 10)" "$(get lift_steady u)" 1e-9
# the cycle: lifting with the valve fully open, the relief valve shut, the piston runs at the pump's flow
# over the piston area (t = 0.8 s, within the leakage and compressibility: 0.1 %) ...
R=401
expect_near lift.cycle_speed "$(get cycle cyl.v $R)" "$(calc "$U"' BEGIN { print qpump('"$(get cycle unit.supply.p $R)"')/AA }')" 1e-3
expect_true lift.cycle_relief_shut_lifting "$(get cycle unit.relief.Q $R) < 1e-7"
# ... and at the end, lowered onto its bottom stop with the valve centred, the pump's flow goes over the relief
# valve at the unit's override pressure
expect_near lift.cycle_rest_override "$(get cycle unit.supply.p -1)" "$(calc "$U"' BEGIN { print punit(0) }')" 1e-5
expect_true lift.cycle_on_bottom_stop "$(get cycle cyl.x -1) < 0 && $(get cycle cyl.x -1) > -1e-4"
