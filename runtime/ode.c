/* ode.c — our own integrators: fixed-step RK4 and Dormand–Prince 5(4) with
 * dense output (nrt_ode_integrate; nrt_integrate, integrate.c, chooses
 * between them and CVODE, cvode.c).
 *
 * Common to both: outputs on the grid t0 + k*dt with the
 * last row exactly at t1; a stop exactly at every tstop (a known input
 * discontinuity) with a restart behind it; state events located in time and
 * the step ended exactly on the far side of the root; on_step after every
 * accepted step; a NaN/Inf check of the state after every step. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nutrt.h"

/* ---- one run -------------------------------------------------------------- */

typedef struct ivp {
  nrt_ivp_opts o;           /* defaulted copy */
  nrt_rhsfn rhs;
  nrt_outfn out;
  void *ctx;
  int n;
  nrt_err *err;
  nrt_ivp_stats st;         /* this run; added to the caller's at the end */
  long nintervals, kout;    /* output grid; next output index */
  /* root functions: at the step start (a component that has just crossed
   * reads 0 there), step end / bracket end, bracket start, trial, a stage */
  double *ga, *gb, *glo, *gm, *gs;
  /* per component (0/1): the last stage of the step end / of the trial has
   * crossed (RK4 only; see rk4_step) */
  double *touch_end, *touch;
  double *ym;               /* trial state of the root search */
  double t_lo, *y_lo;       /* near end of the root bracket and its state */
  double *f_lo;             /* scratch: the derivative there */
  nrt_progress pb;
  double stage_cap;         /* latest time a stage may sample; see set_stage_cap */
  nrt_chatter chatter;
} ivp;

/* A step that ends at a tstop must see the input as it was before the jump,
 * but its last stage falls on the tstop itself, where a step input
 * (t >= at) has already jumped.  So stages sample at most one ulp before
 * the next tstop; the restart behind it samples the new value. */
static void set_stage_cap(ivp *v, double t) {
  double s = nrt_next_stop(&v->o, t);
  v->stage_cap = s < v->o.t1 ? nextafter(s, -INFINITY) : INFINITY;
}

static int rhs(ivp *v, double t, const double *y, double *ydot) {
  v->st.rhs_evals++;
  return v->rhs(v->ctx, fmin(t, v->stage_cap), y, ydot);
}

static int check_state(ivp *v, double t, const double *y) {
  int i = nrt_first_nonfinite(v->n, y);
  if (i < 0) return NRT_OK;
  return nrt_fail(v->err, NRT_ENAN, t, "state y[%d] became %g at t = %.17g", i, y[i], t);
}

/* NRT_ESTEP once accepted plus rejected steps reach max_steps, else 0. */
static int step_budget(ivp *v, double t) {
  if (v->st.steps + v->st.rejected < v->o.max_steps) return NRT_OK;
  return nrt_fail(v->err, NRT_ESTEP, t, "too many steps (%ld) at t = %.17g before t1 = %g",
                  v->o.max_steps, t, v->o.t1);
}

/* Every output time not yet written up to tnew, the state between steps
 * from `at` (the dense output), at tnew itself ynew. */
/* The state at t inside the current step; *touched: the trial sampled the
 * right-hand side beyond an event surface (RK4 trials, see rk4_step). */
typedef int (*state_fn)(void *self, double t, double *y, int *touched);

static int write_outputs(ivp *v, double tnew, const double *ynew, state_fn at, void *self) {
  while (v->kout <= v->nintervals) {
    double tk = nrt_grid_time(&v->o, v->kout);
    if (tk > tnew) break;
    const double *yk = ynew;
    if (tk < tnew && at) {
      int touched;
      int st = at(self, tk, v->ym, &touched);
      if (st) return st;
      yk = v->ym;
    }
    int st = v->out(v->ctx, tk, yk);
    if (st) return st;
    v->kout++;
  }
  return NRT_OK;
}

/* ---- state events ----------------------------------------------------------- */

/* g changed sign from a to b (an exact zero counts on arrival, not on
 * departure, so a root that ended a step is not found again). */
static int crossed(double a, double b) { return (a < 0 && b >= 0) || (a > 0 && b <= 0); }

static int any_crossed(int m, const double *a, const double *b) {
  for (int i = 0; i < m; i++)
    if (crossed(a[i], b[i])) return 1;
  return 0;
}

