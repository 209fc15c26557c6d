# Hardening: what the fuzzer found (tests/fuzz/, fuzz/README.md), errors that
# only planning or emission reports, generated limits (10^5-deep nesting),
# empty files, and generated C that names and strings cannot break out of.
. tests/lib.sh
D=tests/e2e/hardening
O=$TEST_OUT/hardening
mkdir -p "$O"

# ---- fuzzer finds --------------------------------------------------------------------------
# each input of tests/fuzz/ through check and, task by task, emit: an answer or
# an error message (status 0 or 1), no signal, no sanitizer report
for f in tests/fuzz/*.nut; do
  n=$(basename "$f" .nut)
  "$NUTC" check "$f" >"$O/$n.check.out" 2>"$O/$n.check.err"; s=$?
  if [ $s -le 1 ] && ! grep -q 'runtime error\|Sanitizer' "$O/$n.check.err"; then echo "PASS fuzz.$n.check"
  else echo "FAIL fuzz.$n.check: status $s"; head -5 "$O/$n.check.err"; fi
  for t in $(sed -n 's/^task  *\([A-Za-z_][A-Za-z0-9_]*\).*/\1/p' "$f"); do
    "$NUTC" emit "$f" -t "$t" >"$O/$n.$t.c" 2>"$O/$n.$t.err"; s=$?
    if [ $s -le 1 ] && ! grep -q 'runtime error\|Sanitizer' "$O/$n.$t.err"; then echo "PASS fuzz.$n.$t.emit"
    else echo "FAIL fuzz.$n.$t.emit: status $s"; head -5 "$O/$n.$t.err"; fi
  done
done
run_task $D/objective_param_part.nut fi
expect_near fuzz.objective_param_part "$(csv_get "$TEST_OUT/fi.csv" tau)" "$(awk 'BEGIN { printf "%.17g", 2/log(10) }')" 1e-6

# ---- generated C safe from its input (inject.nut) -----------------------------------------
case $NUTC in /*) N=$NUTC ;; *) N=$(pwd)/$NUTC ;; esac
J=$O/inject
rm -rf "$J"; mkdir -p "$J"
DIRNAME='x%s"\??*'
mkdir -p "$J/$DIRNAME/tab*/\"q\"\\??"
cp $D/inject.nut $D/inject.c "$J/$DIRNAME/"
printf 't,u\n0,3\n1,3\n' >"$J/$DIRNAME/tab*/\"q\"\\??/n.csv"
(cd "$J" && "$N" emit "$DIRNAME/inject.nut" -o gen.c) 2>"$J/emit.err"
expect_true inject.emits "$? == 0"
expect_grep inject.comment_end_escaped 'from x%s"\\??\* /inject.nut' "$J/gen.c"
expect_grep inject.string_escaped 'nrt_table_load("x%s\\"\\\\\\?\\?\*/tab\*/\\"q\\"\\\\\\?\\?/n.csv"' "$J/gen.c"
(cd "$J" && "$N" run "$DIRNAME/inject.nut" --t1 0.5) >"$J/run.out" 2>"$J/run.err"
expect_true inject.compiles_and_runs "$? == 0"
R="$J/o\"\\??=*x.csv"
expect_true inject.output_file "$([ -f "$R" ] && echo 1 || echo 0) == 1"
if [ -f "$R" ]; then
  # y' = -2y, rk4 at dt = 0.25 (its step cut where y crosses 0.5): y(0.5) = exp(-1) within 1e-3
  expect_near inject.y "$(csv_get "$R" y -1)" "$(awk 'BEGIN { printf "%.17g", exp(-1) }')" 1e-3
  expect_near inject.P "$(csv_get "$R" P -1)" "$(csv_get "$R" y -1 | awk '{ printf "%.17g", 2*$1 }')" 1e-15
  expect_near inject.m "$(csv_get "$R" m -1)" "$(csv_get "$R" P -1)" 1e-15
  expect_near inject.table "$(csv_get "$R" z -1)" 6 0
  expect_near inject.V_first "$(csv_get "$R" V 1)" 3 0
  expect_near inject.goto "$(csv_get "$R" goto -1)" 2 0
  expect_near inject.s "$(csv_get "$R" s -1)" 3 0
