/* kinsol.c — nrt_kinsol: the nrt_newton contract, solved by SUNDIALS KINSOL
 * (Newton with line search, dense difference-quotient Jacobian); and
 * nrt_kinsol_klu, big sparse loops by KINSOL with KLU (at the end).
 *
 * KINSOL's own difference quotients perturb u_j by sqrt(eps)*max(|u_j|,
 * 1/uscale_j), and it stops on ||fscale*F||.  Both scalings come from one
 * Jacobian of ours at the start (nrt_fd_jacobian): 1/uscale_j is the
 * magnitude that made the residuals notice u_j, fscale is the row scaling
 * that makes residuals in Pa and in m³/s comparable. */
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "colgroups.h"

/* What the residual wrapper needs, and the first callback failure. */
typedef struct kin_user {
  nrt_resfn f;
  void *ctx;
  int n;
  int status;   /* non-zero: the callback failed with this status */
} kin_user;

/* The SUNDIALS objects of one solve; every field NULL until created. */
typedef struct kin_run {
  SUNContext sunctx;
  void *mem;
  N_Vector u, uscale, fscale;
  SUNMatrix J;
  SUNLinearSolver ls;
} kin_run;

/* Our own work arrays: start residual, Jacobian, scalings. */
typedef struct kin_work {
  double *r, *J, *typ, *D, *fdwork, *dx;
  int *piv;
  long fevals, jacobians;
} kin_work;

static int kin_residual(N_Vector u, N_Vector fu, void *user_data) {
  kin_user *ku = user_data;
  double *r = N_VGetArrayPointer(fu);
  int st = ku->f(ku->ctx, N_VGetArrayPointer(u), r);
  if (st) {
    ku->status = st;
    return -1;   /* unrecoverable: KINSOL stops, we pass st back */
  }
  for (int i = 0; i < ku->n; i++)
    if (!isfinite(r[i])) return 1;   /* recoverable: outside the domain */
  return 0;
}

/* KINSOL would print its errors on stderr; we report them ourselves. */
static void kin_silent(int code, const char *module, const char *function, char *msg,
                       void *data) {
  (void)code, (void)module, (void)function, (void)msg, (void)data;
}

static int work_alloc(kin_work *w, int n) {
  double *block = calloc((size_t)n * n + 8 * (size_t)n, sizeof *block);
  w->piv = calloc(n, sizeof *w->piv);
  if (!block || !w->piv) {
    free(block);
    free(w->piv);
    return NRT_ENOMEM;
  }
  w->J = block;
  w->r = w->J + (size_t)n * n;
  w->typ = w->r + n;
  w->D = w->typ + n;
  w->dx = w->D + n;
  w->fdwork = w->dx + n;   /* 3n */
  return NRT_OK;
}

static void work_free(kin_work *w) {
  free(w->J);
  free(w->piv);
}

static void run_free(kin_run *k) {
  if (k->mem) KINFree(&k->mem);
  if (k->ls) SUNLinSolFree(k->ls);
  if (k->J) SUNMatDestroy(k->J);
  if (k->u) N_VDestroy(k->u);
  if (k->uscale) N_VDestroy(k->uscale);
  if (k->fscale) N_VDestroy(k->fscale);
  if (k->sunctx) SUNContext_Free(&k->sunctx);
}

static int zero_column(int n, const double *J) {
  for (int j = 0; j < n; j++) {
    int zero = 1;
    for (int i = 0; i < n && zero; i++) zero = J[i * n + j] == 0;
    if (zero) return j;
  }
  return -1;
}

/* Residual and Jacobian at x: the scalings, and the Newton correction dx.
 * Also the start-point checks nrt_newton makes. */
static int newton_look(nrt_resfn f, void *ctx, int n, const double *x, double atol,
                       kin_work *w, const nrt_solver_opts *opts, nrt_err *err) {
  int st = f(ctx, x, w->r);
  w->fevals++;
  if (st) return st;
  char name[256];
  for (int i = 0; i < n; i++)
    if (!isfinite(w->r[i]))
      return nrt_fail(err, NRT_ENAN, NAN, "residual of %s is NaN/Inf at %s",
                      nrt_solver_name(opts, 0, i, name, sizeof name),
                      w->jacobians ? "the KINSOL result" : "the start point");
  st = nrt_fd_jacobian(f, ctx, n, x, w->r, atol, w->J, w->typ, w->fdwork, &w->fevals, opts, err);
  if (st) return st;
  w->jacobians++;
  nrt_row_scale(n, w->J, w->typ, w->r, w->D);
  int k = zero_column(n, w->J);
  if (k >= 0)
    return nrt_fail(err, NRT_ESINGULAR, NAN, "singular Jacobian: no residual depends on %s (= %g)",
                    nrt_solver_name(opts, 1, k, name, sizeof name), x[k]);
  for (int i = 0; i < n; i++) w->dx[i] = -w->r[i];
  double *lu = w->J;   /* J is not needed after the scalings */
  if (nrt_lu_factor(n, lu, w->piv))
    return nrt_fail(err, NRT_ESINGULAR, NAN, "singular Jacobian: the column of %s depends on the others",
                    nrt_solver_name(opts, 1, w->piv[0], name, sizeof name));
  nrt_lu_solve(n, lu, w->piv, w->dx);
  return NRT_OK;
}

