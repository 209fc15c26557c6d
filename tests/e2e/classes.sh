# Knowledge base (classes/) end to end: each element against a closed form or
# a published figure, computed here with awk (tests/e2e/classes/liquid.awk
# holds the liquid laws of PHYSICS.md), never copied from nutc's output.
. tests/lib.sh
D=tests/e2e/classes
# calc PROGRAM [CSV...]: awk with the liquid laws, full precision, fields split at commas
calc() { printf '%s\n' "$1" >"$TEST_OUT/calc.awk"; shift; awk -F, -v OFMT=%.17g -f $D/liquid.awk -f "$TEST_OUT/calc.awk" "$@"; }
get() { csv_get "$TEST_OUT/$1.csv" "$2" "${3:-1}"; }
# form NAME PLAN-FILE INSTANCE LETTER: the plan names the form the instance took
form() {
  if grep -q "^  $3: $4 " "$2"; then echo "PASS $1"; else echo "FAIL $1: '$3: $4' not in $2"; sed -n '/multi-port/,$p' "$2"; fi
}

# ---- one resistor in four contexts (LaminarResistance, l = 0.01, d = 0.5 mm, HLP22 at 40 degC, 0.5 % air)
L='l = 0.01; d = 0.5e-3; hlp22(40, 0.005)'
for t in y z g h; do
  "$NUTC" plan $D/resistor.nut -t $t >"$TEST_OUT/resistor_$t.plan" 2>&1
  run_task $D/resistor.nut $t
done
form resistor.form_Y "$TEST_OUT/resistor_y.plan" '(root)' Y
form resistor.form_Z "$TEST_OUT/resistor_z.plan" '(root)' Z
form resistor.form_G "$TEST_OUT/resistor_g.plan" '(root)' G
form resistor.form_H "$TEST_OUT/resistor_h.plan" '(root)' H
# Y: Q = (p1 - p2)/RL(pm)
expect_near resistor.Y_Q "$(get y Q)" "$(calc "BEGIN { $L; print (10e6 - 4e6)/rlam(10e6, 4e6, l, d) }")" 1e-12
expect_near resistor.Y_RL "$(get y RL)" "$(calc "BEGIN { $L; print rlam(10e6, 4e6, l, d) }")" 1e-12
# Z: the mean pressure where rl = RL (bisection; rl grows with p), the drop RL*Q about it
expect_near resistor.Z_p1 "$(get z p1)" "$(calc "BEGIN { $L; a = 0; b = 30e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (rlam(m, m, l, d) < 1.5e11) a = m; else b = m }
  print m + 1.5e11*2e-5/2 }")" 1e-9
expect_near resistor.Z_p2 "$(get z p2)" "$(calc "BEGIN { $L; a = 0; b = 30e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (rlam(m, m, l, d) < 1.5e11) a = m; else b = m }
  print m - 1.5e11*2e-5/2 }")" 1e-9
# G: p2 with p1 - p2 = rl((p1 + p2)/2)*Q (bisection: the left side falls faster than the right)
expect_near resistor.G_p2 "$(get g p2)" "$(calc "BEGIN { $L; a = 0; b = 10e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (10e6 - m > rlam(10e6, m, l, d)*2e-5) a = m; else b = m }
  print m }")" 1e-12
# H: p1 with p1 - p2 = rl((p1 + p2)/2)*Q
expect_near resistor.H_p1 "$(get h p1)" "$(calc "BEGIN { $L; a = 4e6; b = 30e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (m - 4e6 < rlam(m, 4e6, l, d)*2e-5) a = m; else b = m }
  print m }")" 1e-12

# ---- sharp orifice (d = 1 mm, Cd = 0.62, Re_cr = 10), regularised through dp = 0:
#      Q = Cd*A*sqrt(2/rho)*dp/(dp^2 + pcr^2)^(1/4), pcr = rho/2*(Re_cr*nu*pi*d/(4*Cd*A))^2 at the mean pressure
O='BEGIN { d = 1e-3; Cd = 0.62; Re = 10; A = PI*d^2/4; hlp22(40, 0.005) }
   function pcr(pa, pb,   pm) { pm = (pa + pb)/2; return rho(pm)/2*(Re*nu(pm)*PI*d/(4*Cd*A))^2 }
   function qor(pa, pb,   dp) { dp = pa - pb; return Cd*A*sqrt(2/rho((pa + pb)/2))*dp/(dp^2 + pcr(pa, pb)^2)^0.25 }'
