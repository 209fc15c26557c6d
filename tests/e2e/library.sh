# The fluid-power knowledge base (classes/valves.nut, pumps.nut, actuators.nut,
# sources.nut, lines.nut, ...) end to end: every element against its law
# written out independently in awk (tests/e2e/library/fp.awk, with the
# liquid laws of tests/e2e/classes/liquid.awk), against a closed form, a
# limiting case or a conservation law -- never against nutc's own output.
. tests/lib.sh
D=tests/e2e/library
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f $D/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
get() { csv_get "$TEST_OUT/$1.csv" "$2" "${3:-1}"; }
# rows NAME CSV EXPR-OF-$1..$n RTOL ATOL [COLUMN]: every data row's COLUMN (default 2) against EXPR
rows() {
  calc "$PRE"' FNR == 1 { next }
     { y = '"$3"'; a = $(col); e = a - y; if (e < 0) e = -e; lim = rt*(y < 0 ? -y : y) + at
       if (!(a ~ NUMRE) || e > lim) bad = bad sprintf(" [%s: %s, want %.17g]", $1, a, y); n++ }
     END { if (bad == "" && n > 0) print "PASS " tn; else print "FAIL " tn ":" bad }' \
    tn="$1" rt="$4" at="${5:-0}" col="${6:-2}" NUMRE="$NUM_RE" "$2"
}
PRE='BEGIN { hlp22(40, 0.005) }'

# ---- valves (valves.nut), HLP22 at 40 degC with 0.5 % air
V=$D/valve_tasks.nut
for t in check_open check_band check_shut check_inverse relief_sweep relief_inverse relief_step \
         reduce_sweep reduce_load fcv_sweep fcv_low dcv_plus dcv_minus dcv_centre dcv_tandem dcv_blocked; do
  run_task $V $t
done
# check valve: A = Aleak + Amax*sclamp((dp - pcrack)/dpo, 0.02), Q = q(dp, A, rho(pm))
CK='function ack(dp) { return 1e-12 + 20e-6*sclamp((dp - 0.1e6)/0.3e6, 0.02) }'
PRE="$PRE $CK"
expect_near check.open_law "$(get check_open Q)" "$(calc "$PRE"' BEGIN { print qm(1.3e6, 0.3e6, ack(1e6)) }')" 1e-12
# ... and the plain turbulent law within (pcr/dp)^2/4 = 6.3e-4 (the regularisation) at 1 MPa
expect_near check.open_turbulent "$(get check_open Q)" "$(calc "$PRE"' BEGIN { print 0.62*20e-6*sqrt(2*1e6/rho(0.8e6)) }')" 7e-4
expect_near check.band_half_area "$(get check_band A)" "$(calc 'BEGIN { print 1e-12 + 10e-6 }')" 1e-12
expect_near check.band_law "$(get check_band Q)" "$(calc "$PRE"' BEGIN { print qm(0.55e6, 0.3e6, 1e-12 + 10e-6) }')" 1e-12
expect_true check.shut_leaks_little "$(get check_shut Q) < 0 && $(get check_shut Q) > -1e-7"
expect_near check.inverse_H "$(get check_inverse p1)" "$(calc "$PRE"' BEGIN { a = 0.3e6; b = 5e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (qm(m, 0.3e6, ack(m - 0.3e6)) < 1e-4) a = m; else b = m }; print m }')" 1e-10
# relief valve, poppet balanced: As*(dp - pset) - k*x + kst*(sp(-x) - sp(x - xmax)) = 0 (bisection on x),
# Q = q(dp, Aleak + pi*ds*sp(x, 1e-7), rho); open, x = As*(dp - pset)/k (the spring alone)
RV='BEGIN { As = PI*6e-3^2/4 }
    function fx(x, dp) { return As*(dp - 20e6) - 2e5*x + 1e8*(sp(-x, 1e-7) - sp(x - 2e-3, 1e-7)) }
    function xbal(dp,   a, b, m, i) { a = -1e-3; b = 3e-3; for (i = 0; i < 200; i++) { m = (a + b)/2; if (fx(m, dp) > 0) a = m; else b = m }; return m }
    function qrv(p1, p2) { return qm(p1, p2, 1e-12 + PI*6e-3*sp(xbal(p1 - p2), 1e-7)) }'
