/* cvode.c — the NRT_CVODE branch of nrt_integrate: SUNDIALS CVODE, BDF with
 * Newton iteration.  Its linear solver follows the structure of d(ydot)/dy
 * that the compiler found: sparse (KLU, the Jacobian by differences of
 * column groups that share no row: a few right-hand sides, not n), band
 * (band LU, CVODE's own difference quotients over ml + mu + 1 groups), or
 * dense.
 *
 * CVODE runs in CV_ONE_STEP mode so that on_step follows every internal
 * step; output rows come from its interpolant (CVodeGetDky) on the grid
 * t0 + k*dt.  The stop time is always the next tstop or t1, so CVODE lands
 * on them exactly; at a tstop and at a located root it is re-initialised,
 * since the right-hand side may change there.  CVodeReInit resets CVODE's
 * counters, so they are harvested before each restart. */
#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "colgroups.h"
#include "kernels.h"

/* What the CVODE callbacks need, and the first callback failure. */
typedef struct cv_user {
  nrt_rhsfn rhs;
  nrt_rootfn roots;
  void *ctx;
  int n, nroots;
  int status;        /* non-zero: a callback failed with this status */
  int soft_status;   /* the last recoverable failure of the model (NaN, loop) */
  double nan_t;      /* last time the rhs gave NaN/Inf (NAN: never) */
  int *held;         /* root components held at zero since the last event */
  /* sparse Jacobian: its structure, column groups, steps, CVODE's memory
   * (for the error weights), right-hand sides spent on it */
  const nrt_sparsity *jac;
  nrt_colgroups groups;
  double *inc;
  void *mem;
  long jac_rhs;
} cv_user;

/* One run: the SUNDIALS objects (NULL until created) and our bookkeeping. */
typedef struct cv_run {
  const nrt_ivp_opts *o;
  nrt_outfn out;
  cv_user user;
  nrt_err *err;
  SUNContext sunctx;
  void *mem;
  N_Vector y, ytmp;
  SUNMatrix A;
  SUNLinearSolver ls;
  int linsol;                /* NRT_LS_DENSE, _BAND or _SPARSE */
  nrt_sparsity band_pattern; /* a band as a sparse structure (--jacobian sparse) */
  nrt_ivp_stats st;
  long kout, nintervals;
  nrt_progress pb;
  nrt_chatter chatter;
} cv_run;

static int cv_rhs(realtype t, N_Vector y, N_Vector ydot, void *data) {
  cv_user *u = data;
  double *f = N_VGetArrayPointer(ydot);
  int st = u->rhs(u->ctx, t, N_VGetArrayPointer(y), f);
  if (st == NRT_ENAN || st == NRT_ENOCONV) {
    /* the model left its domain or a loop inside it did not converge at a
     * trial point: CVODE may retry with a smaller step.  Should it give up,
     * the model's own message (which names the relation) is the report. */
    u->soft_status = st;
    u->nan_t = t;
    return 1;
  }
  if (st) {
    u->status = st;
    return -1;   /* unrecoverable: CVODE stops, we pass st back */
  }
  for (int i = 0; i < u->n; i++)
    if (!isfinite(f[i])) {
      u->nan_t = t;
      return 1;   /* recoverable: CVODE retries with a smaller step */
    }
  return 0;
}

static int cv_roots(realtype t, N_Vector y, realtype *g, void *data) {
  cv_user *u = data;
  int st = u->roots(u->ctx, t, N_VGetArrayPointer(y), g);
  if (st) {
    u->status = st;
    return -1;
  }
  /* A component that just crossed sits a hair past zero; if the event turns
   * it back (a relay), CVODE would find it crossing again at once.  Until
   * the next step ends it reads exactly zero, which CVODE treats as
   * inactive at the restart, and leaving zero is no crossing. */
  for (int i = 0; i < u->nroots; i++)
    if (u->held[i]) g[i] = 0;
  return 0;
}

/* f for the differences: the right-hand side at the stepped states, which
 * live in the N_Vector yt (cv_rhs reads N_Vectors) */
typedef struct JacCall { cv_user *u; double t; N_Vector yt, ft; } JacCall;

static int jac_rhs(void *data, const double *x, double *f) {
  JacCall *c = data;
  (void)x, (void)f;   /* the arrays of yt and ft */
  c->u->jac_rhs++;
  return cv_rhs(c->t, c->yt, c->ft, c->u);
}

