# The aileron EHPCS (examples/aileron/aileron.nut): the tasks of Table 1
# checked against each other and against hand formulas.  Tasks that ask
# other questions of the same classes are in tests/e2e/aileron/checks.nut.
# Every tolerance is stated where it is used; docs/aileron.md
# ("Validation") has the numbers these checks measured.
. tests/lib.sh
D=tests/e2e/aileron
M=examples/aileron/aileron.nut
C=$D/checks.nut
B=$TEST_OUT/aileron
mkdir -p "$B"

build() {  # build FILE TASK: the simulator $B/TASK
  if "$NUTC" build "$1" -t "$2" -o "$B/$2" >"$B/$2.build" 2>&1; then return 0; fi
  echo "FAIL aileron.build.$2: $(head -3 "$B/$2.build")"; return 1
}
sim() {  # sim TASK NAME [options]: run $B/TASK, CSV $B/NAME.csv, stderr $B/NAME.err
  t=$1; n=$2; shift 2
  "$B/$t" -o "$B/$n.csv" --plot /dev/null "$@" 2>"$B/$n.err" && return 0
  echo "FAIL aileron.run.$n: $(tail -2 "$B/$n.err")"; return 1
}
# every field of every data row is a finite number
finite() {
  awk -F, -v re="$NUM_RE" 'NR > 1 { for (i = 1; i <= NF; i++) if ($i !~ re) { bad++; if (!w) w = "row " NR " column " i ": " $i } }
    END { if (NR < 2) print "no rows"; else if (bad) print bad " not finite, first at " w; else print "ok" }' "$1"
}
# largest |a - b| over the rows of two CSVs with the same times, relative to
# the largest |a|, for column COL (by name)
maxrel() {  # maxrel A.csv B.csv COL
  awk -F, -v col="$3" 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
    NR == FNR { r[sprintf("%.9f", $1)] = $c; next }
    { k = sprintf("%.9f", $1); if (!(k in r)) next; n++
      d = $c - r[k]; if (d < 0) d = -d; if (d > w) w = d; a = r[k] < 0 ? -r[k] : r[k]; if (a > m) m = a }
    END { if (!n || !m) print "nan"; else printf "%.6g\n", w / m }' "$1" "$2"
}

# within NAME VALUE LO HI: LO < VALUE < HI, and VALUE is a number (a "nan"
# in expect_true would be an awk variable, 0)
within() {
  awk -v n="$1" -v a="$2" -v lo="$3" -v hi="$4" -v re="$NUM_RE" 'BEGIN {
    if (a ~ re && a + 0 > lo + 0 && a + 0 < hi + 0) print "PASS " n
    else printf "FAIL %s: got %s, want in (%s, %s)\n", n, a, lo, hi }'
}

# The liquid MIL5606 at 40 degC (classes/liquids.nut) and the parameters of
# AileronParams, written out again here for the hand formulas.
LIQ='function beta(p) { pc = p > -0.9e5 ? p : -0.9e5; return 1/(9*pc + 1.45e9) + 0.005*1e5/((pc + 1e5)^2) }
function rho(p) { return 872/(1 + 8e-4*25)*(1 + p*beta(p)) }
function nu(p) { pc = p > -0.9e5 ? p : -0.9e5; v = 14.1e-6*(1 + 1.5*0.005)*(1 + 3e-8*pc); return v < 2.5*14.1e-6 ? v : 2.5*14.1e-6 }
function orifice(p1, p2, Cd, A, dh,   pm, r, pcr, dp) { pm = 0.5*(p1 + p2); r = rho(pm); dp = p1 - p2
  pcr = 0.5*r*(10*nu(pm)*3.141592653589793*dh/(4*Cd*A))^2; return Cd*A*sqrt(2/r)*dp/(dp^2 + pcr^2)^0.25 }
function kvr(f,   r, L0) { r = 0.155; L0 = 0.45; return r*(L0*cos(f) + r*sin(f))/sqrt((L0 + r*sin(f))^2 + (r*cos(f) - r)^2) }'

for t in static_point hold steady_curve drive knock static_neg steady_neg valve_flow valve_pressure; do build $C $t; done
for t in static_sweep steady_sweep step_fi torque_om; do build $M $t; done

