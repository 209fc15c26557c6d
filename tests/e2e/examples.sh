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

# ---- the DC-motor position servo (examples/dcservo): a digital PID at 1 kHz
S=examples/dcservo/dcservo.nut
for t in hold step step_cvode; do run_task $S $t; done
# holding 0.3 rad against 0.5 N*m: the integral leaves no error, the motor carries Tl/i = 0.05 N*m: I = 0.05/k = 1 A, U = Ra*I
expect_near servo.hold_angle "$(get hold phi)" 0.3 1e-8
expect_near servo.hold_current "$(get hold motor.I)" 1 1e-9
expect_near servo.hold_voltage "$(get hold pid.y)" 1 1e-8
# the controller at every instant t_k = k ms: its difference equations (DigitalPID, written out here) from the
# measured angles phi(t_k) of the rows; the output held by the rows is what they give
PIDREC='BEGIN { T = 1e-3; kp = 40; ki = 200; kd = 1.2; Tf = 2e-3; Tt = 0.005; ee = 1e-5*48 }
  NR > 1 { t = $1; k = t/T; if ((k - int(k + 0.5))^2 > 1e-12) next
    r = (t >= 0.01) ? 1 : 0; ym = $2; e = r - ym
    dn = (Tf*d - kd*(ym - yh))/(Tf + T); xin = xi + T*(ki*e + (y - v)/Tt); vn = kp*e + xin + dn
    d = dn; xi = xin; v = vn; yh = ym; y = smin(smax(v, -24, ee), 24, ee)
    dd = $3 - y; if (dd < 0) dd = -dd; if (dd > 1e-9*24) bad = bad sprintf(" [t=%s: %s/%.17g]", t, $3, y); n++ }
  END { print (bad == "" && n == 1001) ? "ok" : n " instants," bad }'
r=$(calc "$PIDREC" $TEST_OUT/step.csv); if [ "$r" = ok ]; then echo "PASS servo.pid_difference_equations"; else echo "FAIL servo.pid_difference_equations: $r"; fi
r=$(calc "$PIDREC" $TEST_OUT/step_cvode.csv); if [ "$r" = ok ]; then echo "PASS servo.pid_difference_equations_cvode"; else echo "FAIL servo.pid_difference_equations_cvode: $r"; fi
# two integrators, the same sampled loop: the angle at the instants within their tolerances
calc 'FNR == 1 { next } NR == FNR { a[$1] = $2; next } { d = $2 - a[$1]; if (d < 0) d = -d; if (d > m) m = d }
  END { if (m < 1e-5) print "PASS servo.dopri5_vs_cvode (largest difference " m " rad)"; else print "FAIL servo.dopri5_vs_cvode: " m " rad" }' \
  $TEST_OUT/step.csv $TEST_OUT/step_cvode.csv
# it reaches the reference without overshoot and holds it against the load torque: at 1 s within 0.5 %, the
# motor carrying the load (1 A)
expect_near servo.step_final "$(get step phi -1)" 1 0.005
expect_true servo.step_no_overshoot "$(calc 'NR > 1 && $2 > m { m = $2 } END { print m }' $TEST_OUT/step.csv) < 1.001"
expect_near servo.step_load_current "$(get step motor.I -1)" 1 0.01

# ---- the accumulator charging circuit (examples/accumulator): pump 8 cm3/rev at 1500 rpm, 4 L accumulator
#      pre-charged to 9 MPa (n = 1.4), unloading valve cut-out 18 MPa / cut-in 15 MPa, consumer 1.1 mm2 at 0.8 MPa
A=examples/accumulator/accumulator.nut
run_task $A charge
AC='BEGIN { hlp46(50, 0.005); pa = 1.01325e5; V0 = 4e-3; p0 = 9e6; n = 1.4; om = 1500*2*PI/60 }
    function vo(p) { return V0*(1 - ((p0 + pa)/(p + pa))^(1/n)) }'