/* d(ydot)/dy into the sparse matrix J, column group by column group, each
 * state stepped as CVODE steps it for its own dense quotients:
 * max(sqrt(eps) |y_j|, minInc / w_j), w the error weights and
 * minInc = 1000 |h| eps n ||f||_wrms (1 when f is zero).  CVODE zeroes J's
 * structure before each call: it is written anew. */
static int cv_jac(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *data, N_Vector tmp1,
                  N_Vector tmp2, N_Vector tmp3) {
  cv_user *u = data;
  const nrt_sparsity *S = u->jac;
  sunindextype *colptr = SUNSparseMatrix_IndexPointers(J), *rowind = SUNSparseMatrix_IndexValues(J);
  for (int j = 0; j <= S->n; j++) colptr[j] = S->colptr[j];
  for (int k = 0; k < S->nnz; k++) rowind[k] = S->rowind[k];
  double h = 0;
  if (CVodeGetErrWeights(u->mem, tmp1) || CVodeGetCurrentStep(u->mem, &h)) return -1;
  const double srur = 1.4901161193847656e-08;   /* sqrt(DBL_EPSILON) */
  double fnorm = N_VWrmsNorm(fy, tmp1);
  double min_inc = fnorm != 0 ? 1000 * fabs(h) * 2.220446049250313e-16 * S->n * fnorm : 1;
  double *scale = N_VGetArrayPointer(tmp1);   /* w_j into the scale of step j */
  for (int j = 0; j < S->n; j++) scale[j] = scale[j] > 0 ? min_inc / (srur * scale[j]) : 1;
  JacCall call = {u, t, tmp2, tmp3};
  return nrt_colgroups_fd(&u->groups, S, jac_rhs, &call, N_VGetArrayPointer(y), N_VGetArrayPointer(fy), scale,
                          N_VGetArrayPointer(tmp2), N_VGetArrayPointer(tmp3), u->inc, SUNSparseMatrix_Data(J));
}

/* CVODE would print its errors on stderr; we report them ourselves. */
static void cv_silent(int code, const char *module, const char *function, char *msg,
                      void *data) {
  (void)code, (void)module, (void)function, (void)msg, (void)data;
}

static void run_free(cv_run *r) {
  if (r->mem) CVodeFree(&r->mem);
  if (r->ls) SUNLinSolFree(r->ls);
  if (r->A) SUNMatDestroy(r->A);
  if (r->y) N_VDestroy(r->y);
  if (r->ytmp) N_VDestroy(r->ytmp);
  if (r->sunctx) SUNContext_Free(&r->sunctx);
  free(r->user.held);
  free(r->user.inc);
  nrt_colgroups_free(&r->user.groups);
  free((int *)r->band_pattern.colptr);
  free((int *)r->band_pattern.rowind);
}

/* CVODE's counters into ours (before a re-initialisation resets them). */
static void harvest(cv_run *r) {
  long steps = 0, fe = 0, lfe = 0, jac = 0, nni = 0, etf = 0;
  CVodeGetNumSteps(r->mem, &steps);
  CVodeGetNumRhsEvals(r->mem, &fe);
  CVodeGetNumLinRhsEvals(r->mem, &lfe);
  CVodeGetNumJacEvals(r->mem, &jac);
  CVodeGetNumNonlinSolvIters(r->mem, &nni);
  CVodeGetNumErrTestFails(r->mem, &etf);
  r->st.steps += steps;
  r->st.rhs_evals += fe + lfe;
  r->st.jacobians += jac;
  r->st.newton_iters += nni;
  r->st.rejected += etf;
}

/* A band of half bandwidths ml, mu as a sparse structure: column j holds
 * rows j - mu .. j + ml. */
static const nrt_sparsity *band_as_sparse(cv_run *r, int n, int ml, int mu) {
  nrt_sparsity *S = &r->band_pattern;
  if (ml > n - 1) ml = n - 1;
  if (mu > n - 1) mu = n - 1;
  if ((double)n * (ml + mu + 1) > 2e9) return NULL;   /* beyond KLU's int indices */
  int *colptr = malloc(sizeof *colptr * ((size_t)n + 1));
  int *rowind = malloc(sizeof *rowind * (size_t)n * (size_t)(ml + mu + 1));
  S->colptr = colptr, S->rowind = rowind;
  if (!colptr || !rowind) return NULL;
  int nnz = 0;
  for (int j = 0; j < n; j++) {
    colptr[j] = nnz;
    for (int i = j - mu < 0 ? 0 : j - mu; i <= j + ml && i < n; i++) rowind[nnz++] = i;
  }
  colptr[n] = nnz;
  S->n = n, S->nnz = nnz;
  return S;
}