# ---- static (Table 1, row 1) against a transient held at its inputs -------
# static_point: fi = 0.02 rad held, Uin = 0 -> the holding torque TS.  hold:
# the load T = TS, Uin = 0, from rest, 12 s (CVODE): the surface must come
# to rest at fi = 0.02 and every other variable at its static value.  The
# slowest motion left is a 0.5 Hz creep of the servo (the pressure
# high-pass), 1e-7 of fi after 12 s: tolerance 1e-6.
sim static_point static_point
S=$B/static_point.csv
TS=$(csv_get $S T)
sim hold hold -p T="$TS"
H=$B/hold.csv
expect_near aileron.static_vs_transient.fi "$(csv_get $H fi -1)" 0.02 1e-6
echo "aileron: static TS = $TS N*m at fi = 0.02; held transient after 12 s: fi = $(csv_get $H fi -1), p1ch = $(csv_get $H p1ch -1) (static $(csv_get $S p1ch))"
for v in p1ch p2ch Qp xs zsp; do
  expect_near aileron.static_vs_transient.$v "$(csv_get $H $v -1)" "$(csv_get $S $v)" 1e-5
done

# ---- static balances --------------------------------------------------------
# No liquid leaves the system except through the return: the pilot flow
# (inlet orifices -> nozzles), the leakage of the four overlapped slits and
# the flow through the piston orifice Q5 (chamber 1 -> chamber 2) all end in
# the return, so Qp = Qt.  With every der = 0: Q1ch = Q5 = Q2ch (what enters
# chamber 1 leaves through the piston), Q5 = the orifice law at p1ch - p2ch
# (computed here), Qp = pilot + main stage, pilot in = pilot out.
expect_near aileron.static_balance.Qp_eq_Qt "$(csv_get $S Qt)" "$(csv_get $S Qp)" 1e-12
expect_near aileron.static_balance.Q1ch_eq_Q5 "$(csv_get $S Q1ch)" "$(csv_get $S pis.Q5)" 1e-12
expect_near aileron.static_balance.Q2ch_eq_Q5 "$(csv_get $S Q2ch)" "$(csv_get $S pis.Q5)" 1e-12
Q5=$(awk "$LIQ"' BEGIN { printf "%.17g", orifice('"$(csv_get $S p1ch)"', '"$(csv_get $S p2ch)"', 0.62, 3.141592653589793*0.1e-3^2/4, 0.1e-3) }')
expect_near aileron.static_balance.Q5_orifice_law "$(csv_get $S pis.Q5)" "$Q5" 1e-9
echo "aileron: static Qp = $(csv_get $S Qp), Qt = $(csv_get $S Qt), pilot $(csv_get $S nfsp.Q1nf), main stage $(csv_get $S rs.Qp), Q1ch = Q5 = $(csv_get $S pis.Q5) (orifice law $Q5) m3/s"
expect_near aileron.static_balance.Qp_parts "$(csv_get $S Qp)" "$(awk -v a="$(csv_get $S nfsp.Q1nf)" -v b="$(csv_get $S rs.Qp)" 'BEGIN { printf "%.17g", a + b }')" 1e-12
expect_near aileron.static_balance.pilot "$(csv_get $S nfsp.Q8nf)" "$(csv_get $S nfsp.Q1nf)" 1e-12
# ... and at every point of the static characteristic
sim static_sweep static_sweep
w=$(awk -F, 'NR > 1 { d = ($4 - $5)/$4; if (d < 0) d = -d; if (d > w) w = d } END { printf "%.3g", w }' $B/static_sweep.csv)
within aileron.static_balance.sweep_Qp_eq_Qt "$w" -1 1e-12

# ---- steady-state motion (Table 1, row 2) ----------------------------------
# steady_curve at the angle and command the transient reaches (fi, Uin given;
# continuation in om up to 0.05 rad/s).  Balances: the chamber flows minus
# the piston orifice are the piston's swept volume flow, Q1ch - Q5 = A1*vrel,
# Q2ch - Q5 = A2*vrel (chamber 2 shrinks), and vrel = kvr(fic)*om, the crank
# kinematics (computed here).
sim drive drive
R=$B/drive.csv
FI1=$(csv_get $R fi -1); U1=$(csv_get $R Uin -1)
sim steady_curve steady_curve -p fi="$FI1" -p Uin="$U1"
St=$B/steady_curve.csv
for c in 1 2; do
  got=$(awk -v q="$(csv_get $St Q${c}ch -1)" -v q5="$(csv_get $St pis.Q5 -1)" 'BEGIN { printf "%.17g", q - q5 }')
  expect_near aileron.steady_balance.Q${c}ch_swept "$got" "$(awk -v v="$(csv_get $St pis.vrel -1)" 'BEGIN { printf "%.17g", 5.71e-3*v }')" 1e-9