fi
# the C method fails below y = 0.3: its message names the file, not a format
(cd "$J" && "$N" run "$DIRNAME/inject.nut") >"$J/fail.out" 2>"$J/fail.err"
expect_true inject.method_fails "$? != 0"
expect_grep inject.method_message 'method twice (x%s"\\??\*/inject.nut:2[0-9]) returned status 7' "$J/fail.err"

# ---- limits: 10^5-deep nesting, generated -------------------------------------------------
# every kind of nesting stops at the limit with a message at the 1001st level,
# not with a stack overflow
# deep NAME COL HEAD OPEN LEAF CLOSE TAIL: HEAD, 10^5 times OPEN, LEAF, 10^5
# times CLOSE, TAIL; the error must be at line 1, column COL
deep() {
  awk -v head="$3" -v op="$4" -v leaf="$5" -v cl="$6" -v tl="$7" 'BEGIN { n = 100000
    printf "%s", head; for (i = 0; i < n; i++) printf "%s", op; printf "%s", leaf
    for (i = 0; i < n; i++) printf "%s", cl; print tl }' >"$O/deep_$1.nut"
  expect_error "nesting.$1_1e5" "$O/deep_$1.nut:1:$2: error: nesting too deep (limit 1000)" "$NUTC" check "$O/deep_$1.nut"
}
deep parens 1026 "class A { var x; rel x = " "(" 1 ")" "; }"
deep for 18036 "class A { var x; " "for i in 1 .. 1 { " "rel x = 1;" "}" " }"
deep if 14026 "class A { var x; rel x = " "if 1 > 0 then " 1 " else 2" "; }"
deep index 2039 "class A { param N = 1; var v[N]; rel " "v[" 1 "]" " = 1; }"
deep calls 4029 "class A { var x; rel x = " "sin(" 1 ")" "; }"
deep minus 1026 "class A { var x; rel x = " "-" "1; }" "" ""
deep power 2028 "class A { var x; rel x = " "2^" "1; }" "" ""
deep not 4025 "class A { var x; rel x = if " "not " "1 > 0 then 1 else 2; }" "" ""
# a flat sum of 10^5 terms is as deep as long for the passes after parsing (it overflowed the stack)
awk 'BEGIN { printf "class A { var x, y; rel y = 2; rel x = "; for (i = 0; i < 100000; i++) printf "y+"; print "y; }\ntask t on A { find x; static; }" }' >"$O/long_sum.nut"
expect_error limits.sum_1e5 "$O/long_sum.nut:1:20039: error: expression more than 10000 levels deep (the limit; each operator of a chain is a level): split it" "$NUTC" check "$O/long_sum.nut"
awk 'BEGIN { printf "class A { var x, y; rel y = 2; rel x = "; for (i = 0; i < 9999; i++) printf "y+"; print "y; }\ntask t on A { find x; static; }" }' >"$O/sum_1e4.nut"
"$NUTC" run "$O/sum_1e4.nut" >"$O/sum_1e4.csv" 2>"$O/sum_1e4.err"
expect_near limits.sum_1e4_runs "$(csv_get "$O/sum_1e4.csv" x)" 20000 0
# 10^5 classes, each the super of the next (was quadratic: 10 GB), and 10^5
# nested components: limits too
awk 'BEGIN { n = 100000; for (i = 0; i < n; i++) printf "class S%d super S%d { var v%d; }\n", i, i + 1, i
  printf "class S%d { var x; rel x = 1; }\ntask t on S0 { find x; static; }\n", n }' >"$O/deep_super.nut"
expect_error nesting.supers_1e5 "$O/deep_super.nut:202:7: error: inheritance nested deeper than 200 (does class 'S201' inherit from itself?)" "$NUTC" check "$O/deep_super.nut"
awk 'BEGIN { n = 100000; for (i = 0; i < n; i++) printf "class C%d { var c: C%d; }\n", i, i + 1
  printf "class C%d { var x; rel x = 1; }\n", n }' >"$O/deep_comp.nut"
expect_error nesting.components_1e5 "$O/deep_comp.nut:202:7: error: component cycle: instances nested deeper than 200 (does class 'C201' contain itself?)" "$NUTC" check "$O/deep_comp.nut"

