#!/bin/sh
# bench/linear/run.sh — the cost of linear analysis (docs/performance.md,
# "Linear analysis and frequency response"):
#   * the aileron (examples/aileron/linear.nut, 20 states, 2 inputs): the
#     operating point and the differences (task poles), and a 200-point
#     Bode of both inputs by the linear model;
#   * the RC ladder of bench/gen.sh (N states, 1 input, 2 outputs) for N in
#     $SIZES: the same two (beyond 2000 states: the band path, no poles);
#   * the linearisation (+ 1 frequency) with A, B, C, D by the compiler's
#     exact derivatives (the default) and by differences (--differences,
#     in column groups), their right-hand sides and the differences' groups,
#     and the time nutc build takes for it (the exact derivatives' C included).
# Each figure is the best of $REPEAT runs of the built simulator (wall time,
# --stats), the build not counted.  Usage: sh bench/linear/run.sh [SIZES]
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
SIZES=${1:-10 100 300 1000 10000}
REPEAT=${REPEAT:-3}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
best() {  # best CMD...: the smallest "wall time" of REPEAT runs ("failed" when a run fails)
  for i in $(seq "$REPEAT"); do
    "$@" --stats -o /dev/null >"$TMP/run.out" 2>&1 || { echo failed; return; }
    sed -n 's/^  wall time *//p' "$TMP/run.out" | sed 's/ s$//'
  done | sort -g | head -1
}
cat >"$TMP/ail.nut" <<EOF2
use "$ROOT/examples/aileron/linear.nut";
task bode200 on Ehpcs {
  given Uin = 0, T = 0, pp = 21e6, pt = 0.3e6;
  find fi;
  frequency(f1 = 0.05, f2 = 200, n = 200, inputs = (Uin, T));
}
EOF2
"$NUTC" build "$TMP/ail.nut" -t poles -o "$TMP/ail_poles"
"$NUTC" build "$TMP/ail.nut" -t bode200 -o "$TMP/ail_bode"
cc -O2 -std=c11 -D_POSIX_C_SOURCE=200809L -I"$ROOT/runtime" "$ROOT/bench/linear/hess.c" "$ROOT/build/libnutrt.a" \
  $(make -s -C "$ROOT" rtlibs) -o "$TMP/hess"
printf '%-14s %8s %18s %14s %16s %16s %10s  %s\n' model states "lin. + 1 freq [s]" "+ poles [s]" "200-pt Bode [s]" \
  "differences [s]" "build [s]" "rhs exact / differences (groups)"
lin=$("$TMP/ail_bode" --stats -o /dev/null 2>&1 | sed -n 's/^  rhs evaluations *\([0-9]*\).*/\1/p')
printf '%-14s %8s %18s %14s %16s %16s %10s  (%s rhs)\n' aileron 20 - "$(best "$TMP/ail_poles")" "$(best "$TMP/ail_bode")" \
  "$(best "$TMP/ail_poles" --differences)" - "$lin"
for n in $SIZES; do
  sh "$ROOT/bench/gen.sh" rcladder "$n" | sed 's/^task sim on Ladder {/task bode on Ladder {/;
    s/  transient(t1 = 1, dt = 0.01, method = cvode);/  frequency(f1 = 0.01, f2 = 1e4, n = 200);/' >"$TMP/rc$n.nut"
  cat >>"$TMP/rc$n.nut" <<EOF2
task poles on Ladder { given u = 1; find seg[1].i1; linear; }
task point on Ladder { given u = 1; find seg[1].i1; frequency(f1 = 1, f2 = 1, n = 1); }
EOF2
  t0=$(date +%s.%N)
  NUTC_CACHE=off "$NUTC" build "$TMP/rc$n.nut" -t point -o "$TMP/rc${n}_point"
  build=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  for t in bode poles; do "$NUTC" build "$TMP/rc$n.nut" -t $t -o "$TMP/rc${n}_$t"; done
  # from 300 to 2000 states, 200 dense complex LUs of O(n^3) take minutes (reference BLAS);
  # beyond 2000 (NRT_LIN_DENSE) A is kept by its band, one zgbsv per frequency, and the
  # poles are refused (dense dgeev)
  bode=-; poles=-
  [ "$n" -le 300 ] || [ "$n" -gt 2000 ] && bode=$(best "$TMP/rc${n}_bode")
  [ "$n" -le 2000 ] && poles=$(best "$TMP/rc${n}_poles")
  rhs=$("$TMP/rc${n}_point" --stats -o /dev/null 2>&1 | sed -n 's/^  rhs evaluations *\([0-9]*\).*/\1/p')
  "$TMP/rc${n}_point" --differences --stats -o /dev/null >"$TMP/fd.out" 2>&1 || true
  rhsd=$(sed -n 's/^  rhs evaluations *\([0-9]*\).*/\1/p' "$TMP/fd.out")
  groups=$(sed -n 's/^  A, B, C, D .* in \([0-9]*\) groups.*/\1/p' "$TMP/fd.out")
  printf '%-14s %8s %18s %14s %16s %16s %10s  %s / %s (%s)\n' rcladder "$n" "$(best "$TMP/rc${n}_point")" "$poles" "$bode" \
    "$(best "$TMP/rc${n}_point" --differences)" "$build" "$rhs" "$rhsd" "${groups:-columns}"
done
# one complex LU per frequency against the Hessenberg form (random dense models)
[ -x "$TMP/hess" ] && "$TMP/hess" 10 20 50 100 300 1000