done
expect_near aileron.steady_balance.vrel_crank "$(csv_get $St pis.vrel -1)" "$(awk "$LIQ"' BEGIN { printf "%.17g", kvr('"$(csv_get $St cm.fic -1)"')*0.05 }')" 1e-9
expect_near aileron.steady_balance.Qp_eq_Qt "$(csv_get $St Qt -1)" "$(csv_get $St Qp -1)" 1e-10
# ... against the transient: drive moves the surface at om = 0.05 rad/s for
# 5 s with the command following the angle, Uin = 2 V + Ks*r*fi, so that the
# motion becomes steady.  Its torque at t1 is the steady torque at
# (fi(t1), Uin(t1)) up to the lag of a motion whose torque still falls by
# 0.5 kN*m/s (the hinge torque, the crank): 2 N*m of 15.3 kN*m.  Tolerance 3e-4.
# The supply flow also carries the oil compressed in chamber 1 while its
# pressure still rises at ~0.3 MPa/s, V/E*dp/dt ~ 1e-7 of 5.7e-5 m3/s:
# tolerance 5e-3.
expect_near aileron.steady_vs_transient.T "$(csv_get $R T -1)" "$(csv_get $St T -1)" 3e-4
expect_near aileron.steady_vs_transient.p1ch "$(csv_get $R p1ch -1)" "$(csv_get $St p1ch -1)" 3e-4
expect_near aileron.steady_vs_transient.Qp "$(csv_get $R Qp -1)" "$(csv_get $St Qp -1)" 5e-3
echo "aileron: at fi = $FI1, Uin = $U1, om = 0.05: transient T = $(csv_get $R T -1), steady T = $(csv_get $St T -1) N*m; Q1ch - Q5 = $(awk -v q="$(csv_get $St Q1ch -1)" -v q5="$(csv_get $St pis.Q5 -1)" 'BEGIN { printf "%.10g", q - q5 }'), A1*vrel = $(awk -v v="$(csv_get $St pis.vrel -1)" 'BEGIN { printf "%.10g", 5.71e-3*v }') m3/s"

# ---- transients that start at equilibrium (start = static) ---------------
# hold with no load and Uin = 0, 0.5 s by RK4 at dt = 1e-5 from the static
# point at t = 0 (--start static, as the aileron's transients start): nothing
# moves, fi stays within 1e-9 rad of where it starts, and the pump's flow is
# the tank's.  From the start values instead fi sags by more than 1 mrad.
# Where it starts is the static point by a second method: static_point at
# that fi (the static plan, not the ODE's equilibrium) needs no torque
# (|T| below 1e-9 of the holding torque TS at fi = 0.02).
sim hold still -p T=0 --start static --t1 0.5 --method rk4 --dt 1e-5
moved=$(awk -F, 'NR == 2 { f = $2 } NR > 1 { d = $2 - f; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.3g", m }' $B/still.csv)
within aileron.start_static.fi_holds "$moved" -1 1e-9
expect_near aileron.start_static.Qp_is_Qt "$(csv_get $B/still.csv Qp 1)" "$(csv_get $B/still.csv Qt 1)" 1e-9
sim hold sag -p T=0 --t1 0.5 --method rk4 --dt 1e-5
sagged=$(awk -F, 'NR == 2 { f = $2 } NR > 1 { d = $2 - f; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.3g", m }' $B/sag.csv)
within aileron.start_values.fi_sags "$sagged" 1e-3 1
FI0=$(csv_get $B/still.csv fi 1)
sim static_point static_at_rest -p fi="$FI0"
within aileron.start_static.is_static_point "$(awk -v t="$(csv_get $B/static_at_rest.csv T)" -v ts="$TS" 'BEGIN { printf "%.3g", (t < 0 ? -t : t)/(ts < 0 ? -ts : ts) }')" -1 1e-9
echo "aileron: start = static: fi = $FI0 rad moves by $moved rad over 0.5 s (from the start values: $sagged); static T there $(csv_get $B/static_at_rest.csv T) N*m"
# torque_om from its static start: om is given (0.02 rad/s * sin 4 pi t), so
# fi (der(fi) = om) cannot come to rest and keeps its start value 0, which a
# note says; the servo is at rest at t = 0: Qp = Qt, and the torque is the
# static plan's at fi = 0 less the surface's inertia (I = 177 kg*m2) times
# the given acceleration der(om)(0) = 0.02*2*pi*2 rad/s2 (Newton's second law)
sim torque_om tom --t1 0.001
expect_near aileron.torque_om.Qp_is_Qt "$(csv_get $B/tom.csv Qp 1)" "$(csv_get $B/tom.csv Qt 1)" 1e-9
expect_grep aileron.torque_om.note "torque_om: note: start = static: fi keeps its start value 0 (its derivative depends on no state: it cannot come to rest)" $B/tom.err
sim static_point static_fi0 -p fi=0
expect_near aileron.torque_om.T0 "$(csv_get $B/tom.csv T 1)" "$(awk -v ts="$(csv_get $B/static_fi0.csv T)" 'BEGIN { printf "%.17g", ts - 177*0.02*2*3.14159265358979324*2 }')" 1e-8
echo "aileron: torque_om at t = 0: T = $(csv_get $B/tom.csv T 1) N*m (static at fi = 0: $(csv_get $B/static_fi0.csv T)), Qp = $(csv_get $B/tom.csv Qp 1), Qt = $(csv_get $B/tom.csv Qt 1) m3/s"

