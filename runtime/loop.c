/* loop.c — nrt_solve_loop: what is tried, in order, until an algebraic
 * loop (or one equation solved numerically) has its solution.
 *
 * The loop solvers (newton.c, sparse.c, kinsol.c) are local methods: from
 * a start near the answer they converge fast, from the classes' start
 * values they may not, and a start outside the domain of a square root
 * (sqrt(p1 - p2) with p2 above p1) gives them nothing to work with.  So:
 *
 *  1. the loop's solver from the start values (the only cost when it works);
 *  2. one unknown: a bracket of a sign change around the start, then
 *     safeguarded regula falsi (Illinois) inside it;
 *  3. the domain extended: sqrt, x^a and pow continued as odd functions
 *     beyond 0, asin/acos beyond ±1 (the generated code reads in->relax),
 *     which leaves every solution inside the domain as it is and makes the
 *     residual finite everywhere — solved from the start values, then the
 *     true residual from there;
 *  4. a Newton homotopy H(x, λ) = F(x) − (1 − λ) F(x0) from λ = 0, where
 *     the start values solve it, to λ = 1, on the extended residual when
 *     there is one: a secant predictor, the loop's solver as corrector,
 *     the step in λ halved on failure and doubled after easy steps; the
 *     true residual from where it ends.
 *
 * When all fail, the message names the tear variables, their last iterate,
 * the residual relations and what to try. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutrt.h"

/* Homotopy: the first step in λ, the smallest, and the most steps. */
#define HOM_DL0 0.1
#define HOM_DLMIN 1e-6
#define HOM_MAXSTEPS 400
/* Corrector iterations per homotopy step. */
#define HOM_MAXIT 12
/* Up to this many unknowns, the fallbacks use the dense Newton whatever the
 * loop's own solver (the sparse ones give up sooner at a square root's kink). */
#define DENSE_FALLBACK 400
/* Newton iterations on the extended residual (finite everywhere, but with
 * a square root's kink at 0 to cross: damped steps make slow progress). */
#define EXT_MAXIT 300
/* Newton iterations per problem of the smoothing continuation. */
#define SMOOTH_MAXIT 50
/* Spread starts tried after the start values. */
#define SPREAD_STARTS 3

typedef struct Solve {
  const nrt_loop *L;
  nrt_resfn f;
  void *ctx;
  int *relax;
  const double *known;   /* the model's values, L->inputs index them */
  int n;
  const nrt_solver_opts *opts;
  nrt_solver_stats st;   /* everything spent, over the stages */
  nrt_err *err;
  int fresh_jac;         /* the fallbacks: every solve with a Jacobian of its own */
  int dense;             /* the fallbacks by the dense Newton (its differences step
                            back from a domain's edge column by column) */
  char first[400];       /* the solver's own words from the start values */
  double *xlast;         /* and where it ended */
} Solve;

static int finite_all(int n, const double *v) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

/* A failure worth another method (not the model's own error, not memory). */
static int numeric(int st) { return st == NRT_ENOCONV || st == NRT_ESINGULAR || st == NRT_ENAN; }

/* One run of the loop's own solver on f from x. */
static int base(Solve *S, nrt_resfn f, void *ctx, double *x, const nrt_solver_opts *o) {
  const nrt_loop *L = S->L;
  nrt_solver_opts careful;
  if (S->fresh_jac) {   /* the fallbacks: judged carefully (nrt_solver_opts) */
    careful = o ? *o : (nrt_solver_opts){0};
    careful.careful = 1;
    o = &careful;
  }
  switch (S->dense ? NRT_LOOP_NEWTON : L->solver) {
  case NRT_LOOP_KINSOL: return nrt_kinsol(f, ctx, S->n, x, o, &S->st, S->err);
  case NRT_LOOP_SPARSE:
    /* a Jacobian kept from another problem (a smoothed or extended one, or
     * the first attempt's) would scale the residual wrongly: its "at the
     * level of rounding" could be a relative error of 1e-7 */
    if (S->fresh_jac) nrt_sparse_forget(*(nrt_sparse **)L->ws);
    return nrt_sparse_newton(f, ctx, S->n, x, L->S, (nrt_sparse **)L->ws, o, &S->st, S->err);
  case NRT_LOOP_KINSOL_KLU: return nrt_kinsol_klu(f, ctx, S->n, x, L->S, (nrt_kinsol_ws **)L->ws, o, &S->st, S->err);
  default: return nrt_newton(f, ctx, S->n, x, o, &S->st, S->err);
  }
}

