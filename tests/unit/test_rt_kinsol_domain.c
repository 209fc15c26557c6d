/* test_rt_kinsol_domain.c — KINSOL (nrt_kinsol, dense, and nrt_kinsol_klu,
 * sparse with KLU) meets the domain of a square root: from a start inside
 * it, the full Newton step lands where the residual is not a number, the
 * residual function says so (a recoverable failure), and KINSOL's line
 * search shortens the step instead of stopping.  Closed forms:
 *   sqrt(x) = 2 from x = 100: the full step goes to x = -60; the root is 4;
 *   an orifice passing a given flow Q0, its drop dp and its flow q the
 *   unknowns, from dp 100 times too big: dp = (Q0/K)^2. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "nutrt.h"

typedef struct Count { long evals, outside; } Count;

static int root4(void *ctx, const double *x, double *r) {
  Count *c = ctx;
  c->evals++;
  if (x[0] < 0) c->outside++;
  r[0] = sqrt(x[0]) - 2;
  return 0;
}

/* an orifice passing a given flow Q0, unknowns its drop dp and its flow q:
 * q = K*sqrt(dp), q = Q0; dp = (Q0/K)^2.  From dp 100 times too big the
 * full Newton step goes to dp = -80 (Q0/K)^2. */
static const double K = 2e-8, Q0 = 4e-5;
static int orifice(void *ctx, const double *x, double *r) {
  Count *c = ctx;
  c->evals++;
  if (x[0] < 0) c->outside++;
  r[0] = x[1] - K * sqrt(x[0]);
  r[1] = x[1] - Q0;
  return 0;
}

static void test_dense(void) {
  Count c = {0, 0};
  double x = 100;
  nrt_err err = {0};
  nrt_solver_stats st = {0};
  int s = nrt_kinsol(root4, &c, 1, &x, NULL, &st, &err);
  check_true("kinsol.domain.root4.solved", s == 0, err.msg);
  check_near("kinsol.domain.root4.x", x, 4, 1e-10, 0);
  check_true("kinsol.domain.root4.met_boundary", c.outside > 0, "no trial point outside the domain: the test tests nothing");
}

static void test_orifice(int sparse) {
  Count c = {0, 0};
  double want = (Q0 / K) * (Q0 / K);
  double x[2] = {100 * want, Q0};
  nrt_err err = {0};
  nrt_solver_stats st = {0};
  int s;
  if (sparse) {
    static const int colptr[3] = {0, 1, 3}, rowind[3] = {0, 0, 1};
    nrt_sparsity S = {2, 3, colptr, rowind};
    nrt_kinsol_ws *ws = NULL;
    s = nrt_kinsol_klu(orifice, &c, 2, x, &S, &ws, NULL, &st, &err);
    nrt_kinsol_free(ws);
  } else {
    s = nrt_kinsol(orifice, &c, 2, x, NULL, &st, &err);
  }
  const char *kind = sparse ? "klu" : "dense";
  char name[80];
  snprintf(name, sizeof name, "kinsol.domain.orifice.%s.solved", kind);
  check_true(name, s == 0, err.msg);
  snprintf(name, sizeof name, "kinsol.domain.orifice.%s.dp", kind);
  check_near(name, x[0], want, 1e-9, 0);
  snprintf(name, sizeof name, "kinsol.domain.orifice.%s.q", kind);
  check_near(name, x[1], Q0, 1e-12, 0);
  snprintf(name, sizeof name, "kinsol.domain.orifice.%s.met_boundary", kind);
  check_true(name, c.outside > 0, "no trial point outside the domain: the test tests nothing");
}

int main(void) {
  test_dense();
  test_orifice(0);
  test_orifice(1);
  return check_failures ? 1 : 0;
}
