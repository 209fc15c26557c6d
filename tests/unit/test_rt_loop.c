/* test_rt_loop.c — nrt_solve_loop against closed forms: starts outside the
 * domain of sqrt (with and without the extended residual), a two-unknown
 * network from all-zero starts by each loop solver, a cubic whose damped
 * Newton stalls, and the failure's words. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "nutrt.h"

static double K(double A) { return 0.62 * A * sqrt(2 / 870.0); }
static double xsqrt(int relax, double x) { return nrt_xsqrt(relax, x); }

/* the model's side: values (ps, pt), the relax flag, evaluations */
typedef struct Model { double v[2]; int relax; long evals; } Model;

/* divider: Ka*sqrt(ps - pm) = Kb*sqrt(pm - pt), tear pm */
static int divider(void *ctx, const double *x, double *r) {
  Model *m = ctx;
  m->evals++;
  r[0] = K(2e-6) * xsqrt(m->relax, m->v[0] - x[0]) - K(1e-6) * xsqrt(m->relax, x[0] - m->v[1]);
  return 0;
}

/* network: a -> (b | c) -> d, tears n1, n2 (residuals: the two nodes) */
static int network(void *ctx, const double *x, double *r) {
  Model *m = ctx;
  m->evals++;
  double qa = K(3e-6) * xsqrt(m->relax, m->v[0] - x[0]);
  double qbc = (K(1e-6) + K(2e-6)) * xsqrt(m->relax, x[0] - x[1]);
  double qd = K(4e-6) * xsqrt(m->relax, x[1] - m->v[1]);
  r[0] = qd - qbc;
  r[1] = qa - qbc;
  return 0;
}

static const char *const div_tear[1] = {"pm"};
static const char *const div_resid[1] = {"div.nut:7: a.Q = b.Q"};
static const int inputs[2] = {0, 1};

static void test_divider(void) {
  double ka = K(2e-6), kb = K(1e-6), ps = 1e6, pt = 0.3e6;
  double want = (ka * ka * ps + kb * kb * pt) / (ka * ka + kb * kb);
  for (int ext = 0; ext < 2; ext++) {
    Model m = {{ps, pt}, 0, 0};
    nrt_loop L = {1, NRT_LOOP_NEWTON, div_tear, div_resid, NULL, NULL, inputs, 2};
    double x = 10e6;   /* above the supply: sqrt(ps - pm) is not a number */
    nrt_err err = {0};
    nrt_solver_stats st = {0};
    int s = nrt_solve_loop(&L, divider, &m, ext ? &m.relax : NULL, m.v, &x, NULL, &st, &err);
    char name[64];
    snprintf(name, sizeof name, "loop.divider.%s", ext ? "extended" : "bracket");
    check_true(name, s == 0, err.msg);
    snprintf(name, sizeof name, "loop.divider.%s.pm", ext ? "extended" : "bracket");
    check_near(name, x, want, 1e-10, 0);
    snprintf(name, sizeof name, "loop.divider.%s.relax_off", ext ? "extended" : "bracket");
    check_true(name, m.relax == 0, "relax left on");
    snprintf(name, sizeof name, "loop.divider.%s.one_call", ext ? "extended" : "bracket");
    check_true(name, st.calls == 1 && st.failures == 0 && st.fevals == m.evals, "stats not of one successful call");
  }
}

