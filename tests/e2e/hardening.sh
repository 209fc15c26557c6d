# Hardening: what the fuzzer found (tests/fuzz/, fuzz/README.md), errors that
# only planning or emission reports, generated limits (10^5-deep nesting),
# empty files, and generated C that names and strings cannot break out of.
. tests/lib.sh
D=tests/e2e/hardening
O=$TEST_OUT/hardening
mkdir -p "$O"

# expect_error NAME WANT-FIRST-LINE CMD...: status 1 and exactly that first line on stderr
expect_error() {
  n=$1; w=$2; shift 2
  "$@" >"$O/$n.out" 2>"$O/$n.err"; s=$?
  g=$(head -1 "$O/$n.err")
  if [ "$s" -eq 1 ] && [ "$g" = "$w" ]; then echo "PASS $n"
  else echo "FAIL $n: status $s, got '$g', want '$w'"; fi
}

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
