/* test_rt_ode.c — RK4, Dormand–Prince and CVODE against closed-form
 * solutions: accuracy and order, output grid, stiffness, input jumps
 * (tstops), state events, failures. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "nutrt.h"

static const int methods[] = {NRT_RK4, NRT_DOPRI5, NRT_CVODE};
enum { NMETHODS = 3, MAXROWS = 4096 };

/* What a run recorded: output rows (t and y[0]), accepted steps. */
typedef struct rec {
  long rows, steps;
  double t[MAXROWS], y0[MAXROWS];
  double step_t[MAXROWS];   /* times of the first MAXROWS accepted steps */
  double maxerr;            /* of the outputs against `exact`, if set */
  double (*exact)(double t);
  /* model parameters */
  double lambda, jump_at, fail_at;
  int up;                   /* relay state */
  nrt_err *err;
} rec;

static int record(void *ctx, double t, const double *y) {
  rec *r = ctx;
  if (r->rows < MAXROWS) {
    r->t[r->rows] = t;
    r->y0[r->rows] = y[0];
  }
  r->rows++;
  if (r->exact) r->maxerr = fmax(r->maxerr, fabs(y[0] - r->exact(t)));
  return 0;
}

static int count_step(void *ctx, double t, const double *y) {
  (void)y;
  rec *r = ctx;
  if (r->steps < MAXROWS) r->step_t[r->steps] = t;
  r->steps++;
  return 0;
}

static nrt_ivp_opts opts_for(int method, double t1, double dt, double rtol) {
  nrt_ivp_opts o = {.method = method, .t0 = 0, .t1 = t1, .dt = dt, .rtol = rtol,
                    .atol = rtol * 1e-3, .on_step = count_step};
  return o;
}

static const char *mname(int m) { return nrt_method_name(m); }

/* ---- problems ------------------------------------------------------------- */

static int decay(void *ctx, double t, const double *y, double *ydot) {
  (void)t, (void)ctx;
  ydot[0] = -y[0];
  return 0;
}
static double decay_exact(double t) { return exp(-t); }

static int oscillator(void *ctx, double t, const double *y, double *ydot) {
  (void)t, (void)ctx;
  ydot[0] = y[1];
  ydot[1] = -y[0];
  return 0;
}
static double osc_exact(double t) { return cos(t); }

/* y1' = -1000 (y1 - cos t) - sin t: y1 = cos t + e^{-1000 t} from y1(0) = 2.
 * y2' = -y2 rides along: the slow component. */
static int stiff(void *ctx, double t, const double *y, double *ydot) {
  rec *r = ctx;
  ydot[0] = -r->lambda * (y[0] - cos(t)) - sin(t);
  ydot[1] = -y[1];
  return 0;
}
static double stiff_exact(double t) { return cos(t) + exp(-1000 * t); }

/* y' = -y + u(t), u a unit step at jump_at: y = 1 - e^{-(t - a)} after it. */
static int stepped(void *ctx, double t, const double *y, double *ydot) {
  rec *r = ctx;
  ydot[0] = -y[0] + (t >= r->jump_at ? 1 : 0);
  return 0;
}

/* Falling body from 10 m: y'' = -g.  Hits the floor at sqrt(2 h / g). */
static const double G = 9.81, H0 = 10;
static int falling(void *ctx, double t, const double *y, double *ydot) {
  (void)t, (void)ctx;
  ydot[0] = y[1];
  ydot[1] = -G;
  return 0;
}
static int floor_root(void *ctx, double t, const double *y, double *g) {
  (void)t, (void)ctx;
  g[0] = y[0];
  return 0;
}

/* A relay with hysteresis: x' = +1 while up, -1 while down; it switches at
 * x = +0.5 and x = -0.5.  From x = 0, up: a triangle wave of period 2 whose
 * corners are at t = 0.5, 1.5, 2.5, ...  The switch happens in on_step, the
 * way generated code updates pre() memory. */