/* Illinois (regula falsi, halving the weight of an end kept twice) on the
 * earliest crossing component, every fourth trial a bisection, until the
 * bracket is below 1e-10*max(1, |t|).  A trial is past the event when a
 * component has crossed since the step start (ga), or when the trial
 * touched a surface on its way.  On entry gb/yb hold g and the state at tb;
 * on return *troot is the far end of the final bracket, and gb, yb and
 * touch_end describe it. */
static int locate_root(ivp *v, double ta, const double *ya, double tb, double *yb,
                       state_fn at, void *self, double *troot) {
  int m = v->o.nroots, n = v->n;
  double lo = ta, hi = tb, wlo = 1, whi = 1;
  int kept = 0;   /* +1: lo kept last time, -1: hi kept */
  double tol = 1e-10 * fmax(1, fabs(tb));
  memcpy(v->glo, v->ga, m * sizeof *v->glo);
  memcpy(v->y_lo, ya, n * sizeof *ya);
  for (int it = 0; hi - lo > tol && it < 200; it++) {
    double tm = 0.5 * (lo + hi);
    if (it % 4 != 3) {   /* the earliest secant estimate */
      double ts = hi;
      for (int i = 0; i < m; i++) {
        if (!crossed(v->ga[i], v->gb[i])) continue;
        double a = wlo * v->glo[i], b = whi * v->gb[i];
        ts = fmin(ts, lo + (hi - lo) * a / (a - b));
      }
      if (ts < hi) tm = ts;   /* none crossed at the end (only touched): bisect */
    }
    tm = fmin(fmax(tm, lo + 0.25 * tol), hi - 0.25 * tol);
    int touched = 0;
    int st = at(self, tm, v->ym, &touched);
    if (!st) st = v->o.roots(v->ctx, tm, v->ym, v->gm);
    if (st) return st;
    if (touched || any_crossed(m, v->ga, v->gm)) {   /* the event is in [lo, tm] */
      hi = tm;
      memcpy(v->gb, v->gm, m * sizeof *v->gm);
      memcpy(yb, v->ym, n * sizeof *yb);
      for (int i = 0; i < m; i++) v->touch_end[i] = touched ? v->touch[i] : 0;
      whi = 1;
      wlo = kept == 1 ? 0.5 * wlo : 1;
      kept = 1;
    } else {
      lo = tm;
      memcpy(v->glo, v->gm, m * sizeof *v->gm);
      memcpy(v->y_lo, v->ym, n * sizeof *v->ym);
      wlo = 1;
      whi = kept == -1 ? 0.5 * whi : 1;
      kept = -1;
    }
  }
  *troot = hi;
  v->t_lo = lo;
  v->st.events++;
  return NRT_OK;
}

static int any_set(int m, const double *flags) {
  for (int i = 0; i < m; i++)
    if (flags[i] != 0) return 1;
  return 0;
}

/* The far end of the bracket touched a surface: its end point was computed
 * with the new branch in its last stage, off by O(h * jump).  The near end
 * is clean and within 1e-10 of the surface in time (a touch comes O(h^3)
 * before the crossing), so an Euler step on the old branch carries it just
 * past the surface; the next step then starts on the new branch. */
/* tmax: the end of the step that found the surface, never past the next
 * tstop or t1.  The Euler line may not pass it: where the state barely
 * moves (a model at rest whose event function drifts by rounding), the
 * line's rate puts the surface arbitrarily far ahead, and a line that long
 * would step over an input's jump (the aileron's command step at 0.01 s,
 * started at rest, was taken 6 ms late). */
