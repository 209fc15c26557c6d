/* err.c — failure reports, status and method names. */
#include <stdarg.h>
#include <string.h>

#include "nutrt.h"

int nrt_fail(nrt_err *err, int status, double t, const char *fmt, ...) {
  if (!err) return status;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err->msg, sizeof err->msg, fmt, ap);
  va_end(ap);
  err->status = status;
  err->t = t;
  return status;
}

const char *nrt_status_name(int status) {
  switch (status) {
  case NRT_OK: return "ok";
  case NRT_ENOCONV: return "did not converge";
  case NRT_ESINGULAR: return "singular matrix";
  case NRT_ENAN: return "NaN or Inf produced";
  case NRT_ESTEP: return "step size failure";
  case NRT_EUSER: return "callback failed";
  case NRT_EIO: return "input/output error";
  case NRT_EARG: return "bad argument";
  case NRT_ESUNDIALS: return "SUNDIALS/NLopt failure";
  case NRT_ENOMEM: return "out of memory";
  case NRT_ESIGNAL: return "stopped by a signal";
  }
  return "unknown status";
}

/* Indexed by the NRT_RK4 ... NRT_TWOLEVEL and NRT_LS_* constants. */
static const char *const method_names[] = {"rk4", "dopri5", "cvode", "twolevel"};
static const char *const linsol_names[] = {"auto", "dense", "band", "sparse"};
#define COUNT(a) ((int)(sizeof a / sizeof a[0]))

static int name_index(const char *const *names, int n, const char *name) {
  if (!name) return -1;
  for (int i = 0; i < n; i++)
    if (strcmp(name, names[i]) == 0) return i;
  return -1;
}

const char *nrt_method_name(int method) {
  return method < 0 || method >= COUNT(method_names) ? "unknown" : method_names[method];
}

int nrt_method_parse(const char *name) { return name_index(method_names, COUNT(method_names), name); }

const char *nrt_linsol_name(int linsol) {
  return linsol < 0 || linsol >= COUNT(linsol_names) ? "unknown" : linsol_names[linsol];
}

int nrt_linsol_parse(const char *name) { return name_index(linsol_names, COUNT(linsol_names), name); }
