/* test_rt_sparse.c — the big loops' solvers, nrt_sparse_newton (runtime/
 * sparse.c) and nrt_kinsol_klu (runtime/kinsol.c), on systems whose
 * solution is chosen first, so that the reference is independent of the
 * solver: a nonlinear tridiagonal system of 20000 unknowns, the
 * oscillator network's linear node balance (Jacobian reused across calls),
 * a singular system and a structure that does not match. */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "nutrt.h"

/* F_i(x) = 4 x_i - x_{i-1} - x_{i+1} + 0.1 x_i^3 + exp(x_i)/10 - b_i, b from x* */
typedef struct Tri { int n; double *b; long calls; } Tri;

static double tri_row(const double *x, int n, int i) {
  double l = i > 0 ? x[i - 1] : 0, r = i + 1 < n ? x[i + 1] : 0;
  return 4 * x[i] - l - r + 0.1 * x[i] * x[i] * x[i] + exp(x[i]) / 10;
}

static int tri_f(void *ctx, const double *x, double *r) {
  Tri *t = ctx;
  t->calls++;
  for (int i = 0; i < t->n; i++) r[i] = tri_row(x, t->n, i) - t->b[i];
  return 0;
}

/* tridiagonal structure, compressed columns, rows sorted */
static nrt_sparsity tri_pattern(int n, int **colptr, int **rowind) {
  int *cp = malloc(sizeof(int) * (size_t)(n + 1)), *ri = malloc(sizeof(int) * (size_t)(3 * n));
  int k = 0;
  for (int j = 0; j < n; j++) {
    cp[j] = k;
    for (int i = j - 1; i <= j + 1; i++)
      if (i >= 0 && i < n) ri[k++] = i;
  }
  cp[n] = k;
  *colptr = cp; *rowind = ri;
  return (nrt_sparsity){n, k, cp, ri};
}

/* Either solver, through one signature; its workspace kept between calls. */
typedef struct Solver {
  const char *name;
  int kinsol;
  nrt_sparse *newton_ws;
  nrt_kinsol_ws *kinsol_ws;
} Solver;

static int solve(Solver *v, nrt_resfn f, void *ctx, int n, double *x, const nrt_sparsity *S,
                 nrt_solver_stats *st, nrt_err *err) {
  return v->kinsol ? nrt_kinsol_klu(f, ctx, n, x, S, &v->kinsol_ws, NULL, st, err)
                   : nrt_sparse_newton(f, ctx, n, x, S, &v->newton_ws, NULL, st, err);
}

static void solver_reset(Solver *v) {
  nrt_sparse_free(v->newton_ws);
  nrt_kinsol_free(v->kinsol_ws);
  v->newton_ws = NULL;
  v->kinsol_ws = NULL;
}

static char name_buf[128];
static const char *name(const Solver *v, const char *what) {
  snprintf(name_buf, sizeof name_buf, "%s.%s", v->name, what);
  return name_buf;
}

static void test_nonlinear(Solver *v) {
  int n = 20000;
  double *xs = malloc(sizeof(double) * (size_t)n), *x = calloc((size_t)n, sizeof(double));
  Tri t = {n, malloc(sizeof(double) * (size_t)n), 0};
  for (int i = 0; i < n; i++) xs[i] = sin(0.001 * i) + 0.5 * cos(0.37 * i);
  for (int i = 0; i < n; i++) t.b[i] = tri_row(xs, n, i);
  int *cp, *ri;
  nrt_sparsity S = tri_pattern(n, &cp, &ri);
  nrt_solver_stats st = {0};
  nrt_err err = {0};
  int s = solve(v, tri_f, &t, n, x, &S, &st, &err);
  check_true(name(v, "nonlinear_status"), s == 0, err.msg);
  double e = 0;
  for (int i = 0; i < n; i++) e = fmax(e, fabs(x[i] - xs[i]));
  check_near(name(v, "nonlinear_solution"), e, 0, 0, 1e-9);
  /* three colors for a tridiagonal structure: a Jacobian costs 3 evaluations, not n */
  check_true(name(v, "nonlinear_few_evaluations"), t.calls < 100, "more than 100 residual evaluations");
  check_true(name(v, "nonlinear_counted"), st.fevals == t.calls, "the statistics miss residual evaluations");
  solver_reset(v);
  free(xs); free(x); free(t.b); free(cp); free(ri);
}

