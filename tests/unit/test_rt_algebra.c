/* test_rt_algebra.c — LU, Newton, KINSOL and Wegstein against closed forms. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "nutrt.h"

typedef int (*solver_fn)(nrt_resfn, void *, int, double *, const nrt_solver_opts *,
                         nrt_solver_stats *, nrt_err *);

/* ---- LU ----------------------------------------------------------------- */

static void test_lu(void) {
  /* a zero in the first pivot position forces a row exchange */
  double a[9] = {0, 2, 1, 1, 1, 1, 2, 1, 0};
  double b[3] = {7, 6, 4};   /* = A * (1, 2, 3) */
  int piv[3];
  check_true("lu.factor", nrt_lu_factor(3, a, piv) == NRT_OK, "factor failed");
  nrt_lu_solve(3, a, piv, b);
  check_near("lu.x0", b[0], 1, 1e-14, 0);
  check_near("lu.x1", b[1], 2, 1e-14, 0);
  check_near("lu.x2", b[2], 3, 1e-14, 0);

  /* columns of Pa/(m³/s) and of 1 (dimensionless): the solution
   * (2e-3 m³/s, 1e8 Pa) */
  double s[4] = {1e7, 1e-4, 3e7, -2e-4};
  double sb[2] = {1e7 * 2e-3 + 1e-4 * 1e8, 3e7 * 2e-3 - 2e-4 * 1e8};
  int sp[2];
  check_true("lu.scaled.factor", nrt_lu_factor(2, s, sp) == NRT_OK, "factor failed");
  nrt_lu_solve(2, s, sp, sb);
  check_near("lu.scaled.x", sb[0], 2e-3, 1e-14, 0);
  check_near("lu.scaled.y", sb[1], 1e8, 1e-14, 0);

  double sing[4] = {1, 2, 2, 4};
  int spiv[2];
  int st = nrt_lu_factor(2, sing, spiv);
  check_true("lu.singular", st == NRT_ESINGULAR, "rank-1 matrix not reported");
  check_true("lu.singular.column", st == NRT_ESINGULAR && spiv[0] == 1,
             "wrong singular column");
  /* singular only up to rounding: 0.1*3 vs 0.3 */
  double near[4] = {0.1, 0.3, 1, 3};
  check_true("lu.rounding_singular", nrt_lu_factor(2, near, spiv) == NRT_ESINGULAR,
             "pivot at rounding level accepted");
}

/* ---- test systems -------------------------------------------------------- */

/* Rosenbrock's system: 10(y - x²) = 0, 1 - x = 0; root (1, 1). */
static int rosen(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = 10 * (x[1] - x[0] * x[0]);
  r[1] = 1 - x[0];
  return 0;
}

/* Circle and line: x² + y² = 4, x = y; root (√2, √2) from the first quadrant. */
static int circle(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = x[0] * x[0] + x[1] * x[1] - 4;
  r[1] = x[0] - x[1];
  return 0;
}

/* Three orifices in series between ps and pt: unknowns p1, p2 (Pa) and Q
 * (m³/s).  Residuals deliberately mix units: rows 0 and 2 in m³/s, row 1 in
 * Pa.  Q = k*sqrt(Δp) per orifice, so Q² Σ 1/k_i² = ps - pt. */
typedef struct orifices {
  double ps, pt, k[3];
} orifices;

static double ssqrt(double v) { return v >= 0 ? sqrt(v) : -sqrt(-v); }

static int orifice_res(void *ctx, const double *x, double *r) {
  const orifices *o = ctx;
  double p1 = x[0], p2 = x[1], Q = x[2];
  r[0] = Q - o->k[0] * ssqrt(o->ps - p1);
  r[1] = (p1 - p2) - Q * fabs(Q) / (o->k[1] * o->k[1]);
  r[2] = Q - o->k[2] * ssqrt(p2 - o->pt);
  return 0;
}

static orifices orifice_case(void) {
  /* k = Cd*A*sqrt(2/rho): Cd 0.62, rho 870, areas 1, 1.5, 0.8 mm² */
  double c = 0.62 * sqrt(2 / 870.0);
  orifices o = {.ps = 21e6, .pt = 0.3e6, .k = {c * 1e-6, c * 1.5e-6, c * 0.8e-6}};
  return o;
}

static void orifice_exact(const orifices *o, double *p1, double *p2, double *Q) {
  double s = 0;
  for (int i = 0; i < 3; i++) s += 1 / (o->k[i] * o->k[i]);
  *Q = sqrt((o->ps - o->pt) / s);
  *p1 = o->ps - *Q * *Q / (o->k[0] * o->k[0]);
  *p2 = o->pt + *Q * *Q / (o->k[2] * o->k[2]);
}

