/*
 * nutrt.h — the nutc numerical runtime (libnutrt).
 *
 * Small public header in the SUNDIALS habit: a prefix (nrt_), integer status
 * codes, no global state.  Every function that can fail returns an int status
 * (NRT_OK = 0) and, when given an nrt_err, writes a one-line reason into it.
 *
 * Generated simulators include only this header.  They describe their model
 * with an nrt_model (callbacks + tables) and hand it to nrt_main(), which owns
 * the command line, the solvers, the CSV and the plots.
 */
#ifndef NUTRT_H
#define NUTRT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define NRT_VERSION "0.1.0"

/* ---- status codes ------------------------------------------------------ */
enum {
  NRT_OK = 0,
  NRT_ENOCONV = 1,    /* iteration did not converge */
  NRT_ESINGULAR = 2,  /* singular Jacobian / matrix */
  NRT_ENAN = 3,       /* NaN or Inf produced */
  NRT_ESTEP = 4,      /* step size collapsed / too many steps */
  NRT_EUSER = 5,      /* a callback (C method, residual) reported failure */
  NRT_EIO = 6,        /* file could not be read or written */
  NRT_EARG = 7,       /* bad argument / option / malformed input */
  NRT_ESUNDIALS = 8,  /* a SUNDIALS or NLopt call failed */
  NRT_ENOMEM = 9,
  NRT_ESIGNAL = 10    /* stopped by SIGINT, SIGTERM or SIGHUP (nrt_stopped) */
};

/* A failure report: status, time (or NAN when not time related), message. */
typedef struct nrt_err {
  int status;
  double t;
  char msg[1024];
} nrt_err;

