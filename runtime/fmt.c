/*
 * fmt.c — a double printed exactly as printf's "%.17g" prints it, without
 * printf's cost.
 *
 * glibc's %.17g is exact (it works with multi-precision integers) and costs
 * ~250 ns a number: a third of a fast simulation that writes its CSV.  Most
 * numbers need no multi-precision: the 17 significant digits of x = m·2^e
 * are D = round(x·10^p) for the p that puts D in [10^16, 10^17), and when
 * m·10^p (p >= 0) or m·2^e (p < 0) fits in 128 bits, D and the remainder
 * that rounds it are exact integer arithmetic.  That covers 1e-6 <= |x| <
 * 1.7e38.  Everything else (zero, subnormals, tiny or huge numbers, NaN,
 * Inf) goes to snprintf, so the output is byte for byte printf's in every
 * case; tests/unit/test_rt_fmt.c compares the two on millions of numbers.
 */
#include "nutrt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

typedef unsigned __int128 u128;

static u128 pow10_u128(int k) {   /* 10^k, k <= 38 */
  u128 r = 1;
  while (k-- > 0) r *= 10;
  return r;
}

/* D = x·10^p rounded to nearest, ties to even, for x = m·2^e; 0 when it does
 * not fit the 128-bit arithmetic (the caller falls back). */
static uint64_t scaled_digits(uint64_t m, int e, int p) {
  u128 n, q, r;
  if (p >= 0) {
    if (p > 22) return 0;            /* m·10^p must stay below 2^128 */
    n = (u128)m * pow10_u128(p);
    if (e >= 0) {
      if (e > 10) return 0;
      return (uint64_t)(n << e);     /* exact, nothing to round */
    }
    int s = -e;
    if (s >= 127) return 0;
    q = n >> s;
    r = n & (((u128)1 << s) - 1);
    u128 half = (u128)1 << (s - 1);
    if (r > half || (r == half && (q & 1))) q++;
  } else {
    if (e < 0 || e > 74 || -p > 38) return 0;   /* m·2^e below 2^127 */
    n = (u128)m << e;
    u128 d = pow10_u128(-p);
    q = n / d;
    r = n % d;
    if (2 * r > d || (2 * r == d && (q & 1))) q++;
  }
  return q >> 64 ? 0 : (uint64_t)q;
}

/* The 17 digits of |x| and its decimal exponent X (x = d.dddd·10^X); 0 when
 * the fast path does not apply. */
static int digits17(double ax, char dig[17], int *X) {
  int e;
  double f = frexp(ax, &e);              /* ax = f·2^e, f in [0.5, 1) */
  if (e < -1021) return 0;               /* subnormal or nearly */
  uint64_t m = (uint64_t)ldexp(f, 53);   /* exact: 53 bits */
  e -= 53;
  int k = (int)floor(log10(ax));
  for (int tries = 0; tries < 3; tries++) {
    uint64_t D = scaled_digits(m, e, 16 - k);
    if (D == 0) return 0;
    if (D >= 100000000000000000ull) { k++; continue; }
    if (D < 10000000000000000ull) { k--; continue; }
    if (D == 10000000000000000ull) {   /* rounded up from below 10^16?  then one digit more */
      uint64_t D1 = scaled_digits(m, e, 17 - k);
      if (D1 == 0) return 0;
      if (D1 < 100000000000000000ull) { D = D1; k--; }
    }
    for (int i = 16; i >= 0; i--, D /= 10) dig[i] = (char)('0' + D % 10);
    *X = k;
    return 1;
  }
  return 0;
}

int nrt_fmt_g17(double x, char *buf) {
  char dig[17];
  int X;
  if (!isfinite(x) || x == 0 || !digits17(fabs(x), dig, &X))
    return snprintf(buf, NRT_FMT_MAX, "%.17g", x);
  int nd = 17;
  while (nd > 1 && dig[nd - 1] == '0') nd--;   /* %g drops trailing zeros */
  char *o = buf;
  if (x < 0) *o++ = '-';
  if (X >= -4 && X < 17) {                     /* fixed notation */
    if (X < 0) {
      *o++ = '0'; *o++ = '.';
      for (int i = 0; i < -X - 1; i++) *o++ = '0';
      memcpy(o, dig, (size_t)nd); o += nd;
    } else {
      for (int i = 0; i <= X; i++) *o++ = i < nd ? dig[i] : '0';
      if (nd > X + 1) { *o++ = '.'; memcpy(o, dig + X + 1, (size_t)(nd - X - 1)); o += nd - X - 1; }
    }
  } else {                                     /* d.ddde±XX */
    *o++ = dig[0];
    if (nd > 1) { *o++ = '.'; memcpy(o, dig + 1, (size_t)(nd - 1)); o += nd - 1; }
    *o++ = 'e';
    *o++ = X < 0 ? '-' : '+';
    int ax = X < 0 ? -X : X;
    if (ax >= 100) *o++ = (char)('0' + ax / 100);
    *o++ = (char)('0' + ax / 10 % 10);
    *o++ = (char)('0' + ax % 10);
  }
  *o = 0;
  return (int)(o - buf);
}