static int relay(void *ctx, double t, const double *y, double *ydot) {
  (void)t, (void)y;
  rec *r = ctx;
  ydot[0] = r->up ? 1 : -1;
  return 0;
}
static int relay_roots(void *ctx, double t, const double *y, double *g) {
  (void)t, (void)ctx;
  g[0] = y[0] - 0.5;
  g[1] = y[0] + 0.5;
  return 0;
}
static int relay_switch(void *ctx, double t, const double *y) {
  rec *r = ctx;
  count_step(ctx, t, y);
  if (r->up && y[0] >= 0.5) r->up = 0;
  else if (!r->up && y[0] <= -0.5) r->up = 1;
  return 0;
}
/* A right-hand side that switches on the state itself, as generated code
 * does for `if x < 1 then x else 0.2`: x = e^t / 2 until x = 1 at t = ln 2,
 * then x = 1 + 0.2 (t - ln 2). */
static int switched(void *ctx, double t, const double *y, double *ydot) {
  (void)t, (void)ctx;
  ydot[0] = y[0] < 1 ? y[0] : 0.2;
  return 0;
}
static int switch_root(void *ctx, double t, const double *y, double *g) {
  (void)t, (void)ctx;
  g[0] = y[0] - 1;
  return 0;
}

static double relay_exact(double t) {
  double u = fmod(t + 0.5, 2);   /* 0 at a lower corner */
  return u <= 1 ? -0.5 + u : 1.5 - u;
}

static int nan_after(void *ctx, double t, const double *y, double *ydot) {
  rec *r = ctx;
  ydot[0] = t > r->fail_at ? NAN : -y[0];
  return 0;
}

static int fail_after(void *ctx, double t, const double *y, double *ydot) {
  rec *r = ctx;
  ydot[0] = -y[0];
  if (t > r->fail_at) return nrt_fail(r->err, 42, t, "orifice_q: negative pressure");
  return 0;
}

/* y' = y²: y = 1/(1 - t), infinite at t = 1. */
static int blowup(void *ctx, double t, const double *y, double *ydot) {
  (void)t, (void)ctx;
  ydot[0] = y[0] * y[0];
  return 0;
}

/* ---- tests ------------------------------------------------------------------ */

static double rk4_decay_error(double dt) {
  rec r = {0};
  nrt_ivp_opts o = opts_for(NRT_RK4, 1, dt, 0);
  double y[1] = {1};
  nrt_err err;
  nrt_integrate(&o, decay, record, &r, 1, y, NULL, &err);
  return fabs(y[0] - exp(-1));
}

static void test_rk4(void) {
  double e1 = rk4_decay_error(0.1), e2 = rk4_decay_error(0.05);
  double ratio = e1 / e2;
  printf("  rk4 decay: error %.3g at dt 0.1, %.3g at 0.05, ratio %.3f\n", e1, e2, ratio);
  check_near("rk4.order.ratio", ratio, 16, 0, 2);
  /* on y' = -y one RK4 step multiplies by exactly R(h) = 1 - h + h²/2 - h³/6
   * + h⁴/24, so ten steps of 0.1 give R(0.1)^10 */
  double h = 0.1, R = 1 - h + h * h / 2 - h * h * h / 6 + h * h * h * h / 24;
  check_near("rk4.decay.exact_discrete", e1, fabs(pow(R, 10) - exp(-1)), 1e-6, 0);

  rec r = {.exact = osc_exact};
  nrt_ivp_opts o = opts_for(NRT_RK4, 10, 0.01, 0);
  double y[2] = {1, 0};
  nrt_ivp_stats st = {0};
  nrt_err err;
  int s = nrt_integrate(&o, oscillator, record, &r, 2, y, &st, &err);
  check_true("rk4.osc.status", s == NRT_OK, err.msg);
  /* global error ~ t * dt^4 / 120 */
  check_true("rk4.osc.error", r.maxerr < 10 * 1e-8 / 120 * 1.5, "too large");
  check_near("rk4.osc.velocity", y[1], -sin(10), 0, 1e-9);
  check_true("rk4.osc.rows", r.rows == 1001, "output count");
  check_true("rk4.osc.steps", st.steps == 1000 && r.steps == 1000 && st.rhs_evals == 4000,
             "step count / on_step calls");
  printf("  rk4 oscillator: max error %.3g over 1000 steps\n", r.maxerr);

  /* t1 off the grid: the last step is shortened, the last row is t1 */
  rec q = {.exact = decay_exact};
  nrt_ivp_opts o2 = opts_for(NRT_RK4, 1.05, 0.1, 0);
  double z[1] = {1};
  s = nrt_integrate(&o2, decay, record, &q, 1, z, NULL, &err);
  check_true("rk4.offgrid.rows", q.rows == 12, "output count");
  check_true("rk4.offgrid.last_t", q.t[11] == 1.05, "last row not at t1");
  check_true("rk4.offgrid.grid", q.t[3] == 0.30000000000000004 || q.t[3] == 0.3,
             "grid point");
  check_near("rk4.offgrid.y", z[0], exp(-1.05), 0, 1e-6);
}