static int eval(Solve *S, const double *x, double *r) {
  S->st.fevals++;
  return S->f(S->ctx, x, r);
}

/* ---- one unknown: bracket, then regula falsi ---------------------------- */

/* f at x, 0 when finite; 1 outside the domain; or f's failure (< 0 as -st). */
static int value_at(Solve *S, double x, double *r) {
  int st = eval(S, &x, r);
  if (st) return -st;
  return isfinite(*r) ? 0 : 1;
}

/* Outward from x0 in steps growing tenfold, on both sides: the first pair
 * of finite neighbours whose residuals differ in sign.  Returns 0 with the
 * bracket, 1 when none was found, -st on f's failure. */
static int bracket(Solve *S, double x0, double *a, double *fa, double *b, double *fb) {
  double scale = fmax(fabs(x0), 1e-3);
  double prev[2], fprev[2];
  int have[2] = {0, 0};
  double f0;
  int st = value_at(S, x0, &f0);
  if (st < 0) return st;
  if (st == 0) {
    if (f0 == 0) { *a = *b = x0; *fa = *fb = 0; return 0; }
    prev[0] = prev[1] = x0;
    fprev[0] = fprev[1] = f0;
    have[0] = have[1] = 1;
  }
  for (double h = 1e-3 * scale; h < 1e12 * scale; h *= 10)
    for (int side = 0; side < 2; side++) {
      double x = side ? x0 - h : x0 + h, fx;
      st = value_at(S, x, &fx);
      if (st < 0) return st;
      if (st) continue;   /* outside the domain: go on further out, or on the other side */
      if (have[side] && (fx == 0 || (fx > 0) != (fprev[side] > 0))) {
        *a = prev[side]; *fa = fprev[side]; *b = x; *fb = fx;
        return 0;
      }
      if (!have[side] && have[!side] && (fx > 0) != (fprev[!side] > 0)) {
        *a = prev[!side]; *fa = fprev[!side]; *b = x; *fb = fx;
        return 0;
      }
      prev[side] = x; fprev[side] = fx; have[side] = 1;
      if (!have[!side]) { prev[!side] = x; fprev[!side] = fx; have[!side] = 1; }
    }
  return 1;
}

/* Illinois regula falsi in [a, b], bisecting where f is not finite. */
static int falsi(Solve *S, double a, double fa, double b, double fb, double *x) {
  double rtol = S->opts && S->opts->rtol > 0 ? S->opts->rtol : 1e-10;
  double atol = S->opts && S->opts->atol > 0 ? S->opts->atol : 1e-12;
  int side = 0;
  for (int it = 0; it < 200; it++) {
    if (fa == 0) { *x = a; return 0; }
    if (fb == 0) { *x = b; return 0; }
    double c = b - fb * (b - a) / (fb - fa);
    if (!(c > fmin(a, b) && c < fmax(a, b))) c = 0.5 * (a + b);
    double fc;
    int st = value_at(S, c, &fc);
    if (st < 0) return -st;
    if (st) { c = 0.5 * (a + b); if ((st = value_at(S, c, &fc)) < 0) return -st; }
    if (st) return NRT_ENAN;
    S->st.iterations++;
    if (fabs(b - a) <= rtol * fabs(c) + atol || fc == 0) { *x = c; return 0; }
    if ((fc > 0) == (fb > 0)) {
      b = c; fb = fc;
      if (side == 1) fa *= 0.5;   /* Illinois: the end that stays is halved */
      side = 1;
    } else {
      a = c; fa = fc;
      if (side == -1) fb *= 0.5;
      side = -1;
    }
  }
  *x = 0.5 * (a + b);
  return NRT_ENOCONV;
}