static int step_within_tol(int n, const double *dx, const double *x, double rtol,
                           double atol) {
  for (int i = 0; i < n; i++)
    if (!(fabs(dx[i]) <= rtol * fabs(x[i]) + atol)) return 0;
  return 1;
}

static int kin_setup(kin_run *k, kin_user *ku, int n, const double *x, const kin_work *w,
                     int maxit, double rtol) {
  if (SUNContext_Create(NULL, &k->sunctx)) return -1;
  k->u = N_VNew_Serial(n, k->sunctx);
  k->uscale = N_VNew_Serial(n, k->sunctx);
  k->fscale = N_VNew_Serial(n, k->sunctx);
  k->J = SUNDenseMatrix(n, n, k->sunctx);
  if (!k->u || !k->uscale || !k->fscale || !k->J) return -1;
  double *u = N_VGetArrayPointer(k->u), *us = N_VGetArrayPointer(k->uscale);
  memcpy(u, x, n * sizeof *u);
  for (int j = 0; j < n; j++) us[j] = 1 / w->typ[j];
  memcpy(N_VGetArrayPointer(k->fscale), w->D, n * sizeof *u);
  /* steps are limited in units of the start scaling (uscale): a Newton step
   * beyond 1e5 typical magnitudes is divergence, not progress */
  k->ls = SUNLinSol_Dense(k->u, k->J, k->sunctx);
  k->mem = KINCreate(k->sunctx);
  if (!k->ls || !k->mem) return -1;
  if (KINInit(k->mem, kin_residual, k->u) || KINSetUserData(k->mem, ku) ||
      KINSetErrHandlerFn(k->mem, kin_silent, NULL) || KINSetLinearSolver(k->mem, k->ls, k->J) ||
      KINSetNumMaxIters(k->mem, maxit) || KINSetMaxSetupCalls(k->mem, 1) ||
      KINSetFuncNormTol(k->mem, 1e-14) || KINSetScaledStepTol(k->mem, rtol) ||
      KINSetMaxNewtonStep(k->mem, 1e5 * sqrt(n)))
    return -1;
  return 0;
}

static double scaled_residual(int n, const double *D, const double *r) {
  double m = 0;
  for (int i = 0; i < n; i++) m = fmax(m, fabs(D[i] * r[i]));
  return m;
}

/* "; largest in NAME, where it is R": the worst row of r (KINSOL's last
 * iterate's residual), by the row scaling D; nothing when r is not finite. */
static void largest_row(int n, const double *D, const double *r, const nrt_solver_opts *opts, char *out,
                        size_t size) {
  int row = 0;
  out[0] = '\0';
  for (int i = 0; i < n; i++) {
    if (!isfinite(r[i])) return;
    if (fabs(D[i] * r[i]) > fabs(D[row] * r[row])) row = i;
  }
  char name[256];
  if (n > 0) snprintf(out, size, ", largest in %s, where it is %.6g", nrt_solver_name(opts, 0, row, name, sizeof name), r[row]);
}

/* A KINSOL failure flag as our status and message; w->r is the residual at
 * KINSOL's last iterate. */