static void test_dopri5(void) {
  double err_at[2];
  const double tols[2] = {1e-4, 1e-8};
  for (int k = 0; k < 2; k++) {
    rec r = {.exact = osc_exact};
    nrt_ivp_opts o = opts_for(NRT_DOPRI5, 10, 0.1, tols[k]);
    double y[2] = {1, 0};
    nrt_ivp_stats st = {0};
    nrt_err err;
    int s = nrt_integrate(&o, oscillator, record, &r, 2, y, &st, &err);
    char name[64];
    snprintf(name, sizeof name, "dopri5.osc.status.%g", tols[k]);
    check_true(name, s == NRT_OK, err.msg);
    snprintf(name, sizeof name, "dopri5.osc.rows.%g", tols[k]);
    check_true(name, r.rows == 101 && r.t[100] == 10, "101 rows, the last at t1");
    snprintf(name, sizeof name, "dopri5.osc.on_step.%g", tols[k]);
    check_true(name, r.steps == st.steps && st.rhs_evals > 6 * st.steps, "step counts");
    err_at[k] = r.maxerr;   /* over every dense-output row */
    printf("  dopri5 oscillator rtol %g: max output error %.3g, %ld steps, %ld rejected\n",
           tols[k], r.maxerr, st.steps, st.rejected);
  }
  check_true("dopri5.tolerance.scales", err_at[1] < err_at[0] / 1000, "no convergence");
  check_true("dopri5.tolerance.1e-4", err_at[0] < 100 * 1e-4, "error above 100 rtol");
  check_true("dopri5.tolerance.1e-8", err_at[1] < 100 * 1e-8, "error above 100 rtol");

  /* hmax bounds the steps: 10 s in steps of at most 0.05 */
  rec r = {0};
  nrt_ivp_opts o = opts_for(NRT_DOPRI5, 10, 1, 1e-6);
  o.hmax = 0.05;
  double y[2] = {1, 0};
  nrt_ivp_stats st = {0};
  nrt_err err;
  nrt_integrate(&o, oscillator, record, &r, 2, y, &st, &err);
  double hbig = 0;
  for (long i = 1; i < r.steps && i < MAXROWS; i++)
    hbig = fmax(hbig, r.step_t[i] - r.step_t[i - 1]);
  check_true("dopri5.hmax", st.steps >= 200 && hbig <= 0.05 * (1 + 1e-12), "hmax ignored");
}

static void test_stiff(void) {
  /* RK4 at dt = 0.01: lambda*dt = -10, outside its stability region
   * (|R(-10)| = 291 per step): it must blow up */
  rec r = {.lambda = 1000};
  nrt_ivp_opts o = opts_for(NRT_RK4, 2, 0.01, 0);
  double y[2] = {2, 1};
  nrt_err err = {0};
  int s = nrt_integrate(&o, stiff, record, &r, 2, y, NULL, &err);
  check_true("stiff.rk4.blows_up", s == NRT_ENAN || (s == NRT_OK && !(fabs(y[0]) < 1e6)),
             "RK4 stayed bounded above its stability limit");
  check_true("stiff.rk4.enan_time", s != NRT_ENAN || (err.t > 0 && err.t <= 2), err.msg);
  printf("  rk4 at dt 0.01 on lambda -1000: status %d (%s)\n", s, err.msg);

  rec c = {.lambda = 1000, .exact = stiff_exact};
  nrt_ivp_opts oc = opts_for(NRT_CVODE, 2, 0.01, 1e-6);
  double yc[2] = {2, 1};
  nrt_ivp_stats st = {0};
  s = nrt_integrate(&oc, stiff, record, &c, 2, yc, &st, &err);
  check_true("stiff.cvode.status", s == NRT_OK, err.msg);
  check_near("stiff.cvode.y1", yc[0], cos(2), 0, 1e-4);
  check_near("stiff.cvode.y2", yc[1], exp(-2), 0, 1e-4);
  check_true("stiff.cvode.rows", c.rows == 201 && c.t[200] == 2, "201 rows, the last at t1");
  check_true("stiff.cvode.all_rows", c.maxerr < 1e-3, "output rows inaccurate");
  check_true("stiff.cvode.few_steps", st.steps < 400 && st.jacobians > 0 && st.newton_iters > 0,
             "BDF should take large steps");
  check_true("stiff.cvode.on_step", c.steps == st.steps, "on_step not after every step");
  printf("  cvode stiff: %ld steps, %ld rhs, %ld Jacobians, %ld Newton, max row error %.3g\n",
         st.steps, st.rhs_evals, st.jacobians, st.newton_iters, c.maxerr);
}

