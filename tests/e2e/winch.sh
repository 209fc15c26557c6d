# The hoist winch (examples/winch/winch.nut: a case-drained 16 cm3/rev pump at 1500 rpm, a 20 MPa relief valve,
# a hose, a case-drained 50 cm3/rev motor, an elastic shaft, a 20:1 gearbox, a 0.15 m drum with bearing
# friction, windage and a pressure-released brake, the rope over a two-part reeving to a 1000 kg hook) against
# the units' laws (pumps.nut, Wilson's losses) and the drive train's balance worked out here: the hoisting
# speed from the flows, the pressure from the torques, the case pressure behind its restriction, the
# stall against the top limit (static), the relief valve's pressure at the stall.
. tests/lib.sh
H=examples/winch/winch.nut
for t in hoist stall; do
  "$NUTC" run $H -t $t -o $TEST_OUT/winch_$t.csv >/dev/null 2>$TEST_OUT/winch_$t.err || echo "FAIL winch.$t.runs: $(head -3 $TEST_OUT/winch_$t.err)"
done
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f tests/e2e/library/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
at() { awk -F, -v t="$1" -v col="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
  ($1 - t)^2 < 1e-10 { print $c; exit }' $TEST_OUT/winch_hoist.csv; }
st() { csv_get $TEST_OUT/winch_stall.csv $1; }
BASE='BEGIN { hlp46(50, 0.005); omp = 1500*2*PI/60; Vp = 16e-6; Vm = 50e-6; Cl = 1e-12; Cep = 0.5e-12; Cem = 1e-12
  i = 20; r = 0.15; m = 1000; g = 9.80665; Ao = PI*1e-3^2/4 }
  # the case drain restriction (a sharp orifice, Re_cr = 10): the case pressure pD where it passes Ce*(p - pD)
  function qor(dp,   rr, pcr) { rr = rho(0.5*dp); pcr = 0.5*rr*(10*nu(0.5*dp)*PI*1e-3/(4*0.62*Ao))^2; return 0.62*Ao*sqrt(2/rr)*dp/(dp^2 + pcr^2)^0.25 }
  function pcase(p,   a, b, c, k) { a = 0; b = p; for (k = 0; k < 200; k++) { c = (a + b)/2; if (qor(c) < Cem*(p - c)) a = c; else b = c }; return c }
  # the pump delivers its ideal flow less its internal and case leakage; the relief valve (20 MPa, 1 MPa band)
  function qpump(p) { return Vp*omp/(2*PI) - (Cl + Cep)*p }
  function qrel(p) { return qm(p, 0, 1e-12 + 10e-6*sclamp((p - 20e6)/1e6, 0.02)) }
  # the motor: its ideal flow is what enters less its internal leakage and its case drain
  function ommotor(p) { return 2*PI*(qpump(p) - qrel(p) - Cl*p - Cem*(p - pcase(p)))/Vm }
  # the drum: the rope (m*g/2 on r), the bearings (Stribeck: 20 N*m, breakaway 26 N*m at 0.05 rad/s), the
  # windage 5 N*m*s/rad, the brake (3000 N*m while the pressure is below 2 MPa, free from 3 MPa, smooth)
  function tdrum(om, p,   vS) { vS = 0.05*sqrt(2); return r*m*g/2 + sqrt(2*exp(1))*6*exp(-(om/vS)^2)*om/vS + 20*tanh(om/0.005) + 5*om + 3000*(1 - sclamp((p - 2e6)/1e6, 0.02))*tanh(om/0.01) }
  # the motor gives its ideal torque less Wilson losses (0.5 N*m + 4 % of the ideal, 2e-3 N*m*s/rad)
  function tmotor(p, om) { return Vm*p/(2*PI) - (0.5 + 0.04*sqrt((Vm*p/(2*PI))^2 + 1e-6))*tanh(om) - 2e-3*om }
  # steady hoisting: the pressure where the motor carries the drum at the speed the flows give
  function phoist(   a, b, c, k, om) { a = 1e6; b = 19e6; for (k = 0; k < 200; k++) { c = (a + b)/2; om = ommotor(c); if (tmotor(c, om) < tdrum(om/i, c)/i) a = c; else b = c }; return c }'