static int finish_touched(ivp *v, double *tnew, double *ynew, double tmax) {
  int m = v->o.nroots, n = v->n;
  double t = v->t_lo;
  tmax = fmin(tmax, nrt_next_stop(&v->o, t));
  int st = rhs(v, t, v->y_lo, v->f_lo);
  if (st) return st;
  double d = fmax(*tnew - t, 1e-13 * fmax(1, fabs(t)));   /* probe for the rates */
  for (int i = 0; i < n; i++) v->ym[i] = v->y_lo[i] + d * v->f_lo[i];
  if ((st = v->o.roots(v->ctx, t + d, v->ym, v->gm))) return st;
  double tau = INFINITY;
  for (int i = 0; i < m; i++) {
    double rate = (v->gm[i] - v->glo[i]) / d;
    if (v->touch_end[i] != 0 && rate != 0 && -v->glo[i] / rate >= 0)
      tau = fmin(tau, -v->glo[i] / rate);
  }
  if (!isfinite(tau)) tau = *tnew - t;
  double over = 1e-12 * tau + 1e-15 * fmax(1, fabs(t));
  for (int k = 0; k < 12; k++, over *= 4) {
    double te = tau + over;
    if (t + te >= tmax) te = tmax - t, k = 11;   /* the surface lies beyond the step */
    for (int i = 0; i < n; i++) v->ym[i] = v->y_lo[i] + te * v->f_lo[i];
    if ((st = v->o.roots(v->ctx, t + te, v->ym, v->gm))) return st;
    if (any_crossed(m, v->ga, v->gm) || k == 11) {
      *tnew = t + te;
      memcpy(ynew, v->ym, n * sizeof *ynew);
      memcpy(v->gb, v->gm, m * sizeof *v->gb);
      break;
    }
  }
  return NRT_OK;
}

/* The event function that switched at the bracket's far end (gb). */
static int switched(const ivp *v) {
  for (int i = 0; i < v->o.nroots; i++)
    if (crossed(v->ga[i], v->gb[i]) || v->touch_end[i]) return i;
  return -1;
}

/* A step ends at an event at t (gb: g there): counted against chattering,
 * and g set up for the next step.  A component that has just crossed sits
 * a hair past zero (or, touched, a hair before it); if the event turns it
 * back (a relay) it would cross again at once.  It starts the next step at
 * exactly zero, and leaving zero is no crossing. */
static int event_done(ivp *v, double t) {
  int st = nrt_event_seen(&v->chatter, &v->o, t, switched(v), v->err);
  if (st) return st;
  for (int i = 0; i < v->o.nroots; i++)
    v->ga[i] = crossed(v->ga[i], v->gb[i]) || v->touch_end[i] ? 0 : v->gb[i];
  return NRT_OK;
}

/* After a step from (t, ·) to (*tnew, ynew): look for a crossing (or a
 * touch, v->touch_end from the step itself); if there is one, move *tnew
 * and ynew back to it.  g at the step end is left in ga for the next step.
 * *hit tells whether the step now ends at an event. */
static int step_events(ivp *v, double t, const double *y, double *tnew, double *ynew,
                       state_fn at, void *self, int touched, int *hit) {
  int m = v->o.nroots;
  *hit = 0;
  if (m <= 0) return NRT_OK;
  int st = v->o.roots(v->ctx, *tnew, ynew, v->gb);
  if (st) return st;
  if (!touched && !any_crossed(m, v->ga, v->gb)) {
    memcpy(v->ga, v->gb, m * sizeof *v->ga);
    return NRT_OK;
  }
  if (!touched) memset(v->touch_end, 0, m * sizeof *v->touch_end);
  double tend = *tnew;
  st = locate_root(v, t, y, *tnew, ynew, at, self, tnew);
  if (!st && any_set(m, v->touch_end)) st = finish_touched(v, tnew, ynew, tend);
  if (st) return st;
  *hit = 1;
  return event_done(v, *tnew);
}

/* ---- RK4 ------------------------------------------------------------------
 * A model that switches on its state (if x < 1 then ...) switches inside a
 * step as soon as a stage samples beyond the surface.  The last stage, at
 * y + h*k3, samples nearest the step end; a trial whose last stage has
 * crossed has already used the new branch, so it counts as past the event
 * ("touched") even when its end point has not crossed yet.  Without this the
 * root search would converge where the mixed formula crosses, O(h) late. */

typedef struct rk4 {
  ivp *v;
  const double *y;   /* step start */
  double t;
  double *k1, *k2, *k3, *k4, *tmp;
} rk4;

/* Did the last stage's state cross an event surface?  Per component in
 * v->touch. */
static int rk4_touch(rk4 *r, double t, const double *ystage, int *touched) {
  ivp *v = r->v;
  int st = v->o.roots(v->ctx, t, ystage, v->gs);
  if (st) return st;
  *touched = 0;
  for (int i = 0; i < v->o.nroots; i++) {
    v->touch[i] = crossed(v->ga[i], v->gs[i]);
    *touched |= v->touch[i] != 0;
  }
  return NRT_OK;
}

/* One classical RK4 step of size h from (t, y) into yout; *touched as
 * above (0 without event functions). */
