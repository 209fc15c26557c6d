# The load-holding circuit (examples/loadhold/loadhold.nut: 12 L/min into a 0.1 L supply, a relief valve with
# hysteresis 16/14 MPa, a float-centre 4/3 valve, a meter-out throttle and a pilot-operated check valve under a
# 63/36 cylinder lifting 2000 kg, a shuttle valve releasing a spring-applied rod lock through a 4 MPa reducing
# valve with a bleed orifice).  Each phase of the cycle against a closed form or a conservation law worked out
# here from the elements' laws (tests/e2e/classes/liquid.awk, tests/e2e/library/fp.awk) -- never against
# nutc's own output.
. tests/lib.sh
C=$TEST_OUT/loadhold_cycle.csv
"$NUTC" run examples/loadhold/loadhold.nut -t cycle -o $C >/dev/null 2>$TEST_OUT/loadhold.err || echo "FAIL loadhold.runs: $(head -3 $TEST_OUT/loadhold.err)"
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f tests/e2e/library/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
# at T COLUMN: the value of a column in the row at time T (dt = 2 ms)
at() { awk -F, -v t="$1" -v col="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
  ($1 - t)^2 < 1e-8 { print $c; exit }' $C; }
BASE='BEGIN { hlp46(50, 0.005); Qs = 2e-4; AA = PI*0.063^2/4; AB = PI*(0.063^2 - 0.036^2)/4; Al = PI*0.02^2/4
  pset = 4e6; dpb = 0.5e6; Ar = 2e-6; RL = rlam(2e6, 2e6, 10e-3, 0.3e-3); pop = 16e6; pcl = 14e6; dpo = 1e6 }
  function qred(p1, p2) { return qm(p1, p2, 1e-12 + Ar*sclamp((pset - p2)/dpb, 0.02)) }
  # the lock pressure: the reducing valve passes what the bleed takes, p2/RL (RL at the mean pressure of the bleed)
  function plock(p1,   a, b, m, i) { a = 0; b = pset; for (i = 0; i < 200; i++) { m = (a + b)/2; if (qred(p1, m) > m/rlam(m, 0, 10e-3, 0.3e-3)) a = m; else b = m }; return m }
  # ... fed from the higher line through the open seat of the shuttle (2 mm2), which drops what the bleed takes
  function pshut(pl, Q,   a, b, m, i) { a = 0; b = pl; for (i = 0; i < 200; i++) { m = (a + b)/2; if (qm(pl, m, 1e-12 + 2e-6) > Q) a = m; else b = m }; return m }
  function plock2(pl,   p, k) { p = plock(pl); for (k = 0; k < 20; k++) p = plock(pshut(pl, p/rlam(p, 0, 10e-3, 0.3e-3))); return p }
  # the piston of the lock balances its spring (500 N + 3.2e5 N/m*x) and the smoothing tails of its stops
  function xlock(p,   x, k) { x = 0; for (k = 0; k < 20; k++) x = (Al*p - 500 - 1e9*(sp(x - 5e-3, 1e-6) - sp(-x, 1e-6)))/3.2e5; return x }'

