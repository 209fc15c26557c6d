# bench/aileron/common.sh — shared by the aileron benchmarks (sourced).
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
NUTC=${NUTC:-$ROOT/build/nutc}
MODEL=$ROOT/examples/aileron/aileron.nut
OUT=${OUT:-$ROOT/build/bench-aileron}
mkdir -p "$OUT"
[ -x "$NUTC" ] || { echo "bench: build nutc first (make)" >&2; exit 2; }

# build TASK: the simulator $OUT/TASK (once per run of a script)
build() { "$NUTC" build "$MODEL" -t "$1" -o "$OUT/$1"; }   # (nutc caches the simulators)

# maxrel A.csv B.csv COL: max |b - a| over the rows of B whose time is in A,
# relative to max |a|
maxrel() {
  awk -F, -v col="$3" 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
    NR == FNR { r[sprintf("%.9f", $1)] = $c; next }
    { k = sprintf("%.9f", $1); if (!(k in r)) next; n++
      d = $c - r[k]; if (d < 0) d = -d; if (d > w) w = d; a = r[k] < 0 ? -r[k] : r[k]; if (a > m) m = a }
    END { if (!n || !m) print "nan"; else printf "%.2e\n", w / m }' "$1" "$2"
}

# timed RUNS CMD...: runs CMD RUNS times; prints "min_wall med_wall min_cpu med_cpu" [s]
timed() {
  local n=$1; shift
  local f=$OUT/times.$$
  : >"$f"
  for _ in $(seq "$n"); do
    ( TIMEFORMAT='%R %U %S'; time "$@" >/dev/null 2>&1 ) 2>>"$f"
  done
  awk '{ w[NR] = $1; c[NR] = $2 + $3 }
    function sort(a, n,   i, j, t) { for (i = 2; i <= n; i++) for (j = i; j > 1 && a[j-1] > a[j]; j--) { t = a[j]; a[j] = a[j-1]; a[j-1] = t } }
    END { n = NR; sort(w, n); sort(c, n); printf "%.3f %.3f %.3f %.3f\n", w[1], w[int((n+1)/2)], c[1], c[int((n+1)/2)] }' "$f"
  rm -f "$f"
}