# the gas law at every row: p = (p0 + pa)*(V0/(V0 - Vo))^n - pa (within the stiff branch's tail p0*eV^2/(4*Ve*Vo):
# 3e-6 at the start), and the class's law with its smoothing (eV = 1e-5*V0, Ve = 1e-3*V0) to 1e-12
calc "$AC"' FNR == 1 { next } { p = (p0 + pa)*(V0/(V0 - $3))^n - pa; d = ($2 - p)/p; if (d < 0) d = -d; if (d > m) m = d
    v = sp($3, 4e-8); p = (p0 + pa)*(V0/(V0 - v))^n - pa + p0/4e-6*($3 - v); d = ($2 - p)/p; if (d < 0) d = -d; if (d > m2) m2 = d; k++ }
  END { if (m < 5e-6 && m2 < 1e-12 && k == 1201) print "PASS acc.circuit_gas_law"; else print "FAIL acc.circuit_gas_law: " m ", " m2 " over " k " rows" }' $TEST_OUT/charge.csv
# the duty cycle: the valve opens (s through 1/2) at the cut-out and closes at the cut-in pressure; between, the
# accumulator gives or takes dV = vo(pset) - vo(pin): unloaded it drains at the consumer's flow Qc = q(dpc, Am, rho),
# loading it fills at the pump's flow less its leakage and the consumer's: dV/Qc + dV/(Qp - Qc)
calc "$AC"' FNR == 1 { next } { if ($5 > 0.5 && !o) { o = 1; no++; to[no] = $1; po[no] = $2 } else if ($5 < 0.5 && o) { o = 0; nc++; tc[nc] = $1; pc_[nc] = $2 } }
  END { dV = vo(18e6) - vo(15e6); qc = 0.62*1.1e-6*sqrt(2*0.8e6/rho(8.25e6)); qp = 8e-6*om/(2*PI) - 1e-12*(16.5e6 + 0.25e6)
        drain = tc[2] - to[2]; period = to[3] - to[2]
        e1 = (drain - dV/qc)/(dV/qc); e2 = (period - dV/qc - dV/(qp - qc))/period
        if (no >= 4 && po[2] > 17.9e6 && po[2] < 18.1e6 && pc_[2] > 14.9e6 && pc_[2] < 15.1e6 && e1^2 < 0.02^2 && e2^2 < 0.02^2)
          print "PASS acc.circuit_duty_cycle (drain " drain " s, period " period " s; closed form " dV/qc " s, " dV/qc + dV/(qp - qc) " s)"
        else print "FAIL acc.circuit_duty_cycle: " no " openings, at " po[2] " / " pc_[2] " Pa, drain " drain " vs " dV/qc ", period " period " vs " dV/qc + dV/(qp - qc) }' $TEST_OUT/charge.csv
# unloaded, the pump works against the open valve alone: its outlet where q(p, 0, Amax*s) takes the pump's flow,
# its torque the Wilson law there (Tc = 0.5, Cf = 0.04, Cv = 2e-3): a few percent of the loaded torque
R=$(calc 'FNR > 1 && $1 == 15 { print FNR - 1 }' $TEST_OUT/charge.csv)
# (the pump's flow less the check valve's reverse leakage, the outlet volume at rest)
expect_near acc.circuit_unloaded_pressure "$(get charge outlet.p $R)" "$(calc "$AC"' BEGIN { s = '"$(get charge unload.s $R)"'; qk = '"$(get charge check.Q $R)"'; a = 0; b = 5e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (qm(m, 0, 1e-12 + 20e-6*s) < 8e-6*om/(2*PI) - 1e-12*m - qk) a = m; else b = m }; print m }')" 1e-6
expect_near acc.circuit_unloaded_torque "$(get charge pump.T $R)" "$(calc "$AC"' BEGIN { p = '"$(get charge outlet.p $R)"'; tt = 8e-6*p/(2*PI)
  print tt + (0.5 + 0.04*sqrt(tt^2 + 1e-6))*tanh(om) + 2e-3*om }')" 1e-9