PRE="$PRE $RV"
rows relief.balanced_lift $TEST_OUT/relief_sweep.csv 'xbal($1 - 0.2e6)' 1e-9 1e-15 3
rows relief.flow_law $TEST_OUT/relief_sweep.csv 'qrv($1, 0.2e6)' 1e-9 1e-15 2
# (within the seat spring's tail kst*ex^2/(4*x): 1e-4 of the spring force at 0.1 mm lift)
rows relief.open_spring_lift $TEST_OUT/relief_sweep.csv '($1 > 20.5e6 ? As*($1 - 0.2e6 - 20e6)/2e5 : $3)' 2e-4 0 3
calc 'NR > 1 && $1 < 20.2e6 { if ($2 > 2e-7) bad = bad " " $1 ": " $2 } END { if (bad == "") print "PASS relief.closed_below_set"; else print "FAIL relief.closed_below_set:" bad }' $TEST_OUT/relief_sweep.csv
expect_near relief.inverse_H "$(get relief_inverse p1)" "$(calc "$PRE"' BEGIN { a = 20.3e6; b = 30e6
  for (i = 0; i < 100; i++) { m = (a + b)/2; if (qrv(m, 0.2e6) < 5e-4) a = m; else b = m }; print m }')" 1e-9
# step onto a seated poppet: a second-order response, wn = sqrt(k/m), zeta = b/(2*sqrt(k*m)):
# overshoot exp(-zeta*pi/sqrt(1 - zeta^2)) about the balanced lift, which it settles to
expect_near relief.step_final "$(get relief_step x -1)" "$(calc "$PRE"' BEGIN { print xbal(21.8e6) }')" 1e-6
expect_near relief.step_overshoot "$(calc 'NR > 1 && $2 > m { m = $2 } END { print m }' $TEST_OUT/relief_step.csv)" \
  "$(calc "$PRE"' BEGIN { z = 40/(2*sqrt(2e5*0.02)); print xbal(21.8e6)*(1 + exp(-z*PI/sqrt(1 - z^2))) }')" 0.01
# reducing valve: A = Aleak + Amax*sclamp((pset - p2)/dpb, 0.02), Q = q(p1 - p2, A, rho)
rows reduce.law $TEST_OUT/reduce_sweep.csv 'qm(20e6, $1, 1e-12 + 10e-6*sclamp((5e6 - $1)/0.5e6, 0.02))' 1e-12
calc 'NR > 1 { n++; if (!($2 > 4.5e6 && $2 < 5e6)) bad = bad " " $1 ": " $2; if (n > 1 && !($2 > pp)) up = up " " $1; pp = $2 }
  END { if (bad == "" && up == "" && n == 12) print "PASS reduce.holds_outlet_in_band"; else print "FAIL reduce.holds_outlet_in_band: out of [4.5, 5] MPa at" bad ", not rising at" up }' $TEST_OUT/reduce_load.csv
