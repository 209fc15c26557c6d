#!/bin/sh
# bench/fmu/dd.sh — what fmi2GetDirectionalDerivative costs (docs/performance.md,
# "FMU directional derivatives"):
#   * nutc fmu of the aileron step (examples/aileron, task step_fi): processor
#     time (best of $REPEAT) and the sizes of the archive and of the library, by
#     this nutc and by the nutc of commit BASE (before the directional
#     derivatives), built from `git archive` in a scratch directory;
#   * the aileron FMU at a point 0.5 ms after the command step (tests/e2e/fmu/jac.c
#     --time): the 20x20 Jacobian of the derivatives by 20 directional
#     derivatives against 21 fmi2GetDerivatives (one-sided differences), and one
#     fmi2GetDerivatives, each after fmi2SetContinuousStates.
# Usage: sh bench/fmu/dd.sh [BASE]   (BASE: a commit, default c33fc92)
set -e
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
BASE=${1:-c33fc92}
REPEAT=${REPEAT:-3}
JACS=${JACS:-20000}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$TMP/base"
git -C "$ROOT" archive "$BASE" | tar -x -C "$TMP/base"
make -s -C "$TMP/base" -j2 build/nutc build/libnutrt.a >"$TMP/base.make" 2>&1 || { tail "$TMP/base.make"; exit 1; }
# cpu NUTC OUT: user + system seconds of one nutc fmu of the aileron, best of REPEAT
cpu() {
  for i in $(seq "$REPEAT"); do
    (cd "$TMP" && /usr/bin/time -f '%U %S' "$1" fmu "$ROOT/examples/aileron/aileron.nut" -t step_fi -o "$2" 2>&1 >/dev/null) |
      tail -1 | awk '{ printf "%.2f\n", $1 + $2 }'
  done | sort -g | head -1
}
size() { unzip -l "$1" | awk -v e="$2" '$4 ~ e { print $1 }'; }
printf '%-8s %12s %14s %12s %14s %14s\n' nutc "fmu cpu [s]" "archive [B]" ".so [B]" "model.c [B]" "fmu.c [B]"
for which in base this; do
  n=$NUTC; [ "$which" = base ] && n=$TMP/base/build/nutc
  t=$(cpu "$n" "$TMP/Aileron_$which.fmu")
  printf '%-8s %12s %14s %12s %14s %14s\n' "$which" "$t" "$(wc -c <"$TMP/Aileron_$which.fmu")" \
    "$(size "$TMP/Aileron_$which.fmu" 'binaries/linux64/.*[.]so$')" "$(size "$TMP/Aileron_$which.fmu" 'sources/model[.]c$')" \
    "$(size "$TMP/Aileron_$which.fmu" 'sources/fmu[.]c$')"
done
cc -std=c11 -O2 -D_POSIX_C_SOURCE=200809L -I"$ROOT/runtime" -o "$TMP/jac" "$ROOT/tests/e2e/fmu/jac.c" -ldl -lm
cc -std=c11 -O2 -D_POSIX_C_SOURCE=200809L -I"$ROOT/runtime" -o "$TMP/host" "$ROOT/tests/e2e/fmu/host.c" -lzip -ldl -lm
mkdir -p "$TMP/a"
"$TMP/host" unpack "$TMP/Aileron_this.fmu" "$TMP/a"
md() { xmllint --xpath "$1" "$TMP/a/modelDescription.xml"; }
unk=; kn=; nx=0
for d in $(md '//ModelStructure/Derivatives/Unknown/@index' | tr -c '0-9' '\n' | grep .); do
  s=$(md "string(//ModelVariables/ScalarVariable[$d]/Real/@derivative)")
  unk="$unk${unk:+,}$(md "string(//ModelVariables/ScalarVariable[$d]/@valueReference)")"
  kn="$kn${kn:+,}$(md "string(//ModelVariables/ScalarVariable[$s]/@valueReference)")@$nx"
  nx=$((nx + 1))
done
echo "the aileron FMU, $nx states, $JACS Jacobians (best of $REPEAT), seconds per Jacobian:"
for i in $(seq "$REPEAT"); do
  "$TMP/jac" "$TMP/a/binaries/linux64/Aileron_this.so" "$(md 'string(/fmiModelDescription/@guid)')" $nx 0.0105 20 1e-7 \
    "$unk" "$kn" --time "$JACS" 2>/dev/null
done | awk '{ if (!($2 in b) || $3 < b[$2]) b[$2] = $3 }
  END { printf "  %d directional derivatives  %.3g\n  %d fmi2GetDerivatives       %.3g\n  one fmi2GetDerivatives     %.3g\n",
        '"$nx"', b["dd"], '"$nx"' + 1, b["diff"], b["rhs"] }'