/* A leakage path and a tiny orifice: Q = G (ps - p) = k sqrt(p); flows of
 * ~1e-10 m³/s against pressures of ~1e7 Pa. */
typedef struct leak {
  double ps, G, k;
} leak;

static int leak_res(void *ctx, const double *x, double *r) {
  const leak *l = ctx;
  r[0] = x[1] - l->G * (l->ps - x[0]);
  r[1] = x[1] - l->k * ssqrt(x[0]);
  return 0;
}

/* x² + 1 = 0 has no real root. */
static int no_root(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = x[0] * x[0] + 1;
  return 0;
}

/* Names for residual i ("FILE:i+1: residual i") and unknown i (x, y). */
static const char *test_name(void *ctx, int unknown, int i, char *buf, size_t size) {
  static const char *const vars[] = {"x", "y"};
  if (unknown) return i < 2 ? vars[i] : NULL;
  snprintf(buf, size, "%s:%d: residual %d", (const char *)ctx, i + 1, i);
  return buf;
}

/* y does not appear at all: the Jacobian's column for unknown #1 is zero. */
static int missing_y(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = x[0] - 1;
  r[1] = 2 * x[0] - 2;
  return 0;
}

/* The two equations are the same equation: the columns are dependent. */
static int dependent(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = x[0] + x[1] - 2;
  r[1] = 2 * x[0] + 2 * x[1] - 4;
  return 0;
}

/* A callback that fails the way a C method does: status 42, its own text. */
static int failing(void *ctx, const double *x, double *r) {
  nrt_err *e = ctx;
  r[0] = x[0];
  if (x[0] > 0.5) return 0;
  return nrt_fail(e, 42, NAN, "orifice_q: negative pressure");
}

static int nan_start(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = sqrt(x[0]) - 1;   /* NaN at the start x = -1 */
  return 0;
}

/* ---- Newton and KINSOL, one table of cases for both ---------------------- */