static void test_tstops(void) {
  const double jump = 0.3, stops[1] = {0.3};
  double exact = 1 - exp(-(1 - jump));
  for (int k = 0; k < NMETHODS; k++) {
    int m = methods[k];
    char name[64];
    for (int with = 0; with < 2; with++) {
      rec r = {.jump_at = jump};
      nrt_ivp_opts o = opts_for(m, 1, 0.25, 1e-10);
      if (m == NRT_RK4) o.dt = 0.01;
      if (with) {
        o.tstops = stops;
        o.ntstops = 1;
      }
      double y[1] = {0};
      nrt_err err;
      int s = nrt_integrate(&o, stepped, record, &r, 1, y, NULL, &err);
      snprintf(name, sizeof name, "tstop.%s.%s", mname(m), with ? "with" : "status_without");
      if (!with) {
        check_true(name, s == NRT_OK, err.msg);
        if (m == NRT_RK4)   /* a stage straddles the jump: an O(dt) error */
          check_true("tstop.rk4.without_is_wrong", fabs(y[0] - exact) > 1e-5,
                     "jump was not straddled?");
        continue;
      }
      double tol = m == NRT_RK4 ? 1e-9 : 1e-7;
      check_near(name, y[0], exact, 0, tol);
      int stopped = 0;
      for (long i = 0; i < r.steps && i < MAXROWS; i++) stopped |= r.step_t[i] == jump;
      snprintf(name, sizeof name, "tstop.%s.step_ends_at_jump", mname(m));
      check_true(name, stopped, "no step ended exactly at the tstop");
      printf("  tstop %s: error %.3g\n", mname(m), fabs(y[0] - exact));
    }
  }
}

