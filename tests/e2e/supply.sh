# The aileron on a hydraulic supply (examples/aileron/supply.nut): a pump,
# relief valve, accumulator and lines instead of the ideal pp = 21 MPa and
# pt = 0.3 MPa.  Its operating point against the pump's and the relief
# valve's laws solved here (bisection in awk, MIL5606 at 40 degC of
# tests/e2e/classes/liquid.awk), and its position step against the ideal
# supply's (aileron.nut step_fi) within the bound docs/aileron.md states.
. tests/lib.sh
A=examples/aileron
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f tests/e2e/library/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
S=$TEST_OUT/step_fi_supply.csv
run_task $A/supply.nut step_fi_supply || { echo "FAIL supply.runs: $(head -3 $TEST_OUT/step_fi_supply.err)"; }
"$NUTC" run $A/aileron.nut -t step_fi -o $TEST_OUT/step_fi.csv >/dev/null 2>$TEST_OUT/step_fi.err || echo "FAIL supply.ideal_runs: $(head -3 $TEST_OUT/step_fi.err)"
I=$TEST_OUT/step_fi.csv
g() { csv_get "$S" "$1" "${2:-1}"; }

# ---- the operating point at t = 0 (start = static, the servo centred): the pump (10 cm3/rev at 3000 rpm,
#      Cl = 2e-12 from 0.3 MPa) delivers what the relief valve (cracking at a drop of 20.6 MPa, band 0.5 MPa,
#      20 mm2) passes plus the actuator's Qp; the accumulator takes nothing
PRE='BEGIN { mil5606(40, 0.005); Qth = 10e-6*3000/60 }
  function qrel(p) { return qm(p, 0.3e6, 1e-12 + 20e-6*sclamp((p - 0.3e6 - 20.6e6)/0.5e6, 0.02)) }
  function pop(qd,   a, b, m, i) { a = 20e6; b = 22e6; for (i = 0; i < 200; i++) { m = (a + b)/2; if (Qth - 2e-12*(m - 0.3e6) > qrel(m) + qd) a = m; else b = m }; return m }'
expect_near supply.static_pump_flow "$(g pump.Q2)" "$(calc "$PRE"' BEGIN { print Qth - 2e-12*('"$(g pump.p2)"' - 0.3e6) }')" 1e-12
expect_near supply.static_balance "$(g pump.Q2)" "$(calc "BEGIN { print $(g relief.Q) + $(g e.Qp) }")" 1e-9
expect_near supply.static_pressure "$(g pump.p2)" "$(calc "$PRE"' BEGIN { print pop('"$(g e.Qp)"') }')" 1e-10
expect_true supply.static_accumulator_still "($(g acc.Q1))^2 < 1e-24"
expect_true supply.static_line_drop "$(g pump.p2) > $(g e.pp) && $(g pump.p2) - $(g e.pp) < 0.05e6"

# ---- a static task of the whole (tests/e2e/aileron/supplied.nut: its 86 unknowns solved together, not through the
#      transient's equilibrium start): the same laws, Qp = Qt, the transient's static start by a second method, and
#      the ideal supply's static plan at its pp, pt and fi needs no torque (|T| below 1e-9 of the holding torque TS)
SS=$TEST_OUT/supplied_static.csv
run_task tests/e2e/aileron/supplied.nut supplied_static || echo "FAIL supply.static_task.runs: $(head -3 $TEST_OUT/supplied_static.err)"
h() { csv_get "$SS" "$1"; }
expect_near supply.static_task.pump_flow "$(h pump.Q2)" "$(calc "$PRE"' BEGIN { print Qth - 2e-12*('"$(h pump.p2)"' - 0.3e6) }')" 1e-12
expect_near supply.static_task.balance "$(h pump.Q2)" "$(calc "BEGIN { print $(h relief.Q) + $(h e.Qp) }")" 1e-9
expect_near supply.static_task.pressure "$(h pump.p2)" "$(calc "$PRE"' BEGIN { print pop('"$(h e.Qp)"') }')" 1e-10
expect_near supply.static_task.Qp_is_Qt "$(h e.Qp)" "$(h e.Qt)" 1e-9
expect_true supply.static_task.accumulator_still "($(h acc.Q1))^2 < 1e-24"
expect_near supply.static_task.fi_is_transient_start "$(h e.fi)" "$(g e.fi)" 1e-8
"$NUTC" run tests/e2e/aileron/checks.nut -t static_point >$TEST_OUT/ts.csv 2>/dev/null
"$NUTC" run tests/e2e/aileron/checks.nut -t static_point -p fi="$(h e.fi)" -p pp="$(h e.pp)" -p pt="$(h e.pt)" >$TEST_OUT/ideal_at.csv 2>$TEST_OUT/ideal_at.err
expect_true supply.static_task.ideal_static_point "$(awk -v t="$(csv_get $TEST_OUT/ideal_at.csv T)" -v ts="$(csv_get $TEST_OUT/ts.csv T)" -v re="$NUM_RE" 'BEGIN { if (t !~ re || ts !~ re) print 1; else printf "%.3g", (t < 0 ? -t : t)/(ts < 0 ? -ts : ts) }') <= 1e-9"
echo "supply: static task: fi = $(h e.fi) rad (the transient's start $(g e.fi)), pp = $(h e.pp), pt = $(h e.pt) Pa; the ideal supply's static plan there needs $(csv_get $TEST_OUT/ideal_at.csv T) N*m"

# ---- the position step: the same 1 V command as step_fi, the supply in the loop.  The largest difference of fi
#      from the ideal supply's, over 0.5 s, below 1.5 % of the final angle; at 0.5 s within 0.1 %
cmp=$(calc 'FNR == 1 { next } FILENAME == ideal { f[FNR] = $2; next }
  { d = $2 - f[FNR]; if (d < 0) d = -d; if (d > m) { m = d; tm = $1 }; last = $2; lf = f[FNR]; if (!pmin || $3 < pmin) pmin = $3; if ($4 > ptmax) ptmax = $4; n++ }
  END { print m, tm, last, lf, pmin, ptmax, n }' ideal="$I" "$I" "$S")
set -- $cmp
echo "supply: fi differs from the ideal supply's by at most $1 rad (at t = $2 s); at 0.5 s $3 against $4 rad; pp down to $5 Pa, pt up to $6 Pa"
expect_true supply.rows "$7 == 50001"
expect_true supply.step_within_bound "$1 < 0.015*$4"
expect_near supply.step_final "$3" "$4" 1e-3
# the supply matters: the pressure at the actuator dips and the return pressure rises while the piston accelerates
expect_true supply.pressure_dips "$5 < 20e6 && $6 > 1e6"