for t in flow reverse through slope inverse; do run_task $D/orifice.nut $t; done
expect_near orifice.Q "$(get flow Q)" "$(calc "$O"' BEGIN { print qor(21e6, 0.3e6) }')" 1e-12
expect_near orifice.Q2_equals_Q "$(get flow Q2)" "$(get flow Q)" 0
expect_near orifice.pcr "$(get flow pcr)" "$(calc "$O"' BEGIN { print pcr(21e6, 0.3e6) }')" 1e-12
expect_near orifice.rho_mean "$(get flow rho)" "$(calc "$O"' BEGIN { print rho(10.65e6) }')" 1e-13
# far above pcr the law is the turbulent one, Q = Cd*A*sqrt(2*dp/rho) (relative difference (pcr/dp)^2/4 ~ 5e-12)
expect_near orifice.turbulent "$(get flow Q)" "$(calc "$O"' BEGIN { print Cd*A*sqrt(2*(21e6 - 0.3e6)/rho(10.65e6)) }')" 1e-10
expect_near orifice.odd "$(get reverse Q)" "$(calc "BEGIN { print -$(get flow Q) }")" 1e-15
expect_near orifice.inverse_G "$(get inverse p1)" "$(calc "$O"' BEGIN { a = 0.3e6; b = 100e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (qor(m, 0.3e6) < 1e-4) a = m; else b = m }; print m }')" 1e-12
# through dp = 0: Q(0) = 0, the slope there Cd*A*sqrt(2/rho)/sqrt(pcr), the same on both sides
expect_near orifice.zero_at_zero "$(get slope Q 2)" 0 0 1e-30
s0=$(calc "$O"' BEGIN { print Cd*A*sqrt(2/rho(1e6))/sqrt(pcr(1e6, 1e6)) }')
expect_near orifice.slope_left "$(calc 'NR == 2 { q = $2; p = $1 } NR == 3 { print ($2 - q)/($1 - p) }' $TEST_OUT/slope.csv)" "$s0" 1e-6
expect_near orifice.slope_right "$(calc 'NR == 3 { q = $2; p = $1 } NR == 4 { print ($2 - q)/($1 - p) }' $TEST_OUT/slope.csv)" "$s0" 1e-6
# the sweep over +-6 pcr: every point on the closed form; every step's slope positive (no jump back),
# at most the slope at 0 (no jump up), rising to dp = 0 and falling after it (one smooth hump)
expect_near orifice.sweep_closed_form "$(calc "$O"' NR > 1 { e = ($2 - qor($1, 1e6))/(Cd*A*sqrt(2/rho(1e6))*sqrt(320)); if (e < 0) e = -e; if (e > m) m = e } END { print m }' $TEST_OUT/through.csv)" 0 0 1e-12
calc 'NR > 2 { k = ($2 - q)/($1 - p); n++
              if (k <= 0) bad = bad " nonpositive at " $1
              if (k > s0*(1 + 1e-4)) bad = bad " above the slope at 0 at " $1
              if (n > 1 && $1 <= 1e6 && k < kp) bad = bad " falls before 0 at " $1
              if (n > 1 && $1 > 1e6 + 5 && k > kp) bad = bad " rises after 0 at " $1
              if (k > kmax) kmax = k; kp = k }
     NR > 1 { q = $2; p = $1 }
     END { if (bad == "" && n == 128) print "PASS orifice.sweep_smooth (max slope " kmax/s0 " of the slope at 0)"
           else print "FAIL orifice.sweep_smooth:" bad " (" n " steps)" }' s0="$s0" $TEST_OUT/through.csv

