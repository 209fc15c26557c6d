# The two-level method against the monolithic solve and the closed form.
. tests/lib.sh
D=tests/e2e/twolevel
exact='BEGIN { w = sqrt(100*(1 + 1/2)); print 0.1*cos(w*T) }'
run_task $D/twomass.nut mono
run_task $D/twomass.nut split --stats
expect_near twolevel.exact "$(csv_get $TEST_OUT/split.csv r -1)" "$(awk -v OFMT=%.17g -v T=1 "$exact")" 1e-5
# two-level and monolithic agree within 1e-4 of the amplitude at every row
worst=$(paste -d, $TEST_OUT/mono.csv $TEST_OUT/split.csv | awk -F, 'NR > 1 { d = $2 - $5; if (d < 0) d = -d; if (d > w) w = d } END { print w + 0 }')
expect_true twolevel.agrees_with_monolithic "$worst <= 2e-7"   # 4e-8 measured; 1e-5 before the parabola
# the centre of mass stays where it started: a.x*1 + b.x*2 = 0.2 (b.x = a.x + r)
com=$(awk -v OFMT=%.17g -F, 'NR > 1 { c = $3 + 2*($3 + $2); d = c - 0.2; if (d < 0) d = -d; if (d > w) w = d } END { print w + 0 }' $TEST_OUT/split.csv)
expect_true twolevel.momentum "$com <= 1e-6"
# ~500 points per period: the paper's "no more than two iterations"
mean=$(sed -n 's/.*mean \([0-9.]*\) iterations.*/\1/p' $TEST_OUT/split.err)
expect_true twolevel.iterations_reported "\"$mean\" != \"\""
expect_true twolevel.at_most_two_on_average "${mean:-99} <= 2"
# 20 points per period: still converges, with more iterations
run_task $D/twomass.nut coarse --stats
coarse=$(sed -n 's/.*mean \([0-9.]*\) iterations.*/\1/p' $TEST_OUT/coarse.err)
expect_true twolevel.coarse_needs_more "${coarse:-0} > ${mean:-99}"