rows reduce.in_circuit_law $TEST_OUT/reduce_load.csv 'qm($1, $2, 1e-12 + 10e-6*sclamp((5e6 - $2)/0.5e6, 0.02))' 1e-10 0 3
# flow control: Q = q(smin(dp, dpc, 0.1*dpc), Am, rho); above 2*dpc, Cd*Am*sqrt(2*dpc/rho) within 0.1 %
rows fcv.law $TEST_OUT/fcv_sweep.csv 'q(smin($1, 0.8e6, 0.08e6), 2e-6, rho($1/2))' 1e-12
# compensated: from dp = 2*dpc on, the edge law at the drop dpc within smin's e^2/(4*(dp - dpc)) (0.13 %)
rows fcv.compensated $TEST_OUT/fcv_sweep.csv '($1 >= 1.6e6 ? q(0.8e6, 2e-6, rho($1/2)) : $2)' 1.3e-3
expect_near fcv.below_dpc_orifice "$(get fcv_low Q)" "$(calc "$PRE"' BEGIN { print q(0.3e6, 2e-6, rho(0.15e6)) }')" 0.006
# 4/3 valve: each edge q(dp, Aleak + w*sp(opening, 1e-6), rho); the valve keeps volume, QP + QB = QA + QT
E='function ed(pa, pb, x) { return qm(pa, pb, 1e-12 + 8e-3*sp(x, 1e-6)) }'
PRE="$PRE $E"
expect_near dcv.plus_PA "$(get dcv_plus QPA)" "$(calc "$PRE"' BEGIN { print ed(20e6, 12e6, 0.48e-3) }')" 1e-12
expect_near dcv.plus_BT "$(get dcv_plus QBT)" "$(calc "$PRE"' BEGIN { print ed(4e6, 0.3e6, 0.48e-3) }')" 1e-12
expect_near dcv.plus_PA_orifice "$(get dcv_plus QPA)" "$(calc "$PRE"' BEGIN { print 0.62*8e-3*0.48e-3*sqrt(2*8e6/rho(16e6)) }')" 1e-4
expect_true dcv.plus_others_closed "$(get dcv_plus QPB) < 1e-8 && $(get dcv_plus QAT) < 1e-8"
expect_near dcv.plus_volume "$(calc "BEGIN { print $(get dcv_plus QP) + $(get dcv_plus QB) }")" "$(calc "BEGIN { print $(get dcv_plus QA) + $(get dcv_plus QT) }")" 1e-13
expect_near dcv.minus_PB "$(get dcv_minus QPB)" "$(calc "$PRE"' BEGIN { print ed(20e6, 4e6, 0.48e-3) }')" 1e-12
expect_near dcv.minus_AT "$(get dcv_minus QAT)" "$(calc "$PRE"' BEGIN { print ed(12e6, 0.3e6, 0.48e-3) }')" 1e-12
expect_near dcv.minus_A_reverses "$(get dcv_minus QA)" "$(calc "$PRE"' BEGIN { print -ed(12e6, 0.3e6, 0.48e-3) + ed(20e6, 12e6, -0.52e-3) }')" 1e-12
expect_near dcv.minus_volume "$(calc "BEGIN { print $(get dcv_minus QP) + $(get dcv_minus QB) }")" "$(calc "BEGIN { print $(get dcv_minus QA) + $(get dcv_minus QT) }")" 1e-13
expect_true dcv.closed_centre_leaks_little "$(get dcv_centre QP) < 1e-7 && $(get dcv_centre QT) < 1e-7 && $(get dcv_centre QA)^2 < 1e-14 && $(get dcv_centre QB)^2 < 1e-14"
expect_near dcv.tandem_centre_PT "$(get dcv_tandem QPT)" "$(calc "$PRE"' BEGIN { print qm(5e6, 0, 1e-12 + 4e-3*sp(0.2e-3 - sabs(0, 1e-6), 1e-6)) }')" 1e-12
expect_true dcv.tandem_closes "$(get dcv_tandem QPT -1) < 1e-8"
# underlapped (open) centre, work ports blocked: pA where P->A passes what A->T takes (equal edges)
expect_near dcv.open_centre_blocked "$(get dcv_blocked pA)" "$(calc "$PRE"' BEGIN { a = 0; b = 20e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (ed(20e6, m, 5e-6) > ed(m, 0, 5e-6)) a = m; else b = m }; print m }')" 1e-10

# ---- pumps and motors (pumps.nut): Wilson's law written out, Vg = 28 cm3/rev, Cl = 2e-12,
#      Tc = 0.5, Cf = 0.04, Cv = 2e-3, om0 = 1, eT = 1e-3
U=$D/unit_tasks.nut
for t in pump_point pump_eps motor_point motor_inverse cyl_steady cyl_static cyl_stop cyl_run sac_static sac_stop \
         acc_charge acc_static acc_empty fill sensor_lag; do
  run_task $U $t
done
PU='BEGIN { Vg = 28e-6; Cl = 2e-12 }
    function tth(eps, pa, pb) { return eps*Vg*(pb - pa)/(2*PI) }
    function tl(eps, om, pa, pb) { return (0.5 + 0.04*sabs(tth(eps, pa, pb), 1e-3))*tanh(om) + 2e-3*om }
    function qu(eps, om, pa, pb) { return eps*Vg*om/(2*PI) - Cl*(pb - pa) }'
PRE="$PU"
W=157.07963267948966
expect_near pump.flow "$(get pump_point Q)" "$(calc "$PRE"' BEGIN { print qu(1, '$W', 0, 20e6) }')" 1e-14
expect_near pump.ideal_flow "$(get pump_point Qth)" 7e-4 1e-14
expect_near pump.torque "$(get pump_point T)" "$(calc "$PRE"' BEGIN { print tth(1, 0, 20e6) + tl(1, '$W', 0, 20e6) }')" 1e-14
expect_near pump.ideal_torque "$(get pump_point Tth)" "$(calc 'BEGIN { print 28e-6*20e6/(2*PI) }')" 1e-14
# the efficiencies these make: volumetric 1 - Cl*dp/Qth = 0.943, hydro-mechanical Tth/T in 0.9 ... 0.97
expect_near pump.volumetric_efficiency "$(calc "BEGIN { print $(get pump_point Q)/$(get pump_point Qth) }")" "$(calc 'BEGIN { print 1 - 2e-12*20e6/7e-4 }')" 1e-13
expect_true pump.hm_efficiency_plausible "$(get pump_point Tth)/$(get pump_point T) > 0.9 && $(get pump_point Tth)/$(get pump_point T) < 0.97"
rows pump.variable_flow $TEST_OUT/pump_eps.csv "qu(\$1, $W, 0.2e6, 10e6)" 1e-13 1e-18
rows pump.variable_torque $TEST_OUT/pump_eps.csv "tth(\$1, 0.2e6, 10e6) + tl(\$1, $W, 0.2e6, 10e6)" 1e-13 1e-12 3
W=104.71975511965977
expect_near motor.flow "$(get motor_point Q)" "$(calc "$PRE"' BEGIN { print qu(1, '$W', 20e6, 0.5e6) }')" 1e-14
expect_near motor.torque "$(get motor_point Tm)" "$(calc "$PRE"' BEGIN { print -(tth(1, 20e6, 0.5e6) + tl(1, '$W', 20e6, 0.5e6)) }')" 1e-14
# a flow and a load torque given: om from the flow, dp from the torque, iterated to a fixed point
expect_near motor.inverse_speed "$(get motor_inverse om)" "$(calc "$PRE"' BEGIN { dp = 1e7
  for (i = 0; i < 100; i++) { om = (5e-4 - Cl*dp)*2*PI/Vg; a = 0; b = 1e8
    for (j = 0; j < 200; j++) { m = (a + b)/2; if (-(tth(1, m + 0.5e6, 0.5e6) + tl(1, om, m + 0.5e6, 0.5e6)) < 60) a = m; else b = m }; dp = m }
  print om }')" 1e-12