# ---- servo slit (tests/e2e/classes/slit.awk: the class's law written out), overlapped vs open
S="$(cat $D/slit.awk)"
for t in leak leak2 leak_half open open4 edge; do run_task $D/slit.nut $t; done
expect_near slit.leak_law "$(get leak Q)" "$(calc "$S"' BEGIN { ecc = 0.5; print qs(1.5e6, 0.5e6, -200e-6) }')" 1e-12
expect_near slit.overlap_length "$(get leak L)" 203e-6 1e-5   # + re^2/(4*203 um) = 1.2 nm of edge rounding
expect_near slit.gap_is_clearance "$(get leak a)" 6e-6 1e-6
# PHYSICS.md's annular gap leakage Q = w*cr^3/(12*mu*L)*(1 + 1.5*ecc^2)*dp (w: the port width the
# leakage crosses): within 3 % at 203 um overlap (the rest is the entrance resistance in series) ...
ql='function qleak(L) { return w*cr^3*(1 + 1.5*0.5^2)/(12*mu(1e6)*L)*1e6 }'
expect_near slit.leak_vs_gap_formula "$(get leak Q)" "$(calc "$S $ql"' BEGIN { print qleak(203e-6) }')" 0.03
# ... and approaching it as the overlap grows: the shortfall halves when the overlap doubles
expect_near slit.leak_converges "$(calc "$S $ql"' BEGIN { print (1 - '"$(get leak Q)"'/qleak(203e-6))/(1 - '"$(get leak_half Q)"'/qleak(103e-6)) }')" 0.5 0.02
expect_near slit.leak_linear_in_dp "$(calc "BEGIN { print $(get leak2 Q)/$(get leak Q) }")" 2 0.005
# open: the orifice law Q = Cd*w*x*sqrt(2*dp/rho) within 1 %, Q ~ sqrt(dp)
expect_near slit.open_law "$(get open Q)" "$(calc "$S"' BEGIN { print qs(10.3e6, 0.3e6, 200e-6) }')" 1e-12
expect_near slit.open_vs_orifice "$(get open Q)" "$(calc "$S"' BEGIN { print Cd*w*197e-6*sqrt(2*10e6/rho(5.3e6)) }')" 0.01
expect_near slit.open_sqrt_dp "$(calc "BEGIN { print $(get open Q)/$(get open4 Q) }")" 2 0.01   # 2.0098: the edge's laminar part, 0.3 % at 10 MPa, 0.6 % at 2.5
# flow force: the jet momentum law, and PHYSICS.md's 2*Cd*Cv*w*x*dp*cos 69 deg (~0.43*w*x*dp), closing
expect_near slit.flow_force_law "$(get open Fz)" "$(calc "$S"' BEGIN { print fz(10.3e6, 0.3e6, 200e-6) }')" 1e-12
expect_near slit.flow_force_2CdCv "$(get open Fz)" "$(calc "$S"' BEGIN { print -2*Cd*Cv*cos(th)*w*197e-6*10e6 }')" 0.02
expect_near slit.flow_force_043 "$(get open Fz)" "$(calc "$S"' BEGIN { print -0.43*w*197e-6*10e6 }')" 0.03
# across the edge: on the law at every point, rising with z, no step larger than at the open end
calc "$S"' NR > 1 { e = ($2 - qs(10.3e6, 0.3e6, $1))/qs(10.3e6, 0.3e6, $1); if (e < 0) e = -e; if (e > m) m = e
                   if (NR > 2) { dq = $2 - q; if (dq <= 0) bad = bad " falls at " $1; if (dq > dmax) dmax = dq }
                   q = $2; n++ }
     END { last = qs(10.3e6, 0.3e6, 33e-6) - qs(10.3e6, 0.3e6, 32.5e-6)
           if (m < 1e-12 && bad == "" && n == 121 && dmax <= last*(1 + 1e-9)) print "PASS slit.edge_continuous"
           else print "FAIL slit.edge_continuous: max rel error " m ", " n " points," bad ", largest step " dmax " vs " last }' $TEST_OUT/edge.csv

# ---- tee coupling IE: Q1 = Q2 + Q3, one pressure at its three ports
run_task $D/tee.nut alone
expect_near tee.alone_Q1 "$(get alone Q1)" 2e-5 1e-15
expect_near tee.alone_p2 "$(get alone p2)" 7e6 0
expect_near tee.alone_p3 "$(get alone p3)" 7e6 0
run_task $D/tee.nut net
expect_near tee.net_balance "$(get net ie.Q1)" "$(calc "BEGIN { print $(get net ie.Q2) + $(get net ie.Q3) }")" 1e-14
expect_near tee.net_p2 "$(get net ie.p2)" "$(get net ie.p1)" 0
expect_near tee.net_p3 "$(get net ie.p3)" "$(get net ie.p1)" 0
# the node pressure where the three laminar flows balance (bisection; the net outflow rises with p)
T='BEGIN { hlp22(40, 0.005) }
   function qr(pa, pb, l, d) { return (pa - pb)/rlam(pa, pb, l, d) }
   function net(p) { return qr(21e6, p, 0.01, 0.5e-3) - qr(p, 0.3e6, 0.02, 0.5e-3) - qr(p, 5e6, 0.03, 0.6e-3) }
   function node(   a, b, m, i) { a = 0.3e6; b = 21e6; for (i = 0; i < 200; i++) { m = (a + b)/2; if (net(m) > 0) a = m; else b = m }; return m }'
expect_near tee.net_pressure "$(get net ie.p1)" "$(calc "$T"' BEGIN { print node() }')" 1e-12
expect_near tee.net_Q2 "$(get net ie.Q2)" "$(calc "$T"' BEGIN { p = node(); print qr(p, 0.3e6, 0.02, 0.5e-3) }')" 1e-10
expect_near tee.net_Q3 "$(get net ie.Q3)" "$(calc "$T"' BEGIN { p = node(); print qr(p, 5e6, 0.03, 0.6e-3) }')" 1e-10