static int rk4_step(rk4 *r, double t, const double *y, double h, double *yout, int *touched) {
  ivp *v = r->v;
  int n = v->n, st;
  *touched = 0;
  if ((st = rhs(v, t, y, r->k1))) return st;
  for (int i = 0; i < n; i++) r->tmp[i] = y[i] + 0.5 * h * r->k1[i];
  if ((st = rhs(v, t + 0.5 * h, r->tmp, r->k2))) return st;
  for (int i = 0; i < n; i++) r->tmp[i] = y[i] + 0.5 * h * r->k2[i];
  if ((st = rhs(v, t + 0.5 * h, r->tmp, r->k3))) return st;
  for (int i = 0; i < n; i++) r->tmp[i] = y[i] + h * r->k3[i];
  if (v->o.nroots > 0 && (st = rk4_touch(r, t + h, r->tmp, touched))) return st;
  if ((st = rhs(v, t + h, r->tmp, r->k4))) return st;
  for (int i = 0; i < n; i++)
    yout[i] = y[i] + h / 6 * (r->k1[i] + 2 * r->k2[i] + 2 * r->k3[i] + r->k4[i]);
  return NRT_OK;
}

/* The root search re-integrates from the step start with a shorter step. */
static int rk4_at(void *self, double t, double *y, int *touched) {
  rk4 *r = self;
  return rk4_step(r, r->t, r->y, t - r->t, y, touched);
}

static int rk4_run(ivp *v, double *y, double *work) {
  int n = v->n;
  rk4 r = {.v = v, .k1 = work, .k2 = work + n, .k3 = work + 2 * n, .k4 = work + 3 * n,
           .tmp = work + 4 * n};
  double *ynew = work + 5 * n;
  double t = v->o.t0;
  for (long k = 1; k <= v->nintervals; k++) {
    double target = nrt_grid_time(&v->o, k);
    while (t < target) {
      int st = step_budget(v, t);
      if (st) return st;
      double tnew = fmin(target, nrt_next_stop(&v->o, t));
      set_stage_cap(v, t);
      r.t = t;
      r.y = y;
      int hit, touched;
      st = rk4_step(&r, t, y, tnew - t, ynew, &touched);
      if (!st && v->o.check_rhs && nrt_first_nonfinite(n, ynew) >= 0) {
        /* again with rhs's tests: its message names the relation */
        v->o.check_rhs(v->ctx, 1);
        st = rk4_step(&r, t, y, tnew - t, ynew, &touched);
        v->o.check_rhs(v->ctx, 0);
      }
      if (!st && touched) memcpy(v->touch_end, v->touch, v->o.nroots * sizeof *v->touch);
      if (!st) st = step_events(v, t, y, &tnew, ynew, rk4_at, &r, touched, &hit);
      if (!st) st = check_state(v, tnew, ynew);
      if (st) return st;
      memcpy(y, ynew, n * sizeof *y);
      t = tnew;
      v->st.steps++;
      /* outputs before on_step: at t_n, pre(x) is still x(t_{n-1}) */
      if (t >= target && (st = write_outputs(v, t, y, NULL, NULL))) return st;
      if (v->o.on_step && (st = v->o.on_step(v->ctx, t, y))) return st;
      nrt_progress_update(&v->pb, t);
    }
    int st = write_outputs(v, t, y, NULL, NULL);
    if (st) return st;
  }
  return NRT_OK;
}

/* ---- Dormand–Prince 5(4) ------------------------------------------------------
 * Coefficients from Dormand & Prince (1980); error weights e = b5 - b4;
 * dense output: Hairer, Nørsett & Wanner's 4th-order continuous extension. */

static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561,
                    A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247,
                    A64 = 49.0 / 176, A65 = -5103.0 / 18656;
static const double A71 = 35.0 / 384, A73 = 500.0 / 1113, A74 = 125.0 / 192,
                    A75 = -2187.0 / 6784, A76 = 11.0 / 84;
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695, E4 = 71.0 / 1920,
                    E5 = -17253.0 / 339200, E6 = 22.0 / 525, E7 = -1.0 / 40;
static const double D1 = -12715105075.0 / 11282082432.0, D3 = 87487479700.0 / 32700410799.0,
                    D4 = -10690763975.0 / 1880347072.0, D5 = 701980252875.0 / 199316789632.0,
                    D6 = -1453857185.0 / 822651844.0, D7 = 69997945.0 / 29380423.0;