/* The linear solver: the one asked for, or the first of sparse, band, dense
 * the model's structure allows; -1 with a message when the one asked for
 * has no structure to go on. */
static int choose_linsol(cv_run *r, int n) {
  const nrt_ivp_opts *o = r->o;
  bool sparse = o->jac && o->jac->n == n;
  bool band = o->band && o->band_ml >= 0 && o->band_mu >= 0;
  switch (o->linsol) {
  case NRT_LS_DENSE: return NRT_LS_DENSE;
  case NRT_LS_BAND:
    if (band) return NRT_LS_BAND;
    nrt_fail(r->err, NRT_EARG, o->t0, "CVODE: no band structure known for this model's Jacobian (dense%s)",
             sparse ? " or sparse" : "");
    return -1;
  case NRT_LS_SPARSE:
    if (sparse || band) return NRT_LS_SPARSE;
    nrt_fail(r->err, NRT_EARG, o->t0, "CVODE: no sparse structure known for this model's Jacobian (dense)");
    return -1;
  }
  return nrt_linsol_auto(n, o->jac, o->band, o->band_ml, o->band_mu);
}

/* --jacobian auto: sparse when the structure is known, else a band when it is
 * narrow (a band as wide as half the matrix saves nothing over dense), else
 * dense.  The driver's --help says the same by calling this. */
int nrt_linsol_auto(int n, const nrt_sparsity *jac, int band, int ml, int mu) {
  if (jac && jac->n == n) return NRT_LS_SPARSE;
  if (band && ml >= 0 && mu >= 0 && 2 * (ml + mu + 1) < n) return NRT_LS_BAND;
  return NRT_LS_DENSE;
}

/* The matrix and solver of r->linsol; a sparse one with its column groups. */
static int linsol_setup(cv_run *r, int n) {
  const nrt_ivp_opts *o = r->o;
  if (r->linsol == NRT_LS_BAND) {
    r->A = SUNBandMatrix(n, o->band_mu, o->band_ml, r->sunctx);
    r->ls = r->A ? SUNLinSol_Band(r->y, r->A, r->sunctx) : NULL;
    if (r->ls) nrt_band_fast(r->A, r->ls);
  } else if (r->linsol == NRT_LS_SPARSE) {
    const nrt_sparsity *S = o->jac && o->jac->n == n ? o->jac : band_as_sparse(r, n, o->band_ml, o->band_mu);
    if (!S || nrt_colgroups_make(S, &r->user.groups) || !(r->user.inc = malloc(sizeof(double) * (size_t)n)))
      return -1;
    r->user.jac = S;
    r->A = SUNSparseMatrix(n, n, S->nnz, CSC_MAT, r->sunctx);
    r->ls = r->A ? SUNLinSol_KLU(r->y, r->A, r->sunctx) : NULL;
  } else {
    r->A = SUNDenseMatrix(n, n, r->sunctx);
    r->ls = r->A ? SUNLinSol_Dense(r->y, r->A, r->sunctx) : NULL;
  }
  return r->ls ? 0 : -1;
}

static int cv_setup(cv_run *r, int n, const double *y0) {
  const nrt_ivp_opts *o = r->o;
  if (SUNContext_Create(NULL, &r->sunctx)) return -1;
  r->y = N_VNew_Serial(n, r->sunctx);
  r->ytmp = N_VNew_Serial(n, r->sunctx);
  if (!r->y || !r->ytmp || linsol_setup(r, n)) return -1;
  nrt_nvec_fast(r->y);   /* CVODE's vectors are clones of y: the runtime's kernels (kernels.c) */
  nrt_nvec_fast(r->ytmp);
  memcpy(N_VGetArrayPointer(r->y), y0, n * sizeof *y0);
  r->mem = CVodeCreate(CV_BDF, r->sunctx);
  r->user.mem = r->mem;
  if (!r->mem) return -1;
  if (CVodeInit(r->mem, cv_rhs, o->t0, r->y) || CVodeSetUserData(r->mem, &r->user) ||
      CVodeSetErrHandlerFn(r->mem, cv_silent, NULL) ||
      CVodeSStolerances(r->mem, o->rtol, o->atol) ||
      CVodeSetLinearSolver(r->mem, r->ls, r->A) ||
      (r->linsol == NRT_LS_SPARSE && CVodeSetJacFn(r->mem, cv_jac)) ||
      CVodeSetStopTime(r->mem, nrt_next_stop(o, o->t0)))
    return -1;
  if (o->hmax > 0 && CVodeSetMaxStep(r->mem, o->hmax)) return -1;
  if (o->nroots > 0 &&
      (CVodeRootInit(r->mem, o->nroots, cv_roots) || CVodeSetNoInactiveRootWarn(r->mem)))
    return -1;
  return 0;
}