static int solve_bracketed(Solve *S, double *x) {
  double a, fa, b, fb;
  int st = bracket(S, *x, &a, &fa, &b, &fb);
  if (st < 0) return -st;
  if (st) return NRT_ENOCONV;
  double r;
  st = falsi(S, a, fa, b, fb, &r);
  if (!st) *x = r;
  return st;
}

/* ---- Newton homotopy ----------------------------------------------------- */

typedef struct Homotopy {
  Solve *S;
  const double *r0;   /* F(x0) */
  double lambda;
} Homotopy;

static int homotopy_res(void *data, const double *x, double *r) {
  Homotopy *h = data;
  int st = h->S->f(h->S->ctx, x, r);
  if (st) return st;
  for (int i = 0; i < h->S->n; i++) r[i] -= (1 - h->lambda) * h->r0[i];
  return 0;
}

/* From x (= x0) along λ; x receives the point at λ = 1.  *reached: how far. */
static int homotopy(Solve *S, double *x, double *reached) {
  int n = S->n;
  double *r0 = malloc(sizeof *r0 * (size_t)(4 * n));
  if (!r0) return nrt_fail(S->err, NRT_ENOMEM, NAN, "out of memory");
  double *xprev = r0 + n, *xt = r0 + 2 * n, *xs = r0 + 3 * n;
  int st = eval(S, x, r0);
  if (!st && !finite_all(n, r0)) st = nrt_fail(S->err, NRT_ENAN, NAN, "the residual is not a number at the start values");
  Homotopy h = {S, r0, 0};
  nrt_solver_opts o = S->opts ? *S->opts : (nrt_solver_opts){0};
  o.maxit = HOM_MAXIT;
  double lam = 0, lprev = -1, dl = HOM_DL0;
  memcpy(xprev, x, sizeof *x * (size_t)n);
  for (int step = 0; !st && lam < 1 && step < HOM_MAXSTEPS; step++) {
    double lt = fmin(1, lam + dl);
    int tries = lprev >= 0 ? 2 : 1, ok = 0;
    for (int k = 0; k < tries && !ok; k++) {   /* with the secant predictor, then without */
      double w = k == 0 && lprev >= 0 ? (lt - lam) / (lam - lprev) : 0;
      for (int i = 0; i < n; i++) xt[i] = x[i] + w * (x[i] - xprev[i]);
      h.lambda = lt;
      long its = S->st.iterations;
      int s = base(S, homotopy_res, &h, xt, &o);
      if (s && !numeric(s)) { st = s; break; }
      ok = !s;
      if (ok && S->st.iterations - its <= 3) dl *= 2;   /* easy: longer steps */
    }
    if (st) break;
    if (!ok) {
      dl *= 0.25;
      if (dl < HOM_DLMIN) st = nrt_fail(S->err, NRT_ENOCONV, NAN, "the homotopy stalled");
      continue;
    }
    memcpy(xs, x, sizeof *x * (size_t)n);
    memcpy(x, xt, sizeof *x * (size_t)n);
    memcpy(xprev, xs, sizeof *x * (size_t)n);
    lprev = lam;
    lam = lt;
  }
  *reached = lam;
  if (!st && lam < 1) st = nrt_fail(S->err, NRT_ENOCONV, NAN, "the homotopy took too many steps");
  free(r0);
  return st;
}

/* ---- the message in the model's words ------------------------------------ */