# ---- liquids (PHYSICS.md): E, rho, nu at known pressures, temperatures and air contents
F=$D/fluids.nut
for t in dry_low dry air_low air air5 hlp46 mil5606 skydrol rho15; do run_task $F $t; done
# liqcheck NAME TASK LIQUID T AIR KAPPA: every row of the task's sweep on the laws, to 1e-13
liqcheck() {
  calc 'NR == 1 { oil(name, T0, a0); kappa = k0 }
        NR > 1 { n++; chk($2, E($1)); chk($3, rho($1)); chk($4, nu($1)) }
        function chk(x, y,   e) { e = (x - y)/y; if (e < 0) e = -e; if (!(x ~ NUMRE) || e > m) m = x ~ NUMRE ? e : 1 }
        END { if (n > 0 && m <= 1e-13) print "PASS " tn; else print "FAIL " tn ": largest relative error " m " over " n " rows" }' \
    tn="$1" name="$3" T0="$4" a0="$5" k0="$6" NUMRE="$NUM_RE" "$TEST_OUT/$2.csv"
}
liqcheck liquid.hlp22_dry_low dry_low HLP22 40 0 1
liqcheck liquid.hlp22_dry dry HLP22 40 0 1
liqcheck liquid.hlp22_air_low air_low HLP22 40 0.005 1
liqcheck liquid.hlp22_air air HLP22 40 0.005 1
liqcheck liquid.hlp22_air5_adiabatic_cold air5 HLP22 0 0.05 1.4
liqcheck liquid.hlp46_60C hlp46 HLP46 60 0.005 1
liqcheck liquid.mil5606_cold mil5606 MIL5606 -20 0.005 1
liqcheck liquid.skydrol_80C skydrol Skydrol 80 0.005 1
# published figures: HLP22 at 40 degC, no air, atmospheric: E = Bf = 1.64 GPa (PHYSICS.md, 18.4e8 at 20 degC
# less 0.1e8 per K); at 35 MPa E = Bf + Af*p = 1.64e9 + 12*35e6; density 870 at 15 degC
expect_near liquid.E_bulk_40C "$(get dry E 1)" 1.64e9 1e-14
expect_near liquid.E_bulk_35MPa "$(get dry E -1)" 2.06e9 1e-14
expect_near liquid.rho15 "$(get rho15 rho)" 870 1e-15
# undissolved air: the bulk modulus collapses near atmospheric pressure (0.5 % air: E/Ef = 1/(1 + Ef*0.005/1e5)
# ~ 1.2 %) and recovers under pressure (> 99 % at 21 MPa); it rises monotonically with p from the vacuum clamp
expect_near liquid.air_drop_at_0 "$(calc "BEGIN { print $(get air_low E 2)/$(get dry_low E 2) }")" "$(calc 'BEGIN { print 1/(1 + 1.64e9*0.005/1e5) }')" 1e-12
expect_true liquid.air_drop_below_2pc "$(get air_low E 2)/$(get dry_low E 2) < 0.02"
expect_true liquid.air_recovers_35MPa "$(get air E -1)/$(get dry E -1) > 0.999"
calc 'FNR > 2 && !($2 > e) { bad = bad " " $1 } { e = $2 }
      END { if (bad == "") print "PASS liquid.air_E_rises"; else print "FAIL liquid.air_E_rises: not above the previous at" bad }' \
  "$TEST_OUT/air_low.csv" "$TEST_OUT/air.csv"
