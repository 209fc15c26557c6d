# Studies (docs/studies.md): grids of sweeps and Monte Carlo samples, each
# point one run, against closed forms; the rows the same on any number of
# threads and MPI ranks; failed points kept as rows with their reason.
. tests/lib.sh
D=tests/e2e/studies
O=$TEST_OUT/studies
mkdir -p "$O"

# 1. a 5 x 4 grid of an orifice: p1 outermost, A innermost, every row
# against Q = Cd*A*sqrt(2/rho)*sqrt(p1 - p2)
"$NUTC" run $D/orifice.nut -t map -o "$O/map.csv" 2>"$O/map.err"
expect_true grid.rows "$(wc -l <"$O/map.csv") == 21"
expect_true grid.header "\"$(head -1 "$O/map.csv")\" == \"p1,A,Q,error\""
expect_true grid.order "$(awk -F, 'NR == 3 { print ($1 == 1000000 && $2 + 0 == 2e-6) }' "$O/map.csv") == 1"
expect_true grid.closed_form "$(awk -F, 'NR > 1 { w = 0.62*$2*sqrt(2/870)*sqrt($1); d = ($3 - w)/w; if (d < 0) d = -d
  if (d > m) m = d; n++ } END { print (n == 20 ? m + 0 : 1) }' "$O/map.csv") <= 1e-13"

# 2. Monte Carlo: p2 ~ normal(3e5, 2e4) with the flow given, so p1 = p2 + dp,
# dp = Q^2 rho/(2 Cd^2 A^2): p1's mean is 3e5 + dp and its sd 2e4, within
# 4 standard errors of the 2000 points (se of the mean sd/sqrt(n), of the sd
# sd/sqrt(2(n-1)))
"$NUTC" run $D/orifice.nut -t tolerance -o "$O/tol.csv" 2>"$O/tol.err"
DP=$(awk 'BEGIN { printf "%.17g", 1e-8*870/(2*0.62^2*1e-12) }')
expect_true mc.rows "$(wc -l <"$O/tol.csv") == 2001"
expect_near mc.mean "$(csv_get "$O/tol-summary.csv" mean 2)" "$(awk -v dp="$DP" 'BEGIN { printf "%.17g", 3e5 + dp }')" 0 \
  "$(awk 'BEGIN { print 4*2e4/sqrt(2000) }')"
expect_near mc.sd "$(csv_get "$O/tol-summary.csv" sd 2)" 2e4 0 "$(awk 'BEGIN { print 4*2e4/sqrt(2*1999) }')"
# the summary's median against the normal's (its 0.5 quantile is the mean),
# and its mean against the CSV's column averaged here
expect_near mc.median "$(csv_get "$O/tol-summary.csv" q0.5 2)" "$(awk -v dp="$DP" 'BEGIN { printf "%.17g", 3e5 + dp }')" 0 \
  "$(awk 'BEGIN { print 4*1.2533*2e4/sqrt(2000) }')"
expect_near mc.mean_of_rows "$(csv_get "$O/tol-summary.csv" mean 2)" \
  "$(awk -F, 'NR > 1 { s += $3; n++ } END { printf "%.17g", s/n }' "$O/tol.csv")" 1e-12
# every row satisfies the relation: p1 - p2 = dp
expect_true mc.relation "$(awk -F, -v dp="$DP" 'NR > 1 { d = ($3 - $2 - dp)/dp; if (d < 0) d = -d; if (d > m) m = d }
  END { print m + 0 }' "$O/tol.csv") <= 1e-7"

