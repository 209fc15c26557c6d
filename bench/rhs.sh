#!/bin/sh
# bench/rhs.sh [SIZES] — the generated right-hand side against the hand-written
# one (bench/hand/), same compiler and flags as nutc build uses for simulators
# (-O2 -std=c11 -fno-math-errno): processor time of one rhs evaluation at the
# start values, the minimum of ROUNDS runs (generated and hand interleaved),
# each REPS-scaled to ~0.2 s.
#
#   sh bench/rhs.sh                  # cascade and rcladder at 10^3 .. 10^5
#   ROUNDS=9 sh bench/rhs.sh "1000"
#   MODELS=rcladder_plain sh bench/rhs.sh "1000"
#
# rcladder is held to two hand-written versions: bench/hand/rcladder.c mirrors
# the generated code (divides by each R and C, the currents in an array),
# bench/hand/rcladder_plain.c is plain C (1/R and 1/C hoisted, one fused
# loop): the row rcladder_plain is the generated ladder against the latter.
#
#   IR=1 sh bench/rhs.sh "1000"     # instructions per rhs (callgrind) instead
#                                    # of ns: the same on a busy machine
#
#   KEEP=1 sh bench/rhs.sh 1000     # keep the binaries (bench/out/rhs-M-N.gen, .hand)
#
# Writes bench/out/rhs.csv: model,n,generated_ns,hand_ns,ratio (IR=1:
# instructions instead of ns).
set -eu
cd "$(dirname "$0")/.."
OUT=${OUT:-bench/out}
SIZES=${1:-"1000 10000 100000"}
ROUNDS=${ROUNDS:-5}
CC=${CC:-cc}
FLAGS="-O2 -std=c11 -fno-math-errno -D_POSIX_C_SOURCE=200809L -Iruntime"
LIBS="build/libnutrt.a -lsundials_cvode -lsundials_kinsol -lsundials_sunlinsoldense -lsundials_sunmatrixdense -lsundials_sunlinsolband -lsundials_sunmatrixband -lsundials_sunlinsolklu -lsundials_sunmatrixsparse -lsundials_nvecserial -lsundials_generic -lklu -lnlopt -llapack -lblas -lm"
mkdir -p "$OUT"
csv=$OUT/rhs.csv
echo "model,n,generated_ns,hand_ns,ratio" >"$csv"

# instructions per rhs: callgrind's count at 1000 evaluations less at 0
ir() {
  a=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" 1000 ${2:-} 2>&1 >/dev/null | sed -n 's/.*Collected : *\([0-9]*\).*/\1/p')
  b=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" 0 ${2:-} 2>&1 >/dev/null | sed -n 's/.*Collected : *\([0-9]*\).*/\1/p')
  awk -v a="$a" -v b="$b" 'BEGIN { printf "%.0f", (a - b) / 1000 }'
}

# "ns per rhs" of one run of a bench binary
ns() { "$@" | sed -n 's/.* \([0-9.]*\) ns per rhs.*/\1/p'; }
lower() { awk -v a="$1" -v b="${2:-}" 'BEGIN { print (b == "" || a + 0 < b + 0) ? a : b }'; }

# the generated and the hand-written rhs, min over ROUNDS runs each,
# interleaved (generated, hand, generated, ...: on a busy machine both see
# the same load); prints "g h"
both() {
  if [ "${IR:-0}" != 0 ]; then echo "$(ir "$2") $(ir "$3" "$4")"; return; fi
  r=0 g= h=
  while [ $r -lt "$ROUNDS" ]; do
    g=$(lower "$(ns "$2" "$1")" "$g")
    h=$(lower "$(ns "$3" "$1" "$4")" "$h")
    r=$((r + 1))
  done
  echo "$g $h"
}

for m in ${MODELS:-cascade rcladder rcladder_plain}; do
  gm=${m%_plain}   # the generated model
  case $m in
  cascade) setup='#define HAND_SETUP(m, n) (m = (Model){n, 0.1, 1})' ;;
  rcladder) setup='#define HAND_SETUP(m, n) (m = (Model){n, 1.0 / n, 1.0 / n, 1, calloc((size_t)n, sizeof(double))})' ;;
  rcladder_plain) setup='#define HAND_SETUP(m, n) (m = (Model){n, 1.0 / n, 1.0 / n, 1, NULL, 0, 0}, model_set(&m))' ;;
  esac
  for n in $SIZES; do
    base=$OUT/rhs-$m-$n
    sh bench/gen.sh "$gm" "$n" >"$base.nut"
    build/nutc emit "$base.nut" -o "$base.sim.c"
    $CC $FLAGS -DGENERATED="\"$PWD/$base.sim.c\"" bench/rhsbench.c $LIBS -o "$base.gen"
    printf '%s\n#include "%s"\n' "$setup" "$PWD/bench/hand/rhsbench_hand.c" >"$base.hand.c"
    $CC $FLAGS -DHAND="\"$PWD/bench/hand/$m.c\"" "$base.hand.c" $LIBS -o "$base.hand"
    reps=$((200000000 / n))   # ~0.2 s at ~1 ns per state
    set -- $(both "$reps" "$base.gen" "$base.hand" "$n")
    g=$1 h=$2
    echo "$m,$n,$g,$h,$(awk -v g="$g" -v h="$h" 'BEGIN { printf "%.3f", g / h }')" | tee -a "$csv"
    [ "${KEEP:-0}" != 0 ] || rm -f "$base.gen" "$base.hand"
  done
done