# the vacuum clamp: below -0.9e5 Pa (gauge) E stays at its value at -0.9e5
expect_near liquid.vacuum_clamp "$(get air_low E 1)" "$(calc 'BEGIN { hlp22(40, 0.005); print E(-0.9e5) }')" 1e-13
# Walther (ASTM D341) through the two datasheet points: exactly the fitted values there
for w in hlp22:22:4.3 hlp46:46:6.8 mil5606:14.1:5.3 skydrol:10.8:3.9; do
  n=${w%%:*}; a=${w#*:}; a=${a%%:*}; b=${w##*:}
  run_task $F w_${n}_a; run_task $F w_${n}_b
  expect_near walther.${n}_a "$(get w_${n}_a nu)" "${a}e-6" 1e-13
  expect_near walther.${n}_b "$(get w_${n}_b nu)" "${b}e-6" 1e-13
done
# MIL-PRF-5606 limits (PHYSICS.md): nu(40 degC) >= 13.2 cSt, nu(100 degC) >= 4.9 cSt
expect_true walther.mil5606_meets_spec "$(get w_mil5606_a nu) >= 13.2e-6 && $(get w_mil5606_b nu) >= 4.9e-6"

# ---- friction: the smooth Stribeck law of PHYSICS.md,
#      F = sqrt(2e)*(Fbrk - Fc)*exp(-(v/vSt)^2)*v/vSt + Fc*tanh(v/vCoul) + f*v, vSt = vbrk*sqrt(2), vCoul = vbrk/10
R='function tanh(x,   e) { if (x < 0) return -tanh(-x); e = exp(-2*x); return (1 - e)/(1 + e) }
   function strib(v, Fc, Fbrk, vbrk, f,   vSt) { vSt = vbrk*sqrt(2)
     return sqrt(2*exp(1))*(Fbrk - Fc)*exp(-(v/vSt)^2)*v/vSt + Fc*tanh(v/(vbrk/10)) + f*v }'
# rowcheck NAME CSV COLUMN EXPR-OF-x RTOL ATOL: every row's COLUMN (x = first column) against EXPR
rowcheck() {
  calc "$R $B"' FNR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
     { x = $1; y = '"$4"'; e = $c - y; if (e < 0) e = -e; lim = rt*(y < 0 ? -y : y) + at
       if (!($c ~ NUMRE) || e > lim) bad = bad sprintf(" [%s: %s, want %.17g]", $1, $c, y); n++ }
     END { if (bad == "" && n > 0) print "PASS " tn; else print "FAIL " tn ":" bad }' \
    tn="$1" col="$3" rt="$5" at="${6:-0}" NUMRE="$NUM_RE" "$2"
}
B=
for t in stribeck breakaway rot_stribeck seal backlash backlash_smooth backlash_inverse contact_damping rot_backlash; do run_task $D/friction.nut $t; done
rowcheck friction.stribeck $TEST_OUT/stribeck.csv F1 'strib(x, 100, 130, 0.01, 50)' 1e-13 1e-12
expect_near friction.peak_is_breakaway "$(get breakaway F1)" "$(calc "$R"' BEGIN { print 130 - 100*(1 - tanh(10)) }')" 1e-13
expect_near friction.peak_near_Fbrk "$(get breakaway F1)" 130 1e-8
expect_near friction.zero_at_rest "$(get stribeck F1 11)" 0 0 1e-12
expect_near friction.coulomb_plus_viscous "$(get stribeck F1 -1)" "$(calc 'BEGIN { print 100 + 50*0.05 }')" 1e-3
rowcheck friction.rot_stribeck $TEST_OUT/rot_stribeck.csv T1 'strib(x, 10, 15, 0.1, 2)' 1e-13 1e-12
expect_near friction.seal_Fc "$(get seal Fc)" 250 1e-14
rowcheck friction.seal_law $TEST_OUT/seal.csv F 'strib(x, 250, 1.3*250, 5e-3, 0)' 1e-13 1e-12

# ---- backlash: with the smoothing small (eps = b/1000, no stiffness in the play), no force inside +-b/2
#      and the contact law c*(|x| - b/2)*sign(x) outside, to 0.01 N of the 1000 N scale (corners skipped)
B='function ideal(x, b, c) { if (x > b/2) return c*(x - b/2); if (x < -b/2) return c*(x + b/2); return 0 }
   function near_corner(x, b, h) { return (x - b/2)^2 < h^2 || (x + b/2)^2 < h^2 }'
calc "$B"' NR > 1 && !near_corner($1, 1e-4, 2e-6) { n++; e = $2 - ideal($1, 1e-4, 1e7); if (e < 0) e = -e; if (e > m) m = e; if ($1^2 < 2.5e-9) ni++ }
  END { if (n == 29 && ni == 9 && m < 0.01) print "PASS backlash.dead_zone_and_contact (" ni " points in the play, largest deviation " m " N)"
        else print "FAIL backlash.dead_zone_and_contact: " n " points, largest deviation " m " N" }' $TEST_OUT/backlash.csv
# the default smoothing on its law: F = cgap*x + c*dz(x), dz(x) = x + (sqrt((x - b/2)^2 + eps^2) - sqrt((x + b/2)^2 + eps^2))/2
B='function dz(x, b, eps) { return x + 0.5*(sqrt((x - b/2)^2 + eps^2) - sqrt((x + b/2)^2 + eps^2)) }
   function law(x) { return 1e5*x + 1e7*dz(x, 1e-4, 1e-5) }'
rowcheck backlash.smoothed_law $TEST_OUT/backlash_smooth.csv F1 'law(x)' 1e-12 1e-9
expect_near backlash.inverse "$(get backlash_inverse dx)" "$(calc "$B"' BEGIN { a = -1e-3; b = 0
  for (i = 0; i < 200; i++) { m = (a + b)/2; if (law(m) < -300) a = m; else b = m }; print m }')" 1e-12