static int kin_failure(int flag, kin_run *k, int n, const kin_work *w, const nrt_solver_opts *opts, nrt_err *err) {
  long its = 0;
  double fnorm = NAN;
  KINGetNumNonlinSolvIters(k->mem, &its);
  KINGetFuncNorm(k->mem, &fnorm);
  char *name = KINGetReturnFlagName(flag);
  const char *flagname = name ? name : "?";
  int st;
  switch (flag) {
  case KIN_LSETUP_FAIL:
  case KIN_LSOLVE_FAIL:
  case KIN_LINSOLV_NO_RECOVERY:
    st = nrt_fail(err, NRT_ESINGULAR, NAN,
                  "KINSOL: singular Jacobian (%s) after %ld iterations", flagname, its);
    break;
  case KIN_FIRST_SYSFUNC_ERR:
  case KIN_REPTD_SYSFUNC_ERR:
  case KIN_SYSFUNC_FAIL:
    st = nrt_fail(err, NRT_ENAN, NAN,
                  "KINSOL: residual NaN/Inf (%s) after %ld iterations", flagname, its);
    break;
  case KIN_MAXITER_REACHED:
  case KIN_LINESEARCH_NONCONV:
  case KIN_MXNEWT_5X_EXCEEDED:
  case KIN_LINESEARCH_BCFAIL:
  case KIN_STEP_LT_STPTOL: {
    char where[512];
    largest_row(n, w->D, w->r, opts, where, sizeof where);
    st = nrt_fail(err, NRT_ENOCONV, NAN,
                  "KINSOL did not converge (%s) after %ld iterations (scaled residual "
                  "%.3g%s)",
                  flagname, its, flag == KIN_STEP_LT_STPTOL ? scaled_residual(n, w->D, w->r)
                                                            : fnorm, where);
    break;
  }
  default:
    st = nrt_fail(err, NRT_ESUNDIALS, NAN, "KINSOL failed: %s", flagname);
  }
  free(name);
  return st;
}

/* KINSOL stops with KIN_STEP_LT_STPTOL both at a root and when stuck; a
 * fresh Newton correction within tolerance tells which. */
static int verify_root(nrt_resfn f, void *ctx, int n, const double *x, double rtol,
                       double atol, kin_work *w, const nrt_solver_opts *opts, nrt_err *err) {
  int st = newton_look(f, ctx, n, x, atol, w, opts, err);
  if (st) return st;
  return step_within_tol(n, w->dx, x, rtol, atol) ? NRT_OK : -1;
}

static int kin_solve(nrt_resfn f, void *ctx, int n, double *x, int maxit, double rtol,
                     double atol, kin_work *w, long kstats[3], const nrt_solver_opts *opts, nrt_err *err) {
  int st = newton_look(f, ctx, n, x, atol, w, opts, err);
  if (st) return st;
  if (scaled_residual(n, w->D, w->r) <= 1e-14) return NRT_OK;
  kin_user ku = {.f = f, .ctx = ctx, .n = n};
  kin_run k = {0};
  if (kin_setup(&k, &ku, n, x, w, maxit, rtol)) {
    run_free(&k);
    return nrt_fail(err, NRT_ESUNDIALS, NAN, "KINSOL: setting up the solver failed");
  }
  int flag = KINSol(k.mem, k.u, KIN_LINESEARCH, k.uscale, k.fscale);
  memcpy(x, N_VGetArrayPointer(k.u), n * sizeof *x);
  long fe = 0, lfe = 0;
  KINGetNumNonlinSolvIters(k.mem, &kstats[0]);
  KINGetNumFuncEvals(k.mem, &fe);
  KINGetNumLinFuncEvals(k.mem, &lfe);
  KINGetNumJacEvals(k.mem, &kstats[2]);
  kstats[1] = fe + lfe;
  if (ku.status) st = ku.status;
  else if (flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK) st = NRT_OK;
  else if (flag == KIN_STEP_LT_STPTOL) {
    st = verify_root(f, ctx, n, x, rtol, atol, w, opts, err);
    if (st < 0) st = kin_failure(flag, &k, n, w, opts, err);
  } else {   /* the residual where KINSOL stopped, for the message */
    if (f(ctx, x, w->r)) w->r[0] = NAN;
    w->fevals++;
    st = kin_failure(flag, &k, n, w, opts, err);
  }
  run_free(&k);
  return st;
}

int nrt_kinsol(nrt_resfn f, void *ctx, int n, double *x, const nrt_solver_opts *opts,
               nrt_solver_stats *stats, nrt_err *err) {
  int maxit = opts && opts->maxit > 0 ? opts->maxit : 50;
  double rtol = opts && opts->rtol > 0 ? opts->rtol : 1e-10;
  double atol = opts && opts->atol > 0 ? opts->atol : 1e-12;
  kin_work w = {0};
  long kstats[3] = {0, 0, 0};   /* KINSOL's iterations, evaluations, Jacobians */
  int st = NRT_OK;
  if (n < 0) st = nrt_fail(err, NRT_EARG, NAN, "KINSOL: negative system size %d", n);
  else if (n > 0 && work_alloc(&w, n))
    st = nrt_fail(err, NRT_ENOMEM, NAN, "KINSOL: out of memory for %d unknowns", n);
  else if (n > 0) {
    st = kin_solve(f, ctx, n, x, maxit, rtol, atol, &w, kstats, opts, err);
    work_free(&w);
  }
  if (stats) {
    stats->iterations += kstats[0];
    stats->fevals += kstats[1] + w.fevals;
    stats->jacobians += kstats[2] + w.jacobians;
    stats->calls++;
    if (st) stats->failures++;
  }
  return st;
}