/* A failed CVode call as our status and message. */
static int cv_failure(cv_run *r, int flag) {
  if (r->user.status) return r->user.status;   /* err as the callback left it */
  double t = NAN;
  CVodeGetCurrentTime(r->mem, &t);
  char *name = CVodeGetReturnFlagName(flag);
  const char *flagname = name ? name : "?";
  int st;
  bool rhs_flag = flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR || flag == CV_RHSFUNC_FAIL ||
                  flag == CV_CONV_FAILURE || flag == CV_ERR_FAILURE;
  if (r->user.soft_status && rhs_flag) { free(name); return r->user.soft_status; }   /* the model's err */
  if (!isnan(r->user.nan_t) && (flag == CV_FIRST_RHSFUNC_ERR || flag == CV_REPTD_RHSFUNC_ERR ||
                                flag == CV_RHSFUNC_FAIL || flag == CV_CONV_FAILURE ||
                                flag == CV_ERR_FAILURE))
    st = nrt_fail(r->err, NRT_ENAN, r->user.nan_t,
                  "the right-hand side gives NaN/Inf at t = %.17g (CVODE: %s)", r->user.nan_t,
                  flagname);
  else if (flag == CV_ERR_FAILURE || flag == CV_CONV_FAILURE)   /* no step of any size would do */
    st = nrt_fail(r->err, NRT_ESTEP, t, "step size collapsed at t = %.17g (CVODE: %s, %s)", t, flagname,
                  flag == CV_ERR_FAILURE ? "the error test failed repeatedly or at the smallest step"
                                         : "the corrector's Newton iteration failed repeatedly or at the smallest step");
  else
    st = nrt_fail(r->err, NRT_ESUNDIALS, t, "CVODE failed at t = %.17g: %s", t, flagname);
  free(name);
  return st;
}

/* Rows of the grid up to tret, from CVODE's interpolant of the last step. */
static int cv_outputs(cv_run *r, double tret) {
  const double *y = N_VGetArrayPointer(r->y);
  while (r->kout <= r->nintervals) {
    double tk = nrt_grid_time(r->o, r->kout);
    if (tk > tret) break;
    const double *yk = y;
    if (tk < tret) {
      int flag = CVodeGetDky(r->mem, tk, 0, r->ytmp);
      if (flag < 0) return cv_failure(r, flag);
      yk = N_VGetArrayPointer(r->ytmp);
    }
    int st = r->out(r->user.ctx, tk, yk);
    if (st) return st;
    r->kout++;
  }
  return NRT_OK;
}

/* After a stop or an event: start afresh from (t, y) toward the next stop. */
static int cv_restart(cv_run *r, double t) {
  harvest(r);
  int flag = CVodeReInit(r->mem, t, r->y);
  if (flag >= 0) flag = CVodeSetStopTime(r->mem, nrt_next_stop(r->o, t));
  return flag < 0 ? cv_failure(r, flag) : NRT_OK;
}

static int state_check(cv_run *r, double t) {
  const double *y = N_VGetArrayPointer(r->y);
  for (int i = 0; i < r->user.n; i++)
    if (!isfinite(y[i]))
      return nrt_fail(r->err, NRT_ENAN, t, "state y[%d] became %g at t = %.17g", i, y[i], t);
  return NRT_OK;
}

/* CVODE has no minimum step by default and creeps on with steps of
 * rounding size toward a point it cannot pass (a NaN or a singularity);
 * three such steps in a row are a collapse. */
