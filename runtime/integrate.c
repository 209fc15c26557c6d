/* integrate.c — nrt_integrate, the one door to the integrators: the
 * options defaulted and checked, then our own RK4 and Dormand–Prince
 * (ode.c) or SUNDIALS CVODE (cvode.c).  The two-level method runs
 * subsystems and has its own door (nrt_twolevel, twolevel.c). */
#include <math.h>

#include "nutrt.h"

static int check_opts(const nrt_ivp_opts *o, int n, const double *y, nrt_err *err) {
  if (n < 0) return nrt_fail(err, NRT_EARG, NAN, "negative number of states %d", n);
  if (!isfinite(o->t0) || !isfinite(o->t1) || o->t1 < o->t0)
    return nrt_fail(err, NRT_EARG, NAN, "bad time span [%g, %g]", o->t0, o->t1);
  if (!(o->dt > 0) || !isfinite(o->dt))
    return nrt_fail(err, NRT_EARG, NAN, "the step / output interval dt = %g is not positive",
                    o->dt);
  if ((o->t1 - o->t0) / o->dt > 1e15)
    return nrt_fail(err, NRT_EARG, NAN, "dt = %g gives too many output rows", o->dt);
  if (o->nroots > 0 && !o->roots)
    return nrt_fail(err, NRT_EARG, NAN, "%d event functions but no roots callback", o->nroots);
  if (o->ntstops > 0 && !o->tstops)
    return nrt_fail(err, NRT_EARG, NAN, "%d tstops but no array", o->ntstops);
  int bad = nrt_first_nonfinite(n, y);
  if (bad >= 0)
    return nrt_fail(err, NRT_ENAN, o->t0, "initial state y[%d] is %g", bad, y[bad]);
  return NRT_OK;
}

static nrt_ivp_opts with_defaults(const nrt_ivp_opts *opts) {
  nrt_ivp_opts o = *opts;
  if (!(o.rtol > 0)) o.rtol = 1e-6;
  if (!(o.atol > 0)) o.atol = 1e-9;
  if (o.max_steps <= 0) o.max_steps = 100000000L;
  if (o.nroots < 0) o.nroots = 0;
  if (o.ntstops < 0) o.ntstops = 0;
  return o;
}

int nrt_integrate(const nrt_ivp_opts *opts, nrt_rhsfn rhsfn, nrt_outfn out, void *ctx, int n,
                  double *y, nrt_ivp_stats *stats, nrt_err *err) {
  nrt_ivp_opts o = with_defaults(opts);
  int st = check_opts(&o, n, y, err);
  if (st) return st;
  switch (o.method) {
  case NRT_RK4:
  case NRT_DOPRI5: break;
  case NRT_CVODE:
    if (n > 0) return nrt_cvode_integrate(&o, rhsfn, out, ctx, n, y, stats, err);
    break;   /* nothing to integrate: the grid walk of rk4_run */
  case NRT_TWOLEVEL:
    return nrt_fail(err, NRT_EARG, NAN,
                    "the two-level method runs subsystems (nrt_twolevel), not nrt_integrate");
  default: return nrt_fail(err, NRT_EARG, NAN, "unknown integration method %d", o.method);
  }
  return nrt_ode_integrate(&o, rhsfn, out, ctx, n, y, stats, err);
}