static void test_events(void) {
  const double T = sqrt(2 * H0 / G);   /* 1.4278431229270645 s */
  for (int k = 0; k < NMETHODS; k++) {
    int m = methods[k];
    char name[64];
    rec r = {0};
    nrt_ivp_opts o = opts_for(m, 2, 0.1, 1e-8);
    o.nroots = 1;
    o.roots = floor_root;
    double y[2] = {H0, 0};
    nrt_ivp_stats st = {0};
    nrt_err err;
    int s = nrt_integrate(&o, falling, record, &r, 2, y, &st, &err);
    snprintf(name, sizeof name, "event.fall.%s.status", mname(m));
    check_true(name, s == NRT_OK, err.msg);
    double best = INFINITY, at = NAN;
    for (long i = 0; i < r.steps && i < MAXROWS; i++)
      if (fabs(r.step_t[i] - T) < best) {
        best = fabs(r.step_t[i] - T);
        at = r.step_t[i];
      }
    snprintf(name, sizeof name, "event.fall.%s.located", mname(m));
    check_true(name, best <= 1e-8, "no step ended at the floor");
    snprintf(name, sizeof name, "event.fall.%s.count", mname(m));
    check_true(name, st.events == 1, "one crossing expected");
    snprintf(name, sizeof name, "event.fall.%s.grid", mname(m));
    check_true(name, r.rows == 21 && r.t[20] == 2 && fabs(r.t[14] - 1.4) < 1e-15,
               "outputs left the grid");
    snprintf(name, sizeof name, "event.fall.%s.final", mname(m));
    check_near(name, y[0], H0 - G * 2, 0, 1e-6);   /* no floor in the model */
    printf("  event %s: a step ends at %.17g, exact %.17g, error %.3g\n", mname(m), at, T,
           best);
  }

  for (int k = 0; k < NMETHODS; k++) {
    int m = methods[k];
    char name[64];
    rec r = {.up = 1, .exact = relay_exact};
    nrt_ivp_opts o = opts_for(m, 3.2, 0.1, 1e-8);
    o.nroots = 2;
    o.roots = relay_roots;
    o.on_step = relay_switch;
    double y[1] = {0};
    nrt_ivp_stats st = {0};
    nrt_err err;
    int s = nrt_integrate(&o, relay, record, &r, 1, y, &st, &err);
    snprintf(name, sizeof name, "event.relay.%s.status", mname(m));
    check_true(name, s == NRT_OK, err.msg);
    snprintf(name, sizeof name, "event.relay.%s.events", mname(m));
    check_true(name, st.events == 3, "three switchings expected (0.5, 1.5, 2.5)");
    /* every corner late by d shifts x(3.2) by d: the final state measures
     * the location of all three */
    snprintf(name, sizeof name, "event.relay.%s.final", mname(m));
    check_near(name, y[0], -0.2, 0, 1e-8);
    snprintf(name, sizeof name, "event.relay.%s.rows", mname(m));
    check_true(name, r.rows == 33 && r.maxerr < 1e-8, "outputs wrong");
    printf("  relay %s: x(3.2) error %.3g, max row error %.3g\n", mname(m),
           fabs(y[0] + 0.2), r.maxerr);
  }
}

static void test_state_switch(void) {
  double exact = 1 + 0.2 * (2 - log(2));
  for (int k = 0; k < NMETHODS; k++) {
    int m = methods[k];
    char name[64];
    double err_at[2];
    for (int half = 0; half < 2; half++) {
      rec r = {0};
      nrt_ivp_opts o = opts_for(m, 2, half ? 0.005 : 0.01, 1e-10);
      o.nroots = 1;
      o.roots = switch_root;
      double y[1] = {0.5};
      nrt_ivp_stats st = {0};
      nrt_err err;
      int s = nrt_integrate(&o, switched, record, &r, 1, y, &st, &err);
      snprintf(name, sizeof name, "switch.%s.status%s", mname(m), half ? ".half" : "");
      check_true(name, s == NRT_OK && st.events == 1, err.msg);
      err_at[half] = fabs(y[0] - exact);
    }
    snprintf(name, sizeof name, "switch.%s.x", mname(m));
    check_true(name, err_at[0] < 1e-9, "event misplaced");
    printf("  state switch %s: x(2) error %.3g (dt 0.01), %.3g (dt 0.005)\n", mname(m),
           err_at[0], err_at[1]);
    if (m == NRT_RK4)   /* the event costs no order: the error still falls ~16x */
      check_true("switch.rk4.order", err_at[0] / err_at[1] > 10, "order lost at the event");
  }
}