/* massless nodes: kc (y[i-1] - y[i]) + kc (y[i+1] - y[i]) + k (x[i] - y[i]) = 0 */
typedef struct Net { int n; const double *xm; long calls; } Net;

static int net_f(void *ctx, const double *y, double *r) {
  Net *w = ctx;
  w->calls++;
  for (int i = 0; i < w->n; i++) {
    double l = i > 0 ? y[i - 1] : 0, rr = i + 1 < w->n ? y[i + 1] : 0;
    r[i] = (l - y[i]) + (rr - y[i]) + (w->xm[i] - y[i]);
  }
  return 0;
}

static void test_reuse(Solver *v) {
  int n = 5000;
  double *xm = malloc(sizeof(double) * (size_t)n), *y = calloc((size_t)n, sizeof(double));
  double *ys = malloc(sizeof(double) * (size_t)n);
  int *cp, *ri;
  nrt_sparsity S = tri_pattern(n, &cp, &ri);
  nrt_solver_stats st = {0};
  nrt_err err = {0};
  int bad = 0;
  double worst = 0;
  for (int call = 0; call < 5; call++) {
    /* choose the node positions, make the masses' positions that balance them */
    for (int i = 0; i < n; i++) ys[i] = cos(0.01 * i + call);
    for (int i = 0; i < n; i++) {
      double l = i > 0 ? ys[i - 1] : 0, rr = i + 1 < n ? ys[i + 1] : 0;
      xm[i] = 3 * ys[i] - l - rr;
    }
    Net w = {n, xm, 0};
    if (solve(v, net_f, &w, n, y, &S, &st, &err)) bad++;
    for (int i = 0; i < n; i++) worst = fmax(worst, fabs(y[i] - ys[i]));
  }
  check_true(name(v, "reuse_status"), bad == 0, err.msg);
  check_near(name(v, "reuse_solution"), worst, 0, 0, 1e-10);
  /* a linear system: one Jacobian for all five calls (KINSOL: and the one of
   * the first call that gave its row scaling) */
  check_true(name(v, "reuse_jacobians"), st.jacobians == 1 + v->kinsol,
             "the linear system's Jacobian was made again");
  solver_reset(v);
  free(xm); free(y); free(ys); free(cp); free(ri);
}

/* r0 = x0 + x1 - 1, r1 = 2 x0 + 2 x1 - 2: singular */
static int sing_f(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = x[0] + x[1] - 1;
  r[1] = 2 * x[0] + 2 * x[1] - 3;
  return 0;
}

static void test_failures(Solver *v) {
  int cp[] = {0, 2, 4}, ri[] = {0, 1, 0, 1};
  nrt_sparsity S = {2, 4, cp, ri};
  double x[2] = {0, 0};
  nrt_err err = {0};
  int s = solve(v, sing_f, NULL, 2, x, &S, NULL, &err);
  check_true(name(v, "singular_status"), s == NRT_ESINGULAR, err.msg);
  check_true(name(v, "singular_message"), strstr(err.msg, "singular") != NULL, err.msg);
  solver_reset(v);
  nrt_sparsity wrong = {3, 4, cp, ri};
  s = solve(v, sing_f, NULL, 2, x, &wrong, NULL, &err);
  check_true(name(v, "wrong_structure"), s == NRT_EARG, err.msg);
  solver_reset(v);
}

int main(void) {
  Solver solvers[] = {{.name = "sparse"}, {.name = "kinsol_klu", .kinsol = 1}};
  for (int k = 0; k < 2; k++) {
    test_nonlinear(&solvers[k]);
    test_reuse(&solvers[k]);
    test_failures(&solvers[k]);
  }
  CHECK_DONE();
}
