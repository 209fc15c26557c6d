/* nrt_fmt_g17 against glibc's printf("%.17g"), the reference: byte for byte
 * on random bit patterns (every class of double), on numbers spread over
 * the magnitudes models produce, and on exact ties at the 18th digit,
 * where rounding must go to even as printf's does. */
#include "check.h"
#include "nutrt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint64_t next(void) {   /* xorshift64* */
  rng ^= rng >> 12; rng ^= rng << 25; rng ^= rng >> 27;
  return rng * 2685821657736338717ull;
}

static long mismatches;
static char first_bad[200];

static void compare(double x) {
  char want[64], got[NRT_FMT_MAX];
  snprintf(want, sizeof want, "%.17g", x);
  int n = nrt_fmt_g17(x, got);
  if (strcmp(want, got) != 0 || n != (int)strlen(want)) {
    if (!mismatches++) snprintf(first_bad, sizeof first_bad, "%a: printf %s, nrt_fmt_g17 %s", x, want, got);
  }
}

int main(void) {
  long count = 0;
  for (int i = 0; i < 300000; i++, count++) {   /* any bit pattern */
    uint64_t b = next();
    double x;
    memcpy(&x, &b, sizeof x);
    compare(x);
  }
  for (int i = 0; i < 600000; i++, count++) {   /* 1e-12 .. 1e20, both signs */
    double u = (double)(next() >> 11) / 9007199254740992.0;
    double x = pow(10, -12 + 32 * u);
    compare(i & 1 ? -x : x);
  }
  /* ties: odd·2^-17 in [1, 10) has 18 significant digits, the last a 5 */
  for (uint64_t j = (1u << 17) + 1; j < 10u << 17; j += 2, count++) compare(ldexp((double)j, -17));
  for (uint64_t j = (10u << 16) + 1; j < 20u << 16; j += 2, count++) compare(ldexp((double)j, -16));
  /* the edges of fixed and exponent notation, integers, powers of ten */
  const double edge[] = {1e-5, 9.9999999999999991e-5, 1e-4, 0.1, 1, 10, 123, 1e16, 1e17, 99999999999999999.0,
                         12345678901234567.0, 1.7e38, 1.8e38, 1e300, 5e-324, 2.2250738585072014e-308, 0.0, -0.0,
                         INFINITY, -INFINITY, NAN, 0.30000000000000004, 2.5, 1e22, 1e23, 9007199254740993.0};
  for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++, count++) { compare(edge[i]); compare(-edge[i]); }
  for (int k = -30; k <= 40; k++, count++) { compare(pow(10, k)); compare(nextafter(pow(10, k), 0)); }
  char why[300];
  snprintf(why, sizeof why, "%ld of %ld numbers differ from printf, first %s", mismatches, count, first_bad);
  check_true("fmt.g17_equals_printf", mismatches == 0, why);
  printf("fmt: %ld numbers compared with printf's %%.17g\n", count);
  CHECK_DONE();
}