expect_near motor.inverse_pressure "$(get motor_inverse p1)" "$(calc "$PRE"' BEGIN { dp = 1e7
  for (i = 0; i < 100; i++) { om = (5e-4 - Cl*dp)*2*PI/Vg; a = 0; b = 1e8
    for (j = 0; j < 200; j++) { m = (a + b)/2; if (-(tth(1, m + 0.5e6, 0.5e6) + tl(1, om, m + 0.5e6, 0.5e6)) < 60) a = m; else b = m }; dp = m }
  print dp + 0.5e6 }')" 1e-12

# ---- cylinders (actuators.nut): D = 50 mm, d = 28 mm, s = 0.2 m, Cip = 1e-14, bv = 1000, kst = 1e9, dst = 1e5, ex = 1e-6
CY='BEGIN { AA = PI*0.05^2/4; AB = PI*(0.05^2 - 0.028^2)/4; s = 0.2 }
    function fst(x, v) { return 1e9*(sp(x - s, 1e-6) - sp(-x, 1e-6)) + 1e5*v*(sstep(x - s, 1e-6) + sstep(-x, 1e-6)) }'
PRE="$CY"
expect_near cyl.steady_QA "$(get cyl_steady QA)" "$(calc "$PRE"' BEGIN { print AA*0.1 + 1e-14*8e6 }')" 1e-14
expect_near cyl.steady_QB "$(get cyl_steady QB)" "$(calc "$PRE"' BEGIN { print AB*0.1 + 1e-14*8e6 }')" 1e-14
expect_near cyl.steady_force "$(get cyl_steady F)" "$(calc "$PRE"' BEGIN { print AA*10e6 - AB*2e6 - 1000*0.1 - fst(0.05, 0.1) }')" 1e-14
expect_near cyl.steady_held "$(get cyl_steady x)" 0.05 1e-15
expect_near cyl.static_force "$(get cyl_static F)" "$(calc "$PRE"' BEGIN { print AA*10e6 - AB*2e6 }')" 1e-9
expect_near cyl.static_leak "$(get cyl_static QA)" 8e-8 1e-14
expect_near cyl.stop_force "$(get cyl_stop Fst)" "$(calc "$PRE"' BEGIN { print AA*10e6 - 1e3 }')" 1e-12
expect_near cyl.stop_overtravel "$(get cyl_stop x)" "$(calc "$PRE"' BEGIN { a = s; b = s + 1e-3
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (fst(m, 0) < AA*10e6 - 1e3) a = m; else b = m }; print m }')" 1e-12
expect_near cyl.stop_spring_rate "$(get cyl_stop x)" "$(calc "$PRE"' BEGIN { print s + (AA*10e6 - 1e3)/1e9 }')" 1e-7
# fed at Qs = 2e-4 against 5 kN and 100 kg (bv = 2e4, the rod side through a 4 mm orifice): once settled, volume
# conservation gives v = (Qs - Cip*(pA - pB))/AA and the force balance AA*pA - AB*pB - bv*v = Fload; at the end
# of its stroke it stops on the stop within Fst/kst
R=51   # t = 0.5 s
expect_near cyl.run_velocity "$(get cyl_run cyl.v $R)" "$(calc "$PRE"' BEGIN { print (2e-4 - 1e-14*('"$(get cyl_run cyl.pA $R) - $(get cyl_run cyl.pB $R)"'))/AA }')" 1e-6
expect_near cyl.run_force_balance "$(calc "$PRE"' BEGIN { print AA*'"$(get cyl_run cyl.pA $R)"' - AB*'"$(get cyl_run cyl.pB $R)"' - 2e4*'"$(get cyl_run cyl.v $R)"' }')" 5e3 1e-6
expect_near cyl.run_position "$(get cyl_run cyl.x $R)" "$(calc "$PRE"' BEGIN { print 0.02 + 2e-4/AA*0.5 }')" 2e-3
expect_true cyl.run_stops_at_stroke "$(get cyl_run cyl.x -1) > 0.2 && $(get cyl_run cyl.x -1) < 0.2 + 1e-3 && $(get cyl_run cyl.v -1) < 0.01*2e-4/(PI*0.05^2/4)"
expect_near cyl.run_stop_spring "$(get cyl_run cyl.Fst -1)" "$(calc "$PRE"' BEGIN { print fst('"$(get cyl_run cyl.x -1), $(get cyl_run cyl.v -1)"') }')" 1e-9
# single-acting: AA*pA = Fs0 + ks*x + Fst(x) (bisection); mid-stroke the spring alone within the stops'
# tails kst*ex^2/(4*distance) (0.02 N at 11.5 mm from the stop: 1.1e-4 of x)
SA='BEGIN { AA = PI*0.04^2/4 }
    function fsa(x) { return 200 + 2e3*x + 1e9*(sp(x - 0.1, 1e-6) - sp(-x, 1e-6)) }
    function xsa(p,   a, b, m, i) { a = -0.01; b = 0.2; for (i = 0; i < 200; i++) { m = (a + b)/2; if (fsa(m) < AA*p) a = m; else b = m }; return m }'
