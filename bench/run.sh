#!/bin/sh
# bench/run.sh [MODELS [SIZES]] — nutc on the bench/gen.sh models at growing
# sizes: processor time of each pass (NUTC_TIMES), peak memory of nutc
# (/usr/bin/time -v), size of the generated C, the C compiler's time (nutc
# build), and the simulation (the built simulator, CSV to /dev/null).
#
#   sh bench/run.sh                               # every model, 10^3 .. 10^6
#   sh bench/run.sh "cascade heat" "1000 10000"   # a few
#   SIM=0 sh bench/run.sh ...                     # no cc, no simulation
#   SIM_MAX=100000 sh bench/run.sh                # cc and simulation up to that N
#   APPEND=1 sh bench/run.sh flat ...             # add rows to results.csv
#
# Times are processor times (user + system), not wall: the machine may be
# shared.  cc_s is the C compiler's (nutc build's children), sim_s the
# simulator's; load1 the one-minute load average when the row was measured.
#
# Results: bench/out/results.csv, and on standard output a table with the
# growth exponent of each figure between consecutive sizes,
#   e = log(t2/t1) / log(n2/n1)   (1: linear, 2: quadratic).
# Needs /usr/bin/time (Debian package `time`).
set -eu
cd "$(dirname "$0")/.."
NUTC=${NUTC:-build/nutc}
OUT=${OUT:-bench/out}
MODELS=${1:-"cascade flat rcladder heat oscnet"}
SIZES=${2:-"1000 10000 100000 1000000"}
SIM=${SIM:-1}
SIM_MAX=${SIM_MAX:-1000000000}
export NUTC_CACHE=off
[ -x /usr/bin/time ] || { echo "bench/run.sh: needs /usr/bin/time (apt-get install time)" >&2; exit 2; }
mkdir -p "$OUT"
csv=$OUT/results.csv
[ "${APPEND:-0}" != 0 ] && [ -s "$csv" ] ||
  echo "model,n,relations,variables,parse_s,flatten_s,plan_s,emit_s,nutc_peak_kb,c_bytes,cc_s,sim_s,load1" >"$csv"

# cpu seconds of one pass from NUTC_TIMES output
pass() { awk -v p="$1" '$2 == p { for (i = 3; i < NF; i++) if ($i == "(cpu") print $(i + 1) }' "$2"; }

for m in $MODELS; do
  for n in $SIZES; do
    base=$OUT/$m-$n
    sh bench/gen.sh "$m" "$n" >"$base.nut"
    NUTC_TIMES=1 /usr/bin/time -v "$NUTC" emit "$base.nut" -o "$base.sim.c" 2>"$base.emit"
    peak=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$base.emit")
    rels=$(sed -n 's/.* \([0-9]*\) variables, [0-9]* parameters, \([0-9]*\) relations.*/\2/p' "$base.sim.c" | head -1)
    vars=$(sed -n 's/.* \([0-9]*\) variables, [0-9]* parameters, \([0-9]*\) relations.*/\1/p' "$base.sim.c" | head -1)
    cc=NA sim=NA
    if [ "$SIM" != 0 ] && [ "$n" -le "$SIM_MAX" ]; then
      # nutc build's processor time with its children's, less its own passes: the C compiler's
      NUTC_TIMES=1 /usr/bin/time -f "%U %S" -o "$base.buildtime" "$NUTC" build "$base.nut" -o "$base.sim" 2>"$base.build"
      own=$(awk '$1 == "nutc:" && $2 != "cc" { for (i = 3; i < NF; i++) if ($i == "(cpu") s += $(i + 1) } END { print s + 0 }' "$base.build")
      cc=$(tail -1 "$base.buildtime" | awk -v own="$own" '{ printf "%.3f", $1 + $2 - own }')
      /usr/bin/time -f "%U %S" -o "$base.simtime" "$base.sim" -o /dev/null 2>"$base.simerr" || true
      sim=$(tail -1 "$base.simtime" | awk '{ printf "%.3f", $1 + $2 }')
      rm -f "$base.sim"
    fi
    load=$(cut -d' ' -f1 /proc/loadavg)
    echo "$m,$n,$rels,$vars,$(pass parse "$base.emit"),$(pass flatten "$base.emit"),$(pass plan "$base.emit"),$(pass emit "$base.emit"),$peak,$(wc -c <"$base.sim.c"),$cc,$sim,$load" >>"$csv"
    tail -1 "$csv"
  done
done

echo
awk -F, 'NR > 1 {
  key = $1; n = $2
  pe = $7 + $8; all = $5 + $6 + $7 + $8; bpe = $9 * 1024 / ($3 > 0 ? $3 : 1)
  if (key == last) {
    l = log(n / pn)
    e1 = (ppe > 0 && pe > 0) ? sprintf("%.2f", log(pe / ppe) / l) : "-"
    e2 = (pall > 0 && all > 0) ? sprintf("%.2f", log(all / pall) / l) : "-"
    e3 = sprintf("%.2f", log($9 / ppk) / l)
    e4 = ($11 != "NA" && pcc != "NA" && pcc > 0 && $11 > 0) ? sprintf("%.2f", log($11 / pcc) / l) : "-"
  } else { e1 = e2 = e3 = e4 = "-" }
  printf "%-9s %8d rel %8d  plan+emit %7.3f s (e %s)  nutc %7.3f s (e %s)  peak %8d KB = %5.0f B/rel (e %s)  C %9d B  cc %s s (e %s)  sim %s s  load %s\n",
         key, n, $3, pe, e1, all, e2, $9, bpe, e3, $10, $11, e4, $12, $13
  last = key; pn = n; ppe = pe; pall = all; ppk = $9; pcc = $11
}' "$csv"
