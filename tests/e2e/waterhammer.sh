# The water hammer in a long pressure line (examples/waterhammer/waterhammer.nut: 5 MPa, 20 m of 10 mm steel
# tube in 20 segments, HLP46 at 40 degC without air, a valve passing 14 L/min shut in 2 ms) against the
# closed forms of the wave: the steady flow through the line's laminar resistance and the valve (by
# bisection), the wave speed c = sqrt(Ee/rho) with 1/Ee = 1/E(p) + 1/Ewall from the liquid's law, the
# reflection's return at 2L/c, Joukowsky's jump rho*c*v0; and the frequency-dependent friction damping the
# ringing more than the steady friction (Zielke, "Frequency-dependent friction in transient pipe flow", 1968); the
# same with Skydrol.
. tests/lib.sh
W=examples/waterhammer/waterhammer.nut
for t in hammer hammer_steady hammer_skydrol; do
  "$NUTC" run $W -t $t -o $TEST_OUT/wh_$t.csv >/dev/null 2>$TEST_OUT/wh_$t.err || echo "FAIL waterhammer.$t.runs: $(head -3 $TEST_OUT/wh_$t.err)"
done
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f tests/e2e/library/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
at() { awk -F, -v t="$2" -v col="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
  ($1 - t)^2 < 1e-12 { print $c; exit }' $TEST_OUT/wh_$1.csv; }
BASE='BEGIN { hlp46(40, 0); ps = 5e6; L = 20; d = 10e-3; N = 20; Ew = 3e10; A0 = 4e-6; Ap = PI*d^2/4 }
  # the line at a steady flow Q: each segment drops 150*l*nu*rho/(pi*d^4)*Q (Line, laminar, lambda = 0) at its
  # mean pressure; the pressure at the valve
  function pend(Q,   p, pn, i, k) { p = ps; for (i = 0; i < N; i++) { pn = p; for (k = 0; k < 30; k++) pn = p - 150*(L/N)*mu(0.5*(p + pn))/(PI*d^4)*Q; p = pn }; return p }
  # the flow at which the valve (Cd = 0.62, sharp) passes what the line delivers
  function qv(pa, A) { return 0.62*A*sqrt(2/rho(0.5*pa))*pa/(pa^2 + (0.5*rho(0.5*pa)*(10*nu(0.5*pa)*PI*sqrt(4*A/PI)/(4*0.62*A))^2)^2)^0.25 }
  function qsteady(   a, b, m, i) { a = 0; b = 1e-3; for (i = 0; i < 100; i++) { m = (a + b)/2; if (qv(pend(m), sqrt(A0^2 + 1e-28)) > m) a = m; else b = m }; return m }
  # the wave speed at pressure p: the liquid and the wall in series
  function cw(p) { return sqrt(1/(1/E(p) + 1/Ew)/rho(p)) }'
Q0=$(calc "$BASE"' BEGIN { print qsteady() }')
expect_near waterhammer.steady_flow "$(at hammer 0.3 valve.Q)" "$Q0" 1e-3
expect_near waterhammer.steady_pressure "$(at hammer 0.3 pv)" "$(calc "$BASE"' BEGIN { print pend('"$Q0"') }')" 1e-3
expect_near waterhammer.probe_E "$(at hammer 0.3 probe.E)" "$(calc "$BASE"' BEGIN { print E(ps) }')" 1e-9
# the jump when the valve has shut, over the 20 ms after it (the last segments ring at their cut-off, ~0.5 kHz):
# Joukowsky's rho*c*v0 (rho and c at the mean of the pressures before and after) plus the line packing of the
# friction's gradient the front travels into (Wylie & Streeter, "Fluid transients"): (dpf/L)*c*t/2 after the
# closure's middle, here at the window's mean t = 11.1 ms -- the line with steady friction; with the
# frequency-dependent friction the decelerating column adds its unsteady drop: up to 15 % more
rise() { awk -F, 'NR > 1 && $1 >= 0.3021 && $1 <= 0.3221 { s += $2; n++ } NR > 1 && ($1 - 0.3)^2 < 1e-12 { p0 = $2 } END { print s/n - p0 }' $TEST_OUT/wh_$1.csv; }
p0=$(at hammer_steady 0.3 pv); r=$(rise hammer_steady)
dpj=$(calc "$BASE"' BEGIN { pm = '"$p0"' + '"$r"'/2; print rho(pm)*cw(pm)*'"$Q0"'/Ap + (ps - '"$p0"')/L*cw(pm)*0.0111/2 }')
expect_near waterhammer.joukowsky_and_packing "$r" "$dpj" 0.01
rfd=$(rise hammer)
expect_true waterhammer.joukowsky_fd "$rfd > $dpj && $rfd < 1.15*$dpj"
# the expansion wave back from the supply: the valve's pressure falls through the middle of its jump at
# 2L/c after the closure's middle (c at the mean pressure of the line, 6 MPa); the frequency-dependent
# friction rounds the front and delays its middle (within 10 %)
for t in hammer_steady hammer; do
  p0=$(at $t 0.3 pv); p1=$(at $t 0.3021 pv)
  tf=$(awk -F, -v m="$(calc "BEGIN { print ($p0 + $p1)/2 }")" 'NR > 1 && $1 > 0.31 && $2 < m { print $1; exit }' $TEST_OUT/wh_$t.csv)
  tol=0.02; [ $t = hammer ] && tol=0.1
  expect_near waterhammer.round_trip_$t "$(calc "BEGIN { print $tf - 0.301 }")" "$(calc "$BASE"' BEGIN { print 2*L/cw(6e6) }')" $tol
done
# the ringing that is left at 0.45 ... 0.5 s: smaller with the frequency-dependent friction
amp() { awk -F, 'NR > 1 && $1 >= 0.45 { if (mx == "" || $2 > mx) mx = $2; if (mn == "" || $2 < mn) mn = $2 } END { print mx - mn }' $TEST_OUT/wh_$1.csv; }
afd=$(amp hammer); ast=$(amp hammer_steady)
expect_true waterhammer.fd_friction_damps_more "$afd < 0.8*$ast"
# ---- the same line filled with Skydrol (steady friction): its steady flow, its jump and its round trip
SK=$(printf '%s' "$BASE" | sed 's/hlp46(40, 0)/skydrol(40, 0)/')
Q0=$(calc "$SK"' BEGIN { print qsteady() }')
expect_near waterhammer.skydrol_steady_flow "$(at hammer_skydrol 0.3 valve.Q)" "$Q0" 1e-3
expect_near waterhammer.skydrol_probe_rho "$(at hammer_skydrol 0.3 probe.rho)" "$(calc "$SK"' BEGIN { print rho(ps) }')" 1e-9
p0=$(at hammer_skydrol 0.3 pv); r=$(rise hammer_skydrol)
expect_near waterhammer.skydrol_joukowsky_and_packing "$r" "$(calc "$SK"' BEGIN { pm = '"$p0"' + '"$r"'/2; print rho(pm)*cw(pm)*'"$Q0"'/Ap + (ps - '"$p0"')/L*cw(pm)*0.0111/2 }')" 0.01
p1=$(at hammer_skydrol 0.3021 pv)
tf=$(awk -F, -v m="$(calc "BEGIN { print ($p0 + $p1)/2 }")" 'NR > 1 && $1 > 0.31 && $2 < m { print $1; exit }' $TEST_OUT/wh_hammer_skydrol.csv)
expect_near waterhammer.skydrol_round_trip "$(calc "BEGIN { print $tf - 0.301 }")" "$(calc "$SK"' BEGIN { print 2*L/cw(6e6) }')" 0.02