expect_near sac.static "$(get sac_static x)" "$(calc "$SA"' BEGIN { print xsa(0.3e6) }')" 1e-12
expect_near sac.static_spring "$(get sac_static x)" "$(calc "$SA"' BEGIN { print (AA*0.3e6 - 200)/2e3 }')" 2e-4
expect_near sac.stop "$(get sac_stop x)" "$(calc "$SA"' BEGIN { print xsa(2e6) }')" 1e-12

# ---- accumulator (actuators.nut): isothermal charging at Qs from 6 MPa (p0 = 5 MPa, V0 = 1 L): the oil volume
#      grows at Qs exactly, and (p + pa)*(V0 - Vo) = (p0 + pa)*V0 (Boyle)
AC='BEGIN { pa = 1.01325e5; V0 = 1e-3; p0 = 5e6; Vo0 = V0*(1 - (p0 + pa)/(6e6 + pa)) }'
PRE="$AC"
rows acc.charge_volume $TEST_OUT/acc_charge.csv 'Vo0 + 1e-5*$1' 1e-12 0 3
rows acc.charge_boyle $TEST_OUT/acc_charge.csv '(p0 + pa)*V0/(V0 - $3) - pa' 1e-6 0 2
# adiabatic (n = 1.4, V0 = 4 L, p0 = 9 MPa): Vo = V0*(1 - ((p0 + pa)/(p + pa))^(1/n))
PRE='BEGIN { pa = 1.01325e5 }'
# (within the stiff branch's tail p0*eV^2/(4*Ve*Vo): 3e-6 at 10 MPa)
rows acc.static_polytropic $TEST_OUT/acc_static.csv '4e-3*(1 - ((9e6 + pa)/($1 + pa))^(1/1.4))' 1e-5
# below the pre-charge: empty, the stiff branch p0/Ve per m3 (Ve = 1e-3*V0)
expect_near acc.empty "$(get acc_empty Vo)" "$(calc 'BEGIN { print -(9e6 - 4e6)*4e-6/9e6 }')" 0.01

# ---- a closed volume filled at 1 cm3/s (Volume3, HLP22 with no air: 1/E = 1/(Af*p + Bf)):
#      integral of dp/E = Q*t/V gives p(t) = Bf/Af*(exp(Af*Q*t/V) - 1), Af = 12, Bf = 1.64e9 at 40 degC
PRE='BEGIN { Af = 14 - 0.1*20; Bf = (18.4 - 0.1*20)*1e8 }'
rows volume.fill_closed_form $TEST_OUT/fill.csv 'Bf/Af*(exp(Af*1e-6*$1/1e-4) - 1)' 1e-8 1e-3
# ---- pressure sensor lag (tau = 1 ms) by RK4 at h = 0.5 ms: y_n = p*(1 - R^n), R = 1 + z + z^2/2 + z^3/6 + z^4/24, z = -h/tau
PRE='BEGIN { z = -0.5; R = 1 + z + z^2/2 + z^3/6 + z^4/24 }'
rows sensor.rk4_recurrence $TEST_OUT/sensor_lag.csv '10e6*(1 - R^(NR - 2))' 1e-13 1e-6
rows sensor.first_order_lag $TEST_OUT/sensor_lag.csv '10e6*(1 - exp(-$1/1e-3))' 0 3e4