/* ---- big sparse loops: KINSOL with KLU --------------------------------------
 * A loop solved whole is solved again at every right-hand side, from the last
 * solution: its workspace lives between calls.  The KINSOL memory, the sparse
 * matrix and KLU's analysis of the structure are made once; the Jacobian, by
 * differences of column groups that share no row (a few residuals, not n),
 * is kept from one call to the next (KINSetNoInitSetup) and made afresh when
 * KINSOL asks (every KLU_MSBSET iterations, or when its line search fails),
 * or when a call that started from the old one fails.  The row scaling
 * (fscale) comes from a Jacobian of the first call and of each retry. */
enum { KLU_MSBSET = 10 };

struct nrt_kinsol_ws {
  kin_user ku;             /* first: KINSOL's user data, as kin_residual reads it */
  int n;
  const nrt_sparsity *S;
  nrt_colgroups groups;
  double *typ, *scale, *inc, *r, *xt, *ft, *Ax;
  SUNContext sunctx;
  void *mem;
  N_Vector u, uscale, fscale, tmp;
  SUNMatrix J;
  SUNLinearSolver ls;
  int have_jac;            /* KINSOL holds a factorised Jacobian from an earlier call */
  const nrt_solver_opts *opts;   /* this call's: the names in messages */
  long fevals, jacobians;  /* ours: the differences' residuals, the Jacobians */
};

void nrt_kinsol_free(nrt_kinsol_ws *w) {
  if (!w) return;
  if (w->mem) KINFree(&w->mem);
  if (w->ls) SUNLinSolFree(w->ls);
  if (w->J) SUNMatDestroy(w->J);
  if (w->u) N_VDestroy(w->u);
  if (w->uscale) N_VDestroy(w->uscale);
  if (w->fscale) N_VDestroy(w->fscale);
  if (w->tmp) N_VDestroy(w->tmp);
  if (w->sunctx) SUNContext_Free(&w->sunctx);
  nrt_colgroups_free(&w->groups);
  free(w->typ);
  free(w);
}

/* the residual for the differences: a failure of the model stops KINSOL,
 * NaN/Inf is recoverable (KINSOL shortens its step) */
static int klu_residual(void *data, const double *x, double *r) {
  nrt_kinsol_ws *w = data;
  w->fevals++;
  int st = w->ku.f(w->ku.ctx, x, r);
  if (st) { w->ku.status = st; return -1; }
  for (int i = 0; i < w->n; i++)
    if (!isfinite(r[i])) return 1;
  return 0;
}

/* the steps' scales: the largest magnitude each unknown has had (floored
 * only for one that has been 0 all along) */
static void klu_scales(nrt_kinsol_ws *w, const double *x) {
  double big = 0;
  for (int j = 0; j < w->n; j++) {
    w->typ[j] = fmax(w->typ[j], fabs(x[j]));
    big = fmax(big, w->typ[j]);
  }
  double floor = big > 0 ? 1e-6 * big : 1;
  double *us = N_VGetArrayPointer(w->uscale);
  for (int j = 0; j < w->n; j++) {
    w->scale[j] = w->typ[j] > 0 ? w->typ[j] : floor;   /* own units: see sparse.c */
    us[j] = 1 / w->scale[j];
  }
}

static int klu_jac(N_Vector u, N_Vector fu, SUNMatrix J, void *data, N_Vector tmp1, N_Vector tmp2) {
  nrt_kinsol_ws *w = data;
  const nrt_sparsity *S = w->S;
  (void)tmp1, (void)tmp2;
  sunindextype *colptr = SUNSparseMatrix_IndexPointers(J), *rowind = SUNSparseMatrix_IndexValues(J);
  for (int j = 0; j <= S->n; j++) colptr[j] = S->colptr[j];
  for (int k = 0; k < S->nnz; k++) rowind[k] = S->rowind[k];
  w->jacobians++;
  return nrt_colgroups_fd(&w->groups, S, klu_residual, w, N_VGetArrayPointer(u), N_VGetArrayPointer(fu), w->scale,
                          w->xt, w->ft, w->inc, SUNSparseMatrix_Data(J));
}