static void test_network(void) {
  double ps = 21e6, pt = 0.3e6, ka = K(3e-6), kbc = K(1e-6) + K(2e-6), kd = K(4e-6);
  double q = sqrt((ps - pt) / (1 / (ka * ka) + 1 / (kbc * kbc) + 1 / (kd * kd)));
  double n1 = ps - q * q / (ka * ka), n2 = pt + q * q / (kd * kd);
  static const int colptr[3] = {0, 2, 4}, rowind[4] = {0, 1, 0, 1};
  nrt_sparsity S = {2, 4, colptr, rowind};
  const char *names[] = {"newton", "kinsol", "sparse", "kinsol_klu"};
  for (int solver = 0; solver < 4; solver++) {
    Model m = {{ps, pt}, 0, 0};
    void *ws = NULL;
    nrt_loop L = {2, solver, NULL, NULL, &S, &ws, inputs, 2};
    double x[2] = {0, 0};   /* no start values: sqrt(0 - pt) */
    nrt_err err = {0};
    int s = nrt_solve_loop(&L, network, &m, &m.relax, m.v, x, NULL, NULL, &err);
    char name[64];
    snprintf(name, sizeof name, "loop.network.%s", names[solver]);
    check_true(name, s == 0, err.msg);
    snprintf(name, sizeof name, "loop.network.%s.n1", names[solver]);
    check_near(name, x[0], n1, 1e-10, 0);
    snprintf(name, sizeof name, "loop.network.%s.n2", names[solver]);
    check_near(name, x[1], n2, 1e-10, 0);
    if (solver == NRT_LOOP_SPARSE) nrt_sparse_free(ws);
    if (solver == NRT_LOOP_KINSOL_KLU) nrt_kinsol_free(ws);
  }
}

/* x^3 - 2x + 2 = 0, y = x: damped Newton from 0 stalls at the merit's local
 * minimum x = sqrt(2/3); the real root by Cardano */
static int cubic(void *ctx, const double *x, double *r) {
  (void)ctx;
  r[0] = x[0] * x[0] * x[0] - 2 * x[0] + 2;
  r[1] = x[1] - x[0];
  return 0;
}

static void test_cubic(void) {
  double root = cbrt(-1 + sqrt(19.0 / 27)) + cbrt(-1 - sqrt(19.0 / 27));
  nrt_loop L = {2, NRT_LOOP_NEWTON, NULL, NULL, NULL, NULL, NULL, 0};
  double x[2] = {0, 0};
  nrt_err err = {0};
  int s = nrt_solve_loop(&L, cubic, NULL, NULL, NULL, x, NULL, NULL, &err);
  check_true("loop.cubic", s == 0, err.msg);
  check_near("loop.cubic.root", x[0], root, 1e-10, 0);
  double y[2] = {0, 0};
  s = nrt_newton(cubic, NULL, 2, y, NULL, NULL, &err);
  check_true("loop.cubic.newton_alone_stalls", s != 0, "damped Newton alone solved it");
}

/* x = sqrt(y), y = -1 - x: no real solution */
static int impossible(void *ctx, const double *x, double *r) {
  Model *m = ctx;
  double y = -1 - x[0];
  r[0] = x[0] - nrt_xsqrt(m->relax, y);
  return 0;
}

static void test_failure_words(void) {
  static const char *const tear[1] = {"a.p2"};
  static const char *const resid[1] = {"net.nut:12: Q = K*sqrt(p1 - p2)"};
  nrt_loop L = {1, NRT_LOOP_NEWTON, tear, resid, NULL, NULL, NULL, 0};
  Model m = {{0, 0}, 0, 0};
  double x = 3;
  nrt_err err = {0};
  nrt_solver_stats st = {0};
  int s = nrt_solve_loop(&L, impossible, &m, &m.relax, NULL, &x, NULL, &st, &err);
  check_true("loop.fail.status", s != 0, "an impossible loop solved");
  check_true("loop.fail.counted", st.calls == 1 && st.failures == 1, "not one failed call");
  check_true("loop.fail.iterate", strstr(err.msg, "last iterate: a.p2 = ") != NULL, err.msg);
  check_true("loop.fail.start", strstr(err.msg, "(start 3)") != NULL, err.msg);
  check_true("loop.fail.relation", strstr(err.msg, "residual of net.nut:12: Q = K*sqrt(p1 - p2) is ") != NULL, err.msg);
  /* a component's variable: its class's declaration, or the task's modification ('var a.p2' is no syntax) */
  check_true("loop.fail.advice", strstr(err.msg, "var p2 = ... in the class of a, or the task's modification a.p2 = ...") != NULL &&
             !strstr(err.msg, "var a.p2"), err.msg);
  check_true("loop.fail.relax_off", m.relax == 0, "relax left on");
}

int main(void) {
  test_divider();
  test_network();
  test_cubic();
  test_failure_words();
  CHECK_DONE();
}
