/* test_rt_csv_plot.c — the result CSV round-trips doubles exactly and keeps
 * rows written before a failure; the SVG plot is well formed, names every
 * series, escapes XML, stacks series of different magnitude in panels and
 * survives degenerate data. */
#include "check.h"
#include "nutrt.h"

#include <dirent.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char *read_all(const char *path) {
  FILE *f = fopen(path, "r");
  if (!f) return NULL;
  size_t cap = 1 << 16, len = 0, got;
  char *s = malloc(cap);
  while ((got = fread(s + len, 1, cap - len - 1, f)) > 0) {
    len += got;
    if (cap - len < 2) s = realloc(s, cap *= 2);
  }
  s[len] = '\0';
  fclose(f);
  return s;
}

static int count(const char *s, const char *what) {
  int n = 0;
  for (const char *p = s; (p = strstr(p, what)); p += strlen(what)) n++;
  return n;
}

/* ---- CSV ------------------------------------------------------------------- */
static void test_csv_round_trip(void) {
  static const double rows[3][4] = {
    {0.1, 1.0 / 3, 1e-300, -2.5e17},
    {3.14159265358979323846, DBL_MIN / 4 /* subnormal */, DBL_MAX, -0.0},
    {2.0 / 3, 1e21 + 1e5, 123456789.123456789, 5e-324},
  };
  const char *names[] = {"t", "drive.fi", "p[2]", "Q"};
  nrt_err err = {0};
  remove("round.csv");
  nrt_csv *csv = nrt_csv_open("round.csv", 4, names, &err);
  if (!check_true("csv open", csv != NULL, err.msg)) return;
  nrt_csv_row(csv, rows[0]);
  /* written whole: no round.csv before close, the row already flushed to
   * the temporary file beside it (.nutc-PID-XXXXXX) */
  FILE *none = fopen("round.csv", "r");
  check_true("csv not there before close", none == NULL, "round.csv exists half written");
  if (none) fclose(none);
  char *early = NULL, prefix[64];
  snprintf(prefix, sizeof prefix, ".nutc-%d-", (int)getpid());
  DIR *d = opendir(".");
  for (struct dirent *e; d && (e = readdir(d));)
    if (strncmp(e->d_name, prefix, strlen(prefix)) == 0) early = read_all(e->d_name);
  if (d) closedir(d);
  check_true("csv row flushed", early && count(early, "\n") == 2, "row not in the temporary file before close");
  free(early);
  nrt_csv_row(csv, rows[1]);
  nrt_csv_row(csv, rows[2]);
  nrt_csv_close(csv);

  FILE *f = fopen("round.csv", "r");
  char line[1024];
  check_str("csv header", fgets(line, sizeof line, f), "t,drive.fi,p[2],Q\n");
  int exact = 1, nrows = 0;
  while (fgets(line, sizeof line, f)) {
    char *s = line, *end;
    for (int c = 0; c < 4; c++) {
      double v = strtod(s, &end);
      if (v != rows[nrows][c] || signbit(v) != signbit(rows[nrows][c])) exact = 0;
      s = end + 1;
    }
    nrows++;
  }
  fclose(f);
  check_true("csv three rows", nrows == 3, "wrong number of rows");
  check_true("csv %.17g round trip exact", exact, "a value did not read back bit for bit");
}

static void test_csv_errors(void) {
  nrt_err err = {0};
  const char *names[] = {"a"};
  nrt_csv *csv = nrt_csv_open("no-such-dir/x.csv", 1, names, &err);
  check_true("csv unwritable path", !csv && err.status == NRT_EIO &&
             strstr(err.msg, "no-such-dir/x.csv"), err.msg);
}

/* ---- SVG ------------------------------------------------------------------- */
/* Every element closed in order: a stack of tag names. */
static int well_formed(const char *s) {
  const char *stack[64];
  size_t lens[64];
  int depth = 0, seen_root = 0;
  for (const char *p = strchr(s, '<'); p; p = strchr(p, '<')) {
    const char *gt = strchr(p, '>');
    if (!gt) return 0;
    if (p[1] == '/') {
      size_t n = strcspn(p + 2, " >");
      if (!depth || lens[depth - 1] != n || strncmp(stack[depth - 1], p + 2, n)) return 0;
      depth--;
    } else if (gt[-1] != '/') {
      if (depth == 64) return 0;
      stack[depth] = p + 1;
      lens[depth++] = strcspn(p + 1, " >");
      seen_root = 1;
    }
    p = gt;
  }
  return depth == 0 && seen_root;
}