# 3. the seed rule: the same rows on 1, 2 and 3 threads; the first 50 points
# of a shorter sample are the first 50 rows; another seed, other rows
for j in 1 2 3; do "$NUTC" run $D/orifice.nut -t tolerance --jobs $j -o "$O/tol$j.csv" 2>/dev/null; done
expect_true seed.threads2 "$(cmp -s "$O/tol1.csv" "$O/tol2.csv" && echo 1 || echo 0) == 1"
expect_true seed.threads3 "$(cmp -s "$O/tol1.csv" "$O/tol3.csv" && cmp -s "$O/tol1-summary.csv" "$O/tol3-summary.csv" && echo 1 || echo 0) == 1"
"$NUTC" run $D/orifice.nut -t tolerance --samples 50 -o "$O/tol50.csv" 2>/dev/null
expect_true seed.prefix "$(head -51 "$O/tol1.csv" | cmp -s - "$O/tol50.csv" && echo 1 || echo 0) == 1"
"$NUTC" run $D/orifice.nut -t tolerance --samples 50 --seed 8 -o "$O/seed8.csv" 2>/dev/null
expect_true seed.other "$(awk -F, 'NR == FNR { a[FNR] = $2; next } FNR > 1 && a[FNR] == $2 { same++ } END { print same + 0 }' \
  "$O/tol50.csv" "$O/seed8.csv") == 0"
"$NUTC" run $D/orifice.nut -t map --jobs 2 -o "$O/map2.csv" 2>/dev/null
expect_true grid.threads "$(cmp -s "$O/map.csv" "$O/map2.csv" && echo 1 || echo 0) == 1"

# 4. transients: each point a whole run, its row x(t1) = x0 exp(-a t1)
"$NUTC" run $D/decay.nut -t grid -o "$O/decay.csv" 2>"$O/decay.err"
expect_true transient.grid "$(awk -F, 'NR > 1 { w = $2*exp(-$1); d = ($3 - w)/w; if (d < 0) d = -d; if (d > m) m = d; n++ }
  END { print (n == 12 ? m + 0 : 1) }' "$O/decay.csv") <= 1e-8"
# a uniform rate: E[x(1)] = (exp(-0.5) - exp(-1.5))/(1.5 - 0.5), within 4
# standard errors (the sample's sd over sqrt(400)); the quantiles asked for
"$NUTC" run $D/decay.nut -t spread --summary "$O/spread-sum.csv" -o "$O/spread.csv" 2>"$O/spread.err"
SD=$(csv_get "$O/spread-sum.csv" sd 2)
expect_near transient.mc_mean "$(csv_get "$O/spread-sum.csv" mean 2)" "$(awk 'BEGIN { printf "%.17g", exp(-0.5) - exp(-1.5) }')" 0 \
  "$(awk -v s="$SD" 'BEGIN { print 4*s/sqrt(400) }')"
expect_true transient.quantiles "\"$(head -1 "$O/spread-sum.csv")\" == \"name,points,failed,mean,sd,min,max,q0.1,q0.9\""
# the 0.1 quantile of a is 0.5 + 0.1 within the order statistics' spread
expect_near transient.q_uniform "$(csv_get "$O/spread-sum.csv" q0.1 1)" 0.6 0 0.05

# 5. failing points: c < t1 = 1 makes sqrt(c - time) not a number at t = c;
# those rows keep their reason, the others x(1) = exp(-a) (rk4, dt = 0.05:
# its global error is below 1e-5), the status is 0
"$NUTC" run $D/decay.nut -t failing -o "$O/failing.csv" 2>"$O/failing.err"; st=$?
expect_true failing.status "$st == 0"
expect_true failing.rows "$(wc -l <"$O/failing.csv") == 17"
expect_true failing.which "$(awk -F, 'NR > 1 { bad = ($3 == ""); if (bad != ($1 < 1)) wrong++ } END { print wrong + 0 }' "$O/failing.csv") == 0"
expect_grep failing.reason '^0.5,2,,,"tests/e2e/studies/decay.nut:7 (y = sqrt(c - time)) gave a value that is not a number (-nan); it read c = 0.5 (a square root of a negative number?) (at t = 0.55)"$' "$O/failing.csv"
expect_true failing.values "$(awk -F, 'NR > 1 && $3 != "" { w = exp(-$2); d = ($3 - w)/w; if (d < 0) d = -d; if (d > m) m = d; n++ }
  END { print (n == 10 ? m + 0 : 1) }' "$O/failing.csv") <= 1e-5"
expect_grep failing.note 'failing: note: 6 of the 16 points failed' "$O/failing.err"
"$NUTC" run $D/decay.nut -t failing --jobs 3 -o "$O/failing3.csv" 2>/dev/null
expect_true failing.threads "$(cmp -s "$O/failing.csv" "$O/failing3.csv" && echo 1 || echo 0) == 1"