static void put(char *buf, size_t size, size_t *len, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static void put(char *buf, size_t size, size_t *len, const char *fmt, ...) {
  if (*len >= size) return;
  va_list ap;
  va_start(ap, fmt);
  int k = vsnprintf(buf + *len, size - *len, fmt, ap);
  va_end(ap);
  if (k > 0) *len += (size_t)k;
  if (*len >= size) *len = size - 1;
}

/* The solvers' words for residual i and unknown i (nrt_solver_opts.name):
 * the loop's relations by file:line and text, its tear variables. */
const char *nrt_loop_name(void *ctx, int unknown, int i, char *buf, size_t size) {
  const nrt_loop *L = ctx;
  const char *const *names = unknown ? L->tear_names : L->resid_names;
  (void)buf, (void)size;
  return names && i >= 0 && i < L->n ? names[i] : NULL;
}

/* Where a start value of the variable called name goes: "var x = V" in
 * its class, and for a component's variable also the task's modification
 * (task t on K(a.x = V); an array's element cannot be modified alone). */
static void start_advice(char *msg, size_t size, size_t *len, const char *name, const char *value) {
  const char *dot = strrchr(name, '.');
  if (!dot) { put(msg, size, len, "var %s = %s", name, value); return; }
  put(msg, size, len, "var %s = %s in the class of %.*s", dot + 1, value, (int)(dot - name), name);
  if (!strchr(name, '[')) put(msg, size, len, ", or the task's modification %s = %s (task ... on K(%s = %s))", name, value, name, value);
}

/* "…: no solution from the start values (WHY); …  tears = last iterate,
 * residuals, what to try" */
static int fail_named(Solve *S, const double *x, const double *x0, const double *hint, double reached) {
  int n = S->n;
  char msg[sizeof S->err->msg], tmp[256];
  size_t len = 0, size = sizeof msg;
  double *r = malloc(sizeof *r * (size_t)(n ? n : 1));
  int have_r = r && eval(S, x, r) == 0;
  put(msg, size, &len, "no solution found (%s", S->first);
  const char *sep = S->first[0] ? "; " : "";   /* the first attempt may have left no words */
  if (S->relax) put(msg, size, &len, "%swith sqrt and powers continued beyond their domain, then a homotopy from the start values, neither", sep);
  else if (reached < 1) put(msg, size, &len, "%sa homotopy from the start values reached only %.3g of the way", sep, reached);
  else put(msg, size, &len, "%sa homotopy from the start values went all the way, but Newton did not settle where it ended", sep);
  put(msg, size, &len, ")");
  int shown = n < 4 ? n : 4;
  put(msg, size, &len, "; last iterate:");
  for (int j = 0; j < shown; j++)
    put(msg, size, &len, "%s %s = %.6g (start %.6g)", j ? "," : "", nrt_solver_name(S->opts, 1, j, tmp, sizeof tmp), x[j],
        x0[j]);
  if (n > shown) put(msg, size, &len, " and %d more", n - shown);
  if (have_r) {
    int worst = 0;
    for (int i = 1; i < n; i++)
      if (!(fabs(r[i]) <= fabs(r[worst]))) worst = i;
    put(msg, size, &len, "; residual of %s is %.6g", nrt_solver_name(S->opts, 0, worst, tmp, sizeof tmp), r[worst]);
  }
  const char *name0 = nrt_solver_name(S->opts, 1, 0, tmp, sizeof tmp);
  /* the extended problem's solution: a hint when the true residual is
   * defined there, else a sign that there is no solution in the domain */
  double *rh = hint ? malloc(sizeof *rh * (size_t)n) : NULL;
  int inside = rh && eval(S, hint, rh) == 0 && finite_all(n, rh);
  free(rh);
  if (hint && !inside)
    put(msg, size, &len, "; with sqrt and powers continued beyond their domain the solution is %s = %.6g, outside it: "
        "the equations may have no solution", name0, hint[0]);
  char value[32];
  snprintf(value, sizeof value, hint && inside ? "%.6g" : "...", hint ? hint[0] : 0.0);
  put(msg, size, &len, hint && inside ? "; try: a start value near the answer, e.g. " : "; try: give a start value near the answer: ");
  start_advice(msg, size, &len, name0, value);
  put(msg, size, &len, " (a start value written as a parameter is set at run time with -p name=value)");
  free(r);
  return nrt_fail(S->err, S->err->status ? S->err->status : NRT_ENOCONV, NAN, "%s", msg);
}

/* ---- the order of things --------------------------------------------------- */

static void relaxed(Solve *S, int on) {
  if (S->relax) *S->relax = on;
}

/* Start k: 0 the start values; k >= 1 the unknowns spread over the range
 * of the loop's known inputs (the givens around it suggest where pressures
 * lie), at distinct levels so that no two coincide (sqrt(p1 - p2) at
 * p1 = p2 has no derivative), or around the start values when the loop
 * reads nothing known.  Returns 0 when there is no such start. */
static int start_point(const Solve *S, int k, const double *x0, double *x) {
  int n = S->n;
  memcpy(x, x0, sizeof *x * (size_t)n);
  if (k == 0) return 1;
  if (k > SPREAD_STARTS) return 0;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < S->L->ninputs && S->known; i++) {
    double v = S->known[S->L->inputs[i]];
    if (isfinite(v)) { lo = fmin(lo, v); hi = fmax(hi, v); }
  }
  if (!(hi > lo)) {   /* no range: around the start values' own scale */
    double m = 0;
    for (int j = 0; j < n; j++) m = fmax(m, fabs(x0[j]));
    if (isfinite(lo)) m = fmax(m, fabs(lo));
    lo = (isfinite(lo) ? lo : 0) - (m > 0 ? m : 1);
    hi = lo + 2 * (m > 0 ? m : 1);
  }
  for (int j = 0; j < n; j++) {
    double u = fmod(0.381966 * k + 0.618034 * (j + 1), 1.0);
    x[j] = lo + (hi - lo) * (0.05 + 0.9 * u);
  }
  return 1;
}