# ---- lines (lines.nut): a 10 m, 20 mm line at 10 MPa, HLP22 with 0.5 % air, closed at the right end, the left
#      end raised by 0.02 MPa along a half sine of Tr = 14 ms (= 1/(2*f1): its spectrum is zero at 3*f1, 5*f1, ...,
#      so the closed end rings at the first mode alone).  Wave speed c = sqrt(E/rho) at the mean pressure 10.02 MPa;
#      the quarter-wave pipe f1 = c/(4*l); the chain of N segments (last volume halved) f1*(4N/pi)*sin(pi/(4N)).
#      Measured: the mean period between the first and the last crossing of the mean pressure after Tr.
M=$D/misc_tasks.nut
for t in ring20 ring5 ring_lumped; do run_task $M $t; done
freq() { calc 'FNR == 1 { next }
  { t = $1; y = $2 - m
    if (t > t0 && have && ((yp < 0 && y >= 0) || (yp > 0 && y <= 0))) { tc = tp + (t - tp)*yp/(yp - y); if (!n++) first = tc; last = tc }
    tp = t; yp = y; have = 1 }
  END { print (n - 1)/(2*(last - first)) }' m=10.02e6 t0="$2" "$TEST_OUT/$1.csv"; }
LN='BEGIN { hlp22(40, 0.005); p = 10.02e6; c = sqrt(E(p)/rho(p)); f1 = c/(4*10) }
    function fN(N) { return f1*(4*N/PI)*sin(PI/(4*N)) }'
f20=$(freq ring20 0.014); f5=$(freq ring5 0.014)
expect_near line.quarter_wave_N20 "$f20" "$(calc "$LN"' BEGIN { print f1 }')" 1e-3
expect_near line.chain_N20 "$f20" "$(calc "$LN"' BEGIN { print fN(20) }')" 5e-5
expect_near line.chain_N5 "$f5" "$(calc "$LN"' BEGIN { print fN(5) }')" 3e-4
# the discretisation error falls as 1/N^2: (f1 - f(5))/(f1 - f(20)) = 16 within the measurement
expect_near line.error_order "$(calc "$LN"' BEGIN { print (f1 - '"$f5"')/(f1 - '"$f20"') }')" 16 0.15
# the lumped line (all its volume at the closed end): 1/(2*pi*sqrt(L*C)) = c/(2*pi*l)
expect_near line.lumped_LC "$(freq ring_lumped 0)" "$(calc "$LN"' BEGIN { print c/(2*PI*10) }')" 2e-4

# ---- mechanics (drives.nut)
for t in mass_push lift lift_static lever gear gear_back rack; do run_task $M $t; done
# pushed by 50 N from rest at 0.05 m (2 kg): x = 0.05 + 12.5*t^2 until the stop at 0.1 m (t = 63 ms), then held
PRE=''
# (within the stops' tails kst*ex^2/(4*distance): 1.25e-3 N at 2 cm)
rows mass.free_motion "$TEST_OUT/mass_push.csv" '($1 <= 0.06 ? 0.05 + 12.5*$1^2 : $2)' 5e-6
expect_near mass.held_by_stop "$(get mass_push Fst -1)" 50 1e-6
expect_true mass.stop_position "$(get mass_push x -1) > 0.1 && $(get mass_push x -1) < 0.1 + 1e-6"
# lifted at 150 N, 10 kg: v = (15 - g)*t (RK4 is exact on it)
rows gravity.lift "$TEST_OUT/lift.csv" '(15 - 9.80665)*$1' 1e-13
expect_near gravity.incline_static "$(get lift_static F1)" "$(calc 'BEGIN { print 10*9.80665*sin(0.5) }')" 1e-14
expect_near lever.velocity "$(get lever v2)" 0.6 1e-14
expect_near lever.force "$(get lever F1)" 300 1e-14
expect_near gear.speed "$(get gear om2)" 25 1e-14
expect_near gear.torque "$(get gear T2)" 8 1e-14
expect_near gear.inverse "$(get gear_back T1)" 2 1e-14
expect_near rack.velocity "$(get rack v2)" 1 1e-14
expect_near rack.torque "$(get rack T1)" 10 1e-14

# ---- electrics (circuits.nut)
for t in rlc divider diode motor_static motor_start; do run_task $M $t; done
# series RLC onto 10 V (R = 10, L = 10 mH, C = 10 uF): uc = U*(1 - exp(-a*t)*(cos(wd*t) + a/wd*sin(wd*t))),
# a = R/(2L), wd = sqrt(1/(LC) - a^2); the current C*duc/dt = U*C*(a^2 + wd^2)/wd*exp(-a*t)*sin(wd*t)
PRE='BEGIN { al = 10/(2*10e-3); wd = sqrt(1/(10e-3*10e-6) - al^2) }'
rows rlc.capacitor_voltage "$TEST_OUT/rlc.csv" '10*(1 - exp(-al*$1)*(cos(wd*$1) + al/wd*sin(wd*$1)))' 1e-7 1e-9
rows rlc.current "$TEST_OUT/rlc.csv" '10*10e-6*(al^2 + wd^2)/wd*exp(-al*$1)*sin(wd*$1)' 1e-7 1e-9 3
# divider: 12 V over 1 k to 2 k || 3 k = 1.2 k
expect_near divider.node "$(get divider n.U1)" "$(calc 'BEGIN { print 12*1.2/2.2 }')" 1e-14
expect_near divider.kirchhoff "$(calc "BEGIN { print $(get divider r2.I) + $(get divider r3.I) }")" "$(calc 'BEGIN { print 12/2.2e3 }')" 1e-14
PRE='function soft(x, e) { return (x > 0 ? x : 0) + e*log(1 + exp(-(x < 0 ? -x : x)/e)) }'
rows diode.law "$TEST_OUT/diode.csv" 'soft($1 - 0.7, 0.02)/0.05 + 1e-9*$1' 1e-12 1e-20
rows diode.reverse_blocks "$TEST_OUT/diode.csv" '($1 <= 0 ? 1e-9*$1 : $2)' 1e-6 1e-15
rows diode.forward_on "$TEST_OUT/diode.csv" '($1 >= 1 ? ($1 - 0.7)/0.05 : $2)' 1e-6
# DC motor (Ra = 1, k = 0.05, b = 1e-5, J = 1e-4): at 24 V and 0.2 N*m, om = (k*U - Ra*T)/(k^2 + Ra*b), I = (T + b*om)/k;
# started unloaded (La = 1 uH): the second-order step response om = om_ss*(1 + (s2*exp(s1*t) - s1*exp(s2*t))/(s1 - s2)),
# s1, s2 the roots of s^2 + (Ra/La + b/J)*s + (k^2 + Ra*b)/(La*J); nearly om_ss*(1 - exp(-t/tm)), tm = J*Ra/(k^2 + Ra*b)
expect_near motor.steady_speed "$(get motor_static om)" "$(calc 'BEGIN { print (0.05*24 - 0.2)/(0.0025 + 1e-5) }')" 1e-13
expect_near motor.steady_current "$(get motor_static I)" "$(calc 'BEGIN { om = (0.05*24 - 0.2)/(0.0025 + 1e-5); print (0.2 + 1e-5*om)/0.05 }')" 1e-13
PRE='BEGIN { oms = 0.05*24/(0.0025 + 1e-5); tm = 1e-4/(0.0025 + 1e-5)
           B = 1/1e-6 + 1e-5/1e-4; C = (0.0025 + 1e-5)/(1e-6*1e-4); s1 = (-B + sqrt(B^2 - 4*C))/2; s2 = (-B - sqrt(B^2 - 4*C))/2 }'
