/*
 * stability.c — how fast the fastest mode of a right-hand side is at one
 * point: the largest |eigenvalue| of its Jacobian, by power iteration on
 * difference quotients, J·v ≈ (f(y + ε·v) − f(y))/ε, one evaluation of f a
 * step, in coordinates scaled by the states' sizes (the same eigenvalues).
 *
 * Why: RK4 with a fixed step dt multiplies a mode with eigenvalue λ by
 * R(λ·dt) = 1 + z + z²/2 + z³/6 + z⁴/24 a step, and |R| > 1 for every z of
 * modulus 3 or more (its stability region reaches 2.79 on the negative real
 * axis and 2.83 on the imaginary one).  A step beyond that writes rows that
 * grow without bound and may never become NaN; run.c asks before the run.
 */
#include "nutrt.h"

#include <math.h>

enum { POWER_STEPS = 40 };

/* u ← D⁻¹·J·D·u / ‖·‖ where D = diag(scale); returns ‖D⁻¹·J·D·u‖ for ‖u‖ = 1. */
static int power_step(nrt_rhsfn f, void *ctx, int n, double t, const double *y, const double *f0,
                      const double *scale, double *u, double *yp, double *fp, double *norm) {
  const double eps = 1e-6;
  for (int i = 0; i < n; i++) yp[i] = y[i] + eps * scale[i] * u[i];
  int st = f(ctx, t, yp, fp);
  if (st) return st;
  double s = 0;
  for (int i = 0; i < n; i++) {
    u[i] = (fp[i] - f0[i]) / (eps * scale[i]);
    s += u[i] * u[i];
  }
  *norm = sqrt(s);
  if (!isfinite(*norm)) return NRT_ENAN;
  if (*norm == 0) return NRT_OK;
  for (int i = 0; i < n; i++) u[i] /= *norm;
  return NRT_OK;
}

int nrt_fastest_mode(nrt_rhsfn f, void *ctx, int n, double t, const double *y, double atol,
                     double *work, double *rho, int *state) {
  double *f0 = work, *u = work + n, *yp = work + 2 * n, *fp = work + 3 * n, *scale = work + 4 * n;
  *rho = 0;
  *state = 0;
  if (n < 1) return NRT_OK;
  int st = f(ctx, t, y, f0);
  if (st) return st;
  double s = 0;
  for (int i = 0; i < n; i++) {
    scale[i] = fabs(y[i]) + 1e3 * (atol > 0 ? atol : 1e-9);   /* a state at 0 moves too */
    u[i] = 1 + 0.5 * sin(1.0 + i);   /* every component present, none alike */
    s += u[i] * u[i];
  }
  for (int i = 0; i < n; i++) u[i] /= sqrt(s);
  double last = 0, now = 0, est = 0;
  for (int k = 0; k < POWER_STEPS; k++) {
    last = now;
    if ((st = power_step(f, ctx, n, t, y, f0, scale, u, yp, fp, &now))) return st;
    if (now == 0) break;
    /* a complex pair turns u each step: the mean of two.  Settled to
     * 1e-3 is plenty for a limit with a factor of 3 in it, and a study's
     * many short runs should not pay 41 right-hand sides each. */
    double prev = est;
    est = sqrt(last * now);
    if (k >= 2 && fabs(est - prev) <= 1e-3 * est) break;
  }
  *rho = est;
  for (int i = 1; i < n; i++)
    if (fabs(u[i]) > fabs(u[*state])) *state = i;
  return NRT_OK;
}