# 6. the command line: a study's own parameters are not set with -p, a grid has no seed
expect_status cli.swept_param 2 "$NUTC" run $D/orifice.nut -t tolerance -p p2=1
expect_grep cli.swept_param.msg "'p2' is swept by the task; it cannot be set" "$TEST_OUT/last.err"
expect_status cli.grid_seed 2 "$NUTC" run $D/orifice.nut -t map --seed 3
expect_grep cli.grid_seed.msg "map: error: --seed is an option of Monte Carlo studies (random givens); task 'map' is a grid" "$TEST_OUT/last.err"

# the plan shows a random given as the task wrote it
"$NUTC" plan $D/orifice.nut -t tolerance >"$O/plan.txt" 2>&1
expect_grep plan.given '^  1. p2 = normal(300000, 20000)   (given)$' "$O/plan.txt"

# an optimisation is not spread: NLopt asks for one point at a time, and says so
"$NUTC" run tests/e2e/optim/design.nut -t tank --jobs 2 >"$O/opt.csv" 2>"$O/opt.err"
expect_grep optim.jobs_note "tank: note: --jobs 2 is not used: NLopt asks for one point at a time" "$O/opt.err"
expect_error optim.no_mpi "nutc: error: --mpi: task 'tank' optimises, and NLopt asks for its objective one point at a time (no batch interface, also for the population methods crs and isres): there is nothing to spread over ranks (docs/studies.md, Optimisation)" \
  "$NUTC" build --mpi tests/e2e/optim/design.nut -t tank -o "$O/tank-mpi"

# 7. MPI (nutc build --mpi, OpenMPI): rank 0 hands out the points, the other
# ranks compute; the CSV and the summary are the serial run's, byte for byte
# OpenMPI's own components (loaded and unloaded with dlopen) leave allocations
# behind at exit, which LeakSanitizer would report as the simulator's: under
# make sanitize leak detection is off for the MPI runs, which come last here
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
if command -v mpirun >/dev/null 2>&1 && [ -f "$NUTC_BUILD/libnutrt_mpi.a" ]; then
  AS_ROOT=; [ "$(id -u)" = 0 ] && AS_ROOT=--allow-run-as-root
  "$NUTC" build --mpi $D/orifice.nut -t tolerance -o "$O/tol-mpi" 2>"$O/mpi.err"
  mpirun -np 2 --oversubscribe $AS_ROOT "$O/tol-mpi" -o "$O/tolmpi.csv" 2>>"$O/mpi.err"
  expect_true mpi.mc_np2 "$(cmp -s "$O/tol1.csv" "$O/tolmpi.csv" && cmp -s "$O/tol1-summary.csv" "$O/tolmpi-summary.csv" && echo 1 || echo 0) == 1"
  "$NUTC" build --mpi $D/orifice.nut -t map -o "$O/map-mpi" 2>>"$O/mpi.err"
  mpirun -np 3 --oversubscribe $AS_ROOT "$O/map-mpi" -o "$O/mapmpi.csv" 2>>"$O/mpi.err"
  expect_true mpi.grid_np3 "$(cmp -s "$O/map.csv" "$O/mapmpi.csv" && echo 1 || echo 0) == 1"
  # nutc run --mpi calls mpirun itself; failed points come through as rows
  "$NUTC" run --mpi -np 2 $D/decay.nut -t failing -o "$O/failmpi.csv" 2>>"$O/mpi.err"; st=$?
  expect_true mpi.failing "$st == 0 && $(cmp -s "$O/failing.csv" "$O/failmpi.csv" && echo 1 || echo 0) == 1"
  expect_error mpi.not_a_study "nutc: error: --mpi spreads a study's points over MPI ranks; task 'held' is not a study (several sweeps, a swept transient, or random givens: docs/studies.md)" \
    "$NUTC" build --mpi tests/e2e/oppoints/cylinder.nut -t held -o "$O/held-mpi"
else
  echo "FAIL mpi: mpirun or $NUTC_BUILD/libnutrt_mpi.a missing (Debian: libopenmpi-dev openmpi-bin; make builds the library with mpicc)"
fi