typedef struct dopri {
  ivp *v;
  double *k[8];          /* k[1..7]; k[1] = f at the step start (FSAL) */
  double *tmp, *ynew, *yerr;
  double *rc[5];         /* dense output coefficients of the last step */
  double told, h;        /* the step they describe */
  double facold;         /* PI controller memory */
} dopri;

static double rms_scaled(const ivp *v, const double *e, const double *y, const double *y2) {
  double s = 0;
  for (int i = 0; i < v->n; i++) {
    double sc = v->o.atol + v->o.rtol * fmax(fabs(y[i]), y2 ? fabs(y2[i]) : 0);
    s += (e[i] / sc) * (e[i] / sc);
  }
  return v->n ? sqrt(s / v->n) : 0;
}

/* Hairer's starting step: a first guess from |y|/|f|, refined by an
 * estimate of the second derivative.  k[1] = f(t, y) on entry. */
static int dp_initial_step(dopri *d, double t, const double *y, double hlim, double *h) {
  ivp *v = d->v;
  int n = v->n;
  double d0 = rms_scaled(v, y, y, NULL), d1 = rms_scaled(v, d->k[1], y, NULL);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = fmin(h0, hlim);
  for (int i = 0; i < n; i++) d->tmp[i] = y[i] + h0 * d->k[1][i];
  int st = rhs(v, t + h0, d->tmp, d->k[2]);
  if (st) return st;
  for (int i = 0; i < n; i++) d->yerr[i] = d->k[2][i] - d->k[1][i];
  double d2 = rms_scaled(v, d->yerr, y, NULL) / h0;
  double dm = fmax(d1, d2);
  double h1 = dm <= 1e-15 ? fmax(1e-6, h0 * 1e-3) : pow(0.01 / dm, 0.2);
  *h = fmin(fmin(100 * h0, h1), hlim);
  if (!(*h > 0)) *h = hlim;   /* NaN estimate: let the error test decide */
  return NRT_OK;
}

/* y + h * sum_j a[j]*k[j+1] over the first s stages. */
static void dp_combine(dopri *d, const double *y, double h, const double *a, int s,
                       double *out) {
  for (int i = 0; i < d->v->n; i++) {
    double acc = 0;
    for (int j = 0; j < s; j++) acc += a[j] * d->k[j + 1][i];
    out[i] = y[i] + h * acc;
  }
}

/* The six new stages of a step from (t, y) with k[1] given; ynew, k[7] =
 * f(t+h, ynew), and the error estimate yerr. */
static int dp_stages(dopri *d, double t, const double *y, double h) {
  ivp *v = d->v;
  const double a2[] = {A21}, a3[] = {A31, A32}, a4[] = {A41, A42, A43},
               a5[] = {A51, A52, A53, A54}, a6[] = {A61, A62, A63, A64, A65},
               a7[] = {A71, 0, A73, A74, A75, A76};
  const double *as[] = {a2, a3, a4, a5, a6};
  const double cs[] = {C2, C3, C4, C5, 1};
  for (int s = 0; s < 5; s++) {
    dp_combine(d, y, h, as[s], s + 1, d->tmp);
    int st = rhs(v, t + cs[s] * h, d->tmp, d->k[s + 2]);
    if (st) return st;
  }
  dp_combine(d, y, h, a7, 6, d->ynew);
  int st = rhs(v, t + h, d->ynew, d->k[7]);
  if (st) return st;
  for (int i = 0; i < v->n; i++)
    d->yerr[i] = h * (E1 * d->k[1][i] + E3 * d->k[3][i] + E4 * d->k[4][i] +
                      E5 * d->k[5][i] + E6 * d->k[6][i] + E7 * d->k[7][i]);
  return NRT_OK;
}

static void dp_dense_prepare(dopri *d, double t, const double *y, double h) {
  for (int i = 0; i < d->v->n; i++) {
    double dy = d->ynew[i] - y[i], bspl = h * d->k[1][i] - dy;
    d->rc[0][i] = y[i];
    d->rc[1][i] = dy;
    d->rc[2][i] = bspl;
    d->rc[3][i] = dy - h * d->k[7][i] - bspl;
    d->rc[4][i] = h * (D1 * d->k[1][i] + D3 * d->k[3][i] + D4 * d->k[4][i] +
                       D5 * d->k[5][i] + D6 * d->k[6][i] + D7 * d->k[7][i]);
  }
  d->told = t;
  d->h = h;
}