# ---- hoisting at a steady speed (t = 2 s)
P=$(calc "$BASE"' BEGIN { print phoist() }')
expect_near winch.hoist_pressure "$(at 2 hose.p)" "$P" 1e-4
expect_near winch.hoist_speed "$(at 2 hook.v)" "$(calc "$BASE"' BEGIN { print r*ommotor('"$P"')/i/2 }')" 1e-4
expect_near winch.case_pressure "$(at 2 motor.pD)" "$(calc "$BASE"' BEGIN { print pcase('"$P"') }')" 1e-4
expect_near winch.rope_stretch "$(at 2 stretch.dx)" "$(calc "$BASE"' BEGIN { print m*g/2/1e6 }')" 1e-5
# the shackle in tension: the play taken up, the contact (1e8 N/m, corners smoothed over b/10) and the weak
# stiffness inside the play (1e6 N/m) carry the rope's force (BacklashLaw, inverted by bisection)
expect_near winch.shackle_contact "$(at 2 shackle.dx)" "$(calc "$BASE"' function dz(x) { return x + 0.5*(sqrt((x - 1e-3)^2 + 4e-8) - sqrt((x + 1e-3)^2 + 4e-8)) }
  BEGIN { a = 0; b = 0.01; for (k = 0; k < 200; k++) { c = (a + b)/2; if (1e6*c + 1e8*dz(c) < m*g/2) a = c; else b = c }; print c }')" 1e-6
expect_near winch.shaft_twist "$(at 2 shaft.dfi)" "$(calc "$BASE"' BEGIN { p = '"$P"'; print tmotor(p, ommotor(p))/2e4 }')" 1e-4
expect_true winch.brake_released "$(at 2 brake.s) > 0.999 && $(at 2 relief.Q) < 1e-8"
# ---- stalled against the top limit (static): the relief valve takes what the pump gives less the motor's
#      leakage; the motor's ideal torque (no losses at rest: tanh(0) = 0), through the gearbox and the drum
#      onto the rope and the reeving, pulls the hook block onto its limit with 2*i*Tm/r - m*g
PS=$(calc "$BASE"' BEGIN { a = 19e6; b = 22e6; for (k = 0; k < 200; k++) { c = (a + b)/2; if (qrel(c) < qpump(c) - Cl*c - Cem*(c - pcase(c))) a = c; else b = c }; print c }')
expect_near winch.stall_pressure "$(st hose.p)" "$PS" 1e-9
expect_near winch.stall_torque "$(st motor.Tm)" "$(calc "$BASE"' BEGIN { print Vm*'"$PS"'/(2*PI) }')" 1e-9
expect_near winch.stall_limit_force "$(st hook.Fst)" "$(calc "$BASE"' BEGIN { print 2*i*Vm*'"$PS"'/(2*PI)/r - m*g }')" 1e-9
# ---- and the hoist ends there: at t = 4 s the relief pressure within 1e-3 of the static stall's
expect_near winch.hoist_ends_stalled "$(at 4 hose.p)" "$PS" 1e-3
# ---- the pump's start (t = 0.05 s) into the supply block (Volume3, 0.3 L) and the hose (Elastance, 0.4 L), the
#      motor held by its brake: the pressure rises as the oil's compressibility (its air, at low pressure) takes
#      the pump's flow less the leakage, and the motor turns as far as its torque twists the shaft against the
#      held drum (once its torque passes its 0.5 N*m friction, at 65 kPa: a compliance (Vm/2pi)^2*0.96/c, 0.4 %
#      of the oil's at 1 MPa) -- RK4 in awk on dp/dt = (qpump - Cl*p - Ce*p - qrel)/(0.7e-3/E(p) + that) (the
#      motor's case pressure, a few kPa, and the drum's creep against the brake left out: 1e-4 of the flow)
RK=$(calc "$BASE"' function f(p) { return (qpump(p) - Cl*p - Cem*p - qrel(p))/(0.7e-3/E(p) + (p > 0.5*2*PI/(0.96*Vm) ? 0.96*(Vm/(2*PI))^2/2e4 : 0)) }
  BEGIN { p = '"$(at 0.05 hose.p)"'; h = 1e-6; for (k = 1; k <= 9000; k++) { a = f(p); b = f(p + h/2*a); c = f(p + h/2*b); d = f(p + h*c)
    p += h/6*(a + 2*b + 2*c + d); if (k == 5000) printf "%.17g ", p }; print p }')
set -- $RK
expect_near winch.start_compressibility_5ms "$(at 0.055 hose.p)" "$1" 1e-3
expect_near winch.start_compressibility_9ms "$(at 0.059 hose.p)" "$2" 1e-3
