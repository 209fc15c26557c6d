#!/bin/sh
# Runs every test of nutc and prints the closing line "N passed, M failed".
#   tests/unit/*.c  C programs (runtime and compiler passes); each prints
#                   "PASS name" / "FAIL name: why" lines
#   tests/bad/*.nut malformed inputs; line 1 is "// error: <expected first line>"
#   tests/e2e/*.sh  end-to-end scripts using tests/lib.sh
# Usage: sh tests/run.sh [BUILD-DIR [TEST...]]
#   TEST          some tests only: unit/test_plan, bad, e2e/aileron (default: all)
#   TEST_JOBS=N   tests run N at a time (default 2; 1: one after the other)
#   TEST_TIMES=1  the wall seconds of each test, slowest first, before the closing line
# One e2e script alone, without this script (what a developer runs while iterating):
#   NUTC=$PWD/build/nutc NUTC_BUILD=$PWD/build TEST_OUT=/tmp/out sh tests/e2e/X.sh
#
# The tests run side by side, but each in a directory of its own and with its
# output in a file of its own; their results are reported in the order of
# the list below (unit, bad, e2e), each as soon as it and all before it are done.
BUILD=${1:-build}
[ $# -gt 0 ] && shift
ONLY=$*
JOBS=${TEST_JOBS:-2}
[ "$JOBS" -ge 1 ] 2>/dev/null || JOBS=1
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 2
# each run its own scratch directory, so that runs side by side (a sanitizer
# run, another developer's) do not clear each other's files; removed when
# everything passed, kept for a look when something failed
OUT=tests/out/$(basename "$BUILD").$$
rm -rf "$OUT"; mkdir -p "$OUT/unit" "$OUT/e2e"
export NUTC="$ROOT/$BUILD/nutc" NUTC_BUILD="$ROOT/$BUILD" TEST_OUT="$ROOT/$OUT"
# the simulators `nutc run` builds, shared by the tests of this run (a task two
# scripts run is compiled once) and by nobody else: a run starts cold, as on
# CI, and does not evict a user's own simulators from ~/.cache/nutc
export NUTC_CACHE="${NUTC_CACHE:-$ROOT/$OUT/cache}"
RT_LIBS="-lsundials_cvode -lsundials_kinsol -lsundials_sunlinsoldense -lsundials_sunmatrixdense -lsundials_sunlinsolband -lsundials_sunmatrixband -lsundials_sunlinsolklu -lsundials_sunmatrixsparse -lsundials_nvecserial -lsundials_generic -lklu -lnlopt -llapack -lblas -lm"
COMPILER_OBJS=$(ls "$BUILD"/compiler/*.o 2>/dev/null | grep -v -e '/main\.o$' -e '/fmu\.o$' -e '/view\.o$' -e '/serve\.o$')   # the commands: main, fmu (libzip), view (zlib), serve (libmicrohttpd)
log="$OUT/results.txt"; : >"$log"

# The tests, in the order their results are reported.
tests() {
  if [ -n "$ONLY" ]; then printf '%s\n' $ONLY; return; fi
  for src in tests/unit/test_*.c; do [ -f "$src" ] && echo "unit/$(basename "$src" .c)"; done
  echo bad
  for f in tests/e2e/*.sh; do [ -f "$f" ] && echo "e2e/$(basename "$f" .sh)"; done
}

# unit/NAME: compiled against the compiler's objects and the runtime, run in
# its directory (TEST_OUT stays $OUT: test_replay finds the project 3 up)
unit_test() {
  name=$1; dir="$OUT/unit/$name"
  if ! ${CC:-cc} -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -g -O1 ${NUTC_SIM_CFLAGS:-} \
       -Iruntime -Icompiler -Itests/unit -o "$dir/$name" "tests/unit/$name.c" $COMPILER_OBJS "$BUILD/libnutrt.a" $RT_LIBS -ludunits2 \
       >"$dir/build.txt" 2>&1; then
    echo "FAIL $name: does not compile: $(grep -m1 'error' "$dir/build.txt")"; sed 's/^/    /' "$dir/build.txt" | head -20
    return 0
  fi
  (cd "$dir" && "./$name")
}

# bad: the first line of stderr must be exactly the expected one (read by
# the shell itself: no head, sed or basename started 145 times)
bad_inputs() {
  for f in tests/bad/*.nut; do
    [ -f "$f" ] || continue
    IFS= read -r want <"$f"
    case $want in "// error: "*) want=${want#"// error: "} ;; *) want= ;; esac
    "$NUTC" check "$f" >/dev/null 2>"$OUT/bad/err"; st=$?
    got=; IFS= read -r got <"$OUT/bad/err"
    if [ "$st" -eq 1 ] && [ "$got" = "$want" ]; then echo "PASS bad/${f##*/}"
    else echo "FAIL bad/${f##*/}: status $st, got '$got', want '$want'"; fi
  done
}