static int dp_at(void *self, double t, double *y, int *touched) {
  dopri *d = self;
  *touched = 0;
  double th = (t - d->told) / d->h, th1 = 1 - th;
  for (int i = 0; i < d->v->n; i++)
    y[i] = d->rc[0][i] +
           th * (d->rc[1][i] + th1 * (d->rc[2][i] + th * (d->rc[3][i] + th1 * d->rc[4][i])));
  return NRT_OK;
}

/* PI step-size control (Hairer's dopri5: beta = 0.04, safety 0.9, the new
 * step within [h/10, 5h]). */
enum { DP_ACCEPT, DP_REJECT };
static double dp_next_h(dopri *d, double h, double err, int verdict) {
  const double beta = 0.04, safe = 0.9;
  if (!isfinite(err)) return 0.2 * h;
  double fac11 = pow(err, 0.2 - 0.75 * beta);
  if (verdict == DP_REJECT) return h / fmin(5, fac11 / safe);
  double fac = fac11 / pow(d->facold, beta) / safe;
  fac = fmax(0.1, fmin(5, fac));
  d->facold = fmax(err, 1e-4);
  return h / fac;
}

/* Restart at a discontinuity (start, tstop, event): fresh f, fresh step. */
static int dp_restart(dopri *d, double t, const double *y, double *h) {
  ivp *v = d->v;
  set_stage_cap(v, t);
  int st = rhs(v, t, y, d->k[1]);
  if (st) return st;
  int bad = nrt_first_nonfinite(v->n, d->k[1]);
  if (bad >= 0)
    return nrt_fail(v->err, NRT_ENAN, t, "the derivative of y[%d] is %g at t = %.17g", bad,
                    d->k[1][bad], t);
  d->facold = 1e-4;
  double hlim = nrt_next_stop(&v->o, t) - t;
  if (v->o.hmax > 0) hlim = fmin(hlim, v->o.hmax);
  return dp_initial_step(d, t, y, hlim, h);
}

static int dp_collapse(ivp *v, double t, double h, int nan) {
  if (nan)
    return nrt_fail(v->err, NRT_ENAN, t,
                    "the right-hand side gives NaN/Inf just after t = %.17g (the step "
                    "size collapsed to %g trying to pass it)",
                    t, h);
  return nrt_fail(v->err, NRT_ESTEP, t, "step size collapsed at t = %.17g (h = %g)", t, h);
}

/* One accepted step's bookkeeping: events, checks, outputs, on_step.
 * *restart: the step ended at a stop or an event. */
/* The step to (tnew, d->ynew) taken: checks, outputs (dense, from d->rc),
 * y updated, on_step. */
static int dp_commit(dopri *d, double tnew, double *y) {
  ivp *v = d->v;
  int st = check_state(v, tnew, d->ynew);
  if (!st) st = write_outputs(v, tnew, d->ynew, dp_at, d);
  if (st) return st;
  memcpy(y, d->ynew, v->n * sizeof *y);
  v->st.steps++;
  if (v->o.on_step && (st = v->o.on_step(v->ctx, tnew, y))) return st;
  nrt_progress_update(&v->pb, tnew);
  return NRT_OK;
}

static int dp_accept(dopri *d, double t, double *tnew, double *y, int at_stop, int *restart) {
  int hit, st = step_events(d->v, t, y, tnew, d->ynew, dp_at, d, 0, &hit);
  if (!st) st = dp_commit(d, *tnew, y);
  *restart = hit || at_stop;
  return st;
}

/* A rejected trial that crossed an event surface was rejected because of
 * the switch: its later stages sampled the other branch.  Shrinking the
 * step by the error estimate alone takes many trials to get past it (a jump
 * in the right-hand side costs O(h·jump) in every straddling step).  So the
 * next trial aims just short of the surface: *theta, the fraction of the
 * trial where g first reaches zero (1: nothing crossed).  The trial's own
 * end is no guide (its mixed stages put it far off); g along the Euler line
 * y + tau·f(t, y) is, to first order. */
