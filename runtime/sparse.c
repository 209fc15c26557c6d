/*
 * sparse.c — damped Newton for large sparse algebraic systems (the big
 * loops of a model solved whole, without tearing): the Jacobian by finite
 * differences of column groups that share no row (Curtis–Powell–Reid: a few
 * residual evaluations instead of n), factorised by SuiteSparse KLU, and
 * kept between Newton steps and between calls while it still converges, so
 * that a loop solved at every right-hand-side evaluation pays for it rarely.
 *
 * The structure comes from the compiler (which residual holds which
 * unknown); it is fixed, so KLU's symbolic analysis is done once.
 */
#include "colgroups.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <suitesparse/klu.h>

/* A scaled residual this small is zero (rows scaled by their Jacobian
 * entries times the unknowns' magnitudes: a relative error of rounding). */
#define RES_ZERO 1e-14

struct nrt_sparse {
  int n, nnz;
  const int *colptr, *rowind;
  nrt_colgroups groups;     /* columns that share no row, differenced together */
  double *Ax;               /* Jacobian values, in the pattern's order */
  double *r, *rt, *xt, *dx, *D, *typ;
  klu_common common;
  klu_symbolic *sym;
  klu_numeric *num;
  int have_jac;             /* num holds a factorised Jacobian */
  double scale0;            /* this call's opts->scale0 */
};

void nrt_sparse_free(nrt_sparse *w) {
  if (!w) return;
  if (w->num) klu_free_numeric(&w->num, &w->common);
  if (w->sym) klu_free_symbolic(&w->sym, &w->common);
  nrt_colgroups_free(&w->groups);
  free(w->Ax);
  free(w->r); free(w->rt); free(w->xt); free(w->dx); free(w->D); free(w->typ);
  free(w);
}

void nrt_sparse_forget(nrt_sparse *w) {
  if (w) w->have_jac = 0;
}

static nrt_sparse *sparse_new(int n, const nrt_sparsity *S, nrt_err *err) {
  nrt_sparse *w = calloc(1, sizeof *w);
  if (!w) { nrt_fail(err, NRT_ENOMEM, NAN, "out of memory for a sparse system of %d unknowns", n); return NULL; }
  w->n = n; w->nnz = S->nnz; w->colptr = S->colptr; w->rowind = S->rowind;
  size_t nd = (size_t)(n ? n : 1);
  w->Ax = calloc((size_t)(S->nnz ? S->nnz : 1), sizeof *w->Ax);
  w->r = calloc(nd, sizeof(double)); w->rt = calloc(nd, sizeof(double)); w->xt = calloc(nd, sizeof(double));
  w->dx = calloc(nd, sizeof(double)); w->D = calloc(nd, sizeof(double)); w->typ = calloc(nd, sizeof(double));
  if (!w->Ax || !w->r || !w->rt || !w->xt || !w->dx || !w->D || !w->typ || nrt_colgroups_make(S, &w->groups)) {
    nrt_sparse_free(w);
    nrt_fail(err, NRT_ENOMEM, NAN, "out of memory for a sparse system of %d unknowns", n);
    return NULL;
  }
  klu_defaults(&w->common);
  w->sym = klu_analyze(n, (int *)S->colptr, (int *)S->rowind, &w->common);
  if (!w->sym) {
    nrt_sparse_free(w);
    nrt_fail(err, NRT_ESUNDIALS, NAN, "KLU could not analyse the structure of a sparse system of %d unknowns", n);
    return NULL;
  }
  return w;
}