/* The true residual from x (a solution of an easier problem). */
static int polish(Solve *S, double *x, double *xh) {
  memcpy(xh, x, sizeof *x * (size_t)S->n);
  return base(S, S->f, S->ctx, x, S->opts);
}

/* The loop's inputs' range (the pressures around a network), else the
 * start values' largest magnitude, else 1: the width square roots are
 * smoothed over at first. */
static double input_range(const Solve *S, const double *x0) {
  double lo = INFINITY, hi = -INFINITY, m = 0;
  for (int i = 0; i < S->L->ninputs && S->known; i++) {
    double v = S->known[S->L->inputs[i]];
    if (isfinite(v)) { lo = fmin(lo, v); hi = fmax(hi, v); }
  }
  for (int j = 0; j < S->n; j++)
    if (isfinite(x0[j])) m = fmax(m, fabs(x0[j]));
  double r = hi > lo ? fmax(hi - lo, m) : m;
  return r > 0 ? r : 1;
}

/* Smoothing continuation: sqrt and x^a continued beyond their domain and
 * smoothed at 0 over a width d (nrt_xsqrt), from d = 100 times the inputs'
 * range, where a network of orifices is nearly linear and Newton solves it
 * from anywhere, down to 1e-14 of it, each problem solved from the last
 * one's solution (d divided by 2^7 a step, by less where that fails), then
 * the continued residual without smoothing, then the true one. */
static int smoothing(Solve *S, const double *x0, double *x, double *xh) {
  int n = S->n;
  double range = input_range(S, x0);
  int level = ilogb(range), last = ilogb(1e-14 * range), step = 7;
  double *xs = malloc(sizeof *xs * (size_t)n);
  if (!xs) return NRT_ENOMEM;
  memcpy(x, x0, sizeof *x * (size_t)n);
  nrt_solver_opts o = S->opts ? *S->opts : (nrt_solver_opts){0};
  o.maxit = SMOOTH_MAXIT;
  o.scale0 = range;
  int st = 0, solved_once = 0, ups = 0;
  while (level > last && step > 0) {
    *S->relax = nrt_relax_smooth(ldexp(1.0, level));
    memcpy(xs, x, sizeof *x * (size_t)n);
    st = base(S, S->f, S->ctx, x, &o);
    if (st && !numeric(st)) break;
    if (st) {   /* too far from the last one: a smaller step, from where it was */
      memcpy(x, xs, sizeof *x * (size_t)n);
      if (!solved_once && ups < 6 && st != NRT_ENAN) {   /* not smooth enough to begin with: wider */
        ups++;
        level += 10;
        continue;
      }
      if (!solved_once) break;   /* not even the smoothest problem */
      level += step;
      step /= 2;
      level -= step;
      continue;
    }
    if (!solved_once) {
      /* the first solution tells the unknowns' scale when the inputs did not
       * (a loop reading only parameters, from start values at 0): the width
       * starts again at the largest unknown */
      double m = 0;
      for (int j = 0; j < n; j++) m = fmax(m, fabs(x[j]));
      solved_once = 1;
      if (m > 16 * range) {
        range = m;
        level = ilogb(m);
        last = ilogb(1e-14 * m);
        o.scale0 = m;
        continue;
      }
    }
    if (step < 7) step++;
    level -= step;
  }
  if (!st && step > 0) {
    *S->relax = 1;
    st = base(S, S->f, S->ctx, x, &o);
  } else if (!st) st = NRT_ENOCONV;
  *S->relax = 0;
  free(xs);
  if (st) return st;
  return polish(S, x, xh);
}