static int dp_trial_crossing(dopri *d, double t, const double *y, double h, double *theta,
                             int *on_line) {
  ivp *v = d->v;
  int m = v->o.nroots;
  *theta = 1;
  *on_line = 0;
  int st = v->o.roots(v->ctx, t + h, d->ynew, v->gb);
  if (st || !any_crossed(m, v->ga, v->gb)) return st;
  for (int i = 0; i < v->n; i++) d->tmp[i] = y[i] + h * d->k[1][i];
  if ((st = v->o.roots(v->ctx, t + h, d->tmp, v->gm))) return st;
  *on_line = any_crossed(m, v->ga, v->gm);
  const double *g = *on_line ? v->gm : v->gb;
  for (int i = 0; i < m; i++)
    if (crossed(v->ga[i], g[i])) *theta = fmin(*theta, v->ga[i] / (v->ga[i] - g[i]));
  return NRT_OK;
}

/* Is an Euler step over the gap to the surface within a tenth of the
 * tolerance?  Its error, gap^2/2·y'', estimated with y'' from f halfway
 * (on the old branch when the gap is right). */
static int dp_euler_ok(dopri *d, double t, const double *y, double gap, int *ok) {
  ivp *v = d->v;
  for (int i = 0; i < v->n; i++) d->tmp[i] = y[i] + 0.5 * gap * d->k[1][i];
  int st = rhs(v, t + 0.5 * gap, d->tmp, d->yerr);
  if (st) return st == NRT_ENAN ? (*ok = 0, NRT_OK) : st;
  for (int i = 0; i < v->n; i++) d->yerr[i] = gap * (d->yerr[i] - d->k[1][i]);
  *ok = rms_scaled(v, d->yerr, y, NULL) <= 0.1;
  return NRT_OK;
}

/* The surface is near enough for an Euler step on the old branch to carry
 * the state just past it, as for RK4's touched steps (finish_touched); the
 * run then restarts on the new branch.  gap: the estimated time to the
 * surface; h: the rejected trial's length, which the surface lies within. */
static int dp_cross(dopri *d, double t, double *y, double gap, double h, double *tnew) {
  ivp *v = d->v;
  int m = v->o.nroots, n = v->n;
  v->t_lo = t;
  memcpy(v->y_lo, y, n * sizeof *y);
  memcpy(v->glo, v->ga, m * sizeof *v->ga);
  for (int i = 0; i < m; i++) v->touch_end[i] = crossed(v->ga[i], v->gb[i]);
  *tnew = fmin(t + 2 * gap, nrt_next_stop(&v->o, t));   /* the probe for the rates */
  int st = finish_touched(v, tnew, d->ynew, t + h);
  if (st) return st;
  v->st.events++;
  if ((st = event_done(v, *tnew))) return st;
  for (int i = 0; i < n; i++) {   /* outputs inside the hair: the line */
    d->rc[0][i] = y[i];
    d->rc[1][i] = d->ynew[i] - y[i];
    d->rc[2][i] = d->rc[3][i] = d->rc[4][i] = 0;
  }
  d->told = t;
  d->h = *tnew - t;
  return dp_commit(d, *tnew, y);
}