# ---- lifting (t = 1 s, the valve open): the lock line held by the reducing valve where it passes the bleed's
#      flow; the bleed's flow less than the pump's fills the piston side (with the piston's leakage Cip)
lA=$(at 1 lineA.p); pl=$(at 1 lockLine.p)
expect_near loadhold.lock_pressure_reduced "$pl" "$(calc "$BASE"' BEGIN { print plock2('"$lA"') }')" 1e-6
expect_true loadhold.lock_pressure_in_band "$pl > 3.5e6 && $pl < 4e6"
expect_near loadhold.bleed_flow "$(at 1 bleed.Q)" "$(calc "$BASE"' BEGIN { print '"$pl"'/rlam('"$pl"', 0, 10e-3, 0.3e-3) }')" 1e-9
expect_near loadhold.lift_speed "$(at 1 cyl.v)" "$(calc "$BASE"' BEGIN { p = '"$pl"'; print (Qs - p/rlam(p, 0, 10e-3, 0.3e-3) - 1e-14*('"$(at 1 cyl.pA) - $(at 1 lineB.p)"'))/AA }')" 2e-4
# the lock's piston balances its spring and the pressure (xlock); the transducer reads the pressure
expect_near loadhold.lock_released "$(at 1 lock.x)" "$(calc "$BASE"' BEGIN { print xlock('"$pl"') }')" 1e-5
expect_near loadhold.lock_sensor "$(at 1 lockSensor.y)" "$pl" 1e-6
# the shuttle connects the higher line (A while lifting, B while lowering)
expect_true loadhold.shuttle_lifting "$(at 1 shuttle.s) > 0.99 && $(at 1 lineA.p) > $(at 1 lineB.p)"
expect_true loadhold.shuttle_lowering "$(at 2.8 shuttle.s) < 0.01 && $(at 2.8 lineB.p) > $(at 2.8 lineA.p)"
expect_near loadhold.lock_released_lowering "$(at 2.8 lock.x)" "$(calc "$BASE"' BEGIN { print xlock('"$(at 2.8 lockLine.p)"') }')" 1e-5
# the relief valve stays shut while lifting at 11.8 MPa: below its opening pressure
expect_true loadhold.relief_shut_lifting "$(at 1 relief.Q) < 1e-7 && $(at 1 supply.p) < 16e6"
# ---- at the top (t = 1.7 s) the relief valve takes the pump's flow: it opened once the supply passed pop
#      (the highest pressure before the piston stopped) and, the peak past, stays open below pop (its
#      hysteresis: a valve without would shut again under 16 MPa) and above pcl; its opening s lies in the
#      play between the rising branch (p - pop)/dpo and the falling one (p - pcl)/dpo; its flow is the edge law
pmax=$(awk -F, 'NR > 1 && $1 >= 1.3 && $1 <= 1.7 && $4 > m { m = $4 } END { print m }' $C)
expect_true loadhold.relief_opened_above_pop "$pmax > 16e6"
ps=$(at 2.3 supply.p); rs=$(at 2.3 relief.s)
expect_true loadhold.relief_open_below_pop "$ps < 16e6 && $ps > 14e6 && $(at 2.3 relief.Q) > 0.99*2e-4"
expect_true loadhold.relief_in_its_play "($ps - 16e6)/1e6 <= $rs + 1e-3 && $rs <= ($ps - 14e6)/1e6 + 1e-3"
expect_near loadhold.relief_flow_law "$(at 2.3 relief.Q)" "$(calc "$BASE"' BEGIN { print qm('"$ps"', 0, 1e-12 + 10e-6*sclamp('"$rs"', 0.01)) }')" 1e-9
# the lock applies with the valve centred (both lines drained through the float centre)
expect_true loadhold.lock_applied_centred "$(at 2.3 lock.x) < 1e-5 && $(at 2.3 lockLine.p) < 0.1e6"
# ---- lowering (t = 2.8 s): the pump fills the rod side, v = -(Qs - bleed)/AB; the supply has fallen below
#      pcl and the relief valve has reseated; the load's oil leaves through the opened check: AA*v
pl=$(at 2.8 lockLine.p)
expect_near loadhold.lower_speed "$(at 2.8 cyl.v)" "$(calc "$BASE"' BEGIN { p = '"$pl"'; print -(Qs - p/rlam(p, 0, 10e-3, 0.3e-3))/AB }')" 1e-3
expect_true loadhold.relief_reseated "$(at 2.8 supply.p) < 14e6 && $(at 2.8 relief.Q) < 1e-8"
expect_near loadhold.check_passes_load "$(at 2.8 check.Q)" "$(calc "$BASE"' BEGIN { print AA*'"$(at 2.8 cyl.v)"' + 1e-14*('"$(at 2.8 cyl.pA) - $(at 2.8 lineB.p)"') }')" 2e-3
# the pilot (line B on 3x the seat) holds the check open against the load side: phi*pB > pA - pA_line + pcrack
expect_true loadhold.pilot_opens "3*$(at 2.8 lineB.p) > $(at 2.8 cyl.pA) - $(at 2.8 lineA.p) + 0.1e6"
# ---- holding half-way (t = 3.5 ... 4 s): the check carries the load, pA = m*g/AA (line B drained), the
#      piston stays (no flow through the check but its leakage)
calc "$BASE"' FNR > 1 && $1 >= 3.5 { n++; s += $5; if (!x0) x0 = $2; x1 = $2; if ($13 > qx || -$13 > qx) qx = ($13 > 0 ? $13 : -$13) }
  END { w = 2000*9.80665/AA; d = s/n - w; if (d < 0) d = -d; dx = x1 - x0; if (dx < 0) dx = -dx
    if (d < 0.01*w && dx < 2e-5 && qx < 1e-6) print "PASS loadhold.check_holds_load"
    else printf "FAIL loadhold.check_holds_load: mean pA %.6g (want %.6g), drift %g m, check flow %g\n", s/n, w, dx, qx }' $C
# the flow sensor between the supply block and the valve reads what the pump gives less the relief valve's
# flow (the block's pressure steady while lifting)
expect_near loadhold.flow_sensor "$(at 1 fs.y)" "$(calc "$BASE"' BEGIN { print Qs - '"$(at 1 relief.Q)"' }')" 1e-5