rows motor.start_speed "$TEST_OUT/motor_start.csv" 'oms*(1 + (s2*exp(s1*$1) - s1*exp(s2*$1))/(s1 - s2))' 1e-7 1e-9
rows motor.start_mechanical_lag "$TEST_OUT/motor_start.csv" 'oms*(1 - exp(-$1/tm))' 1.1e-3

# ---- control blocks (control.nut)
for t in lag1 lag2 leadlag integ limiter deadzone amp lookup piloop; do run_task $M $t; done
PRE=''
rows block.first_order_lag "$TEST_OUT/lag1.csv" '2*(1 - exp(-$1/0.5))' 1e-8 1e-12
PRE='BEGIN { w = 10; z = 0.3; wd = w*sqrt(1 - z^2) }'
rows block.second_order_lag "$TEST_OUT/lag2.csv" '1 - exp(-z*w*$1)*(cos(wd*$1) + z/sqrt(1 - z^2)*sin(wd*$1))' 1e-7 1e-10
PRE=''
rows block.lead_lag "$TEST_OUT/leadlag.csv" '1 + (0.2/0.05 - 1)*exp(-$1/0.05)' 1e-8 1e-12
rows block.integrator "$TEST_OUT/integ.csv" '6*$1' 1e-14
# limits and dead zone: the ideal corner laws away from the corners (within e^2/(4*distance)), at a corner
# rounded by e/2 (sp(0, e) = e/2)
rows block.limiter "$TEST_OUT/limiter.csv" '($1 < -1 ? -1 : ($1 > 2 ? 2 : $1))' 1e-6 5e-4
rows block.limiter_corner "$TEST_OUT/limiter.csv" '($1 == -1 ? -1 + 5e-4 : ($1 == 2 ? 2 - 5e-4 : $2))' 1e-6
rows block.dead_zone "$TEST_OUT/deadzone.csv" '($1 > 0.5 ? $1 - 0.5 : ($1 < -0.5 ? $1 + 0.5 : 0))' 1e-6 5e-4
rows block.amplifier "$TEST_OUT/amp.csv" '($1*10 > 10 ? 10 : ($1*10 < -10 ? -10 : 10*$1))' 1e-6 5e-3
# the lookup between its breakpoints (0 1 2 4 8 -> 0 2 3 3 -1): linear interpolation, clamped outside
PRE='function lin(u) { if (u <= 0) return 0; if (u <= 1) return 2*u; if (u <= 2) return 2 + (u - 1); if (u <= 4) return 3; if (u <= 8) return 3 - (u - 4); return -1 }
     function nearbp(u) { return u == 0 || u == 1 || u == 2 || u == 4 || u == 8 }'
