# The solenoid on 24 V (examples/coil/coil.nut: reverse-polarity diode, 0.5 Ohm cable, 100 uF buffer, coil
# 0.2 H / 24 Ohm) against its circuit worked out here: the holding points by the diode's law inverted
# (bisection), the inrush at t = 0, and the switching-on transient integrated a second way (RK4 in awk,
# 2 us steps, the diode solved by Newton at every stage).
. tests/lib.sh
K=examples/coil/coil.nut
for t in switch_on hold hold_current; do
  "$NUTC" run $K -t $t -o $TEST_OUT/coil_$t.csv >/dev/null 2>$TEST_OUT/coil_$t.err || echo "FAIL coil.$t.runs: $(head -3 $TEST_OUT/coil_$t.err)"
done
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f tests/e2e/classes/liquid.awk -f tests/e2e/library/fp.awk -f "$TEST_OUT/calc.awk" "$@"; }
at() { awk -F, -v t="$2" -v col="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
  ($1 - t)^2 < 1e-16 { print $c; exit }' $TEST_OUT/coil_$1.csv; }
D='# the diode (Uf = 0.7 V, Ron = 0.05 Ohm, Goff = 1e-9 S, knee 0.02 V): its current at a voltage, its voltage at a current
  function softplus(x, e) { return (x > 0 ? x : 0) + e*log(1 + exp(-(x > 0 ? x : -x)/e)) }
  function idiode(u) { return softplus(u - 0.7, 0.02)/0.05 + 1e-9*u }
  function udiode(i,   a, b, m, k) { a = -1; b = 30; for (k = 0; k < 200; k++) { m = (a + b)/2; if (idiode(m) < i) a = m; else b = m }; return m }
  # the current through diode and cable from 24 V into a node at u: 0.5*i + udiode(i) = 24 - u
  function iin(u,   a, b, m, k) { a = 0; b = 100; for (k = 0; k < 200; k++) { m = (a + b)/2; if (0.5*m + udiode(m) < 24 - u) a = m; else b = m }; return m }
  # Newton on the same balance from a guess (RK4 below): f(ud) = ud + 0.5*idiode(ud) - (24 - u)
  function iin_n(u, ud,   k, f, df, x) { for (k = 0; k < 30; k++) { x = (ud - 0.7)/0.02; f = ud + 0.5*idiode(ud) - (24 - u)
      df = 1 + 0.5*((x > 40 ? 1 : exp(x)/(1 + exp(x)))/0.05 + 1e-9); ud -= f/df }; UD = ud; return idiode(ud) }'
# ---- holding at 24 V: the coil's current where the drops add up to the supply; the connector's voltage
I=$(calc "$D"' BEGIN { a = 0; b = 2; for (k = 0; k < 200; k++) { m = (a + b)/2; if (24.5*m + udiode(m) < 24) a = m; else b = m }; print m }')
expect_near coil.hold_current "$(csv_get $TEST_OUT/coil_hold.csv coil.I)" "$I" 1e-9
expect_near coil.hold_connector "$(csv_get $TEST_OUT/coil_hold.csv node.U1)" "$(calc "BEGIN { print 24*$I }")" 1e-9
# ---- a current-regulated amplifier at 0.8 A: it must give 0.8*(24 + 0.5) V plus the diode's drop at 0.8 A
expect_near coil.current_source_voltage "$(csv_get $TEST_OUT/coil_hold_current.csv supply.U2)" "$(calc "$D"' BEGIN { print 0.8*24.5 + udiode(0.8) }')" 1e-9
expect_near coil.current_source_connector "$(csv_get $TEST_OUT/coil_hold_current.csv node.U1)" 19.2 1e-12
# ---- switching on: the buffer empty, the whole supply less the diode drives the inrush through the cable
expect_near coil.inrush "$(at switch_on 0 guard.I)" "$(calc "$D"' BEGIN { print iin(0) }')" 1e-9
# the transient, RK4 on C*duc/dt = iin(uc) - I, L*dI/dt = uc - 24*I; compared at 0.1, 1, 10 and 50 ms
REF=$(calc "$D"' function f(uc, I) { DU = (iin_n(uc, UD) - I)/100e-6; DI = (uc - 24*I)/0.2 }
  BEGIN { uc = 0; I = 0; UD = 20; h = 2e-6; n = 0; split("50 500 5000 25000", want, " "); w = 1
    for (k = 1; k <= 25000; k++) {
      f(uc, I); a1 = DU; b1 = DI; f(uc + h/2*a1, I + h/2*b1); a2 = DU; b2 = DI
      f(uc + h/2*a2, I + h/2*b2); a3 = DU; b3 = DI; f(uc + h*a3, I + h*b3); a4 = DU; b4 = DI
      uc += h/6*(a1 + 2*a2 + 2*a3 + a4); I += h/6*(b1 + 2*b2 + 2*b3 + b4)
      if (k == want[w]) { printf "%.17g %.17g ", uc, I; w++ } } }')
set -- $REF
for t in 1e-4 1e-3 1e-2 5e-2; do
  expect_near coil.switch_on_uc_$t "$(at switch_on $t buffer.uc)" "$1" 1e-6
  expect_near coil.switch_on_I_$t "$(at switch_on $t coil.I)" "$2" 1e-6
  shift 2
done