# ---- the position step (Table 1, row 3): two-level, and halving dt --------
# step_fi with RK4 at dt = 1e-5 (the task) and 5e-6, over the first 0.25 s
# (rise and overshoot); RK4's error is O(dt^4): halving dt changes fi by
# ~1e-10 and the flows by ~1e-8 of their largest values.  Tolerance 1e-7.
sim step_fi mono --t1 0.25
sim step_fi half --t1 0.25 --dt 5e-6
for v in fi Qp Qt; do
  within aileron.halve_dt.$v "$(maxrel $B/mono.csv $B/half.csv $v)" -1 1e-7
done
echo "aileron: halving dt changes fi by $(maxrel $B/mono.csv $B/half.csv fi), Qp by $(maxrel $B/mono.csv $B/half.csv Qp) (relative to the largest value)"
# The paper's two-level method: each subsystem with its own RK4, the
# couplings by Wegstein iteration.  Agrees with the monolithic RK4 within
# 1e-6 of the largest fi at every row (the issue asks 1e-4; the coupling is
# second order in dt, 1.4e-8 at dt = 1e-5).  dt = 1e-5 is 97 points per period of the fastest
# coupled oscillation (1027 Hz, piston against cylinder body on the two oil
# springs): the paper's "no more than two iterations on average".
sim step_fi twolevel --t1 0.25 --method twolevel --stats
within aileron.twolevel_vs_monolithic.fi "$(maxrel $B/mono.csv $B/twolevel.csv fi)" -1 1e-6   # issue: 1e-4; second order: 1.4e-8
within aileron.twolevel_vs_monolithic.Qp "$(maxrel $B/mono.csv $B/twolevel.csv Qp)" -1 1e-5
mean=$(sed -n 's/.*mean \([0-9.]*\) iterations.*/\1/p' $B/twolevel.err)
within aileron.twolevel.at_most_two_iterations "$mean" 0.999 2.001
echo "aileron: two-level vs monolithic: fi $(maxrel $B/mono.csv $B/twolevel.csv fi), Qp $(maxrel $B/mono.csv $B/twolevel.csv Qp); mean $mean iterations per step"
# Before the command step (the first 0.01 s) the two-level coupling has
# nothing to follow when the states start at equilibrium; from the start
# values the servo first settles (measured: 6.03 against 1.88 iterations
# per step at dt = 1e-5).
sim step_fi tl_values --t1 0.01 --method twolevel --start values --stats
sim step_fi tl_static --t1 0.01 --method twolevel --stats
mv_=$(sed -n 's/.*mean \([0-9.]*\) iterations.*/\1/p' $B/tl_values.err)
ms_=$(sed -n 's/.*mean \([0-9.]*\) iterations.*/\1/p' $B/tl_static.err)
expect_true aileron.twolevel.fewer_iterations_from_static "$ms_ < 0.5 * $mv_"
echo "aileron: two-level over the first 0.01 s: mean $mv_ iterations per step from the start values, $ms_ from the static point"
for f in mono half twolevel; do expect_grep aileron.finite.$f '^ok' "$(finite $B/$f.csv >$B/$f.fin; echo $B/$f.fin)"; done

