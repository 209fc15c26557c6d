# tests/lib.sh — helpers for the end-to-end scripts in tests/e2e/.
# A script prints "PASS name" / "FAIL name: why" lines; tests/run.sh counts them.
# $NUTC is the compiler under test, $TEST_OUT a scratch directory.
: "${NUTC:=build/nutc}" "${TEST_OUT:=tests/out}"
mkdir -p "$TEST_OUT"

# run_task FILE TASK [simulator args...]: run, CSV to $TEST_OUT/TASK.csv; status of nutc run
run_task() {
  f=$1; t=$2; shift 2
  "$NUTC" run "$f" -t "$t" "$@" >"$TEST_OUT/$t.csv" 2>"$TEST_OUT/$t.err"
}

# csv_get CSV COLUMN [ROW]: value of a column by header name; ROW 1 = first data row, -1 = last
csv_get() {
  awk -F, -v col="$2" -v row="${3:-1}" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
    { v[NR - 1] = $c; n = NR - 1 }
    END { if (!c) { print "nan"; exit } r = row < 0 ? n + 1 + row : row; print v[r] }' "$1"
}

# A number as text: mawk compares NaN as equal to everything, so the
# actual value must look like a finite number before it is compared.
NUM_RE='^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$'

# expect_near NAME ACTUAL EXPECTED RTOL [ATOL]
expect_near() {
  awk -v n="$1" -v a="$2" -v e="$3" -v r="$4" -v t="${5:-0}" -v re="$NUM_RE" 'BEGIN {
    d = a - e; if (d < 0) d = -d; m = e < 0 ? -e : e
    if (a ~ re && e ~ re && d <= r * m + t) print "PASS " n
    else printf "FAIL %s: got %s, want %s\n", n, a, e }'
}

# expect_true NAME CONDITION-IN-AWK (e.g. "3 < 4")
expect_true() {
  awk "BEGIN { if ($2) print \"PASS $1\"; else print \"FAIL $1: $2\" }"
}

# expect_status NAME WANT CMD...: exit status of a command
expect_status() {
  n=$1; w=$2; shift 2
  "$@" >"$TEST_OUT/last.out" 2>"$TEST_OUT/last.err"; s=$?
  if [ "$s" -eq "$w" ]; then echo "PASS $n"; else echo "FAIL $n: status $s, want $w"; cat "$TEST_OUT/last.err"; fi
}

# expect_error NAME WANT-FIRST-LINE CMD...: status 1 and exactly that first line on stderr
expect_error() {
  n=$1; w=$2; shift 2
  "$@" >"${O:-$TEST_OUT}/$n.out" 2>"${O:-$TEST_OUT}/$n.err"; s=$?
  g=$(head -1 "${O:-$TEST_OUT}/$n.err")
  if [ "$s" -eq 1 ] && [ "$g" = "$w" ]; then echo "PASS $n"
  else echo "FAIL $n: status $s, got '$g', want '$w'"; fi
}

# expect_grep NAME PATTERN FILE
expect_grep() {
  if grep -q -- "$2" "$3"; then echo "PASS $1"; else echo "FAIL $1: '$2' not in $3"; head -20 "$3"; fi
}
