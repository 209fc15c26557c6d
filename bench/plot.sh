#!/bin/sh
# bench/plot.sh [RESULTS.csv [DIR]] — log-log SVG plots of bench/run.sh's
# results (awk writes the SVG; no other tool needed):
#
#   DIR/scale_time.svg     per model: processor time of each nutc pass, of
#                          nutc in all, of cc and of the simulation against
#                          the number of relations, with a slope-1 guide
#   DIR/scale_memory.svg   nutc's peak memory against the number of
#                          relations, every model, with the 1 KiB per
#                          relation target
#
#   sh bench/plot.sh                                  # bench/out/results.csv -> docs/fig
set -eu
cd "$(dirname "$0")/.."
CSV=${1:-bench/out/results.csv}
DIR=${2:-docs/fig}
[ -s "$CSV" ] || { echo "bench/plot.sh: no results in $CSV (run bench/run.sh)" >&2; exit 2; }
mkdir -p "$DIR"

awk -F, -v time_svg="$DIR/scale_time.svg" -v mem_svg="$DIR/scale_memory.svg" '
function lg(v) { return log(v) / log(10) }
function fmtdec(e) { return e == 0 ? "1" : e == 1 ? "10" : "10<tspan dy=\"-5\" font-size=\"8\">" e "</tspan>" }
# a log-log panel at (px, py), size pw x ph, decades [x0, x1] x [y0, y1]
function panel(out, px, py, pw, ph, x0, x1, y0, y1, title, ylabel, xlabel,   e, X, Y) {
  printf "<g font-family=\"sans-serif\" font-size=\"10\">\n" > out
  printf "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" stroke=\"#444\"/>\n", px, py, pw, ph > out
  for (e = x0; e <= x1; e++) {
    X = px + (e - x0) / (x1 - x0) * pw
    printf "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>\n", X, py, X, py + ph > out
    printf "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%s</text>\n", X, py + ph + 13, fmtdec(e) > out
  }
  for (e = y0; e <= y1; e++) {
    Y = py + ph - (e - y0) / (y1 - y0) * ph
    printf "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#ddd\"/>\n", px, Y, px + pw, Y > out
    printf "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%s</text>\n", px - 4, Y + 3, fmtdec(e) > out
  }
  printf "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\" font-size=\"12\" font-weight=\"bold\">%s</text>\n", px + pw / 2, py - 6, title > out
  printf "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%s</text>\n", px + pw / 2, py + ph + 27, xlabel > out
  printf "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\" transform=\"rotate(-90 %g %g)\">%s</text>\n", px - 32, py + ph / 2, px - 32, py + ph / 2, ylabel > out
  printf "</g>\n" > out
  PX = px; PY = py; PW = pw; PH = ph; X0 = x0; X1 = x1; Y0 = y0; Y1 = y1
}
function sx(v) { return PX + (lg(v) - X0) / (X1 - X0) * PW }
function sy(v) { return PY + PH - (lg(v) - Y0) / (Y1 - Y0) * PH }
# a series: n points xs[1..n], ys[1..n]; values <= 0 (below the timer) left out
function series(out, n, xs, ys, color, dash, marker,   i, d, k) {
  d = ""; k = 0
  for (i = 1; i <= n; i++) if (ys[i] != "NA" && ys[i] > 0) { d = d (k++ ? " L" : "M") sprintf("%.1f %.1f", sx(xs[i]), sy(ys[i])) }
  if (k > 1) printf "<path d=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"1.6\"%s/>\n", d, color, dash ? " stroke-dasharray=\"" dash "\"" : "" > out
  for (i = 1; i <= n; i++) if (ys[i] != "NA" && ys[i] > 0) {
    if (marker == "s") printf "<rect x=\"%.1f\" y=\"%.1f\" width=\"5\" height=\"5\" fill=\"%s\"/>\n", sx(xs[i]) - 2.5, sy(ys[i]) - 2.5, color > out
    else printf "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2.6\" fill=\"%s\"/>\n", sx(xs[i]), sy(ys[i]), color > out
  }
}
function legend(out, x, y, label, color, dash) {
  printf "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"%s\" stroke-width=\"1.6\"%s/>\n", x, y, x + 18, y, color, dash ? " stroke-dasharray=\"" dash "\"" : "" > out
  printf "<text x=\"%g\" y=\"%g\" font-family=\"sans-serif\" font-size=\"10\">%s</text>\n", x + 22, y + 3, label > out
}
NR == 1 { next }
{
  m = $1
  if (!(m in nrow)) { models[++nm] = m; nrow[m] = 0 }
  k = ++nrow[m]
  R[m, k] = $3; PARSE[m, k] = $5; FLAT[m, k] = $6; PLAN[m, k] = $7; EMIT[m, k] = $8
  NUTC[m, k] = $5 + $6 + $7 + $8; PEAK[m, k] = $9 * 1024; CC[m, k] = $11; SIM[m, k] = $12
  if (xmin == "" || $3 < xmin) xmin = $3
  if ($3 > xmax) xmax = $3
  if ($9 * 1024 > pmax) pmax = $9 * 1024
  if (pmin == "" || $9 * 1024 < pmin) pmin = $9 * 1024
}
END {
  x0 = int(lg(xmin)); x1 = int(lg(xmax) + 0.999)
  if (x1 <= x0) x1 = x0 + 1
  # ---- time: one panel per model, the same axes
  ncol = 3; nrow_ = int((nm + ncol - 1) / ncol)
  pw = 250; ph = 190; W = 60 + ncol * (pw + 60) + 120; H = 50 + nrow_ * (ph + 70)
  out = time_svg
  printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\">\n", W, H, W, H > out
  printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n" > out
  printf "<text x=\"%d\" y=\"20\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"14\">nutc at scale: processor time against the number of relations (log-log)</text>\n", W / 2 > out
  ty0 = -3; ty1 = 3
  nph = split("parse flatten plan emit nutc cc sim", ph_names, " ")
  split("#1f77b4 #2ca02c #ff7f0e #d62728 #000000 #9467bd #8c564b", ph_colors, " ")
  split(" , , , ,,4 2,2 2", ph_dash, ",")
  for (i = 1; i <= nm; i++) {
    m = models[i]
    col = (i - 1) % ncol; row = int((i - 1) / ncol)
    panel(out, 70 + col * (pw + 60), 55 + row * (ph + 70), pw, ph, x0, x1, ty0, ty1, m, "seconds (CPU)", "relations")
    # slope-1 guide through nutc total at the largest size
    n = nrow[m]
    if (NUTC[m, n] > 0) {
      gx1 = 10 ^ x0; gy1 = NUTC[m, n] * gx1 / R[m, n]; gx2 = 10 ^ x1; gy2 = NUTC[m, n] * gx2 / R[m, n]
      printf "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#aaa\" stroke-dasharray=\"1 3\"/>\n", sx(gx1), sy(gy1), sx(gx2), sy(gy2) > out
    }
    for (p = 1; p <= nph; p++) {
      delete xs; delete ys
      for (k = 1; k <= n; k++) {
        xs[k] = R[m, k]
        v = ph_names[p] == "parse" ? PARSE[m, k] : ph_names[p] == "flatten" ? FLAT[m, k] : ph_names[p] == "plan" ? PLAN[m, k] : \
            ph_names[p] == "emit" ? EMIT[m, k] : ph_names[p] == "nutc" ? NUTC[m, k] : ph_names[p] == "cc" ? CC[m, k] : SIM[m, k]
        ys[k] = (v == "NA" || v == "") ? "NA" : (v + 0 < 10 ^ ty0 && v + 0 > 0) ? 10 ^ ty0 : v + 0
      }
      series(out, n, xs, ys, ph_colors[p], ph_dash[p], p >= 6 ? "s" : "c")
    }
  }
  lx = 70 + ncol * (pw + 60) - 20; ly = 70
  for (p = 1; p <= nph; p++) legend(out, lx, ly + 16 * (p - 1), ph_names[p] == "nutc" ? "nutc, all passes" : ph_names[p] == "sim" ? "simulation" : ph_names[p], ph_colors[p], ph_dash[p])
  printf "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"#aaa\" stroke-dasharray=\"1 3\"/>\n", lx, ly + 16 * nph, lx + 18, ly + 16 * nph > out
  printf "<text x=\"%g\" y=\"%g\" font-family=\"sans-serif\" font-size=\"10\">slope 1 (linear)</text>\n", lx + 22, ly + 16 * nph + 3 > out
  printf "<text x=\"%g\" y=\"%g\" font-family=\"sans-serif\" font-size=\"9\">times below 1 ms</text>\n", lx, ly + 16 * nph + 24 > out
  printf "<text x=\"%g\" y=\"%g\" font-family=\"sans-serif\" font-size=\"9\">drawn at 1 ms</text>\n", lx, ly + 16 * nph + 36 > out
  printf "</svg>\n" > out
  close(out)
  # ---- memory: every model in one panel
  out = mem_svg
  my0 = int(lg(pmin)); my1 = int(lg(pmax) + 0.999)
  if (my0 > int(lg(1024 * 10 ^ x0))) my0 = int(lg(1024 * 10 ^ x0))
  W = 560; H = 400
  printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\">\n", W, H, W, H > out
  printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n" > out
  panel(out, 70, 40, 330, 300, x0, x1, my0, my1, "nutc peak memory (RSS) against relations", "bytes", "relations")
  split("#1f77b4 #2ca02c #ff7f0e #d62728 #9467bd #8c564b", colors, " ")
  # the target: 1 KiB per relation
  printf "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#000\" stroke-dasharray=\"5 3\"/>\n", sx(10 ^ x0), sy(1024 * 10 ^ x0), sx(10 ^ x1), sy(1024 * 10 ^ x1) > out
  for (i = 1; i <= nm; i++) {
    m = models[i]; n = nrow[m]
    delete xs; delete ys
    for (k = 1; k <= n; k++) { xs[k] = R[m, k]; ys[k] = PEAK[m, k] }
    series(out, n, xs, ys, colors[(i - 1) % 6 + 1], "", "c")
    legend(out, 420, 60 + 16 * (i - 1), m, colors[(i - 1) % 6 + 1], "")
  }
  legend(out, 420, 60 + 16 * nm, "1 KiB per relation", "#000", "5 3")
  printf "</svg>\n" > out
  close(out)
}' "$CSV"
echo "$DIR/scale_time.svg $DIR/scale_memory.svg"