# ---- the hydraulic resonance ------------------------------------------------
# knock: stiff linkage, mount and torsion, no backlash, no friction, the
# loop open: a 1 kN*m torque step on the surface rings the hydraulic mode.
# Its frequency from the simulated p1ch - p2ch (spacing of the maxima,
# parabolic interpolation), against the linear estimate
#   w = sqrt(k/m),  k = A^2*Ee*(1/V1 + 1/V2) in series with the stiff
#   linkage, mount and torsion, plus the hinge stiffness q*S*c*|Chd|/r^2;
#   m = mpi + (I + Ic)/r^2; Ee = 1/(beta(p) + 1/Ewall) at p = (ps + pr)/2,
#   V = 0.17*A*stroke + A*stroke/2 (mid stroke).
# Tolerance 5 %.
sim knock knock
fm=$(awk -F, 'NR > 1 { n++; t[n] = $1; d[n] = $2 - $3 }
  END { for (i = 2; i < n; i++) if (t[i] > 0.01 && d[i] > d[i-1] && d[i] >= d[i+1]) {
          a = d[i-1]; b = d[i]; c = d[i+1]; k++; p[k] = t[i] + 0.5*(a - c)/(a - 2*b + c)*(t[i] - t[i-1]) }
        if (k < 3) print "nan"; else printf "%.6g", (k - 1)/(p[k] - p[1]) }' $B/knock.csv)
fe=$(awk "$LIQ"' BEGIN { A = 5.71e-3; V = 0.17*A*0.12 + A*0.06; Ee = 1/(beta(10.65e6) + 0.09765/(5e-3*2.1e11))
  kh = A^2*Ee*(2/V); r = 0.155; k = 1/(1/kh + 1/1e11 + 1/1e11 + r^2/2.4e9) + 10e3*2.5*0.5*0.55/r^2
  m = 8 + (177 + 1)/r^2; printf "%.6g", sqrt(k/m)/(2*3.141592653589793) }')
echo "aileron: hydraulic resonance measured $fm Hz, estimated $fe Hz"
expect_near aileron.resonance.frequency "$fm" "$fe" 0.05

# ---- no NaN anywhere across the sweeps --------------------------------------
sim steady_sweep steady_sweep
sim static_neg static_neg
sim steady_neg steady_neg
for f in static_sweep steady_sweep static_neg steady_neg static_point steady_curve hold drive knock; do
  finite $B/$f.csv >$B/$f.fin
  expect_grep aileron.finite.$f '^ok' $B/$f.fin
done
# 40 points each, every one converged
for f in static_sweep steady_sweep static_neg steady_neg; do
  within aileron.sweep_rows.$f "$(awk 'END { print NR - 1 }' $B/$f.csv)" 39.5 40.5
done

# ---- the servo valve's slit switching (static characteristic of Rs) --------
# valve_flow: flow into chamber 1 against the spool shift, both chambers at
# (ps + pr)/2.  Open (|z| >> overlap + clearance), each metering edge is a
# sharp orifice Cd*w*(z - 3 um)*sqrt(2*dp/rho): the flow gain is
# Cd*w*sqrt(2*(pp - pm)/rho) with rho at the edge's mean pressure.  Inside
# the 3 um overlap only the radial clearance leaks, and the gain is a
# fraction of it (< 35 %).  The switch sits at the overlap and is as wide
# as the radial clearance cr = 6 um (the metering gap is sqrt(xo^2 + cr^2)):
# the gain passes half its open value between 3 um and 3 um + cr, and is
# within 10 % of it at 3 um + 2*cr.
sim valve_flow valve_flow
F=$B/valve_flow.csv
expect_grep aileron.finite.valve_flow '^ok' "$(finite $F >$B/vf.fin; echo $B/vf.fin)"
g_open=$(awk -F, 'NR > 1 && $1 > 199e-6 && $1 < 201e-6 { a = $2 } NR > 1 && $1 > 299e-6 { b = $2; z2 = $1 } NR > 1 && $1 > 199e-6 && $1 < 201e-6 { z1 = $1 } END { printf "%.6g", (b - a)/(z2 - z1) }' $F)
g_est=$(awk "$LIQ"' BEGIN { printf "%.6g", 0.62*9.33e-3*sqrt(2*(21e6 - 10.65e6)/rho(0.5*(21e6 + 10.65e6))) }')
echo "aileron: valve flow gain open $g_open m2/s, orifice formula $g_est m2/s"
expect_near aileron.valve.open_flow_gain "$g_open" "$g_est" 0.01
g_null=$(awk -F, 'NR > 1 && $1 > -1.1e-6 && $1 < -0.9e-6 { a = $2; za = $1 } NR > 1 && $1 > 0.9e-6 && $1 < 1.1e-6 { b = $2; zb = $1 } END { printf "%.6g", (b - a)/(zb - za) }' $F)
within aileron.valve.overlap_gain_small "$(awk -v a="$g_null" -v b="$g_open" 'BEGIN { print a/b }')" 0 0.35
zh=$(awk -F, -v g="$g_open" 'NR > 1 { if (n && $1 > 0 && !done && ($2 - q)/($1 - z) >= 0.5*g) { zh = 0.5*(z + $1); done = 1 } z = $1; q = $2; n++ } END { printf "%.4g", zh }' $F)
echo "aileron: valve flow gain half open at z = $zh m"
within aileron.valve.switch_at_overlap "$zh" 3e-6 9e-6
g15=$(awk -F, 'NR > 1 && $1 > 14.9e-6 && $1 < 15.1e-6 { a = $2; za = $1 } NR > 1 && $1 > 15.9e-6 && $1 < 16.1e-6 { b = $2; zb = $1 } END { printf "%.6g", (b - a)/(zb - za) }' $F)
within aileron.valve.open_beyond_overlap "$(awk -v a="$g15" -v b="$g_open" 'BEGIN { print a/b }')" 0.9 1.01
# odd: the flow out of chamber 2 at -z is the flow into chamber 1 at z
odd=$(awk -F, 'NR > 1 { n++; z[n] = $1; q1[n] = $2; q2[n] = $3 } END { for (i = 1; i <= n; i++) { d = q1[i] + q2[n + 1 - i]; if (d < 0) d = -d; if (d > w) w = d; a = q1[i] < 0 ? -q1[i] : q1[i]; if (a > m) m = a } printf "%.3g", w/m }' $F)
within aileron.valve.antisymmetric "$odd" -1 1e-12
# valve_pressure: ports blocked.  Zero load pressure at null, the supply
# pressure reached within a few overlaps, leakage in = leakage out.
sim valve_pressure valve_pressure
P=$B/valve_pressure.csv
expect_grep aileron.finite.valve_pressure '^ok' "$(finite $P >$B/vp.fin; echo $B/vp.fin)"
expect_near aileron.valve.null_pressure "$(awk -F, 'NR > 1 && $1 > -1e-12 && $1 < 1e-12 { print $2 - $3 }' $P)" 0 0 1
within aileron.valve.saturates "$(awk -F, 'NR > 1 && $1 > 19.9e-6 && $1 < 20.1e-6 { print ($2 - $3)/(21e6 - 0.3e6) }' $P)" 0.85 1
within aileron.valve.saturates_fully "$(awk -F, 'NR > 1 && $1 > 49.9e-6 { print ($2 - $3)/(21e6 - 0.3e6) }' $P)" 0.98 1
w=$(awk -F, 'NR > 1 { d = ($4 - $5)/$4; if (d < 0) d = -d; if (d > w) w = d } END { printf "%.3g", w }' $P)
within aileron.valve.leakage_balance "$w" -1 1e-12
# one point of the tolerance study (montecarlo.nut) by its Dormand-Prince and
# by RK4 at a fiftieth of the output step: the same angle and flow at t1
run_task $C mc_point; run_task $C mc_point_rk4
expect_near aileron.mc_point.fi_two_methods "$(csv_get $TEST_OUT/mc_point.csv fi -1)" "$(csv_get $TEST_OUT/mc_point_rk4.csv fi -1)" 1e-6
expect_near aileron.mc_point.Qp_two_methods "$(csv_get $TEST_OUT/mc_point.csv Qp -1)" "$(csv_get $TEST_OUT/mc_point_rk4.csv Qp -1)" 1e-6