# contact damping adds d*v in contact, and the contact never pulls: F = max(c*(x - b/2) + d*v, 0)
B='function push(v) { f = 1e7*(0.08e-3 - 0.05e-3) + 1e4*v; return f > 0 ? f : 0 }'
rowcheck backlash.damping_never_pulls $TEST_OUT/contact_damping.csv F 'push(x)' 0 0.01
B='function ideal(x, b, c) { if (x > b/2) return c*(x - b/2); if (x < -b/2) return c*(x + b/2); return 0 }'
rowcheck backlash.torsion $TEST_OUT/rot_backlash.csv T1 'ideal(x, 1e-3, 1e6)' 0 0.01

# ---- line (PHYSICS.md): p1 - p2 = RL*Q + RT*Q*|Q| + L*der(Q), RL = 2*75*l*nu*rho/(pi*d^4),
#      RT = 8*rho*(zeta + lambda*l/d)/(pi^2*d^4), L = 4*rho*l/(pi*d^2); l = 1 m, d = 8 mm, zeta 1.5, lambda 0.04
P='BEGIN { hlp22(40, 0.005); l = 1; d = 8e-3 }
   function RL(pm) { return 150*l*nu(pm)*rho(pm)/(PI*d^4) }
   function RT(pm, z, la) { return 8*rho(pm)*(z + la*l/d)/(PI^2*d^4) }
   function qline(pa, pb,   a, b, dp) { dp = pa - pb; a = RT((pa + pb)/2, 1.5, 0.04); b = RL((pa + pb)/2)
     if (dp < 0) return -qline(pb, pa); return (sqrt(b^2 + 4*a*dp) - b)/(2*a) }'
for t in forward reverse given_flow rise; do run_task $D/line.nut $t; done
expect_near line.RL "$(get forward RL)" "$(calc "$P"' BEGIN { print RL(5e6) }')" 1e-13
expect_near line.RT "$(get forward RT)" "$(calc "$P"' BEGIN { print RT(5e6, 1.5, 0.04) }')" 1e-13
expect_near line.L "$(get forward L)" "$(calc "$P"' BEGIN { print 4*rho(5e6)*l/(PI*d^2) }')" 1e-13
expect_near line.steady_Q "$(get forward Q)" "$(calc "$P"' BEGIN { print qline(5.5e6, 4.5e6) }')" 1e-12
expect_near line.steady_reverse "$(get reverse Q)" "$(calc "$P"' BEGIN { print qline(4.5e6, 5.5e6) }')" 1e-12
# H form: p1 = p2 + RL*Q + RT*Q^2 with RL, RT at the mean pressure (bisection on p1)
expect_near line.given_flow "$(get given_flow p1)" "$(calc "$P"' BEGIN { a = 0.3e6; b = 30e6
  for (i = 0; i < 200; i++) { m = (a + b)/2; pm = (m + 0.3e6)/2; if (m - 0.3e6 < RL(pm)*5e-4 + RT(pm, 1.5, 0.04)*25e-8) a = m; else b = m }; print m }')" 1e-12
# the inertance: laminar only, Q(t) = dp/RL*(1 - exp(-RL*t/L)) from rest (RK4, dt = tau/670)
calc "$P"' NR > 1 { t = $1; q = 0.2e6/RL(5e6)*(1 - exp(-RL(5e6)*t/(4*rho(5e6)*l/(PI*d^2)))); e = $2 - q; if (e < 0) e = -e; if (e > m) m = e; n++ }
  END { if (n == 201 && m < 1e-10*0.2e6/RL(5e6)) print "PASS line.inertance_rise"
        else print "FAIL line.inertance_rise: largest error " m " over " n " rows" }' $TEST_OUT/rise.csv

# ---- cylinder + mass + two chamber elastances: the hydraulic natural frequency
#      w_h = sqrt((A^2*E/m)*(1/VA + 1/VB)) (PHYSICS.md), E at the operating pressure (HLP22, 40 degC,
#      0.5 % air; the chambers' wall modulus 1e15 Pa in series), m = piston 8 kg + load 177/0.155^2 kg,
#      VA, VB = V0 +- A*x0.  Measured: the period between the first and the last zero crossing of the
#      velocity over 12 periods (linear interpolation; RK4 at 660 steps per period).
run_task $D/cylinder.nut ring
"$NUTC" plan $D/cylinder.nut -t ring >"$TEST_OUT/cylinder.plan" 2>&1
form cylinder.chamber_1_Z "$TEST_OUT/cylinder.plan" cha Z
form cylinder.chamber_2_Z "$TEST_OUT/cylinder.plan" chb Z
H='BEGIN { hlp22(40, 0.005); A = 5.71e-3; V0 = 0.17*A*0.12 + A*0.06; VA = V0 + A*0.02; VB = V0 - A*0.02; m = 8 + 177/0.155^2
           d = 2e3/2; peq = 10.65e6 + d*(VA - VB)/(VA + VB)   # where dp = 0: chamber 1 expands, chamber 2 is compressed
           wh = sqrt(A^2/(1/E(peq) + 1/1e15)/m*(1/VA + 1/VB)) }'