static void test_failures(void) {
  for (int k = 0; k < NMETHODS; k++) {
    int m = methods[k];
    char name[64];
    nrt_err err = {0};
    rec r = {.fail_at = 0.5};
    nrt_ivp_opts o = opts_for(m, 1, 0.1, 1e-6);
    double y[1] = {1};
    int s = nrt_integrate(&o, nan_after, record, &r, 1, y, NULL, &err);
    snprintf(name, sizeof name, "fail.nan.%s", mname(m));
    check_true(name, s == NRT_ENAN, err.msg);
    snprintf(name, sizeof name, "fail.nan.%s.time", mname(m));
    check_true(name, err.t >= 0.5 - 1e-9 && err.t <= 0.6 + 1e-9 && strstr(err.msg, "t = "),
               err.msg);
    printf("  nan %s: %s\n", mname(m), err.msg);

    nrt_err cb = {0};
    rec q = {.fail_at = 0.5, .err = &cb};
    double z[1] = {1};
    s = nrt_integrate(&o, fail_after, record, &q, 1, z, NULL, &cb);
    snprintf(name, sizeof name, "fail.callback.%s", mname(m));
    check_true(name, s == 42 && strcmp(cb.msg, "orifice_q: negative pressure") == 0, cb.msg);
  }

  /* y' = y², infinite at t = 1 */
  nrt_err err = {0};
  rec r = {0};
  nrt_ivp_opts o = opts_for(NRT_DOPRI5, 2, 0.1, 1e-6);
  double y[1] = {1};
  int s = nrt_integrate(&o, blowup, record, &r, 1, y, NULL, &err);
  check_true("fail.collapse.dopri5", s == NRT_ESTEP && strstr(err.msg, "collapsed"), err.msg);
  check_near("fail.collapse.dopri5.time", err.t, 1, 0, 1e-3);
  printf("  blow-up dopri5: %s\n", err.msg);

  y[0] = 1;
  o.max_steps = 10;
  s = nrt_integrate(&o, blowup, record, &r, 1, y, NULL, &err);
  check_true("fail.max_steps.dopri5", s == NRT_ESTEP && strstr(err.msg, "too many"), err.msg);

  y[0] = 1;
  o = opts_for(NRT_CVODE, 2, 0.1, 1e-6);
  s = nrt_integrate(&o, blowup, record, &r, 1, y, NULL, &err);
  check_true("fail.collapse.cvode", s == NRT_ESTEP && strstr(err.msg, "collapsed"), err.msg);
  check_near("fail.collapse.cvode.time", err.t, 1, 0, 1e-3);
  printf("  blow-up cvode: %s\n", err.msg);

  /* a tolerance below rounding: CVODE's own refusal, by name */
  y[0] = 1;
  o = opts_for(NRT_CVODE, 1, 0.1, 1e-30);
  s = nrt_integrate(&o, decay, record, &r, 1, y, NULL, &err);
  check_true("fail.cvode_flag", s == NRT_ESUNDIALS && strstr(err.msg, "CV_TOO_MUCH_ACC") &&
                                    strstr(err.msg, "t = "),
             err.msg);
  printf("  cvode rtol 1e-30: %s\n", err.msg);

  o = opts_for(NRT_TWOLEVEL, 1, 0.1, 0);
  s = nrt_integrate(&o, blowup, record, &r, 1, y, NULL, &err);
  check_true("fail.twolevel_not_here", s == NRT_EARG, err.msg);
  o = opts_for(NRT_RK4, 1, 0, 0);
  s = nrt_integrate(&o, blowup, record, &r, 1, y, NULL, &err);
  check_true("fail.dt_zero", s == NRT_EARG, err.msg);
}

static void test_grid(void) {
  for (int k = 0; k < NMETHODS; k++) {
    int m = methods[k];
    char name[64];
    rec r = {.exact = decay_exact};
    nrt_ivp_opts o = opts_for(m, 1.05, 0.1, 1e-9);
    double y[1] = {1};
    nrt_err err;
    int s = nrt_integrate(&o, decay, record, &r, 1, y, NULL, &err);
    snprintf(name, sizeof name, "grid.%s", mname(m));
    int ok = s == NRT_OK && r.rows == 12 && r.t[11] == 1.05 && r.t[0] == 0;
    for (int i = 1; i < 11; i++) ok &= fabs(r.t[i] - 0.1 * i) < 1e-15;
    check_true(name, ok, "rows not at t0 + k dt and t1");
    snprintf(name, sizeof name, "grid.%s.accuracy", mname(m));
    check_true(name, r.maxerr < 1e-6, "output rows inaccurate");
  }
  /* t1 == t0: one row */
  rec r = {0};
  nrt_ivp_opts o = opts_for(NRT_DOPRI5, 0, 0.1, 1e-6);
  double y[1] = {1};
  nrt_err err;
  int s = nrt_integrate(&o, decay, record, &r, 1, y, NULL, &err);
  check_true("grid.single_point", s == NRT_OK && r.rows == 1 && y[0] == 1, err.msg);
}

int main(void) {
  test_rk4();
  test_dopri5();
  test_stiff();
  test_tstops();
  test_events();
  test_state_switch();
  test_failures();
  test_grid();
  CHECK_DONE();
}