static int stages(Solve *S, double *x, const double *x0, double *xh, double *reached) {
  int n = S->n;
  int st = base(S, S->f, S->ctx, x, S->opts);
  if (!st || !numeric(st)) return st;
  snprintf(S->first, sizeof S->first, "%.399s", S->err->msg);
  memcpy(S->xlast, x, sizeof *x * (size_t)n);   /* where the solver itself ended */
  S->dense = n <= DENSE_FALLBACK;
  S->fresh_jac = 1;
  if (n == 1) {
    memcpy(x, x0, sizeof *x);
    if (!solve_bracketed(S, x) && !polish(S, x, xh)) return 0;
  }
  if (S->relax) {
    int s = smoothing(S, x0, x, xh);
    if (!s) return 0;
    if (!numeric(s)) return s;
  }
  for (int ext = S->relax ? 1 : 0; ext >= 0; ext--) {
    /* Newton from each start, on the extended residual (then the true one
     * from there), or on the true one from the spread starts */
    for (int k = ext ? 0 : 1; start_point(S, k, x0, x); k++) {
      relaxed(S, ext);
      int s = n == 1 && ext ? solve_bracketed(S, x) : NRT_ENOCONV;
      if (s) {
        start_point(S, k, x0, x);
        nrt_solver_opts o = S->opts ? *S->opts : (nrt_solver_opts){0};
        if (ext && o.maxit < EXT_MAXIT) o.maxit = EXT_MAXIT;
        s = base(S, S->f, S->ctx, x, &o);
      }
      relaxed(S, 0);
      if (!s && (!ext || !polish(S, x, xh))) return 0;
      if (s && !numeric(s)) return s;
    }
    /* the homotopy from the start values, then from the first spread start */
    for (int k = 0; k < 2 && start_point(S, k, x0, x); k++) {
      relaxed(S, ext);
      int s = homotopy(S, x, reached);
      relaxed(S, 0);
      if (!s && !polish(S, x, xh)) return 0;
      if (s && !numeric(s)) return s;
    }
  }
  memcpy(x, S->xlast, sizeof *x * (size_t)n);
  return NRT_ENOCONV;
}

/* A C method that cannot compute at a trial point (it returns a status:
 * its words are in the model's err) is a step too far, as a NaN is: the
 * residual is NaN there and the solvers step back or look elsewhere.  The
 * method's first words are kept for the message. */
typedef struct Guard { nrt_resfn f; void *ctx; int n; nrt_err *err; char words[300]; } Guard;

static int guarded(void *ctx, const double *x, double *r) {
  Guard *g = ctx;
  int st = g->f(g->ctx, x, r);
  if (st != NRT_EUSER || !g->err) return st;
  if (!g->words[0]) snprintf(g->words, sizeof g->words, "%.299s", g->err->msg);
  for (int i = 0; i < g->n; i++) r[i] = NAN;
  return 0;
}