run_test() {  # run_test TEST: its PASS/FAIL lines on stdout, its status
  case $1 in
    unit/*) unit_test "${1#unit/}" ;;
    bad) bad_inputs ;;
    e2e/*) TEST_OUT="$ROOT/$OUT/$1" sh "tests/$1.sh" ;;
    *) echo "FAIL $1: no such test (unit/NAME, bad, e2e/NAME)" ;;
  esac
}

# cpu [FILE]: the seconds of user and system time in what `times` wrote
cpu() { awk '{ for (i = 1; i <= NF; i++) { split($i, t, /[ms]/); c += 60*t[1] + t[2] } } END { printf "%.1f", c }' "${1:--}"; }

# A lane takes the tests in order, each that no other lane has taken
# (mkdir of its directory is the claim: it fails when the directory is there),
# and leaves its output in $OUT/TEST.log, its status in $OUT/TEST.status.
lane() {
  for t in $(tests); do
    mkdir "$OUT/$t" 2>/dev/null || continue
    start=$(date +%s.%N)
    # a subshell of its own, whose `times` are the CPU time of this test alone
    (run_test "$t"; st=$?; times >"$OUT/$t.cpu"; exit $st) >"$OUT/$t.log" 2>&1
    st=$?
    echo "$t $(cpu "$OUT/$t.cpu") $start $(date +%s.%N)" >>"$OUT/times.txt"
    echo $st >"$OUT/$t.status.tmp" && mv "$OUT/$t.status.tmp" "$OUT/$t.status"
  done
}

record() {  # record FILE-OF-OUTPUT EXIT-STATUS NAME
  grep -E '^(PASS|FAIL) ' "$1" >>"$log"
  if [ "$2" -ne 0 ] && ! grep -q '^FAIL ' "$1"; then
    echo "FAIL $3: exited with status $2" >>"$log"
  fi
  grep -E '^FAIL ' "$1" | sed 's/^/  /' >&2
  if [ "$2" -ne 0 ] && ! grep -q '^FAIL ' "$1"; then
    echo "  FAIL $3: exited with status $2"; tail -5 "$1" | sed 's/^/    /'
  fi >&2
}

run_start=$(date +%s.%N)
lanes=
for j in $(seq "$JOBS"); do lane & lanes="$lanes $!"; done
for t in $(tests); do
  until [ -f "$OUT/$t.status" ]; do
    alive=0; for p in $lanes; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive = 1 ] || { echo "FAIL $t: did not run (its lane died)" >"$OUT/$t.log"; echo 1 >"$OUT/$t.status"; break; }
    sleep 0.5
  done
  record "$OUT/$t.log" "$(cat "$OUT/$t.status")" "$t"
done
wait

# the tests' CPU and wall seconds (all with TEST_TIMES, else the five slowest);
# the run's wall time and the CPU time of all it ran (the children's line of `times`)
sort -k2 -rn "$OUT/times.txt" | awk -v all="${TEST_TIMES:-}" '
  all { printf "%7.1f s CPU %7.1f s wall  %s\n", $2, $4 - $3, $1; next }
  NR <= 5 { printf "%s %s %s", NR == 1 ? "(slowest, CPU s:" : ",", $1, $2 } END { if (!all && NR) print ")" }'
wall=$(awk -v s="$run_start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.0f", e - s }')
times >"$OUT/cpu.txt"   # in this shell: in a pipe or $(...), a subshell without children
echo "($(wc -l <"$OUT/times.txt") tests, $JOBS at a time: $wall s wall, $(sed -n 2p "$OUT/cpu.txt" | cpu) s CPU user+sys)"
pass=$(grep -c '^PASS ' "$log"); fail=$(grep -c '^FAIL ' "$log")
rm -rf "$ROOT/$OUT/cache"   # the simulators: nothing to look at, and large
if [ "$fail" -eq 0 ]; then rm -rf "$OUT"; else echo "(test files kept in $OUT)"; fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