# ---- errors that only emission finds ----------------------------------------------------
printf 'class A { param a = b + 1, b = a * 2; var x; rel x = a; }\ntask t on A { find x; static; }\n' >"$O/param_cycle.nut"
expect_error emit.param_cycle "$O/param_cycle.nut:1:17: error: parameter 'a' depends on itself" "$NUTC" emit "$O/param_cycle.nut"
printf 'class A { var x = 1, y; param a = x + 1; rel y = a; }\ntask t on A { find y; static; }\n' >"$O/param_of_var.nut"
expect_error emit.param_of_variable "$O/param_of_var.nut:1:35: error: parameter 'a' must be computed from numbers and parameters only" "$NUTC" emit "$O/param_of_var.nut"
printf 'class A { var y; param a = time + 1; rel y = a; }\ntask t on A { find y; transient(t1 = 1); }\n' >"$O/param_of_time.nut"
expect_error emit.param_of_time "$O/param_of_time.nut:1:28: error: parameter 'a' must be computed from numbers and parameters only" "$NUTC" emit "$O/param_of_time.nut"

# ---- empty files: nothing to check is fine, nothing to run is an error --------------------
: >"$O/empty.nut"
printf '\n  \n\t\n' >"$O/blank.nut"
printf '// nothing but a comment\n/* and another */\n' >"$O/comment.nut"
for e in empty blank comment; do
  expect_status empty.$e.check 0 "$NUTC" check "$O/$e.nut"
  expect_error empty.$e.run "nutc: error: $O/$e.nut has no task" "$NUTC" run "$O/$e.nut"
done

# ---- binary junk: a whole executable; its control bytes are not echoed ------------------
cp "$NUTC" "$O/binary.nut"
expect_error junk.executable "$O/binary.nut:1:1: error: invalid character '\\x7f'" "$NUTC" check "$O/binary.nut"
expect_true junk.no_control_bytes_echoed "$(tr -d '\n\t' <"$O/junk.executable.err" | LC_ALL=C tr -d '\040-\176\200-\377' | wc -c) == 0"
# a megabyte-long line: the excerpt shows the caret's neighbourhood
awk 'BEGIN { printf "class A { var x; /* "; for (i = 0; i < 500000; i++) printf "ab"; print " */ rel x = ; }" }' >"$O/long_line.nut"
expect_error junk.long_line "$O/long_line.nut:1:1000033: error: expected expression before ';'" "$NUTC" check "$O/long_line.nut"
expect_true junk.long_line_excerpt "$(sed -n 2p "$O/junk.long_line.err" | wc -c) < 220 && $(sed -n 2p "$O/junk.long_line.err" | grep -c 'abab \*/ rel x = ; }$') == 1"

# a lattice of 40 diamonds (2^40 paths to the top): a class choice is checked
# along each base once (it took exponential time)
awk 'BEGIN { n = 40; for (i = 0; i < n; i++) printf "class L%da super L%da, L%db { }\nclass L%db super L%da, L%db { }\n", i, i+1, i+1, i, i+1, i+1
  printf "class L%da { var x; rel x = 1; }\nclass L%db { var y; rel y = 2; }\n", n, n
  print "class Other { var x; rel x = 3; }\nclass Host { var c: L0a; }\ntask t on Host(c: Other) { find c.x; static; }" }' >"$O/diamonds.nut"
expect_error limits.diamonds "$O/diamonds.nut:85:19: error: class 'Other' cannot replace 'L0a', the class of 'c': it is not a subclass of 'L0a' or of one of its bases" timeout 20 "$NUTC" check "$O/diamonds.nut"
sed 's/^task t on Host(c: Other)/task t on Host(c: L20b)/; s/^class Other.*//' "$O/diamonds.nut" >"$O/diamonds_ok.nut"
expect_status limits.diamonds_subclass 0 timeout 20 "$NUTC" check "$O/diamonds_ok.nut"