int nrt_solve_loop(const nrt_loop *L, nrt_resfn f, void *ctx, int *relax, const double *known,
                   double *x, const nrt_solver_opts *opts, nrt_solver_stats *stats, nrt_err *err) {
  int n = L->n;
  if (n <= 0) return 0;
  if ((L->solver == NRT_LOOP_SPARSE || L->solver == NRT_LOOP_KINSOL_KLU) && !L->ws)
    return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory for the workspace of a loop of %d unknowns", n);
  Guard g = {.f = f, .ctx = ctx, .n = n, .err = err};
  nrt_err before;
  if (err) before = *err;
  f = guarded;
  ctx = &g;
  /* the solvers' words go to a report of our own: a loop solved in the end
   * must leave no stale failure behind (an integrator may quote err) */
  nrt_err mine;
  mine.status = 0;
  mine.msg[0] = '\0';
  mine.t = NAN;
  /* the solvers name the loop's relations and tears themselves */
  nrt_solver_opts named = opts ? *opts : (nrt_solver_opts){0};
  if (L->tear_names || L->resid_names) named.name = nrt_loop_name, named.name_ctx = (void *)L;
  Solve S = {.L = L, .f = f, .ctx = ctx, .relax = relax, .known = known, .n = n, .opts = &named, .err = &mine};
  double *x0 = malloc(sizeof *x0 * (size_t)(3 * n));
  if (!x0) return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory for a loop of %d unknowns", n);
  double *xh = x0 + n, reached = 0;
  S.xlast = x0 + 2 * n;
  for (int j = 0; j < n; j++) xh[j] = NAN;
  memcpy(x0, x, sizeof *x * (size_t)n);
  int st = stages(&S, x, x0, xh, &reached);
  if (relax) *relax = 0;
  if (st && numeric(st)) {
    int hinted = isfinite(xh[0]);
    st = fail_named(&S, x, x0, hinted ? xh : NULL, reached);
    size_t len = strlen(mine.msg);
    if (g.words[0] && len < sizeof mine.msg)
      snprintf(mine.msg + len, sizeof mine.msg - len, "; a C method could not compute at some of the points tried: %s",
               g.words);
  }
  if (!st && g.words[0] && err) *err = before;   /* solved: the method's refusals on the way are no failure */
  free(x0);
  /* a callback's own failure (a C method's status) left its words in err itself */
  if (st && err && (numeric(st) || mine.msg[0] || !err->msg[0])) *err = mine;
  if (stats) {
    stats->iterations += S.st.iterations;
    stats->fevals += S.st.fevals;
    stats->jacobians += S.st.jacobians;
    stats->calls++;
    if (st) stats->failures++;
  }
  return st;
}

/* ---- per-instance loop storage --------------------------------------------- */

typedef struct Slot { void *ws; int solver; double *buf; int nbuf; } Slot;
typedef struct Slots { int n; Slot *s; } Slots;

static Slot *slot(nrt_inst *in, int k) {
  if (k < 0) return NULL;
  Slots *t = in->loops;
  if (!t && !(t = in->loops = calloc(1, sizeof *t))) return NULL;
  if (k >= t->n) {
    int n = k + 8;
    Slot *s = realloc(t->s, sizeof *s * (size_t)n);
    if (!s) return NULL;
    memset(s + t->n, 0, sizeof *s * (size_t)(n - t->n));
    t->s = s;
    t->n = n;
  }
  return &t->s[k];
}

void **nrt_loop_ws(nrt_inst *in, int k, int solver) {
  Slot *s = slot(in, k);
  if (!s) return NULL;
  s->solver = solver;
  return &s->ws;
}

double *nrt_loop_buf(nrt_inst *in, int k, int n) {
  Slot *s = slot(in, k);
  if (!s) return NULL;
  if (s->nbuf < n) {
    double *b = realloc(s->buf, sizeof *b * 2 * (size_t)n);
    if (!b) return NULL;
    s->buf = b;
    s->nbuf = n;
  }
  return s->buf;
}

void nrt_loops_free(nrt_inst *in) {
  Slots *t = in->loops;
  if (!t) return;
  for (int k = 0; k < t->n; k++) {
    Slot *s = &t->s[k];
    if (s->ws && s->solver == NRT_LOOP_KINSOL_KLU) nrt_kinsol_free(s->ws);
    else if (s->ws) nrt_sparse_free(s->ws);
    free(s->buf);
  }
  free(t->s);
  free(t);
  in->loops = NULL;
}