/* fscale from a Jacobian of ours at x: row i divided by max_j |J_ij| scale_j,
 * so that residuals in different units are compared as changes of x */
static int klu_row_scale(nrt_kinsol_ws *w, const double *x, nrt_err *err) {
  const nrt_sparsity *S = w->S;
  char name[256];
  int st = klu_residual(w, x, w->r);
  if (st && !w->ku.status)
    for (int i = 0; i < w->n; i++)
      if (!isfinite(w->r[i]))
        return nrt_fail(err, NRT_ENAN, NAN, "KINSOL: the residual of %s is NaN/Inf at the start point",
                        nrt_solver_name(w->opts, 0, i, name, sizeof name));
  if (!st) st = nrt_colgroups_fd(&w->groups, S, klu_residual, w, x, w->r, w->scale, w->xt, w->ft, w->inc, w->Ax);
  if (st) return w->ku.status ? w->ku.status : nrt_fail(err, NRT_ENAN, NAN, "KINSOL: a residual is NaN/Inf next to the start point (the Jacobian's differences)");
  w->jacobians++;
  double *D = N_VGetArrayPointer(w->fscale);
  for (int i = 0; i < w->n; i++) D[i] = 0;
  for (int j = 0; j < w->n; j++)
    for (int k = S->colptr[j]; k < S->colptr[j + 1]; k++)
      D[S->rowind[k]] = fmax(D[S->rowind[k]], fabs(w->Ax[k]) * w->scale[j]);
  for (int i = 0; i < w->n; i++) {
    if (D[i] == 0)
      return nrt_fail(err, NRT_ESINGULAR, NAN, "singular Jacobian: the residual of %s depends on no unknown",
                      nrt_solver_name(w->opts, 0, i, name, sizeof name));
    D[i] = 1 / D[i];
  }
  return NRT_OK;
}

static nrt_kinsol_ws *klu_new(int n, const nrt_sparsity *S, int maxit, double rtol) {
  nrt_kinsol_ws *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->n = n, w->S = S, w->ku.n = n;
  w->typ = calloc(6 * (size_t)n + (size_t)(S->nnz ? S->nnz : 1), sizeof(double));
  if (!w->typ || nrt_colgroups_make(S, &w->groups) || SUNContext_Create(NULL, &w->sunctx)) goto fail;
  w->scale = w->typ + n, w->inc = w->scale + n, w->r = w->inc + n, w->xt = w->r + n, w->ft = w->xt + n;
  w->Ax = w->ft + n;
  w->u = N_VNew_Serial(n, w->sunctx), w->uscale = N_VNew_Serial(n, w->sunctx);
  w->fscale = N_VNew_Serial(n, w->sunctx), w->tmp = N_VNew_Serial(n, w->sunctx);
  w->J = SUNSparseMatrix(n, n, S->nnz, CSC_MAT, w->sunctx);
  if (!w->u || !w->uscale || !w->fscale || !w->tmp || !w->J) goto fail;
  w->ls = SUNLinSol_KLU(w->u, w->J, w->sunctx);
  w->mem = KINCreate(w->sunctx);
  if (!w->ls || !w->mem) goto fail;
  if (KINInit(w->mem, kin_residual, w->u) || KINSetUserData(w->mem, w) ||
      KINSetErrHandlerFn(w->mem, kin_silent, NULL) || KINSetLinearSolver(w->mem, w->ls, w->J) ||
      KINSetJacFn(w->mem, klu_jac) || KINSetNumMaxIters(w->mem, maxit) ||
      KINSetMaxSetupCalls(w->mem, KLU_MSBSET) || KINSetFuncNormTol(w->mem, 1e-2 * rtol) ||
      KINSetScaledStepTol(w->mem, rtol) || KINSetMaxNewtonStep(w->mem, 1e5 * sqrt(n)))
    goto fail;
  return w;
fail:
  nrt_kinsol_free(w);
  return NULL;
}

/* KINSOL stops with KIN_STEP_LT_STPTOL both at a root and when stuck, and
 * its line search fails at a root it cannot improve on (a scaled residual
 * at the level of rounding, from a start already that close): a residual
 * that small, or one more Newton correction within tolerance with the
 * Jacobian KLU holds, tells a root. */
