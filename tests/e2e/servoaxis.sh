# The electro-hydraulic servo axis (examples/servoaxis/servoaxis.nut: a 4/3 servo valve on 21 MPa, a 50/36
# cylinder (seal friction rising with the pressures) moving a 200 kg slide on a compliant mount against Stribeck friction; a joystick velocity command
# through a progressive curve, an acceleration limit and an integrator; the position back through a linkage
# with play, a transducer and a filter; a dead band, a lead-lag, a scheduled gain, an amplifier).  Each link of
# the loop against its closed form, and the following error at a steady ramp against the valve's and the
# cylinder's laws solved here by bisection (tests/e2e/classes/liquid.awk, tests/e2e/library/fp.awk).
. tests/lib.sh
S=examples/servoaxis/servoaxis.nut
for t in track creep wave; do
  "$NUTC" run $S -t $t -o $TEST_OUT/servoaxis_$t.csv >/dev/null 2>$TEST_OUT/servoaxis_$t.err || echo "FAIL servoaxis.$t.runs: $(head -3 $TEST_OUT/servoaxis_$t.err)"
done
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f tests/e2e/library/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
# at TASK T COLUMN: a column in the row at time T (dt = 1 ms)
at() { awk -F, -v t="$2" -v col="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
  ($1 - t)^2 < 1e-10 { print $c; exit }' $TEST_OUT/servoaxis_$1.csv; }
BASE='BEGIN { hlp46(50, 0.005); ps = 21e6; w = 0.03; xmax = 0.4e-3; ex = 0.1e-6; AA = PI*0.05^2/4; AB = PI*(0.05^2 - 0.036^2)/4
  kp = 35; bdz = 0.1e-3; Fc = 300; vb = 0.005 }
  function edge(pa, pb, x) { return qm(pa, pb, 1e-12 + w*sp(x, ex)) }
  # the cylinder steady at v: the chambers take AA*v and give AB*v (plus the leakage 1e-14*(pA - pB))
  function QA(pA, xv) { return edge(ps, pA, xv) - edge(pA, 0, -xv) }
  function QB(pB, xv) { return edge(pB, 0, xv) - edge(ps, pB, -xv) }
  function solveA(xv, qq,   a, b, m, i) { a = -1e5; b = ps; for (i = 0; i < 100; i++) { m = (a + b)/2; if (QA(m, xv) > qq) a = m; else b = m }; return m }
  function solveB(xv, qq,   a, b, m, i) { a = 0; b = ps + 1e5; for (i = 0; i < 100; i++) { m = (a + b)/2; if (QB(m, xv) < qq) a = m; else b = m }; return m }
  # the slide steady: the mount passes the friction (Stribeck, breakaway 1.3 Fc at 5 mm/s) and the drag 2e4*v
  function Ffr(v,   vS) { vS = vb*sqrt(2); return sqrt(2*exp(1))*0.3*Fc*exp(-(v/vS)^2)*v/vS + Fc*tanh(v/(vb/10)) + 2e4*v }
  # the seals (SealFriction): Stribeck on the Coulomb level 100 N + 1e-5 m2*(pA + pB), no breakaway peak (fbr = 1), Coulomb velocity 2 mm/s
  function Fseal(v, pA, pB,   vS, Fs) { vS = 0.02*sqrt(2); Fs = 100 + 1e-5*(pA + pB); return sqrt(2*exp(1))*(1 - 1)*Fs*exp(-(v/vS)^2)*v/vS + Fs*tanh(v/0.002) }
  function pres(xv, v,   k) { pB = 0; for (k = 0; k < 4; k++) { pA = solveA(xv, AA*v + 1e-14*(pA - pB)); pB = solveB(xv, AB*v + 1e-14*(pA - pB)) } return AA*pA - AB*pB - 500*v - Fseal(v, pA, pB) - Ffr(v) }
  # the opening that carries the slide at v (pA, pB left behind)
  function opening(v,   a, b, m, i) { a = (v > 0) ? 0 : -xmax; b = (v > 0) ? xmax : 0
    for (i = 0; i < 100; i++) { m = (a + b)/2; if (pres(m, v) < 0) a = m; else b = m }; pres(m, v); return m }
  # the spool steady at xs = xmax*u, shifted by its stroke limit; the amplifier (rated current 1) smooth at 1
  function uof(xv,   a, b, m, i) { a = -1; b = 1; for (i = 0; i < 100; i++) { m = (a + b)/2; if (xmax*(2*sclamp((m + 1)/2, 0.01) - 1) < xv) a = m; else b = m }; return m }
  function ampin(y,   a, b, m, i) { a = -0.99; b = 0.99; for (i = 0; i < 100; i++) { m = (a + b)/2; if (smin(smax(m, -1, 1e-3), 1, 1e-3) < y) a = m; else b = m }; return m }
  # the gain schedule: bilinear on (0, 0.15, 0.3) m x (-20, 0, 20) MPa
  function lin(u, a, b) { return (u - a)/(b - a) }
  function sched(x, pL,   s, t, za, zb) { if (x < 0.15) { s = lin(x, 0, 0.15); za = 0.8; zb = 1.0 } else { s = lin(x, 0.15, 0.3); za = 1.0; zb = 1.2 }
    t = (pL < 0) ? lin(pL, -20e6, 0) - 1 : lin(pL, 0, 20e6); return za + (zb - za)*s + 0.1*t }'

