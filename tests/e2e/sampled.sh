# sample(e, T): sampled (discrete-time) relations run as time events, at the
# sample instants against difference-equation sequences computed here by hand
# (awk), with every integrator (RK4, Dormand-Prince, CVODE, two-level).
. tests/lib.sh
S=tests/e2e/sampled/sampled.nut
for t in dint hold loop_rk4 loop_dopri5 loop_cvode loop_twolevel loop_offgrid loop_static; do
  "$NUTC" run $S -t $t >"$TEST_OUT/$t.csv" 2>"$TEST_OUT/$t.err" || { echo "FAIL sampled.$t: nutc run failed"; head -5 "$TEST_OUT/$t.err"; }
done
# check NAME CSV PROGRAM: PROGRAM (awk, -F,) prints "ok" or what is wrong
check() { r=$(awk -F, -v OFMT=%.17g "$3" "$2"); if [ "$r" = ok ]; then echo "PASS $1"; else echo "FAIL $1: $r"; fi; }
# a discrete integrator: x(t) = (k + 1)*T on [t_k, t_(k+1)), k = floor(t/T); a row at an instant shows the new value
check sampled.discrete_integrator $TEST_OUT/dint.csv 'NR > 1 { k = int($1/0.1 + 1e-9); w = (k + 1)*0.1; d = $2 - w; if (d < 0) d = -d; if (d > 1e-15) bad = bad " " $1 ": " $2 "/" w; n++ }
  END { print (bad == "" && n == 11) ? "ok" : n " rows," bad }'
# a hold of the ramp u = t and its unit delay: h = u(t_k), d = h_(k-1), d_0 = h_(-1) = 5
check sampled.hold_and_delay $TEST_OUT/hold.csv 'NR > 1 { k = int($1/0.25 + 1e-9); h = 0.25*k; d = k ? 0.25*(k - 1) : 5
    if ($3 != h || $4 != d) bad = bad " " $1 ": " $3 "," $4 "/" h "," d; n++ }
  END { print (bad == "" && n == 9) ? "ok" : n " rows," bad }'
# the digital PI loop at the instants t_k = k*T (T = 10 ms): e_k = 1 - y_k, xi_k = xi_(k-1) + ki*T*e_k,
# u_k = kp*e_k + xi_k, and the plant under the hold y_(k+1) = R*y_k + K*(1 - R)*u_k with R = exp(-T/tau)
# (the exact solution) or, for RK4 and the two-level method at h = T, RK4's own amplification
# R = 1 + z + z^2/2 + z^3/6 + z^4/24, z = -T/tau (exact for an affine right-hand side held constant)
loopcheck() {   # NAME CSV R-EXPR TOL [INSTANTS]
  check "$1" "$2" 'BEGIN { T = 0.01; tau = 0.05; K = 2; kp = 1.5; ki = 20; z = -T/tau; R = '"$3"'
           y = 0; xi = 0; for (k = 0; k <= 40; k++) { e = 1 - y; xi += ki*T*e; u = kp*e + xi; Y[k] = y; U[k] = u; y = R*y + K*(1 - R)*u } }
    NR > 1 { k = $1/T; kr = int(k + 0.5); if ((k - kr)^2 > 1e-12) next
      dy = $2 - Y[kr]; du = $3 - U[kr]; if (dy < 0) dy = -dy; if (du < 0) du = -du
      if (dy > '"$4"' || du > '"$4"'*10) bad = bad sprintf(" [t=%s: y %s/%.17g, u %s/%.17g]", $1, $2, Y[kr], $3, U[kr]); n++ }
    END { print (bad == "" && n == '"${5:-31}"') ? "ok" : n " instants," bad }'
}
loopcheck sampled.loop_rk4_recurrence $TEST_OUT/loop_rk4.csv '1 + z + z^2/2 + z^3/6 + z^4/24' 1e-14
loopcheck sampled.loop_twolevel_recurrence $TEST_OUT/loop_twolevel.csv '1 + z + z^2/2 + z^3/6 + z^4/24' 1e-14
loopcheck sampled.loop_dopri5_exact $TEST_OUT/loop_dopri5.csv 'exp(z)' 1e-9
loopcheck sampled.loop_cvode_exact $TEST_OUT/loop_cvode.csv 'exp(z)' 1e-8
loopcheck sampled.loop_offgrid_exact $TEST_OUT/loop_offgrid.csv 'exp(z)' 1e-9 6
# between the instants the output is held: on the 7 ms grid, u at a row is u of the last instant before it
check sampled.held_between $TEST_OUT/loop_offgrid.csv 'BEGIN { T = 0.01; tau = 0.05; K = 2; kp = 1.5; ki = 20; R = exp(-T/tau)
           y = 0; xi = 0; for (k = 0; k <= 40; k++) { e = 1 - y; xi += ki*T*e; u = kp*e + xi; U[k] = u; y = R*y + K*(1 - R)*u } }
    NR > 1 { k = int($1/T + 1e-9); d = $3 - U[k]; if (d < 0) d = -d; if (d > 1e-8) bad = bad " " $1 ": " $3 "/" U[k]; n++ }
    END { print (bad == "" && n == 51) ? "ok" : n " rows," bad }'
# static: sample(e, T) is e; the integrator's fixed point e = 0
expect_near sampled.static_equilibrium_y "$(csv_get $TEST_OUT/loop_static.csv y)" 1 1e-12
expect_near sampled.static_equilibrium_u "$(csv_get $TEST_OUT/loop_static.csv u)" 0.5 1e-12
# the instants are events of the simulator's own making: a period that is no constant is refused at it
printf 'class B { var x, p; rel x = sample(1, p); }\ntask b on B { given p = 1; find x; transient(t1 = 1); }\n' >"$TEST_OUT/badperiod.nut"
"$NUTC" run "$TEST_OUT/badperiod.nut" >/dev/null 2>"$TEST_OUT/badperiod.err"
expect_grep sampled.period_must_be_constant "badperiod.nut:1:39: error: expected a constant expression" "$TEST_OUT/badperiod.err"