static int klu_at_root(nrt_kinsol_ws *w, const double *x, double rtol, double atol) {
  if (klu_residual(w, x, w->r)) return 0;
  if (scaled_residual(w->n, N_VGetArrayPointer(w->fscale), w->r) <= 1e-14) return 1;
  double *dx = N_VGetArrayPointer(w->tmp);
  for (int i = 0; i < w->n; i++) dx[i] = -w->r[i];
  N_Vector b = N_VMake_Serial(w->n, w->r, w->sunctx);
  int ok = b && SUNLinSolSolve(w->ls, w->J, w->tmp, b, 0) == 0;
  if (b) N_VDestroy(b);
  for (int i = 0; i < w->n && ok; i++) ok = fabs(dx[i]) <= rtol * fabs(x[i]) + atol;
  return ok;
}

/* One KINSOL solve from x; 0 when x holds the root. */
static int klu_try(nrt_kinsol_ws *w, double *x, double rtol, double atol, int *flag) {
  klu_scales(w, x);
  memcpy(N_VGetArrayPointer(w->u), x, sizeof *x * (size_t)w->n);
  KINSetNoInitSetup(w->mem, w->have_jac);
  *flag = KINSol(w->mem, w->u, KIN_LINESEARCH, w->uscale, w->fscale);
  if (w->ku.status) return w->ku.status;
  const double *u = N_VGetArrayPointer(w->u);
  bool found = *flag == KIN_SUCCESS || *flag == KIN_INITIAL_GUESS_OK ||
               ((*flag == KIN_STEP_LT_STPTOL || *flag == KIN_LINESEARCH_NONCONV) && klu_at_root(w, u, rtol, atol));
  if (found) memcpy(x, u, sizeof *x * (size_t)w->n);
  w->have_jac = found && *flag != KIN_INITIAL_GUESS_OK;   /* KINSOL made no setup then */
  return found ? NRT_OK : -1;
}

int nrt_kinsol_klu(nrt_resfn f, void *ctx, int n, double *x, const nrt_sparsity *S, nrt_kinsol_ws **ws,
                   const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err) {
  if (n <= 0) return 0;
  if (!S || S->n != n) return nrt_fail(err, NRT_EARG, NAN, "KINSOL: the structure is not of %d unknowns", n);
  int maxit = opts && opts->maxit > 0 ? opts->maxit : 50;
  double rtol = opts && opts->rtol > 0 ? opts->rtol : 1e-10, atol = opts && opts->atol > 0 ? opts->atol : 1e-12;
  if (!*ws && !(*ws = klu_new(n, S, maxit, rtol)))
    return nrt_fail(err, NRT_ENOMEM, NAN, "KINSOL: setting up a sparse system of %d unknowns failed", n);
  nrt_kinsol_ws *w = *ws;
  w->ku.f = f, w->ku.ctx = ctx, w->ku.status = 0, w->opts = opts;
  long fevals0 = w->fevals, jac0 = w->jacobians, iters = 0, fe = 0;
  int st = NRT_OK, flag = 0;
  bool fresh = !w->have_jac;
  if (fresh) { klu_scales(w, x); st = klu_row_scale(w, x, err); }
  if (!st) {
    st = klu_try(w, x, rtol, atol, &flag);
    KINGetNumNonlinSolvIters(w->mem, &iters);
    KINGetNumFuncEvals(w->mem, &fe);
    if (st < 0 && !fresh) {   /* the old Jacobian and scaling misled it: once more, afresh */
      long iters2 = 0, fe2 = 0;
      klu_scales(w, x);
      st = klu_row_scale(w, x, err);
      if (!st) st = klu_try(w, x, rtol, atol, &flag);
      KINGetNumNonlinSolvIters(w->mem, &iters2);
      KINGetNumFuncEvals(w->mem, &fe2);
      iters += iters2, fe += fe2;
    }
  }
  if (st < 0) {   /* the residual where KINSOL stopped, for the message */
    kin_run k = {.mem = w->mem};
    kin_work kw = {.D = N_VGetArrayPointer(w->fscale), .r = w->r};
    if (klu_residual(w, N_VGetArrayPointer(w->u), w->r)) w->r[0] = NAN;
    w->ku.status = 0;   /* a failure there names nothing: the message goes without it */
    st = kin_failure(flag, &k, n, &kw, opts, err);
  }
  if (stats) {
    stats->iterations += iters;
    stats->fevals += fe + w->fevals - fevals0;
    stats->jacobians += w->jacobians - jac0;
    stats->calls++;
    if (st) stats->failures++;
  }
  return st;
}