measured=$(calc 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
  { t = $1; y = $c
    if (FNR > 2 && ((yp < 0 && y >= 0) || (yp > 0 && y <= 0))) { tc = tp + (t - tp)*yp/(yp - y); if (!n++) first = tc; last = tc }
    if (y > vmax) vmax = y
    tp = t; yp = y }
  END { if (n >= 20) print 2*(last - first)/(n - 1), vmax }' col=pis.vpi "$TEST_OUT/ring.csv")
Th=$(calc "$H"' BEGIN { print 2*PI/wh }')
expect_near cylinder.period_1pc "${measured% *}" "$Th" 0.01
expect_near cylinder.period_1e-4 "${measured% *}" "$Th" 1e-4
echo "  (measured period ${measured% *} s, closed form $Th s)"
# the velocity amplitude of m*dv/dt = A*dp, dp = dp0*cos(w*t): A*dp0/(m*w)
expect_near cylinder.amplitude "${measured#* }" "$(calc "$H"' BEGIN { print A*2e3/(m*wh) }')" 1e-3

# ---- signals as classes (signals.nut): each beside the built-in of its name, at every output time,
#      and against its closed form; chosen by class choice to push a mass
G=$D/disturbances.nut
for t in all pushed_rk4 pushed_cvode ramped; do run_task $G $t; done
calc 'NR > 1 { n++; for (i = 2; i < 14; i += 2) if ($i != $(i + 1)) bad = bad " " $1 ":" i }
      END { if (n == 81 && bad == "") print "PASS signals.same_as_builtins"; else print "FAIL signals.same_as_builtins: rows " n bad }' $TEST_OUT/all.csv
B='function ramp(t) { return t < 0.2 ? -1 : t < 0.6 ? -1 + 3*(t - 0.2)/0.4 : 2 }
   function pulse(t,   k) { if (t < 0.1) return 0.5; k = int((t - 0.1)/0.2); if (0.1 + (k + 1)*0.2 - t <= 1e-12*0.2) k++
                            return t < 0.1 + k*0.2 + 0.05 ? 4 : 0.5 }   # edges at the times t_on + k*period (+ width), as computed
   function table(t) { return t < 0.1 ? 20*t : t < 0.3 ? 2 - 15*(t - 0.1) : -1 }'
rowcheck signals.step $TEST_OUT/all.csv st.y 'x < 0.25 ? 1 : 3' 0
rowcheck signals.ramp $TEST_OUT/all.csv ra.y 'ramp(x)' 1e-14 1e-15
rowcheck signals.sine $TEST_OUT/all.csv si.y '1 + 2*sin(2*PI*3*x + 0.5)' 1e-14 1e-14
rowcheck signals.pulse $TEST_OUT/all.csv pu.y 'pulse(x)' 0
rowcheck signals.single_pulse $TEST_OUT/all.csv one.y '(x >= 0.3 && x < 0.5 - 1e-9) ? 2 : 0' 0
rowcheck signals.table_subclass $TEST_OUT/all.csv tb.y 'table(x)' 1e-14 1e-15
rowcheck signals.constant $TEST_OUT/all.csv co.y '7' 0
# a 4 N pulse of 0.1 s from t = 0.0123 on 2 kg: v = 2*(t - 0.0123) while it lasts, 0.2 m/s after
expect_near signals.pulse_located_rk4 "$(get pushed_rk4 body.v 2)" "$(calc 'BEGIN { print 2*(0.05 - 0.0123) }')" 1e-12
expect_near signals.pulse_area_rk4 "$(get pushed_rk4 body.v -1)" 0.2 1e-12
expect_near signals.pulse_area_cvode "$(get pushed_cvode body.v -1)" 0.2 1e-8
rowcheck signals.ramp_force $TEST_OUT/ramped.csv body.v 'x < 0.3 ? 5*x^2 : 0.45 + 3*(x - 0.3)' 1e-12 1e-15

# ---- crank (r = 0.155 m, L0 = 0.45 m): xr = l(fic) - L0, l = sqrt((L0 + r*sin f)^2 + (r*cos f - r)^2);
#      vr = kvr*omc with kvr = dxr/dfic (central differences of the swept stroke), TFr*omc = Fr*vr
#      (virtual work), kvr(0) = r (the lever arm at mid stroke)
M=$D/mechanism.nut
for t in crank pilot_null pilot_h q5; do run_task $M $t; done
B='function xr(f) { return sqrt((0.45 + 0.155*sin(f))^2 + (0.155*cos(f) - 0.155)^2) - 0.45 }'
rowcheck crank.stroke $TEST_OUT/crank.csv xr 'xr(x)' 1e-12 1e-15
calc 'NR > 1 { f[NR] = $1; x[NR] = $2; v[NR] = $3; tq[NR] = $4; n = NR }
      END { for (i = 3; i < n; i++) { d = (x[i + 1] - x[i - 1])/(f[i + 1] - f[i - 1]); e = (v[i] - d)/d; if (e < 0) e = -e; if (e > m) m = e
                                       w = (tq[i] - 1000*v[i])/tq[i]; if (w < 0) w = -w; if (w > mw) mw = w }
            if (m < 1e-4 && mw < 1e-14) print "PASS crank.kvr_is_dxr_dfic (largest difference " m ", the O(h^2) of the differences; power balance " mw + 0 ")"
            else print "FAIL crank.kvr_is_dxr_dfic: largest relative difference " m ", power balance " mw + 0 }' $TEST_OUT/crank.csv
expect_near crank.lever_at_mid "$(get crank vr 31)" 0.155 1e-12

# ---- pilot stage: each end pressure where its inlet orifice (d0 = sqrt(4*Cdf*DN*xf0/Cdo), Cdo 0.8) passes
#      what its nozzle (curtain pi*DN*xg, Cdf 0.6) does; at null both at (ps + pt)/2 up to the densities
#      at the two orifices' mean pressures; Fhd = AN*(pa - pb)
N='BEGIN { hlp22(40, 0.005); DN = 0.4e-3; xf0 = 50.7e-6; d0 = sqrt(4*0.6*DN*xf0/0.8); eg = 0.2e-6; Re = 10 }
   function q(pa, pb, Cd, A, dh,   pm, dp, pcr) { pm = (pa + pb)/2; dp = pa - pb
     pcr = rho(pm)/2*(Re*nu(pm)*PI*dh/(4*Cd*A))^2; return Cd*A*sqrt(2/rho(pm))*dp/(dp^2 + pcr^2)^0.25 }
   function xg(g) { return 0.5*(g + sqrt(g^2 + eg^2)) }
   function side(gap,   a, b, m, i) { a = 0.3e6; b = 21e6
     for (i = 0; i < 200; i++) { m = (a + b)/2; if (q(21e6, m, 0.8, PI*d0^2/4, d0) > q(m, 0.3e6, 0.6, PI*DN*xg(gap), 2*xg(gap))) a = m; else b = m }
     return m }'
expect_near pilot.null_pa "$(get pilot_null pa)" "$(calc "$N"' BEGIN { print side(xf0) }')" 1e-12
expect_near pilot.null_symmetric "$(get pilot_null pb)" "$(get pilot_null pa)" 0
expect_near pilot.null_half_supply "$(get pilot_null pa)" 10.65e6 0.005
expect_near pilot.null_no_jet_force "$(get pilot_null Fhd)" 0 0 1e-12
expect_near pilot.null_flow "$(get pilot_null Q1)" "$(calc "$N"' BEGIN { p = side(xf0); print 2*q(21e6, p, 0.8, PI*d0^2/4, d0) }')" 1e-10
expect_near pilot.null_continuity "$(get pilot_null Q2)" "$(get pilot_null Q1)" 1e-12
# h = 5 um closes nozzle b (gap xf0 - h) and opens a (xf0 + h): pb up, pa down, the jet force restoring
expect_near pilot.h_pa "$(get pilot_h pa)" "$(calc "$N"' BEGIN { print side(xf0 + 5e-6) }')" 1e-12
expect_near pilot.h_pb "$(get pilot_h pb)" "$(calc "$N"' BEGIN { print side(xf0 - 5e-6) }')" 1e-12
expect_near pilot.h_jet_force "$(get pilot_h Fhd)" "$(calc "$N"' BEGIN { print PI*DN^2/4*(side(xf0 + 5e-6) - side(xf0 - 5e-6)) }')" 1e-9
# the piston orifice Q5 (0.1 mm): ~0.05 L/min at 10 MPa, as its source says
expect_near piston_orifice.q5 "$(get q5 Q)" "$(calc 'BEGIN { hlp22(40, 0.005); print 0.62*PI*0.1e-3^2/4*sqrt(2*10e6/rho(10.3e6)) }')" 1e-6

# ---- docs/classes.md is what scripts/classes-doc.sh makes of the class files
sh scripts/classes-doc.sh - >"$TEST_OUT/classes.md"
if cmp -s "$TEST_OUT/classes.md" docs/classes.md; then echo "PASS classes.doc_generated"
else echo "FAIL classes.doc_generated: docs/classes.md differs from the class files: run sh scripts/classes-doc.sh"; diff docs/classes.md "$TEST_OUT/classes.md" | head -10; fi