rows block.lookup_between "$TEST_OUT/lookup.csv" '(nearbp($1) ? $2 : lin($1))' 0 2e-5
# at a breakpoint the rounding is e/2*(the step after - the step before): 1e-3 at 0, -5e-4 at 1 and 2, -2e-3 at 4, 2e-3 at 8
PRE="$PRE"' function dev(u) { return u == 0 ? 1e-3 : (u == 1 || u == 2 ? -5e-4 : (u == 4 ? -2e-3 : 2e-3)) }'
rows block.lookup_breakpoints "$TEST_OUT/lookup.csv" '(nearbp($1) ? lin($1) + dev($1) : $2)' 0 2e-6
# PI with back-calculation (kp = 2, ki = 5, Tt = 0.1, limit 1) on an integrator plant, r = 3: while the output is
# at its limit, p.y = t and xi obeys der(xi) = ki*(3 - t) + (1 - kp*(3 - t) - xi)/Tt, xi(0) = 0:
# xi = -3.65 + 1.5*t + 3.65*exp(-10*t); the plant then settles on r without the windup's overshoot
rows pi.antiwindup_integral "$TEST_OUT/piloop.csv" '($1 <= 2 ? -3.65 + 1.5*$1 + 3.65*exp(-10*$1) : $4)' 1e-4 1e-5 4
rows pi.saturated_plant "$TEST_OUT/piloop.csv" '($1 <= 2 ? $1 : $2)' 1e-5 1e-6
# without anti-windup (Tt = 1e9) the integral is ki*(3*t - t^2/2) while limited, and the plant overshoots
# more than ten times as far
run_task $M piloop_windup
rows pi.windup_integral "$TEST_OUT/piloop_windup.csv" '($1 <= 2 ? 5*(3*$1 - $1^2/2) : $4)' 1e-5 1e-5 4
ov=$(calc 'NR > 1 && $2 > m { m = $2 } END { print m - 3 }' $TEST_OUT/piloop.csv)
ovw=$(calc 'NR > 1 && $2 > m { m = $2 } END { print m - 3 }' $TEST_OUT/piloop_windup.csv)
expect_true pi.antiwindup_overshoot "$ov < 0.1*$ovw"
expect_near pi.settles "$(get piloop p.y -1)" 3 0.005

# ---- the multi-port forms the plan gives the elements (language.md, "Multi-port forms"): one class, several forms
form() {   # NAME NUT TASK LETTER
  "$NUTC" plan "$2" -t "$3" >"$TEST_OUT/$3.plan" 2>&1
  if grep -q "^  (root): $4 " "$TEST_OUT/$3.plan"; then echo "PASS $1"; else echo "FAIL $1: '(root): $4' not in the plan of $3"; sed -n '/multi-port/,$p' "$TEST_OUT/$3.plan"; fi
}
form forms.check_Y $V check_open Y
form forms.check_H $V check_inverse H
form forms.relief_Y $V relief_sweep Y
form forms.relief_H $V relief_inverse H
form forms.dcv_pressures_in $V dcv_plus YC/D
form forms.dcv_work_ports_blocked $V dcv_blocked GD/-
form forms.pump_YD $U pump_point YD/
form forms.motor_HC $U motor_inverse HC/
form forms.cylinder_YD $U cyl_steady YD/
