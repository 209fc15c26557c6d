/* test_rt_driver.c — nrt_main on hand-written models, as the code generator
 * would write them: a static x = sqrt(a) (one point, a sweep, a failing
 * sweep), an exponential decay y' = -k y (rk4, dopri5, a failing rhs), and
 * the command-line errors. */
#include "check.h"
#include "nutrt.h"

#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ---- running nrt_main with stdout/stderr captured ------------------------ */
static char captured_out[8192], captured_err[8192];

static void slurp(const char *path, char *buf, size_t size) {
  FILE *f = fopen(path, "r");
  size_t n = f ? fread(buf, 1, size - 1, f) : 0;
  buf[n] = '\0';
  if (f) fclose(f);
}

/* argv is NULL-terminated; argv[0] is supplied. */
static int run(const nrt_model *m, const char *const *args) {
  char *argv[32];
  int argc = 0;
  argv[argc++] = "sim";
  for (; *args; args++) argv[argc++] = (char *)*args;
  argv[argc] = NULL;
  fflush(stdout);
  fflush(stderr);
  int saved_out = dup(1), saved_err = dup(2);
  int fo = open("driver.stdout", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int fe = open("driver.stderr", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(fo, 1);
  dup2(fe, 2);
  int st = nrt_main(m, argc, argv);
  fflush(stdout);
  fflush(stderr);
  dup2(saved_out, 1);
  dup2(saved_err, 2);
  close(fo); close(fe); close(saved_out); close(saved_err);
  slurp("driver.stdout", captured_out, sizeof captured_out);
  slurp("driver.stderr", captured_err, sizeof captured_err);
  return st;
}

/* A CSV as a header line and rows of numbers. */
typedef struct Csv { char header[1024]; int nrows, ncols; double v[2000][3]; } Csv;

static int read_csv(const char *path, Csv *c) {
  FILE *f = fopen(path, "r");
  memset(c, 0, sizeof *c);
  if (!f) return 0;
  char line[1024];
  if (fgets(line, sizeof line, f)) {
    line[strcspn(line, "\n")] = '\0';
    snprintf(c->header, sizeof c->header, "%s", line);
  }
  while (c->nrows < 2000 && fgets(line, sizeof line, f)) {
    char *s = line, *end;
    int col = 0;
    while (col < 3) {
      double x = strtod(s, &end);
      if (end == s) break;
      c->v[c->nrows][col++] = x;
      if (*end != ',') break;
      s = end + 1;
    }
    c->ncols = col;
    c->nrows++;
  }
  fclose(f);
  return 1;
}

/* ---- model (a): x = sqrt(a) ------------------------------------------------- */
static const char *const sq_params[] = {"a", "orifice.Cd"};
static const double sq_defaults[] = {4, 0.62};
static const char *const sq_outs[] = {"x", "prev"};

static int sq_derive(nrt_inst *in) { (void)in; return 0; }
static int sq_start(nrt_inst *in, double *y) { (void)y; in->v[0] = -1; return 0; }
/* v[1] remembers the solution it started from: shows the warm start */
static int sq_solve(nrt_inst *in) {
  if (in->p[0] > 10) return nrt_fail(&in->err, NRT_ENOCONV, NAN, "no root found");
  in->v[1] = in->v[0];
  in->v[0] = sqrt(in->p[0]);
  return 0;
}
static void sq_output(nrt_inst *in, double *row) { row[0] = in->v[0]; }
static void sq_output2(nrt_inst *in, double *row) { row[0] = in->v[0]; row[1] = in->v[1]; }

static nrt_model square_model(void) {
  return (nrt_model){
    .task = "root", .where = "test.nut:1", .kind = NRT_STATIC, .nparams = 2, .nvars = 2,
    .param_names = sq_params, .param_defaults = sq_defaults, .nout = 1, .out_names = sq_outs,
    .sweep_param = -1, .derive = sq_derive, .start = sq_start, .solve = sq_solve, .output = sq_output,
  };
}

static void test_static(void) {
  nrt_model m = square_model();
  int st = run(&m, (const char *[]){"-p", "a=9", "-o", "out.csv", NULL});
  check_true("static exit 0", st == 0, captured_err);
  Csv c;
  read_csv("out.csv", &c);
  check_str("static header", c.header, "x");
  check_true("static one row", c.nrows == 1 && c.ncols == 1, "expected one row of one value");
  check_near("static x = sqrt(9) = 3", c.v[0][0], 3, 0, 0);
  /* the default a = 4 */
  run(&m, (const char *[]){"-o", "out.csv", NULL});
  read_csv("out.csv", &c);
  check_near("static default a = 4", c.v[0][0], 2, 0, 0);
  /* a single point cannot be plotted: said, not an error */
  st = run(&m, (const char *[]){"-o", "out.csv", "--plot", "static.svg", NULL});
  check_true("static --plot is a note", st == 0 && strstr(captured_err, "nothing to plot") &&
             access("static.svg", F_OK) != 0, captured_err);
}

static void test_sweep(void) {
  nrt_model m = square_model();
  m.nout = 2;
  m.output = sq_output2;
  m.sweep_param = 0;
  m.sweep_a = 1;
  m.sweep_b = 16;
  m.sweep_n = 4;   /* a = 1, 6, 11, 16 */
  int st = run(&m, (const char *[]){"-o", "sweep.csv", NULL});
  /* a > 10 fails: rows for 1 and 6 stay, the error names a = 11 */
  check_true("sweep failure exit 1", st == 1, "expected status 1");
  check_true("sweep failure names the point", strstr(captured_err, "root: error: no root found") &&
             strstr(captured_err, "a = 11"), captured_err);
  Csv c;
  read_csv("sweep.csv", &c);
  check_str("sweep header", c.header, "a,x,prev");
  check_true("sweep rows before failure", c.nrows == 2, "expected the two rows before the failure");

  m.sweep_b = 10;  /* a = 1, 4, 7, 10 */
  st = run(&m, (const char *[]){"-o", "sweep.csv", "--plot", "sweep.svg", NULL});
  check_true("sweep exit 0", st == 0, captured_err);
  read_csv("sweep.csv", &c);
  check_true("sweep four rows", c.nrows == 4, "expected 4 rows");
  int ok = 1;
  for (int i = 0; i < 4 && i < c.nrows; i++) {
    double a = 1 + 3 * i;
    ok &= c.v[i][0] == a && c.v[i][1] == sqrt(a);
    /* warm start: each solve begins at the previous point's solution */
    ok &= c.v[i][2] == (i == 0 ? -1 : sqrt(a - 3));
  }
  check_true("sweep values and warm start", ok, "a row differs from a = 1+3i, x = sqrt(a)");
  FILE *svg = fopen("sweep.svg", "r");
  char head[8] = "";
  if (svg) { if (!fgets(head, sizeof head, svg)) head[0] = '\0'; fclose(svg); }
  check_true("sweep plot written", strncmp(head, "<svg", 4) == 0, "no sweep.svg");
  st = run(&m, (const char *[]){"-p", "a=3", NULL});
  check_true("sweep -p on the swept parameter", st == 2 && strstr(captured_err, "swept"), captured_err);
}

/* ---- model (b): y' = -k y, y(0) = 1 ------------------------------------------- */
static const char *const dec_params[] = {"k", "fail_at"};
static const double dec_defaults[] = {2, 1e300};
static const char *const dec_outs[] = {"y", "ydot"};

static int dec_derive(nrt_inst *in) { (void)in; return 0; }
static int dec_start(nrt_inst *in, double *y) { y[0] = 1; in->v[0] = 1; return 0; }
static int dec_rhs(nrt_inst *in, double t, const double *y, double *ydot) {
  if (t > in->p[1]) return nrt_fail(&in->err, NRT_EUSER, NAN, "valve stuck");
  in->v[0] = y[0];
  in->v[1] = -in->p[0] * y[0];
  ydot[0] = in->v[1];
  return 0;
}
static void dec_output(nrt_inst *in, double *row) { row[0] = in->v[0]; row[1] = in->v[1]; }

static nrt_model decay_model(void) {
  return (nrt_model){
    .task = "decay", .where = "test.nut:9", .kind = NRT_TRANSIENT, .nparams = 2, .nvars = 2,
    .nstates = 1, .param_names = dec_params, .param_defaults = dec_defaults, .nout = 2,
    .out_names = dec_outs, .sweep_param = -1, .method = NRT_RK4, .t0 = 0, .t1 = 1, .dt = 0.01,
    .derive = dec_derive, .start = dec_start, .rhs = dec_rhs, .output = dec_output,
  };
}

static void check_decay(const char *name, const char *method, double k, double rtol) {
  nrt_model m = decay_model();
  char kset[32], label[96];
  snprintf(kset, sizeof kset, "k=%g", k);
  int st = run(&m, (const char *[]){"--method", method, "-p", kset, "--t1", "0.8", "-o", "decay.csv", NULL});
  snprintf(label, sizeof label, "%s exit 0", name);
  check_true(label, st == 0, captured_err);
  Csv c;
  read_csv("decay.csv", &c);
  snprintf(label, sizeof label, "%s header", name);
  check_str(label, c.header, "t,y,ydot");
  int last = c.nrows - 1;
  snprintf(label, sizeof label, "%s rows", name);
  check_true(label, c.nrows == 81, "expected t = 0, 0.01, ..., 0.8");
  if (last < 0) return;
  snprintf(label, sizeof label, "%s last t is t1", name);
  check_near(label, c.v[last][0], 0.8, 0, 0);
  snprintf(label, sizeof label, "%s y(t1) = exp(-k t1)", name);
  check_near(label, c.v[last][1], exp(-k * 0.8), rtol, 0);
  /* output after an rhs at (t, y): ydot = -k y on every row */
  int consistent = 1;
  for (int i = 0; i < c.nrows; i++) consistent &= fabs(c.v[i][2] + k * c.v[i][1]) <= 1e-15;
  snprintf(label, sizeof label, "%s rows consistent", name);
  check_true(label, consistent, "a row's ydot is not -k*y: v is stale");
}

static void test_transient(void) {
  check_decay("rk4", "rk4", 3, 1e-7);
  check_decay("dopri5", "dopri5", 3, 1e-5);

  nrt_model m = decay_model();
  int st = run(&m, (const char *[]){"-p", "fail_at=0.5", "-o", "fail.csv", NULL});
  check_true("rhs failure exit 1", st == 1, "expected status 1");
  check_true("rhs failure message with time", strncmp(captured_err, "decay: error: valve stuck (at t = 0.5", 37) == 0,
             captured_err);
  Csv c;
  read_csv("fail.csv", &c);
  check_true("rhs failure keeps rows", c.nrows >= 50 && c.v[c.nrows - 1][0] <= 0.5,
             "expected the rows up to t = 0.5");

  st = run(&m, (const char *[]){"-o", "plot.csv", "--plot", "decay.svg", "--stats", NULL});
  FILE *svg = fopen("decay.svg", "r");
  check_true("transient --plot", st == 0 && svg, captured_err);
  if (svg) fclose(svg);
  check_true("--stats", strstr(captured_err, "rhs evaluations") && strstr(captured_err, "wall time"),
             captured_err);

  /* the task asks for a plot: beside its CSV, .csv → .svg */
  static const int plot_y[] = {0};
  m.nplot = 1;
  m.plot_out = plot_y;
  m.output_path = "auto.csv";
  remove("auto.svg");
  st = run(&m, (const char *[]){NULL});
  check_true("task plot beside the CSV", st == 0 && access("auto.svg", F_OK) == 0 &&
             access("auto.csv", F_OK) == 0, captured_err);
}

/* ---- the command line ------------------------------------------------------------ */
static void check_usage(const char *name, const nrt_model *m, const char *const *args, const char *want) {
  int st = run(m, args);
  int ok = st == 2 && strstr(captured_err, want) != NULL;
  if (!ok) fprintf(stdout, "  (status %d, stderr: %s)\n", st, captured_err);
  check_true(name, ok, want);
}

static void test_options(void) {
  nrt_model sq = square_model(), dec = decay_model();
  check_usage("unknown -p name", &sq, (const char *[]){"-p", "b=1", NULL}, "root: error: -p b=1: no parameter 'b'");
  check_usage("-p close name", &sq, (const char *[]){"-p", "Cd=1", NULL}, "did you mean orifice.Cd?");
  check_usage("-p not a number", &sq, (const char *[]){"-p", "a=9x", NULL}, "'9x' is not a number");
  check_usage("-p without =", &sq, (const char *[]){"-p", "a", NULL}, "-p expects name=value");
  check_usage("--dt abc", &dec, (const char *[]){"--dt", "abc", NULL}, "decay: error: --dt: 'abc' is not a number");
  check_usage("--dt negative", &dec, (const char *[]){"--dt", "-0.1", NULL}, "--dt must be positive");
  check_usage("--dt zero", &dec, (const char *[]){"--dt=0", NULL}, "--dt must be positive");
  check_usage("missing value", &dec, (const char *[]){"-o", NULL}, "option -o needs a value");
  check_usage("unknown option", &dec, (const char *[]){"--frobnicate", NULL}, "unknown option '--frobnicate'");
  check_usage("t1 before t0", &dec, (const char *[]){"--t0", "1", "--t1", "0.5", NULL}, "t1 = 0.5 is before t0 = 1");
  check_usage("unknown method", &dec, (const char *[]){"--method", "euler", NULL}, "unknown method 'euler'");
  check_usage("twolevel", &dec, (const char *[]){"--method", "twolevel", NULL},
              "method twolevel is not available for this task");
  check_usage("transient option on static", &sq, (const char *[]){"--t1", "2", NULL},
              "--t1 is a setting of transient tasks; task 'root' is static");

  int st = run(&dec, (const char *[]){"--help", NULL});
  check_true("--help", st == 0 && strstr(captured_out, "usage: decay") && strstr(captured_out, "fail_at"),
             captured_out);
  st = run(&dec, (const char *[]){"-p", "k=0.25", "--params", NULL});
  check_true("--params", st == 0 && strstr(captured_out, "k       = 0.25\n") &&
             strstr(captured_out, "fail_at = 1e+300\n"), captured_out);
}

int main(void) {
  test_static();
  test_sweep();
  test_transient();
  test_options();
  CHECK_DONE();
}