# ---- the command: the joystick curve (Lookup5 by hand: the lever at 1 and at 0.5 sits on a breakpoint, where
#      the smoothing takes e/2 of the segment) through the 1 m/s2 limit into the integrator:
#      x0 + V^2/2 + V*(t - V) for t past the corner, less the limiter's lag r*T^2/2 = 5e-7 m, through the
#      stroke window (its smooth corners leave 1e-8/(4*distance) m)
CURVE='function seg(u, a, b, ya, yb) { return (yb - ya)*sclamp((u - a)/(b - a), 1e-3) }
  function window(u) { return smin(smax(u, 0.02, 1e-4), 0.28, 1e-4) }
  function curve(u) { return -0.1 + seg(u, -1, -0.5, -0.1, -0.025) + seg(u, -0.5, 0, -0.025, 0) + seg(u, 0, 0.5, 0, 0.025) + seg(u, 0.5, 1, 0.025, 0.1) }'
expect_near servoaxis.command_full "$(at track 0.9 window.y)" "$(calc "$CURVE"' BEGIN { V = curve(1); print window(0.05 + V*V/2 + V*(0.9 - V) - 5e-7) }')" 1e-6
expect_near servoaxis.command_knee "$(at creep 1 window.y)" "$(calc "$CURVE"' BEGIN { V = curve(0.5); print window(0.05 + V*V/2 + V*(1 - V) - 5e-7) }')" 1e-6
# the wave: 0.4*sin(2 pi t) on the curve's first segments (0.05 m/s per unit, no corner inside), the limiter a first-order lag of
# T = 1 ms on it, integrated: A/(1 + (wT)^2)*((1 - cos wt)/w - T sin wt + w T^2 (1 - exp(-t/T)))
for t in 0.25 1.5; do
  expect_near servoaxis.command_wave_$t "$(at wave $t window.y)" "$(calc "$CURVE"' BEGIN { A = 0.02; w = 2*PI; T = 1e-3; t = '$t'
    print window(0.05 + A/(1 + (w*T)^2)*((1 - cos(w*t))/w - T*sin(w*t) + w*T*T*(1 - exp(-t/T)))) }')" 1e-6
done
# ---- the feedback: the play's half width and the lags of the linkage (1 ms), the transducer (2*zeta/omega)
#      and the filter (1 ms) at the slide's speed, out and in
for r in "track 0.9" "track 1.9" "creep 1"; do
  set -- $r; v=$(at $1 $2 slide.v)
  expect_near servoaxis.feedback_$1_$2 "$(calc 'BEGIN { print '"$(at $1 $2 cyl.x) - $(at $1 $2 filter.y)"' }')" "$(calc 'BEGIN { v = '$v'; s = (v > 0) ? 1 : -1
    print s*0.25e-3 + (1e-3 + 1.4/(2*PI*300) + 1e-3)*v }')" 2e-3
done
# ---- the loop at a steady ramp: the valve's opening the slide's speed needs (bisection over the edges and the
#      forces), its pressures; the error that opens it through the amplifier, the scheduled gain and the dead
#      band (the lead-lag passes a constant; its drift with the schedule is 0.2 %)
for r in "track 0.9" "track 1.9" "creep 1"; do
  set -- $r; v=$(at $1 $2 slide.v)
  ref=$(calc "$BASE"' BEGIN { xv = opening('$v'); print xv, pA, pB }')
  set -- $1 $2 $ref
  expect_near servoaxis.opening_$1_$2 "$(at $1 $2 valve.xv)" "$3" 2e-3
  expect_near servoaxis.pressure_A_$1_$2 "$(at $1 $2 cyl.pA)" "$4" 2e-3
  expect_near servoaxis.pressure_B_$1_$2 "$(at $1 $2 cyl.pB)" "$5" 2e-3
  expect_near servoaxis.error_$1_$2 "$(at $1 $2 err.y)" "$(calc "$BASE"' BEGIN { u = ampin(uof('$3')); z = sched('"$(at $1 $2 filter.y)"', '$4' - AB/AA*'$5')
    e = u/(kp*z); print e + (e > 0 ? bdz : -bdz) }')" 5e-3
done