/* printf-style: set err (if non-NULL) and return status. */
int nrt_fail(nrt_err *err, int status, double t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
const char *nrt_status_name(int status);   /* "did not converge", ... */

/* ---- dense linear algebra (row-major n×n) ------------------------------ */
/* LU with partial pivoting in place; returns NRT_ESINGULAR on a zero pivot.
 * (A pivot below ~n*eps times its column's magnitude counts as zero; on
 * NRT_ESINGULAR piv[0] holds that column, 0-based.) */
int nrt_lu_factor(int n, double *a, int *piv);
void nrt_lu_solve(int n, const double *lu, const int *piv, double *b);

/* ---- dense linear algebra by LAPACK (lapack.c) -------------------------- */
/* Eigenvalues re[k] + i*im[k] of the row-major n×n matrix a (dgeev; a
 * conjugate pair is adjacent, positive imaginary part first).  vl, vr: NULL,
 * or n*n doubles receiving the left and right eigenvectors as LAPACK gives
 * them (column k of the column-major array; a complex pair k, k+1 holds the
 * real part in column k and the imaginary part in column k+1). */
int nrt_eigen(int n, const double *a, double *re, double *im, double *vl, double *vr, nrt_err *err);
/* The same by dgeevx (balanced), with bound[k] the error bound of
 * eigenvalue k: eps ||A balanced|| / (its reciprocal condition number),
 * at most sqrt(eps) ||A balanced||. */
int nrt_eigen_bounds(int n, const double *a, double *re, double *im, double *vl, double *vr, double *bound,
                     nrt_err *err);
/* The least-squares solution of minimum norm of A x = b, A row-major m×n
 * (dgelsd, by the SVD; singular values below rcond times the largest count
 * as zero): b holds max(m, n) doubles, b in, x out; rank: A's numerical rank. */
int nrt_lstsq(int m, int n, const double *a, double *b, double rcond, int *rank, nrt_err *err);
/* The left null space of the row-major n×n matrix a (dgesvd): the k left
 * singular vectors whose singular values are below rcond times the largest,
 * into the rows of w (n×n doubles: k×n used). */
int nrt_left_null(int n, const double *a, double rcond, double *w, int *k, nrt_err *err);
/* Solves A X = B for n×n complex A and n×nrhs complex B, both row-major with
 * (re, im) pairs; B receives X, A is left as it was.  piv: n ints or NULL. */
int nrt_zsolve(int n, int nrhs, double *a, double *b, int *piv, nrt_err *err);
/* The same for a band matrix with kl sub- and ku superdiagonals in LAPACK's
 * band layout: column j of ab, 2 kl + ku + 1 complex entries, holds a[i][j]
 * in entry kl + ku + i - j (the first kl left for the factors); ab is
 * overwritten by its factors (zgbtf2, zgbtrs). */
int nrt_zsolve_band(int n, int kl, int ku, int nrhs, double *ab, double *b, nrt_err *err);
/* A = Q H Q^T, H upper Hessenberg, Q orthogonal: a and q row-major, h
 * column-major, all n×n (dgehrd, dorghr).  scale (n doubles, or NULL):
 * A balanced first (dgebal, scaling only), D^-1 A D = Q H Q^T with D =
 * diag(scale): an orthogonal reduction of a badly scaled A (pressures in
 * Pa beside strokes in m) keeps its errors eps ||A|| off the small entries. */
int nrt_hessenberg(int n, const double *a, double *h, double *q, double *scale, nrt_err *err);

/* ---- nonlinear algebraic systems --------------------------------------- */
/* r = F(x); return 0 on success, non-zero to abort the solve (NRT_EUSER). */
typedef int (*nrt_resfn)(void *ctx, const double *x, double *r);
/* x_new = G(x) for fixed-point iteration. */
typedef int (*nrt_fixfn)(void *ctx, const double *x, double *gx);

typedef struct nrt_solver_opts {
  int maxit;        /* 0 → default 50 (Newton), 200 (Wegstein) */
  double rtol;      /* step test |dx_i| <= rtol*|x_i| + atol; 0 → 1e-10 */
  double atol;      /* 0 → 1e-12 */
  double qmin, qmax;/* Wegstein acceleration bounds; both 0 → [-5, 0] */
  int careful;      /* Newton (static tasks, nrt_solve_loop's fallbacks): the absolute
                       tolerance at most rtol times each unknown's scale (a flow of
                       2e-10 m3/s against atol = 1e-12 would stop at 0.5 %), and a
                       tiny scaled residual a root only when the step agrees */
  double scale0;    /* the sparse solvers: the scale of unknowns that have been 0
                       all along, when all have (0 → 1; nrt_solve_loop's fallbacks
                       give the range of the loop's inputs) */
  /* The words a failure names residual i (unknown = 0) or unknown i
   * (unknown = 1) in: a loop's "file:line: text" of its relation and its
   * tear variable's name.  May write into buf and return it; NULL (or a
   * NULL result) gives "equation #i" / "unknown #i", counted from 0. */
  const char *(*name)(void *name_ctx, int unknown, int i, char *buf, size_t size);
  void *name_ctx;
} nrt_solver_opts;
/* What a solver calls residual i or unknown i in its messages (above). */
const char *nrt_solver_name(const nrt_solver_opts *opts, int unknown, int i, char *buf, size_t size);

typedef struct nrt_solver_stats {
  long iterations;  /* accumulated over calls */
  long fevals;
  long jacobians;
  long calls;
  long failures;
} nrt_solver_stats;

/* Damped Newton with a forward-difference Jacobian, scale-invariant
 * convergence test (step test above, or scaled residual ~ 0), backtracking on
 * the scaled residual norm.  x holds the start value and receives the root.
 * opts and stats may be NULL.  On failure x holds the best iterate. */
int nrt_newton(nrt_resfn f, void *ctx, int n, double *x,
               const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err);

/* Same contract, solved by SUNDIALS KINSOL (line search, dense FD Jacobian). */
int nrt_kinsol(nrt_resfn f, void *ctx, int n, double *x,
               const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err);

/* Large sparse systems (sparse.c): the Jacobian's structure, compressed
 * columns — column j holds rows rowind[colptr[j] .. colptr[j+1]), sorted. */
typedef struct nrt_sparsity { int n, nnz; const int *colptr, *rowind; } nrt_sparsity;
typedef struct nrt_sparse nrt_sparse;     /* one system's workspace, kept between calls */
/* Same contract as nrt_newton, for big loops solved whole: the Jacobian by
 * differences of column groups that share no row (a few residual
 * evaluations, not n), factorised by SuiteSparse KLU and reused while Newton
 * converges well — also across calls.  *ws: NULL at first, made here. */
int nrt_sparse_newton(nrt_resfn f, void *ctx, int n, double *x, const nrt_sparsity *S, nrt_sparse **ws,
                      const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err);
void nrt_sparse_free(nrt_sparse *ws);
/* Drops the kept Jacobian (and its row scaling): the next call makes one
 * afresh, as after a change of the problem (nrt_solve_loop's fallbacks). */
void nrt_sparse_forget(nrt_sparse *ws);
/* The same contract by SUNDIALS KINSOL (line search) with a KLU linear
 * solver, the Jacobian by the same column-group differences and kept
 * between calls (the loop setting `loops = kinsol` for a big loop). */
typedef struct nrt_kinsol_ws nrt_kinsol_ws;
int nrt_kinsol_klu(nrt_resfn f, void *ctx, int n, double *x, const nrt_sparsity *S, nrt_kinsol_ws **ws,
                   const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err);
void nrt_kinsol_free(nrt_kinsol_ws *ws);

/* An algebraic loop as the model states it (loop.c): its solver, and the
 * names its failures are told in. */
enum { NRT_LOOP_NEWTON = 0, NRT_LOOP_KINSOL = 1, NRT_LOOP_SPARSE = 2, NRT_LOOP_KINSOL_KLU = 3 };
typedef struct nrt_loop {
  int n;                              /* unknowns (tear variables) = residuals */
  int solver;                         /* NRT_LOOP_* */
  const char *const *tear_names;      /* per unknown, "a.p2" (may be NULL) */
  const char *const *resid_names;     /* per residual, "file:line: text" (may be NULL) */
  const nrt_sparsity *S;              /* the sparse solvers: structure and workspace */
  void **ws;
  const int *inputs; int ninputs;     /* the known values its relations read (indices
                                         into nrt_solve_loop's known): their range is
                                         where starts are spread when all else fails */
} nrt_loop;
/* Solves L from x with L's solver; when that fails, tries in turn a bracket
 * (one unknown), the residual with its domain extended (*relax = 1 while
 * so: the generated code continues sqrt and powers as odd functions, see
 * nrt_xsqrt), and a Newton homotopy from the start values; a failure names
 * the unknowns, their last iterate, the worst residual and what to try.
 * relax may be NULL (nothing in the loop has a restricted domain). */
int nrt_solve_loop(const nrt_loop *L, nrt_resfn f, void *ctx, int *relax, const double *known,
                   double *x, const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err);
/* nrt_solver_opts.name for a loop's names (name_ctx: its nrt_loop), as
 * nrt_solve_loop gives its solvers; for a loop iterated by Wegstein. */
const char *nrt_loop_name(void *loop, int unknown, int i, char *buf, size_t size);
/* The domain-extended functions of generated loop residuals.  relax 0:
 * the functions themselves; 1: continued beyond their domain (odd
 * continuations of sqrt and x^a, asin/acos clamped), the same inside it;
 * relax >= 2 (nrt_relax_smooth(d)): also smoothed at 0 over a width d,
 * sqrt(x) as sign(x)*(sqrt(|x| + d) - sqrt(d)), linear for |x| << d and
 * sqrt(|x|) for |x| >> d, so that a network of orifices is nearly linear
 * for a large d (nrt_solve_loop follows d down to 0).  nrt_xsqinv is the
 * inverse of nrt_xsqrt (sqrt solved backwards): r^2 for r >= 0, not a
 * number for r < 0 unless relaxed. */
#define NRT_RELAX_BIAS 1100
static inline int nrt_relax_smooth(double d) { return NRT_RELAX_BIAS + __builtin_ilogb(d); }
static inline double nrt_relax_width(int relax) {
  return relax >= 2 ? __builtin_ldexp(1.0, relax - NRT_RELAX_BIAS) : 0;
}
static inline double nrt_xsqrt(int relax, double x) {
  if (relax >= 2) {
    double d = nrt_relax_width(relax);
    return __builtin_copysign(__builtin_sqrt(__builtin_fabs(x) + d) - __builtin_sqrt(d), x);
  }
  return relax && x < 0 ? -__builtin_sqrt(-x) : __builtin_sqrt(x);
}
static inline double nrt_xsqinv(int relax, double r) {
  if (relax >= 2) return r * __builtin_fabs(r) + 2 * __builtin_sqrt(nrt_relax_width(relax)) * r;
  if (relax) return r * __builtin_fabs(r);
  return r >= 0 ? r * r : __builtin_nan("");
}
static inline double nrt_xpow(int relax, double x, double a) {
  if (relax >= 2 && a != __builtin_floor(a)) {
    double d = nrt_relax_width(relax);
    return __builtin_copysign(__builtin_pow(__builtin_fabs(x) + d, a) - __builtin_pow(d, a), x);
  }
  return relax && x < 0 && a != __builtin_floor(a) ? -__builtin_pow(-x, a) : __builtin_pow(x, a);
}
static inline double nrt_xclamp1(int relax, double x) {
  return relax ? (x > 1 ? 1 : x < -1 ? -1 : x) : x;
}

/* Wegstein fixed-point iteration x = G(x), per-component acceleration
 * factor q clamped to [qmin, qmax]. */
int nrt_wegstein(nrt_fixfn g, void *ctx, int n, double *x,
                 const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err);

/* ---- subtasks of methods -------------------------------------------------
 * A C method with subtasks gets one `const nrt_subtask *` per subtask, before
 * its inputs.  run computes the subtask's outputs from its inputs (the plan
 * nutc made for [ins -> outs]); it returns 0 or a status. */
typedef struct nrt_subtask {
  int (*run)(void *ctx, const double *in, double *out);
  void *ctx;
  int nin, nout;
} nrt_subtask;

/* ---- initial value problems --------------------------------------------- */
typedef int (*nrt_rhsfn)(void *ctx, double t, const double *y, double *ydot);
/* called at every output time t0, t0+dt, ..., t1 (last exactly t1) */
typedef int (*nrt_outfn)(void *ctx, double t, const double *y);
/* called after every accepted step (to update pre() memory) */
typedef int (*nrt_stepfn)(void *ctx, double t, const double *y);
/* event functions g[0..nroots-1]; a sign change is an event */
typedef int (*nrt_rootfn)(void *ctx, double t, const double *y, double *g);

enum { NRT_RK4 = 0, NRT_DOPRI5 = 1, NRT_CVODE = 2, NRT_TWOLEVEL = 3 };
const char *nrt_method_name(int method);
int nrt_method_parse(const char *name);     /* -1 when unknown */

typedef struct nrt_ivp_opts {
  int method;
  double t0, t1;
  double dt;          /* RK4: step; adaptive: output interval */
  double rtol, atol;  /* 0 → 1e-6, 1e-9 */
  double hmax;        /* 0 → no limit (adaptive) */
  long max_steps;     /* 0 → 10^8 */
  const double *tstops; int ntstops;   /* times of known discontinuities:
                                          the integrator stops and restarts there */
  int nroots; nrt_rootfn roots;        /* state events */
  const char *const *root_names;       /* per event function, for messages (may be NULL) */
  nrt_stepfn on_step;
  int progress;       /* draw a progress bar on stderr */
  int band, band_ml, band_mu;          /* band = 1: d(ydot)/dy is banded, half bandwidths
                                          below and above the diagonal (CVODE: band solver) */
  const nrt_sparsity *jac;             /* non-NULL: the structure of d(ydot)/dy, column j the
                                          derivatives state j enters (CVODE: KLU) */
  int linsol;                          /* CVODE's linear solver: NRT_LS_AUTO (the first of
                                          sparse, band, dense the model allows) or one of them */
  void (*check_rhs)(void *ctx, int on);/* non-NULL: RK4 asks rhs not to test its derivatives
                                          (on = 0; the new state is tested once a step) and
                                          takes a step that went non-finite again with the
                                          tests (on = 1), for rhs's message naming the relation */
} nrt_ivp_opts;

enum { NRT_LS_AUTO = 0, NRT_LS_DENSE = 1, NRT_LS_BAND = 2, NRT_LS_SPARSE = 3 };
const char *nrt_linsol_name(int linsol);   /* "dense", "band", "sparse" ("auto" for 0) */
/* What --jacobian auto chooses for n states of that structure (cvode.c). */
int nrt_linsol_auto(int n, const nrt_sparsity *jac, int band, int ml, int mu);
int nrt_linsol_parse(const char *name);    /* -1 when unknown */

/* nrt_integrate adds to these (accumulated over calls, like nrt_solver_stats) */
typedef struct nrt_ivp_stats {
  long steps, rejected, rhs_evals, jacobians, newton_iters, events;
  int linsol;         /* CVODE: the linear solver it used (NRT_LS_*; 0: none) */
  long jac_groups;    /* sparse: right-hand sides per Jacobian (column groups) */
} nrt_ivp_stats;

/* Integrate y' = f(t, y) from opts->t0 to opts->t1.  y holds y(t0) and
 * receives y(t_end).  A non-zero status from rhs/out/on_step stops the run
 * and is returned as is (err is left as the callback set it).  Integrator
 * failures (step collapse, NaN, CVODE error) are reported into err with the
 * time. */
int nrt_integrate(const nrt_ivp_opts *opts, nrt_rhsfn rhs, nrt_outfn out,
                  void *ctx, int n, double *y, nrt_ivp_stats *stats, nrt_err *err);

/* ---- disturbance signals ------------------------------------------------ */
double nrt_sig_step(double t, double from, double to, double at);
double nrt_sig_ramp(double t, double t0, double t1, double v0, double v1);
double nrt_sig_sine(double t, double amp, double freq_hz, double phase, double offset);
double nrt_sig_pulse(double t, double low, double high, double t_on, double width,
                     double period);

typedef struct nrt_table nrt_table;   /* a column of a CSV, against its first column */
/* column: name of the value column, or NULL for the second column */
nrt_table *nrt_table_load(const char *path, const char *column, nrt_err *err);
double nrt_table_eval(const nrt_table *tab, double t);  /* linear, clamped at ends */
void nrt_table_free(nrt_table *tab);

/* ---- results ------------------------------------------------------------ */
/* A result file written whole (outfile.c): to a temporary file beside path,
 * renamed onto it by nrt_wclose; standard output ("-", NULL), devices and
 * pipes directly.  nrt_wclose with keep renames even after a write error
 * (cut after the last whole line), without keep it removes the temporary
 * file then; both return 0 or an errno. */
typedef struct nrt_wfile { FILE *f; char *tmp, *target; } nrt_wfile;
int nrt_wopen(nrt_wfile *w, const char *path);
int nrt_wclose(nrt_wfile *w, int keep);
/* SIGINT, SIGTERM, SIGHUP stop a run after the row being written
 * (nrt_csv_row returns NRT_ESIGNAL); nrt_stopped: the signal, or 0. */
void nrt_stop_on_signals(void);
int nrt_stopped(void);

typedef struct nrt_csv nrt_csv;
/* path NULL or "-" → stdout. Header row written at once. */
nrt_csv *nrt_csv_open(const char *path, int ncols, const char *const *names, nrt_err *err);
int nrt_csv_row(nrt_csv *csv, const double *vals);   /* %.17g, flushed */

/* x as printf's "%.17g" prints it (byte for byte), into buf of at least
 * NRT_FMT_MAX bytes; returns the length.  Integer arithmetic for most
 * numbers, snprintf for the rest. */
#define NRT_FMT_MAX 32
int nrt_fmt_g17(double x, char *buf);
void nrt_csv_close(nrt_csv *csv);
long nrt_csv_rows(const nrt_csv *csv);         /* data rows written */
const char *nrt_csv_path(const nrt_csv *csv);  /* its name, NULL for standard output */

/* One SVG plot: x against several series.  Series are grouped into panels
 * by magnitude when their scales differ; units are taken from the names
 * (p… Pa, Q… m³/s, x… m, v… m/s, F… N, T… N·m, fi… rad, om… rad/s,
 * I… A, U… V, t s). */
int nrt_plot_svg(const char *path, const char *title, const char *xname,
                 int npoints, const double *x, int nseries,
                 const char *const *names, const double *const *ys, nrt_err *err);
/* The same with the units of the x axis and of each series given (NULL, or a
 * NULL entry: judged by the name as above); a unit that is not one of the SI
 * units above keeps its scale (bar, L/min: no kbar, no mL/min). */
int nrt_plot_svg_units(const char *path, const char *title, const char *xname, const char *xunit,
                       int npoints, const double *x, int nseries, const char *const *names,
                       const char *const *units, const double *const *ys, nrt_err *err);

/* A Bode plot: magnitude (20 log10 |H|, dB) over phase (degrees), both over a
 * logarithmic frequency axis; curve c has npts[c] points at frequencies
 * fs[c] (Hz), dashed[c] != 0 drawn dashed with markers (a second method
 * beside the first). */
int nrt_plot_bode(const char *path, const char *title, int ncurves, const int *npts, const double *const *fs,
                  const char *const *names, const double *const *mag, const double *const *phase,
                  const int *dashed, nrt_err *err);

/* ---- the generated model and the simulator driver ----------------------- */
enum { NRT_STATIC = 0, NRT_STEADY = 1, NRT_TRANSIENT = 2 };

/* One running instance.  Generated callbacks read and write these arrays. */
typedef struct nrt_inst {
  double *p;            /* parameters (incl. given numbers), nparams */
  unsigned char *pset;  /* pset[i] = 1 when p[i] was set on the command line */
  double *v;            /* every variable of the flat model, nvars */
  double *pre;          /* pre() memory, npre */
  double t;             /* current time */
  int diagnose;         /* set: generated code checks every computed value for
                           NaN/Inf and fails naming the relation */
  int unchecked;        /* set: rhs leaves the test of its derivatives for NaN/Inf
                           to the integrator (RK4: once a step, on the new state) */
  int relax;            /* set by nrt_solve_loop: loop residuals with their
                           domain extended (nrt_xsqrt, ...) */
  nrt_solver_stats newton;  /* loops solved inside the model */
  nrt_solver_opts solver;
  nrt_err err;
  void *user;
  void *loops;          /* the loops' workspaces and big buffers, this instance's own
                           (nrt_loop_ws, nrt_loop_buf); nrt_loops_free releases them */
} nrt_inst;

/* Generated code's per-instance loop storage, so that instances on threads
 * (a study's workers, FMU instances) never share it: the workspace slot of
 * loop k for its sparse solver (kept between solves), and 2n doubles for a
 * loop too big for the stack (x and r).  NULL when out of memory. */
void **nrt_loop_ws(nrt_inst *in, int k, int solver);
double *nrt_loop_buf(nrt_inst *in, int k, int n);
void nrt_loops_free(nrt_inst *in);

/* ---- optimisation and identification (optim.c, NLopt) --------------------
 * A task with `vary` describes its optimisation with an nrt_optim.  One
 * evaluation is one run of the model with p[vary_param[i]] = x[i]: sample()
 * computes the aggregates' arguments at every output point, the runtime
 * aggregates them (NRT_AGG_*) into v[agg_var[k]], then finish() computes
 * f[0] = the objective and f[1..ncons] = the constraints (c <= 0, or h = 0
 * when cons_eq).  A fit (nfit > 0) has no finish for the objective: it is
 * the least squares of v[fit_var[j]] against the data columns. */
enum { NRT_AGG_FINAL, NRT_AGG_INITIAL, NRT_AGG_MAX, NRT_AGG_MIN, NRT_AGG_INTEGRAL, NRT_AGG_MEAN,
       NRT_AGG_RATE /* (final - initial) / span: mean of an integral state */ };

typedef struct nrt_optim {
  int nvary;
  const int *vary_param;
  const double *vary_lo, *vary_hi, *vary_start;
  int nagg;
  const int *agg_kind, *agg_var;
  void (*sample)(nrt_inst *in, double t, double *a);   /* a[k]: aggregate k's argument */
  int ncons;
  const int *cons_eq;
  const char *const *cons_text;
  void (*finish)(nrt_inst *in, double *f);             /* f[0], f[1..ncons] */
  const char *objective_text;                          /* NULL for a fit */
  const char *fit_path;                                /* data file (first column t or swept) */
  int nfit;
  const int *fit_var;
  const char *const *fit_names;                        /* their columns */
  const char *algorithm;                               /* bobyqa, cobyla, ... */
  double xtol, ftol, maxtime;                          /* 0: not used */
  long maxeval;
  int penalize;                                        /* a failed run: penalty, not error */
  double penalty;                                      /* NAN: automatic */
  double fdstep;                                       /* 0: automatic */
} nrt_optim;

/* A unit a value is written in, for people: SI = scale*shown + offset
 * (offset: degC).  The simulator computes in SI; a task's units convert
 * what it reads (-p pp=210bar) and what it shows (find Q [L/min]). */
typedef struct nrt_unit { const char *text; double scale, offset; } nrt_unit;
static inline double nrt_unit_show(const nrt_unit *u, double si) {
  return u && u->text ? (si - u->offset) / u->scale : si;
}

/* ---- studies: grids of sweeps and Monte Carlo (study.c, random.c) -------
 * A task with several sweeps, a sweep of a transient, or random givens is a
 * study: its points are independent runs (docs/studies.md).  Dimension j
 * sets p[param]: a sweep from a to b in n points (the first dimension
 * outermost, the last varying fastest), or a draw from normal(a = mean,
 * b = standard deviation), uniform(a, b) or lognormal(a = mu, b = sigma:
 * those of log x).  A Monte Carlo study (samples > 0) has only random
 * dimensions; point k = 1..samples draws dimension j from the Philox block
 * at counter (k, j) under key = seed (nrt_random_draw). */
enum { NRT_DIM_SWEEP, NRT_DIM_NORMAL, NRT_DIM_UNIFORM, NRT_DIM_LOGNORMAL };
typedef struct nrt_study_dim {
  int param;
  int kind;                  /* NRT_DIM_* */
  double a, b;
  long n;                    /* a sweep's points */
} nrt_study_dim;
typedef struct nrt_study {
  int ndims;
  const nrt_study_dim *dims;
  long samples;              /* Monte Carlo: the points; 0: a grid */
  uint64_t seed;
  int nquantiles;            /* of the summary */
  const double *quantiles;
} nrt_study;

/* Philox4x32-10: 128 random bits from a counter and a key (random.c). */
void nrt_philox4x32(const uint32_t ctr[4], const uint32_t key[2], uint32_t out[4]);
/* Two uniforms in (0, 1) from the block at counter (point, dim). */
void nrt_random_uniforms(uint64_t seed, uint64_t point, uint32_t dim, double *u1, double *u2);
/* A draw of kind NRT_DIM_NORMAL, _UNIFORM or _LOGNORMAL with parameters a, b. */
double nrt_random_draw(uint64_t seed, uint64_t point, uint32_t dim, int kind, double a, double b);

typedef struct nrt_model {
  const char *task;          /* task name */
  const char *where;         /* "file:line" of the task */
  int kind;                  /* NRT_STATIC | NRT_STEADY | NRT_TRANSIENT */
  int nparams, nvars, nstates, npre;
  int ncache;                /* p has nparams + ncache entries: after the parameters,
                                values computed from them once per derive() */
  const char *const *param_names;
  const double *param_defaults;
  int nout;                  /* find variables, in find order */
  const char *const *out_names;
  /* sweep: p[sweep_param] runs from sweep_a to sweep_b in sweep_n points */
  int sweep_param;           /* -1: none */
  double sweep_a, sweep_b;
  int sweep_n;
  /* transient settings (defaults; the command line may override) */
  int method;
  double t0, t1, dt, rtol, atol;
  const double *tstops; int ntstops;
  int nroots;
  const char *const *root_names;   /* per event function: "file:line: a < b" */
  int band, band_ml, band_mu;  /* band = 1: d(ydot)/dy is banded, by the plan's structure */
  const nrt_sparsity *jac;     /* non-NULL: the sparse structure of d(ydot)/dy, by the plan */
  int start_kind;            /* NRT_START_*: where the states start */
  const char *const *state_names;   /* per state (may be NULL) */
  const char *(*der_where)(int state);   /* "file:line (relation)" giving its derivative (may be NULL) */
  /* output settings */
  const char *output_path;   /* NULL: stdout */
  int nplot; const int *plot_out;   /* indices into the outputs */
  /* declared units; NULL where the task declares none.  param_units: the unit each
   * parameter was declared or given in (-p accepts a value in it, --params and a
   * sweep's column show it); out_units: the unit output() writes each find in
   * (find Q [L/min]); plot_units: per plotted output, the unit of its curve (plot Q
   * [L/min]; text NULL: as found). */
  const nrt_unit *param_units, *out_units, *plot_units;

  /* callbacks.  Each returns 0 or a status with inst->err filled in. */
  int (*derive)(nrt_inst *in);                 /* derived parameters (skip pset ones) */
  int (*start)(nrt_inst *in, double *y);       /* start values into v; y0 (transient) */
  int (*solve)(nrt_inst *in);                  /* static/steady: compute v */
  int (*rhs)(nrt_inst *in, double t, const double *y, double *ydot);
  int (*step_done)(nrt_inst *in, double t, const double *y);   /* may be NULL */
  int (*roots)(nrt_inst *in, double t, const double *y, double *g);  /* may be NULL */
  void (*output)(nrt_inst *in, double *row);   /* find values, after solve/rhs */
  /* sample(): takes the instants due at t from v (after rhs at t) and returns how
   * many it took; may be NULL.  The driver calls it before writing a row, so that
   * a row at a sample instant shows the values held from it on; step_done calls
   * it for the instants between rows. */
  int (*sample_take)(nrt_inst *in, double t);

  /* the two-level method (the paper's section 4): subsystems, each with its
   * own integrator, coupled by Wegstein iteration on the variables that
   * pass between them.  nsubsys == 0: not available for this task. */
  int nsubsys;
  const char *const *subsys_names;
  const int *state_subsys;     /* per state: its subsystem */
  int ncoup;
  const int *coup_vars;        /* per coupling variable: its index into v */
  const int *coup_state;       /* the state it is (index into y), or -1 */
  const int *coup_subsys;      /* the subsystem that computes it */
  const char *const *coup_names;
  /* derivatives of subsystem s's states only (other entries untouched);
   * coupling inputs are read from v, where the runtime put them */
  int (*sub_rhs)(nrt_inst *in, int s, double t, const double *y, double *ydot);

  const nrt_optim *optim;      /* NULL: the task does not optimise */
  const struct nrt_linear *linear;   /* NULL: not a linear or frequency task (linear.c) */
  int ntables;                 /* in->user holds ntables nrt_table *, loaded by start() */
  const nrt_study *study;      /* NULL: not a study (one run) */
} nrt_model;

/* ---- equilibrium --------------------------------------------------------- */
/* A transient's states start from their start values (NRT_START_VALUES), or
 * at the static or steady point at t0 (transient(..., start = static)). */
enum { NRT_START_VALUES = 0, NRT_START_STATIC = 1, NRT_START_STEADY = 2 };
/* The states y where every derivative of m is zero at time t (the inputs
 * at t), from y as the first guess, solved by nrt_solve_loop; a state that
 * no derivative depends on, or whose derivative no state changes (steady
 * motion at a given rate), keeps its value, and note (may be NULL) names
 * it: "s keeps its start value 0 (its derivative depends on no state: it
 * cannot come to rest)".  On success in->v holds the model's values at
 * that point.  (equilib.c) */
int nrt_equilibrium(const nrt_model *m, nrt_inst *in, double t, double *y, nrt_solver_stats *stats,
                    char *note, size_t note_size, nrt_err *err);

/* ---- the two-level method ----------------------------------------------- */
typedef struct nrt_twolevel_stats {
  long steps;          /* macro steps */
  long iterations;     /* coupling evaluations, all steps */
  long max_iterations; /* in one step */
  long failures;       /* steps where the iteration did not converge */
  long hist[6];        /* steps that took 1, 2, 3, 4, 5, >5 iterations */
} nrt_twolevel_stats;

/* Integrates m's subsystems with RK4 over each output step dt, each with
 * `substeps` steps of its own, the coupling variables interpolated linearly
 * across the step and iterated (Wegstein) to |G(c) - c| <= rtol*scale.
 * out is called at every output time; y holds y(t0), receives y(t1). */
int nrt_twolevel(const nrt_model *m, nrt_inst *in, const nrt_ivp_opts *opts, int substeps,
                 nrt_outfn out, void *out_ctx, double *y, nrt_ivp_stats *stats,
                 nrt_twolevel_stats *tl, nrt_err *err);

/* The whole simulator: parses -p name=value, --t1, --dt, --method, --rtol,
 * --atol, -o FILE.csv, --plot FILE.svg, --stats, --help; runs; writes
 * results; prints errors as "TASK: error: ..." on stderr.  Returns the exit
 * status for main(). */
int nrt_main(const nrt_model *m, int argc, char **argv);
/* The same for a simulator built with nutc build --mpi (runtime/mpi.c, only
 * in MPI builds): a study's points spread over the MPI ranks. */
int nrt_mpi_main(const nrt_model *m, int argc, char **argv);

/* ---- optimisation: the runtime side --------------------------------------- */
/* Command-line settings of an optimisation (driver.c fills, optim.c reads). */
typedef struct nrt_optim_args {
  const char *trace;        /* --trace FILE.csv: every simulation */
  const char *response;     /* --response FILE.csv: the outputs at the optimum */
  const char *data;         /* --data FILE.csv: instead of the task's fit file */
  const char *algorithm;    /* --algorithm NAME */
  long maxeval;             /* --maxeval N (0: the task's) */
  const char *out_path;     /* -o: the result (NULL: stdout) */
  const char *plot_path;    /* the plot, NULL: none */
  int stats;
} nrt_optim_args;

/* One run of the model as it stands in `in` (p set by the caller): derive,
 * start, then the task's solve, sweep or integration, with sample(ctx, in,
 * x) at every output point (x: t, the swept value, or NAN for a static
 * point) and no CSV, plot or progress bar.  Failures are returned with the
 * whole message in in->err.  stats (may be NULL) receives the integrator's
 * counts.  (run.c) */
typedef int (*nrt_samplefn)(void *ctx, nrt_inst *in, double x);
int nrt_run_model(const nrt_model *m, nrt_inst *in, const nrt_ivp_opts *base, nrt_samplefn sample,
                  void *ctx, nrt_ivp_stats *stats);

/* The optimisation of m->optim: runs, writes the result, the trace, the
 * response and the plot; returns the exit status (0, 1 failed).  The vary
 * values start from p when set with -p (in->pset), else from vary_start. */
int nrt_optimize(const nrt_model *m, nrt_inst *in, const nrt_ivp_opts *base, const nrt_optim_args *args);
/* "bobyqa" → its NLopt algorithm; -1 when unknown.  Capabilities: */
int nrt_optim_algorithm(const char *name, int *ineq, int *eq, int *gradient);
const char *nrt_optim_algorithms(void);   /* "bobyqa, cobyla, ..." */

/* A table's points (the data of a fit). */
int nrt_table_points(const nrt_table *tab, const double **t, const double **v);

/* ---- linear analysis and frequency response (linear.c, freq.c) -----------
 * A `linear` or `frequency` task is a transient model (rhs, output) with
 * this table: the operating point is where rhs = 0 with the inputs at their
 * given values; there A = d(ydot)/dy, B = d(ydot)/du, C = d(out)/dy,
 * D = d(out)/du, u being the parameters input_param. */
enum { NRT_AN_LINEAR = 1, NRT_AN_FREQUENCY = 2 };
/* The exact derivatives the compiler formed (compiler/lindiff.c): fn gives
 * dydot = A dy + B du and dout = C dy + D du at the operating point (in->v
 * and y, ydot there), NaN in an entry that only differences can tell (note
 * says why, or NULL).  w: T of nt doubles, lu of nlu, piv of npiv, ready 0
 * at the first call (which takes the point's values and factors the loops'
 * Jacobians) and while the point stays.  du holds nu * nord seeds: du[r nu
 * + k] moves the r-th time derivative of input k (nord > 1 when a given
 * coordinate's derivatives enter the model: orders names them), whose
 * columns B_r, D_r count (jw)^r times in a frequency response. */
typedef struct nrt_tangent_ws { double *T, *lu; int *piv; int ready; } nrt_tangent_ws;
typedef struct nrt_tangent {
  int (*fn)(nrt_inst *in, nrt_tangent_ws *w, const double *y, const double *ydot, const double *dy,
            const double *du, double *dydot, double *dout);
  int nt, nlu, npiv, nord;
  const char *orders;
  const char *note;
  const int *odep_start, *odep;   /* output i reads the states odep[odep_start[i] .. odep_start[i + 1]) (y
                                     indices), or NULL: with the band of A, the columns' groups */
} nrt_tangent;
enum { NRT_FR_LINEAR = 0, NRT_FR_SINE = 1 };
typedef struct nrt_linear {
  int kind;                    /* NRT_AN_LINEAR | NRT_AN_FREQUENCY */
  int at;                      /* NRT_STATIC | NRT_STEADY (held: states moving at a given velocity) */
  int ninputs;
  const int *input_param;      /* per input: its index into p */
  const char *const *input_names;
  const char *const *state_names;   /* per state (y order), dotted */
  double f1, f2;               /* frequency: Hz, n points logarithmically spaced */
  int n;
  int method;                  /* NRT_FR_LINEAR | NRT_FR_SINE */
  double amplitude;            /* sine: the input's amplitude (model units) */
  const nrt_tangent *tangent;  /* NULL: A, B, C, D by differences only */
  const int *der_param;        /* sine, when an input's time derivatives enter (tangent->nord > 1): per
                                  (r - 1) ninputs + k the index into p of d^r u_k/dt^r, which the plan
                                  reads instead of 0 (-1: not read); NULL otherwise */
} nrt_linear;

typedef struct nrt_linear_args {
  const char *out_path;        /* -o (NULL: standard output) */
  const char *plot_path;       /* --plot (NULL: none) */
  const char *matrices;        /* --matrices FILE.mtx (NULL: none) */
  int method;                  /* --sine / --linear: -1 the task's */
  double amplitude;            /* --amplitude: 0 the task's */
  int stats;
  int differences;             /* --differences: no exact derivatives (m->linear->tangent unused) */
} nrt_linear_args;

/* The whole analysis of m->linear from the parameters in `in` (derived):
 * returns the exit status (0, 1 failed) and writes the results. */
int nrt_linear_run(const nrt_model *m, nrt_inst *in, const nrt_linear_args *args);

/* The linear model at an operating point (linear.c; freq.c reads it). */
enum { NRT_LIN_DENSE = 2000 };   /* up to this many states, A is dense (poles, matrices) */
enum { NRT_LIN_HESS = 8 };
enum { NRT_LIN_BANDPOINT = 100 };
enum { NRT_LIN_GROUPS = 16 };      /* from this many states, a band model's exact columns go in groups */   /* from this many states, a band model's operating point goes by KLU on its band */       /* from this many states, a frequency response goes by the Hessenberg form */
typedef struct nrt_lin {
  int n, nu, ny;               /* states, inputs, outputs */
  double *x0, *u0, *y0;        /* the operating point: states (all of them), inputs, outputs */
  int *state;                  /* per row of A: its index into y (held states left out) */
  int nall;                    /* the model's states, held ones included */
  double *A, *B, *C, *D;       /* row-major: n×n, n×nu, ny×n, ny×nu; A NULL for a band model
                                  of more than NRT_LIN_DENSE states, which has Ab instead */
  int kl, ku; double *Ab;      /* A by rows of its band: a[i][j] at Ab[i*(kl + ku + 1) + j - i + kl] */
  double *Hh, *Qh, *Bh, *Ch;   /* NULL, or A = Qh Hh Qh^T (Hessenberg, Hh column-major), Bh = Qh^T B, Ch = C Qh:
                                  a frequency costs O(n^2) instead of O(n^3) (nrt_lin_hessenberg) */
  int nord;                    /* 1, or 1 + the highest time derivative of an input that enters */
  double *Bd, *Dd, *Bdh;       /* nord > 1: B_r, D_r of the inputs' r-th derivatives, r = 1 .. nord - 1, as
                                  n x (nord - 1) nu and ny x (nord - 1) nu (column (r - 1) nu + k);
                                  Bdh = Qh^T Bd with the Hessenberg form */
  double fd_err;               /* estimated relative error of the differences */
  int nexact;                  /* columns of [A B; C D] by the exact derivatives; the others by differences */
  int groups;                  /* passes that formed the state columns in groups (0: one by one) */
  int fd_groups;               /* groups the columns by differences went in (an input's column alone) */
  long fevals;                 /* right-hand sides evaluated */
} nrt_lin;
int nrt_lin_form(const nrt_model *m, nrt_inst *in, nrt_lin *L, nrt_err *err);
/* A linear task's study (study.c): per point the poles in NRT_POLE_COLS
 * numbers, re_max, fn_re_max (Hz), zeta_min, fn_zeta_min (Hz), unstable,
 * at_origin (linear.c). */
enum { NRT_POLE_COLS = 6 };
int nrt_lin_pole_row(const nrt_lin *L, double *row, nrt_err *err);
/* The same, with exact = 0: by differences only. */
int nrt_lin_form_by(const nrt_model *m, nrt_inst *in, nrt_lin *L, int exact, nrt_err *err);
/* The Hessenberg form of a dense L, once, for the frequencies that follow. */
int nrt_lin_hessenberg(nrt_lin *L, nrt_err *err);
void nrt_lin_free(nrt_lin *L);
/* H(j*2*pi*f) = C (jwI - A)^-1 B + D: H[2*(i*nu + k)] + i*H[2*(i*nu+k)+1]
 * for output i, input k; X (n*nu pairs, may be NULL): (jwI - A)^-1 B. */
int nrt_lin_response(const nrt_lin *L, double f, double *H, double *X, nrt_err *err);
/* The frequency task's CSV and plot at the linear model L (freq.c). */
int nrt_frequency_run(const nrt_model *m, nrt_inst *in, const nrt_lin *L, const nrt_linear_args *args,
                      nrt_err *err);

/* ---- runtime internals ---------------------------------------------------
 * Shared between the runtime's own files (newton.c/kinsol.c, ivp.c/ode.c/cvode.c);
 * generated code does not call these. */

/* Forward-difference Jacobian of f at x, where r = f(x); J row-major n×n.
 * The perturbation of x_j is sqrt(eps)*max(|x_j|, floor), enlarged for the
 * rows that cannot resolve it (an unknown at zero has no scale of its own);
 * typ[j] receives the magnitude it was sized for (h_j/sqrt(eps)).
 * work: 3n doubles.  Adds the evaluations to *fevals.  Returns 0, f's own
 * status, or NRT_ENAN (its message names the unknown by opts, which may be
 * NULL: nrt_solver_name). */
int nrt_fd_jacobian(nrt_resfn f, void *ctx, int n, const double *x, const double *r,
                    double floor, double *J, double *typ, double *work, long *fevals,
                    const nrt_solver_opts *opts, nrt_err *err);
/* Row scaling D_i = 1/max_j |J_ij*typ_j|, which makes residuals written in
 * different units comparable; r is the residual, for rows that are all zero. */
void nrt_row_scale(int n, const double *J, const double *typ, const double *r, double *D);

/* The branches of nrt_integrate (integrate.c; the same contract, opts
 * already defaulted and checked there): NRT_CVODE (cvode.c), NRT_RK4 and
 * NRT_DOPRI5 (ode.c). */
int nrt_cvode_integrate(const nrt_ivp_opts *opts, nrt_rhsfn rhs, nrt_outfn out,
                        void *ctx, int n, double *y, nrt_ivp_stats *stats, nrt_err *err);
int nrt_ode_integrate(const nrt_ivp_opts *opts, nrt_rhsfn rhs, nrt_outfn out,
                      void *ctx, int n, double *y, nrt_ivp_stats *stats, nrt_err *err);

/* ---- shared by the integrators (ivp.c) ---- */
/* The output grid t0, t0+dt, ..., t1 (last point exactly t1). */
long nrt_grid_count(const nrt_ivp_opts *opts);          /* number of points */
double nrt_grid_time(const nrt_ivp_opts *opts, long k); /* k-th point */
/* The first opts->tstops time strictly after t and before opts->t1, else t1. */
double nrt_next_stop(const nrt_ivp_opts *opts, double t);

/* Chattering: a model that slides along a switching surface (a relay
 * without hysteresis holding its sign's boundary) switches ever faster and
 * would spend the step budget there.  Every integrator reports its events
 * here; NRT_ESTEP, naming the switch, when NRT_CHATTER of them fall within
 * 1e-4 of the simulated span (a 1 s run would need a 10 MHz switching
 * signal to get there honestly). */
#define NRT_CHATTER 1000
typedef struct nrt_chatter { double t0; int n; } nrt_chatter;
int nrt_event_seen(nrt_chatter *c, const nrt_ivp_opts *opts, double t, int root, nrt_err *err);

/* Progress bar on stderr, at most ~10 redraws a second. */
typedef struct nrt_progress {
  int on, drawn;
  double t0, t1, start, last;   /* simulated span; wall-clock seconds */
} nrt_progress;
void nrt_progress_begin(nrt_progress *pb, int on, double t0, double t1);
void nrt_progress_update(nrt_progress *pb, double t);
void nrt_progress_end(nrt_progress *pb);
/* The first i with y[i] not finite, -1 when all are. */
int nrt_first_nonfinite(int n, const double *y);
/* stability.c: the largest |eigenvalue| of f's Jacobian at (t, y), *rho,
 * and the state its mode moves most, *state, by power iteration on
 * difference quotients (at most 41 evaluations of f, fewer once the
 * estimate settles); work: 5n doubles.  A status of f's is returned as it
 * is (a point at the edge of f's domain). */
int nrt_fastest_mode(nrt_rhsfn f, void *ctx, int n, double t, const double *y, double atol,
                     double *work, double *rho, int *state);

#endif