static void run_solver(const char *who, solver_fn solve) {
  char name[128];
  nrt_err err = {0};
  nrt_solver_stats st = {0};

  double x[3] = {-1.2, 1};
  int s = solve(rosen, NULL, 2, x, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.rosenbrock.status", who);
  check_true(name, s == NRT_OK, err.msg);
  snprintf(name, sizeof name, "%s.rosenbrock.x", who);
  check_near(name, x[0], 1, 1e-10, 0);
  snprintf(name, sizeof name, "%s.rosenbrock.y", who);
  check_near(name, x[1], 1, 1e-10, 0);

  double c[2] = {3, 0.5};
  s = solve(circle, NULL, 2, c, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.circle.status", who);
  check_true(name, s == NRT_OK, err.msg);
  snprintf(name, sizeof name, "%s.circle.x", who);
  check_near(name, c[0], sqrt(2), 1e-10, 0);
  snprintf(name, sizeof name, "%s.circle.y", who);
  check_near(name, c[1], sqrt(2), 1e-10, 0);

  /* orifices: poor start p1 = p2 = 1 MPa, Q = 0 */
  orifices o = orifice_case();
  double p1, p2, Q;
  orifice_exact(&o, &p1, &p2, &Q);
  double h[3] = {1e6, 1e6, 0};
  long calls0 = st.calls;
  s = solve(orifice_res, &o, 3, h, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.orifices.status", who);
  check_true(name, s == NRT_OK, err.msg);
  snprintf(name, sizeof name, "%s.orifices.p1", who);
  check_near(name, h[0], p1, 1e-9, 0);
  snprintf(name, sizeof name, "%s.orifices.p2", who);
  check_near(name, h[1], p2, 1e-9, 0);
  snprintf(name, sizeof name, "%s.orifices.Q", who);
  check_near(name, h[2], Q, 1e-9, 0);
  /* the worst start: everything zero, so no unknown has a scale */
  double h0[3] = {0, 0, 0};
  s = solve(orifice_res, &o, 3, h0, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.orifices_zero_start.status", who);
  check_true(name, s == NRT_OK, err.msg);
  snprintf(name, sizeof name, "%s.orifices_zero_start.p1", who);
  check_near(name, h0[0], p1, 1e-9, 0);
  snprintf(name, sizeof name, "%s.orifices_zero_start.Q", who);
  check_near(name, h0[2], Q, 1e-9, 0);
  calls0++;
  snprintf(name, sizeof name, "%s.stats.accumulate", who);
  check_true(name, st.calls == calls0 + 1 && calls0 == 3 && st.iterations > 0 &&
                       st.fevals > st.iterations && st.jacobians > 0,
             "stats not accumulated");

  /* leakage: Q ~ 1e-10 m³/s.  The user states the flow resolution (atol). */
  leak l = {.ps = 20e6, .G = 1e-17, .k = 3e-14};
  double sq = (-l.k + sqrt(l.k * l.k + 4 * l.G * l.G * l.ps)) / (2 * l.G);
  double lx[2] = {1e5, 0};
  nrt_solver_opts fine = {.atol = 1e-20};
  s = solve(leak_res, &l, 2, lx, &fine, &st, &err);
  snprintf(name, sizeof name, "%s.leak.status", who);
  check_true(name, s == NRT_OK, err.msg);
  snprintf(name, sizeof name, "%s.leak.p", who);
  check_near(name, lx[0], sq * sq, 1e-9, 0);
  snprintf(name, sizeof name, "%s.leak.Q", who);
  check_near(name, lx[1], l.k * sq, 1e-9, 0);

  /* failures */
  long fail0 = st.failures;
  double z[1] = {2};
  s = solve(no_root, NULL, 1, z, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.noroot.enoconv", who);
  check_true(name, s == NRT_ENOCONV, err.msg);
  snprintf(name, sizeof name, "%s.noroot.message", who);
  check_true(name, strstr(err.msg, "iterations") && strstr(err.msg, "residual"), err.msg);
  snprintf(name, sizeof name, "%s.noroot.best", who);
  check_true(name, isfinite(z[0]) && fabs(z[0]) < 2, "x is not the best iterate");

  double m[2] = {3, 5};
  s = solve(missing_y, NULL, 2, m, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.singular.zero_column", who);
  check_true(name, s == NRT_ESINGULAR && strstr(err.msg, "unknown #1"), err.msg);

  double d[2] = {3, 5};
  s = solve(dependent, NULL, 2, d, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.singular.dependent", who);
  check_true(name, s == NRT_ESINGULAR, err.msg);


  nrt_err cb = {0};
  double u[1] = {0.2};
  s = solve(failing, &cb, 1, u, NULL, &st, &cb);
  snprintf(name, sizeof name, "%s.callback.status", who);
  check_true(name, s == 42, "callback status not passed back");
  snprintf(name, sizeof name, "%s.callback.message", who);
  check_str(name, cb.msg, "orifice_q: negative pressure");

  double v[1] = {-1};
  s = solve(nan_start, NULL, 1, v, NULL, &st, &err);
  snprintf(name, sizeof name, "%s.nan_start", who);
  check_true(name, s == NRT_ENAN, err.msg);
  snprintf(name, sizeof name, "%s.stats.failures", who);
  check_true(name, st.failures == fail0 + 5, "failures not counted");

  /* named: the solver writes the caller's names, not its slot numbers */
  nrt_solver_opts named = {.name = test_name, .name_ctx = "m.nut"};
  double m2[2] = {3, 5};
  s = solve(missing_y, NULL, 2, m2, &named, &st, &err);
  snprintf(name, sizeof name, "%s.named.zero_column", who);
  check_true(name, s == NRT_ESINGULAR && strstr(err.msg, "no residual depends on y (= 5)") && !strchr(err.msg, '#'),
             err.msg);
  double z2[1] = {2};
  s = solve(no_root, NULL, 1, z2, &named, &st, &err);
  snprintf(name, sizeof name, "%s.named.noconv", who);
  check_true(name, s == NRT_ENOCONV && strstr(err.msg, "largest in m.nut:1: residual 0, where it is") && !strchr(err.msg, '#'),
             err.msg);
  double d2[2] = {3, 5};
  s = solve(dependent, NULL, 2, d2, &named, &st, &err);
  snprintf(name, sizeof name, "%s.named.dependent", who);
  check_true(name, s == NRT_ESINGULAR && !strchr(err.msg, '#') && (strstr(err.msg, " x ") || strstr(err.msg, " y ")),
             err.msg);
}

/* ---- Wegstein ------------------------------------------------------------ */

static int cosine(void *ctx, const double *x, double *g) {
  long *evals = ctx;
  (*evals)++;
  g[0] = cos(x[0]);
  return 0;
}

static int slow_monotone(void *ctx, const double *x, double *g) {
  long *evals = ctx;
  (*evals)++;
  g[0] = (x[0] * x[0] + 6) / 5;   /* fixed points 2 (attracting) and 3 */
  return 0;
}

static int linear2(void *ctx, const double *x, double *g) {
  (void)ctx;
  g[0] = 0.5 * x[1] + 1;    /* fixed point (10/7, 6/7) */
  g[1] = 0.25 * x[0] + 0.5;
  return 0;
}

static int nonlinear2(void *ctx, const double *x, double *g) {
  (void)ctx;
  g[0] = sqrt(3 + x[1]);    /* fixed point (2, 1) */
  g[1] = x[0] * x[0] / 4;
  return 0;
}

static int repelling(void *ctx, const double *x, double *g) {
  (void)ctx;
  g[0] = 2 * x[0] + 1;      /* fixed point -1, |g'| = 2 */
  return 0;
}

static void test_wegstein(void) {
  nrt_err err = {0};
  nrt_solver_stats st = {0};
  long evals = 0;
  double x[1] = {1};
  int s = nrt_wegstein(cosine, &evals, 1, x, NULL, &st, &err);
  check_true("wegstein.cos.status", s == NRT_OK, err.msg);
  check_near("wegstein.cos.dottie", x[0], 0.7390851332151607, 1e-10, 0);
  /* g' = -sin(x) < 0: the best q (~0.4) lies outside the default [-5, 0],
   * so only a wider bound accelerates; plain substitution needs ~60 */
  check_true("wegstein.cos.default_evals", evals > 40, "default q range changed?");
  long evals_default = evals;
  evals = 0;
  x[0] = 1;
  nrt_solver_opts damp = {.qmin = -5, .qmax = 0.9};
  s = nrt_wegstein(cosine, &evals, 1, x, &damp, &st, &err);
  check_near("wegstein.cos.wide_q", x[0], 0.7390851332151607, 1e-10, 0);
  check_true("wegstein.cos.accelerated", evals < 12, "no acceleration");
  printf("  wegstein cos: %ld evaluations, %ld with q up to 0.9\n", evals_default, evals);

  /* g = (x² + 6)/5, g'(2) = 0.8: slow monotone; q = -4 inside [-5, 0] */
  evals = 0;
  double mo[1] = {0};
  s = nrt_wegstein(slow_monotone, &evals, 1, mo, NULL, &st, &err);
  check_true("wegstein.monotone.status", s == NRT_OK, err.msg);
  check_near("wegstein.monotone.x", mo[0], 2, 1e-10, 0);
  check_true("wegstein.monotone.accelerated", evals < 15, "no acceleration");
  printf("  wegstein (x²+6)/5: %ld evaluations (direct substitution: ~110)\n", evals);

  double y[2] = {0, 0};
  s = nrt_wegstein(linear2, NULL, 2, y, NULL, &st, &err);
  check_true("wegstein.linear.status", s == NRT_OK, err.msg);
  check_near("wegstein.linear.x", y[0], 10.0 / 7, 1e-9, 0);
  check_near("wegstein.linear.y", y[1], 6.0 / 7, 1e-9, 0);

  double z[2] = {1, 0};
  s = nrt_wegstein(nonlinear2, NULL, 2, z, NULL, &st, &err);
  check_true("wegstein.nonlinear.status", s == NRT_OK, err.msg);
  check_near("wegstein.nonlinear.x", z[0], 2, 1e-9, 0);
  check_near("wegstein.nonlinear.y", z[1], 1, 1e-9, 0);
  check_true("wegstein.stats", st.calls == 5 && st.iterations > 0 && st.fevals > 0,
             "stats not accumulated");

  /* q clamped to [-5, 0] cannot stabilise g' = 2 (that needs q = 2) */
  double w[1] = {0};
  nrt_solver_opts few = {.maxit = 40};
  s = nrt_wegstein(repelling, NULL, 1, w, &few, &st, &err);
  check_true("wegstein.diverges", s == NRT_ENOCONV, err.msg);
  check_true("wegstein.diverges.best", w[0] == 0, "x is not the best iterate");
  /* with qmax = 2 allowed, the secant factor makes it exact in one step */
  nrt_solver_opts wide = {.qmin = -5, .qmax = 5};
  w[0] = 0;
  s = nrt_wegstein(repelling, NULL, 1, w, &wide, &st, &err);
  check_true("wegstein.wide_q.status", s == NRT_OK, err.msg);
  check_near("wegstein.wide_q.x", w[0], -1, 1e-10, 0);
}

static void test_names(void) {
  check_str("method.name", nrt_method_name(NRT_DOPRI5), "dopri5");
  check_true("method.parse", nrt_method_parse("cvode") == NRT_CVODE &&
                                 nrt_method_parse("twolevel") == NRT_TWOLEVEL &&
                                 nrt_method_parse("euler") == -1,
             "parse");
  nrt_err e;
  int s = nrt_fail(&e, NRT_ESTEP, 0.25, "step %d at t = %g", 3, 0.25);
  check_true("fail.fields", s == NRT_ESTEP && e.status == NRT_ESTEP && e.t == 0.25,
             "fields");
  check_str("fail.msg", e.msg, "step 3 at t = 0.25");
  check_str("status.name", nrt_status_name(NRT_ENOCONV), "did not converge");
}

int main(void) {
  test_names();
  test_lu();
  run_solver("newton", nrt_newton);
  run_solver("kinsol", nrt_kinsol);
  test_wegstein();
  CHECK_DONE();
}