static int all_finite(const double *v, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* Scaled residual norm: max_i |D_i r_i| (D from the last Jacobian). */
static double rnorm(const nrt_sparse *w, const double *r) {
  double s = 0;
  for (int i = 0; i < w->n; i++) {
    double a = fabs(w->D[i] * r[i]);
    if (a > s) s = a;
  }
  return s;
}

/* The row where the scaled residual is largest. */
static int worst_row(const nrt_sparse *w, const double *r) {
  int row = 0;
  for (int i = 1; i < w->n; i++)
    if (fabs(w->D[i] * r[i]) > fabs(w->D[row] * r[row])) row = i;
  return row;
}

/* f at x into r, counted; NRT_ENAN naming the first residual that is not a
 * number (where: at which point, for the message). */
static int eval(nrt_resfn f, void *ctx, const double *x, double *r, int n, nrt_solver_stats *stats,
                const nrt_solver_opts *opts, const char *where, nrt_err *err) {
  if (stats) stats->fevals++;
  int s = f(ctx, x, r);
  if (s) return s;
  for (int i = 0; i < n; i++)
    if (!isfinite(r[i])) {
      char name[256];
      return nrt_fail(err, NRT_ENAN, NAN, "residual of %s is NaN/Inf %s", nrt_solver_name(opts, 0, i, name, sizeof name),
                      where);
    }
  return 0;
}

/* f for the differences: a residual evaluation, counted and checked */
typedef struct FdCall {
  nrt_resfn f; void *ctx; int n; nrt_solver_stats *stats; const nrt_solver_opts *opts; nrt_err *err;
} FdCall;

static int fd_eval(void *data, const double *x, double *r) {
  FdCall *c = data;
  return eval(c->f, c->ctx, x, r, c->n, c->stats, c->opts, "at a difference step of the Jacobian", c->err);
}

/* J at x (r = f(x) given), factorised; row scaling D. */
static int jacobian(nrt_sparse *w, nrt_resfn f, void *ctx, const double *x, nrt_solver_stats *stats,
                    const nrt_solver_opts *opts, nrt_err *err) {
  int n = w->n;
  double big = 0;
  for (int j = 0; j < n; j++) {
    double a = fabs(x[j]);
    if (a > w->typ[j]) w->typ[j] = a;
    if (w->typ[j] > big) big = w->typ[j];
  }
  /* an unknown's scale is its own largest magnitude; only one that has been
   * 0 all along borrows 1e-6 of the largest (a flow of 1e-5 m3/s floored at
   * 1e-6 of a pressure of 1e7 Pa was scaled as 10 m3/s: rows of flows looked
   * converged by the scaling alone) */
  double floor = big > 0 ? 1e-6 * big : w->scale0 > 0 ? w->scale0 : 1;
  for (int j = 0; j < n; j++) w->D[j] = w->typ[j] > 0 ? w->typ[j] : floor;   /* the steps' scales, for now */
  FdCall call = {f, ctx, n, stats, opts, err};
  nrt_sparsity S = {n, w->nnz, w->colptr, w->rowind};
  int s = nrt_colgroups_fd(&w->groups, &S, fd_eval, &call, x, w->r, w->D, w->xt, w->rt, w->dx, w->Ax);
  if (s) return s;
  if (stats) stats->jacobians++;
  /* rows in comparable units: D_i = 1 / max_j |J_ij| typ_j */
  for (int i = 0; i < n; i++) w->D[i] = 0;
  for (int j = 0; j < n; j++) {
    double t = w->typ[j] > 0 ? w->typ[j] : floor;
    for (int k = w->colptr[j]; k < w->colptr[j + 1]; k++) {
      double a = fabs(w->Ax[k]) * t;
      if (a > w->D[w->rowind[k]]) w->D[w->rowind[k]] = a;
    }
  }
  for (int i = 0; i < n; i++) w->D[i] = w->D[i] > 0 ? 1 / w->D[i] : 1;
  int ok;
  if (w->num) {
    ok = klu_refactor((int *)w->colptr, (int *)w->rowind, w->Ax, w->sym, w->num, &w->common);
    if (ok) {   /* a pivot order that has gone bad: factorise afresh */
      klu_rcond(w->sym, w->num, &w->common);
      if (!(w->common.rcond > 1e-14)) ok = 0;
    }
    if (!ok) klu_free_numeric(&w->num, &w->common);
  }
  if (!w->num) w->num = klu_factor((int *)w->colptr, (int *)w->rowind, w->Ax, w->sym, &w->common);
  if (!w->num || w->common.status == KLU_SINGULAR) {
    int col = w->common.singular_col;   /* KLU's first column without a pivot */
    w->have_jac = 0;
    if (w->num) klu_free_numeric(&w->num, &w->common);
    char name[256];
    if (col >= 0 && col < n)
      return nrt_fail(err, NRT_ESINGULAR, NAN, "singular Jacobian of a sparse system of %d unknowns (the column of %s "
                      "depends on the others)", n, nrt_solver_name(opts, 1, col, name, sizeof name));
    return nrt_fail(err, NRT_ESINGULAR, NAN, "singular Jacobian of a sparse system of %d unknowns", n);
  }
  w->have_jac = 1;
  return 0;
}

int nrt_sparse_newton(nrt_resfn f, void *ctx, int n, double *x, const nrt_sparsity *S, nrt_sparse **ws,
                      const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err) {
  if (n <= 0) return 0;
  if (!S || S->n != n) return nrt_fail(err, NRT_EARG, NAN, "sparse Newton: the structure is not of %d unknowns", n);
  if (!*ws && !(*ws = sparse_new(n, S, err))) return err ? err->status : NRT_ENOMEM;
  nrt_sparse *w = *ws;
  int maxit = opts && opts->maxit > 0 ? opts->maxit : 50;
  double rtol = opts && opts->rtol > 0 ? opts->rtol : 1e-10, atol = opts && opts->atol > 0 ? opts->atol : 1e-12;
  w->scale0 = opts ? opts->scale0 : 0;
  if (stats) stats->calls++;
  int s = eval(f, ctx, x, w->r, n, stats, opts, "at the start point", err);
  if (s) { if (stats) stats->failures++; return s; }
  int fresh = 0;   /* the Jacobian was made during this call */
again:;
  int at_x = 0;    /* ... and at the current iterate: its step is a Newton step */
  if (!w->have_jac) {
    if ((s = jacobian(w, f, ctx, x, stats, opts, err))) { if (stats) stats->failures++; return s; }
    fresh = at_x = 1;
  }
  double norm = rnorm(w, w->r), prev = -1;   /* prev: the last step against tolerance */
  for (int it = 0; it < maxit; it++) {
    /* no return on a residual at the level of rounding by itself: rows are
     * scaled by their largest entry, and a square root's slope near its
     * kink makes any residual of its row look like rounding; the Newton
     * step below tells (an exact zero gives a zero step) */
    if (stats) stats->iterations++;
    for (int i = 0; i < n; i++) w->dx[i] = -w->r[i];
    klu_solve(w->sym, w->num, n, 1, w->dx, &w->common);
    if (!all_finite(w->dx, n)) goto refresh;
    double lambda = 1, tnorm = 0;
    int accepted = 0;
    for (int half = 0; half < 12; half++, lambda *= 0.5) {
      for (int i = 0; i < n; i++) w->xt[i] = x[i] + lambda * w->dx[i];
      s = eval(f, ctx, w->xt, w->rt, n, stats, opts, "along the Newton step", err);
      if (s && s != NRT_ENAN) { if (stats) stats->failures++; return s; }
      if (s) continue;
      tnorm = rnorm(w, w->rt);
      if (tnorm <= (1 - 1e-4 * lambda) * norm || tnorm <= RES_ZERO) { accepted = 1; break; }
    }
    if (!accepted) goto refresh;
    /* within tolerance: |dx_i| <= rtol*|x_i| + atol_i, the absolute part no
     * more than rtol times the unknown's scale (its size, floored at 1e-6 of
     * the largest it has had): a flow of 2e-10 m3/s against atol = 1e-12
     * would stop at 0.5 % */
    double ratio = 0, plain = 0;   /* the step against tolerance, and against the plain one */
    for (int i = 0; i < n; i++) {
      double a = fmin(atol, rtol * fmax(fabs(w->xt[i]), 1e-6 * w->typ[i]));
      ratio = fmax(ratio, fabs(lambda * w->dx[i]) / (rtol * fabs(w->xt[i]) + (a > 0 ? a : atol)));
      plain = fmax(plain, fabs(lambda * w->dx[i]) / (rtol * fabs(w->xt[i]) + atol));
    }
    /* a Newton step within tolerance is convergence; a step of an older
     * Jacobian (a chord step) only when the steps contract, by the error
     * the contraction leaves: ratio*rho/(1 - rho) (as CVODE judges its
     * iteration); a kept Jacobian of another problem makes tiny steps that
     * do not contract */
    double rho = prev > 0 ? ratio / prev : 1;
    int converged = ratio <= 1 && (at_x || (rho < 1 && ratio * rho / (1 - rho) <= 1));
    /* or a residual at the level of rounding, by the scaling of a Jacobian of
     * this call, with the step within the plain tolerance (an unknown that is
     * 0 by symmetry takes steps of noise) */
    converged |= fresh && tnorm <= RES_ZERO && plain <= 1;
    prev = ratio;
    at_x = 0;
    memcpy(x, w->xt, sizeof(double) * (size_t)n);
    memcpy(w->r, w->rt, sizeof(double) * (size_t)n);
    double before = norm;
    norm = tnorm;
    if (converged) return 0;
    if (norm > 0.5 * before && !fresh) goto refresh;   /* slow: the Jacobian is stale */
    continue;
  refresh:
    if (fresh) break;   /* a fresh Jacobian that does not help: give up */
    w->have_jac = 0;
    goto again;
  }
  if (stats) stats->failures++;
  char name[256];
  int row = worst_row(w, w->r);
  return nrt_fail(err, NRT_ENOCONV, NAN, "sparse Newton did not converge in %d iterations (%d unknowns, scaled residual %.3g, "
                  "largest in %s, where it is %.6g)", maxit, n, norm, nrt_solver_name(opts, 0, row, name, sizeof name), w->r[row]);
}