static int collapsed(cv_run *r, double t, int *tiny) {
  double h = 0;
  CVodeGetLastStep(r->mem, &h);
  if (fabs(h) >= 1e-14 * fmax(fabs(t), r->o->t1 - r->o->t0)) {
    *tiny = 0;
    return NRT_OK;
  }
  if (++*tiny < 3) return NRT_OK;
  if (r->user.soft_status) {   /* the model said why: keep its message, add the collapse */
    char why[sizeof r->err->msg];
    snprintf(why, sizeof why, "%s", r->err->msg);
    return nrt_fail(r->err, r->user.soft_status, t, "%s; the step size collapsed to %g trying to pass it", why, h);
  }
  if (!isnan(r->user.nan_t))
    return nrt_fail(r->err, NRT_ENAN, t,
                    "the right-hand side gives NaN/Inf just after t = %.17g (the step size "
                    "collapsed to %g trying to pass it)",
                    t, h);
  return nrt_fail(r->err, NRT_ESTEP, t, "step size collapsed at t = %.17g (h = %g)", t, h);
}

static int cv_loop(cv_run *r) {
  const nrt_ivp_opts *o = r->o;
  double t = o->t0;
  long steps = 0;
  int tiny = 0;
  while (t < o->t1) {
    if (steps >= o->max_steps)
      return nrt_fail(r->err, NRT_ESTEP, t, "too many steps (%ld) at t = %.17g before t1 = %g",
                      o->max_steps, t, o->t1);
    double tret = t;
    int flag = CVode(r->mem, o->t1, r->y, &tret, CV_ONE_STEP);
    if (flag < 0 || r->user.status) return cv_failure(r, flag);
    steps++;
    int st = collapsed(r, tret, &tiny);
    if (!st) st = state_check(r, tret);
    if (!st) st = cv_outputs(r, tret);
    if (st) return st;
    t = tret;
    if (flag == CV_ROOT_RETURN) {
      r->st.events++;
      CVodeGetRootInfo(r->mem, r->user.held);
      int root = 0;
      while (root < r->user.nroots - 1 && !r->user.held[root]) root++;
      if ((st = nrt_event_seen(&r->chatter, o, t, root, r->err))) return st;
    } else if (r->user.nroots > 0)
      memset(r->user.held, 0, r->user.nroots * sizeof *r->user.held);
    if (o->on_step && (st = o->on_step(r->user.ctx, t, N_VGetArrayPointer(r->y)))) return st;
    nrt_progress_update(&r->pb, t);
    if ((flag == CV_ROOT_RETURN || flag == CV_TSTOP_RETURN) && t < o->t1 &&
        (st = cv_restart(r, t)))
      return st;
  }
  return NRT_OK;
}

int nrt_cvode_integrate(const nrt_ivp_opts *opts, nrt_rhsfn rhs, nrt_outfn out, void *ctx,
                        int n, double *y, nrt_ivp_stats *stats, nrt_err *err) {
  cv_run r = {.o = opts, .out = out, .err = err,
              .user = {.rhs = rhs, .roots = opts->roots, .ctx = ctx, .n = n, .nan_t = NAN}};
  r.nintervals = nrt_grid_count(opts) - 1;
  int st = out(ctx, opts->t0, y);
  if (st) return st;
  r.kout = 1;
  if (r.nintervals == 0) return NRT_OK;
  if (opts->nroots > 0 && !(r.user.held = calloc(opts->nroots, sizeof *r.user.held)))
    return nrt_fail(err, NRT_ENOMEM, opts->t0, "out of memory for %d event functions",
                    opts->nroots);
  r.user.nroots = opts->nroots;
  if ((r.linsol = choose_linsol(&r, n)) < 0) {
    run_free(&r);
    return NRT_EARG;
  }
  if (cv_setup(&r, n, y)) {
    run_free(&r);
    return nrt_fail(err, NRT_ESUNDIALS, opts->t0, "CVODE: setting up the solver failed");
  }
  nrt_progress_begin(&r.pb, opts->progress, opts->t0, opts->t1);
  st = cv_loop(&r);
  nrt_progress_end(&r.pb);
  harvest(&r);
  memcpy(y, N_VGetArrayPointer(r.y), n * sizeof *y);
  if (stats) {
    stats->steps += r.st.steps;
    stats->rejected += r.st.rejected;
    stats->rhs_evals += r.st.rhs_evals;
    stats->jacobians += r.st.jacobians;
    stats->newton_iters += r.st.newton_iters;
    stats->events += r.st.events;
    stats->rhs_evals += r.user.jac_rhs;
    stats->linsol = r.linsol;
    if (r.linsol == NRT_LS_SPARSE) stats->jac_groups = r.user.groups.ngroups;
  }
  run_free(&r);
  return st;
}
