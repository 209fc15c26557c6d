/* check.h — the few assertions unit tests use.  Each prints one line,
 * "PASS name" or "FAIL name: why", which tests/run.sh counts. */
#ifndef CHECK_H
#define CHECK_H
#include <math.h>
#include <stdio.h>
#include <string.h>

static int check_failures;

/* |actual - expected| <= rtol*|expected| + atol */
static inline int check_near(const char *name, double actual, double expected,
                             double rtol, double atol) {
  double err = fabs(actual - expected);
  int ok = err <= rtol * fabs(expected) + atol && !isnan(actual);
  if (ok) printf("PASS %s\n", name);
  else { printf("FAIL %s: got %.17g, want %.17g (err %.3g)\n", name, actual, expected, err); check_failures++; }
  return ok;
}

static inline int check_true(const char *name, int cond, const char *why) {
  if (cond) printf("PASS %s\n", name);
  else { printf("FAIL %s: %s\n", name, why); check_failures++; }
  return cond;
}

static inline int check_str(const char *name, const char *got, const char *want) {
  int ok = got && strcmp(got, want) == 0;
  if (ok) printf("PASS %s\n", name);
  else { printf("FAIL %s: got '%s', want '%s'\n", name, got ? got : "(null)", want); check_failures++; }
  return ok;
}

#define CHECK_DONE() return check_failures ? 1 : 0
#endif