# ---- pre(x) is x in a static task: x = pre(x) + 1 has no solution (it gave x = 1) ----------
printf 'class A { var x, y; rel x = pre(x) + 1; rel y = pre(y) + 0*y + 2*x; }\ntask t on A { find x; static; }\n' >"$O/pre_static.nut"
"$NUTC" run "$O/pre_static.nut" >"$O/pre_static.csv" 2>"$O/pre_static.err"; s=$?
expect_true pre.static_self_reference_fails "$s == 1"
printf 'class A { var x, y; rel x = 2; rel y = pre(x) + 1; }\ntask t on A { find y; static; }\n' >"$O/pre_static_ok.nut"
"$NUTC" run "$O/pre_static_ok.nut" >"$O/pre_static_ok.csv" 2>"$O/pre_static_ok.err"
expect_near pre.static_is_x "$(csv_get "$O/pre_static_ok.csv" y)" 3 0

# ---- valgrind on generated simulators (not under make sanitize: ASan and valgrind exclude
# each other); the aileron model with each integrator, a static sweep with loops, an optimum
case "${NUTC_SIM_CFLAGS:-}" in *sanitize*) VG= ;; *) VG=$(command -v valgrind) ;; esac
if [ -n "$VG" ]; then
  "$NUTC" build examples/aileron/aileron.nut -t step_fi -o "$O/vg_step" 2>"$O/vg_build.err" &&
  "$NUTC" build examples/aileron/aileron.nut -t static_sweep -o "$O/vg_sweep" 2>>"$O/vg_build.err" &&
  "$NUTC" build $D/objective_param_part.nut -t fi -o "$O/vg_opt" 2>>"$O/vg_build.err"
  expect_true valgrind.builds "$? == 0"
  for m in rk4 dopri5 cvode; do
    expect_status valgrind.aileron_$m 0 "$VG" --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q \
      "$O/vg_step" --t1 0.002 --method $m -o "$O/vg_$m.csv" --plot "$O/vg_$m.svg"
  done
  expect_status valgrind.static_sweep 0 "$VG" --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q "$O/vg_sweep" -o "$O/vg_sweep.csv"
  expect_status valgrind.optimum 0 "$VG" --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q "$O/vg_opt" -o "$O/vg_opt.csv"
  # the sparse solvers: CVODE with KLU (a ring of 3000 nodes), a big loop by KINSOL with KLU
  "$NUTC" build tests/e2e/scale/ring.nut -t heat -o "$O/vg_ring" 2>>"$O/vg_build.err" &&
  "$NUTC" build tests/e2e/scale/oscnet.nut -t swing_kinsol -o "$O/vg_kinsol" 2>>"$O/vg_build.err"
  expect_true valgrind.sparse_builds "$? == 0"
  expect_status valgrind.cvode_klu 0 "$VG" --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q \
    "$O/vg_ring" --t1 0.01 -o "$O/vg_ring.csv"
  expect_status valgrind.kinsol_klu 0 "$VG" --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect -q \
    "$O/vg_kinsol" --t1 0.1 -o "$O/vg_kinsol.csv"
fi

# ---- inlining: f(u) = u + u nested 60 deep is 2^60 terms (it hung); deep bodies nested -----
awk 'BEGIN { printf "class A { fun f(u) = u + u; var x, y; rel y = 2; rel x = "; for (i = 0; i < 60; i++) printf "f("; printf "y"; for (i = 0; i < 60; i++) printf ")"; print "; }\ntask t on A { find x; static; }" }' >"$O/inline_dag.nut"
expect_error inline.exponential "$O/inline_dag.nut:1:140: error: calling 'f' here makes an expression of more than 1000000 terms (the limit): functions are inlined, and an argument counts as often as it is used" timeout 20 "$NUTC" check "$O/inline_dag.nut"
awk 'BEGIN { printf "class A { fun f(u) = u"; for (i = 0; i < 200; i++) printf "+y"; printf "; var x, y; rel y = 2; rel x = "; for (i = 0; i < 90; i++) printf "f("; printf "y"; for (i = 0; i < 90; i++) printf ")"; print "; }\ntask t on A { find x; static; }" }' >"$O/inline_deep.nut"
expect_error inline.deep "$O/inline_deep.nut:1:534: error: calling 'f' here makes an expression more than 10000 levels deep (the limit): functions are inlined" "$NUTC" check "$O/inline_deep.nut"