static int dp_run(ivp *v, double *y, double *work) {
  int n = v->n;
  dopri d = {.v = v};
  for (int j = 1; j <= 7; j++) d.k[j] = work + (j - 1) * n;
  for (int j = 0; j < 5; j++) d.rc[j] = work + (7 + j) * n;
  d.tmp = work + 12 * n;
  d.ynew = work + 13 * n;
  d.yerr = work + 14 * n;
  double t = v->o.t0, h;
  int st = dp_restart(&d, t, y, &h), rejected_last = 0;
  while (!st && t < v->o.t1) {
    if ((st = step_budget(v, t))) break;
    double tstop = nrt_next_stop(&v->o, t);
    set_stage_cap(v, t);
    if (v->o.hmax > 0) h = fmin(h, v->o.hmax);
    int at_stop = t + 1.01 * h >= tstop;
    if (at_stop) h = tstop - t;
    if ((st = dp_stages(&d, t, y, h)) == NRT_ENAN) {
      /* a trial stage left the model's domain (a pressure below zero under
       * a square root): a step too long, not yet a failure.  The model's
       * message, which names the relation, stays for when h collapses. */
      v->st.rejected++;
      h *= 0.25;
      rejected_last = 1;
      if (h < 1e-14 * fmax(fabs(t), fabs(v->o.t1 - v->o.t0))) break;
      st = NRT_OK;
      continue;
    }
    if (st) break;
    double err = rms_scaled(v, d.yerr, y, d.ynew);
    if (!(err <= 1)) {   /* rejected, also when NaN */
      v->st.rejected++;
      double hnew = dp_next_h(&d, h, err, DP_REJECT), theta = 1;
      int on_line = 0;
      if (v->o.nroots > 0 && (st = dp_trial_crossing(&d, t, y, h, &theta, &on_line))) break;
      if (theta < 1) {
        /* The Euler step carries the state onto the surface only if its
         * line reaches it: where the state's rate is zero along the event
         * function (a mass starting from rest), it never would. */
        int euler = 0;
        if (on_line && (st = dp_euler_ok(&d, t, y, theta * h, &euler))) break;
        if (euler) {   /* onto the surface, and switch */
          double tnew;
          if ((st = dp_cross(&d, t, y, theta * h, h, &tnew))) break;
          t = tnew;
          if (t < v->o.t1) st = dp_restart(&d, t, y, &h);
          rejected_last = 0;
          continue;
        }
        hnew = fmin(hnew, 0.98 * theta * h);   /* just short of it */
      }
      if (hnew < 1e-14 * fmax(fabs(t), fabs(v->o.t1 - v->o.t0)))
        return dp_collapse(v, t, hnew, !isfinite(err));
      h = hnew;
      rejected_last = 1;
      continue;
    }
    double hnew = dp_next_h(&d, h, err, DP_ACCEPT);
    if (rejected_last) hnew = fmin(hnew, h);   /* no growth right after a rejection */
    rejected_last = 0;
    double tnew = at_stop ? tstop : t + h;
    dp_dense_prepare(&d, t, y, h);
    int restart;
    if ((st = dp_accept(&d, t, &tnew, y, at_stop, &restart))) break;
    t = tnew;
    h = hnew;
    if (restart && t < v->o.t1) st = dp_restart(&d, t, y, &h);
    else memcpy(d.k[1], d.k[7], n * sizeof *y);   /* first same as last */
  }
  return st;
}

/* ---- front door ---------------------------------------------------------------- */

static void add_stats(nrt_ivp_stats *to, const nrt_ivp_stats *s) {
  if (!to) return;
  to->steps += s->steps;
  to->rejected += s->rejected;
  to->rhs_evals += s->rhs_evals;
  to->jacobians += s->jacobians;
  to->newton_iters += s->newton_iters;
  to->events += s->events;
}

/* Our own integrators: work space, the first output, the run. */
static int own_run(ivp *v, double *y) {
  int n = v->n, m = v->o.nroots;
  double *work = calloc(18 * (size_t)n + 7 * (size_t)m + 1, sizeof *work);
  if (!work) return nrt_fail(v->err, NRT_ENOMEM, v->o.t0, "out of memory for %d states", n);
  v->ym = work + 15 * (size_t)n;
  v->y_lo = work + 16 * (size_t)n;
  v->f_lo = work + 17 * (size_t)n;
  double *g = work + 18 * (size_t)n;
  double **slots[] = {&v->ga, &v->gb, &v->glo, &v->gm, &v->gs, &v->touch_end, &v->touch};
  for (int i = 0; i < 7; i++) *slots[i] = g + i * m;
  v->kout = 0;
  int st = write_outputs(v, v->o.t0, y, NULL, NULL);
  if (!st && m > 0) st = v->o.roots(v->ctx, v->o.t0, y, v->ga);
  if (!st && v->nintervals > 0 && v->o.method == NRT_DOPRI5 && n > 0) st = dp_run(v, y, work);
  else if (!st && v->nintervals > 0) {
    if (v->o.check_rhs) v->o.check_rhs(v->ctx, 0);   /* rk4_run tests each new state */
    st = rk4_run(v, y, work);
    if (v->o.check_rhs) v->o.check_rhs(v->ctx, 1);
  }
  free(work);
  return st;
}

/* The NRT_RK4 and NRT_DOPRI5 branch of nrt_integrate (integrate.c). */
int nrt_ode_integrate(const nrt_ivp_opts *opts, nrt_rhsfn rhsfn, nrt_outfn out, void *ctx, int n,
                      double *y, nrt_ivp_stats *stats, nrt_err *err) {
  ivp v = {.o = *opts, .rhs = rhsfn, .out = out, .ctx = ctx, .n = n, .err = err};
  v.nintervals = nrt_grid_count(&v.o) - 1;
  nrt_progress_begin(&v.pb, v.o.progress, v.o.t0, v.o.t1);
  int st = own_run(&v, y);
  nrt_progress_end(&v.pb);
  add_stats(stats, &v.st);
  return st;
}
