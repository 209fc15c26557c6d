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
run_task $D/objective_param_part.nut fi
expect_near fuzz.objective_param_part "$(csv_get "$TEST_OUT/fi.csv" tau)" "$(awk 'BEGIN { printf "%.17g", 2/log(10) }')" 1e-6