# ---- the hydrostatic transmission (examples/hst): pump 28 cm3/rev at 1500 rpm, motor 40 cm3/rev (Cl = 2e-12 both,
#      Wilson's losses Tc = 0.5, Cf = 0.04, Cv = 2e-3), load inertia with a load torque
H=examples/hst/hst.nut
for t in point point_full drive; do run_task $H $t; done
# the operating point at eps = 0.5, 100 N*m, from the low side's pressure: the motor's torque balance gives the
# high side's (bisection), the loop's flow balance the speed (pump flow = motor flow + the seated relief's leak)
HS='BEGIN { wp = 1500*2*PI/60; Vp = 28e-6; Vm = 40e-6; Cl = 2e-12 }
    function tm(dp, om,   tt) { tt = Vm*dp/(2*PI); return tt - (0.5 + 0.04*sqrt(tt^2 + 1e-6))*tanh(om) - 2e-3*om }
    function solve(eps, TL, pl, qr,   a, b, m, i, om, dp) { om = eps*Vp*wp/Vm
      for (j = 0; j < 50; j++) { a = 0; b = 50e6; for (i = 0; i < 200; i++) { m = (a + b)/2; if (tm(m, om) < TL) a = m; else b = m }
        dp = m; om = (eps*Vp*wp/(2*PI) - 2*Cl*dp - qr)*2*PI/Vm }
      P = pl + dp; return om }'
expect_near hst.point_speed "$(get point load.om)" "$(calc "$HS"' BEGIN { print solve(0.5, 100, '"$(get point lp.p), $(get point hprelief.Q)"') }')" 1e-6
expect_near hst.point_pressure "$(get point hp.p)" "$(calc "$HS"' BEGIN { solve(0.5, 100, '"$(get point lp.p), $(get point hprelief.Q)"'); print P }')" 1e-6
expect_near hst.point_loop_flow "$(calc "BEGIN { print $(get point motor.Q) + $(get point hprelief.Q) }")" "$(get point pump.Q)" 1e-9
# the start-up ends (t = 4 s, a second after the load step) at the static point of full displacement and 150 N*m:
# the transient's integration and the static Newton solve agree
expect_near hst.drive_ends_at_point_speed "$(get drive load.om -1)" "$(get point_full load.om)" 1e-3
expect_near hst.drive_ends_at_point_pressure "$(get drive hp.p -1)" "$(get point_full hp.p)" 1e-3
expect_near hst.point_full_speed "$(get point_full load.om)" "$(calc "$HS"' BEGIN { print solve(1, 150, '"$(get point_full lp.p), $(get point_full hprelief.Q)"') }')" 1e-6
# the speed governor (HSTSpeed: a PI on the displacement): holding 60 rad/s against 100 N*m the integral leaves
# no error, and the plant's own balance (solve above) at the displacement the PI found gives that speed back;
# after the load step from 50 to 150 N*m (at 1.5 s) the speed dips and returns within 0.1 % by 3 s
run_task $H speed_hold; "$NUTC" run $H -t speed_step -o $TEST_OUT/speed_step.csv >/dev/null 2>$TEST_OUT/speed_step.err   # -o: its plot beside the CSV
expect_near hst.governor_holds "$(get speed_hold load.om)" 60 1e-6
expect_near hst.governor_plant "$(calc "$HS"' BEGIN { print solve('"$(get speed_hold eps), 100, $(get speed_hold lp.p), $(get speed_hold hprelief.Q)"') }')" 60 1e-6
expect_near hst.governor_recovers "$(get speed_step load.om -1)" 60 1e-3
calc 'NR > 1 && $1 > 1.5 && $1 < 2 { if (m == "" || $2 < m) m = $2 } END { if (m < 60 - 0.01) print "PASS hst.governor_dips_at_load_step"; else print "FAIL hst.governor_dips_at_load_step: lowest " m }' $TEST_OUT/speed_step.csv