static void test_plot_basic(void) {
  enum { N = 201 };
  double t[N], x[N], v[N];
  for (int i = 0; i < N; i++) {
    t[i] = 0.5 * i / (N - 1);
    x[i] = 0.04 * t[i];          /* 0 .. 20 mm */
    v[i] = 0.04 + 0.001 * i / N; /* same magnitude as x: one panel */
  }
  x[100] = NAN;                  /* breaks the line */
  const char *names[] = {"cyl.x", "z<b&c"};
  const double *ys[] = {x, v};
  nrt_err err = {0};
  int st = nrt_plot_svg("basic.svg", "step \"response\"", "t", N, t, 2, names, ys, &err);
  if (!check_true("plot writes", st == NRT_OK, err.msg)) return;
  char *svg = read_all("basic.svg");
  check_true("plot starts with <svg", strncmp(svg, "<svg", 4) == 0, "no <svg at the start");
  check_true("plot well formed", well_formed(svg), "unbalanced tags");
  check_true("plot white background", strstr(svg, "fill=\"white\"") != NULL, "no white background");
  check_true("plot legend name", strstr(svg, ">cyl.x<") != NULL, "legend lacks cyl.x");
  check_true("plot escaped name", strstr(svg, ">z&lt;b&amp;c<") && !strstr(svg, "z<b"), "name not escaped");
  check_true("plot escaped title", strstr(svg, "step &quot;response&quot;") != NULL, "title not escaped");
  check_true("plot one panel", count(svg, "<clipPath") == 1, "expected one panel");
  /* ticks: x m → y axis 0, 2 mm, ..., 20 mm; t in s → 0 ... 500 ms */
  check_true("plot y tick 20 mm", strstr(svg, ">20 mm<") != NULL, "no 20 mm tick");
  check_true("plot x tick 500 ms", strstr(svg, ">500 ms<") != NULL, "no 500 ms tick");
  check_true("plot x axis label", strstr(svg, ">t [s]<") != NULL, "no t [s] label");
  /* the NaN splits cyl.x's path into two subpaths */
  const char *path = strstr(svg, "<path");
  const char *d = path ? strstr(path, " d=\"") : NULL;
  int moves = 0;
  for (const char *c = d ? d + 4 : ""; *c && *c != '"'; c++) moves += *c == 'M';
  check_true("plot NaN breaks line", moves == 2, "expected two subpaths");
  check_true("plot no nan text", !strstr(svg, "nan") && !strstr(svg, "inf"), "nan/inf in SVG");
  free(svg);
}

static void test_plot_panels(void) {
  enum { N = 50 };
  double t[N], p1[N], p2[N], q[N], fi[N];
  for (int i = 0; i < N; i++) {
    t[i] = i;
    p1[i] = 2e7 * sin(0.1 * i);  /* 20 MPa */
    p2[i] = 3e6;                 /* 3 MPa: within 20 of p1 */
    q[i] = 1e-4 * i;             /* up to 4.9e-3 */
    fi[i] = 0.2;                 /* constant */
  }
  const char *names[] = {"p1", "p2", "Q", "fi"};
  const double *ys[] = {p1, p2, q, fi};
  nrt_err err = {0};
  int st = nrt_plot_svg("panels.svg", "panels", "t", N, t, 4, names, ys, &err);
  if (!check_true("plot panels writes", st == NRT_OK, err.msg)) return;
  char *svg = read_all("panels.svg");
  /* groups: {p1, p2} Pa, {Q} m³/s, {fi} rad */
  check_true("plot three panels", count(svg, "<clipPath") == 3, "expected three panels");
  check_true("plot panels well formed", well_formed(svg), "unbalanced tags");
  check_true("plot panels legend", strstr(svg, ">p1<") && strstr(svg, ">p2<") && strstr(svg, ">Q<") &&
             strstr(svg, ">fi<"), "legend lacks a name");
  check_true("plot MPa ticks", strstr(svg, ">20 MPa<") != NULL, "no 20 MPa tick");
  free(svg);

  /* a current and a flow of the same size: an axis has one unit */
  const char *mixed[] = {"Iin", "Qp"};
  const double *same_size[] = {q, q};
  nrt_plot_svg("units.svg", "units", "t", N, t, 2, mixed, same_size, &err);
  svg = read_all("units.svg");
  check_true("plot one unit per panel", count(svg, "<clipPath") == 2 && strstr(svg, ">Iin [A]<") &&
             strstr(svg, ">Qp [m³/s]<"), "expected panels Iin [A] and Qp [m³/s]");
  free(svg);

  /* factor 5 apart: one panel */
  const double *close[] = {p1, p2};
  nrt_plot_svg("close.svg", "close", "t", N, t, 2, names, close, &err);
  svg = read_all("close.svg");
  check_true("plot factor 5 one panel", count(svg, "<clipPath") == 1, "expected one panel");
  free(svg);
}

static void test_plot_degenerate(void) {
  double t1[1] = {2}, y1[1] = {7};
  const char *names[] = {"x", "y"};
  const double *ys1[] = {y1};
  nrt_err err = {0};
  int st = nrt_plot_svg("point.svg", "one point", "t", 1, t1, 1, names, ys1, &err);
  char *svg = read_all("point.svg");
  check_true("plot single point", st == NRT_OK && well_formed(svg) && !strstr(svg, "nan") &&
             !strstr(svg, "inf"), err.msg);
  free(svg);

  double t[4] = {0, 1, 2, 3}, c[4] = {5, 5, 5, 5}, z[4] = {0, 0, 0, 0};
  const double *ys[] = {c, z};
  st = nrt_plot_svg("const.svg", "constant", "t", 4, t, 2, names, ys, &err);
  svg = read_all("const.svg");
  check_true("plot constant and zero", st == NRT_OK && well_formed(svg) && !strstr(svg, "nan") &&
             !strstr(svg, "inf"), err.msg);
  free(svg);

  double n4[4] = {NAN, NAN, NAN, NAN};
  const double *ysn[] = {n4};
  st = nrt_plot_svg("nan.svg", "all NaN", "t", 4, t, 1, names, ysn, &err);
  svg = read_all("nan.svg");
  check_true("plot all NaN", st == NRT_OK && well_formed(svg) && !strstr(svg, "nan"), err.msg);
  free(svg);

  st = nrt_plot_svg("empty.svg", "nothing", "t", 0, t, 1, names, ys, &err);
  svg = read_all("empty.svg");
  check_true("plot no points", st == NRT_OK && well_formed(svg), err.msg);
  free(svg);
}

int main(void) {
  test_csv_round_trip();
  test_csv_errors();
  test_plot_basic();
  test_plot_panels();
  test_plot_degenerate();
  CHECK_DONE();
}
