/* test_rt_lapack.c — the LAPACK module (runtime/lapack.c) against matrices
 * whose eigenvalues and solutions are known in closed form. */
#include "check.h"
#include "nutrt.h"

#include <stdlib.h>

static int by_re(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

int main(void) {
  nrt_err err = {0};
  /* companion matrix of (s+1)(s+2)(s+3) = s^3 + 6s^2 + 11s + 6: eigenvalues -1, -2, -3 */
  double a[9] = {0, 1, 0, 0, 0, 1, -6, -11, -6}, re[3], im[3];
  check_true("eigen.status", nrt_eigen(3, a, re, im, NULL, NULL, &err) == NRT_OK, err.msg);
  qsort(re, 3, sizeof *re, by_re);
  check_near("eigen.companion_-3", re[0], -3, 1e-12, 0);
  check_near("eigen.companion_-2", re[1], -2, 1e-12, 0);
  check_near("eigen.companion_-1", re[2], -1, 1e-12, 0);
  check_near("eigen.companion_real", fabs(im[0]) + fabs(im[1]) + fabs(im[2]), 0, 0, 1e-12);
  /* x'' + 0.4 x' + 4 x: -0.2 +- j sqrt(4 - 0.04), the positive imaginary part first */
  double b[4] = {0, 1, -4, -0.4}, vl[4], vr[4];
  check_true("eigen.vectors", nrt_eigen(2, b, re, im, vl, vr, &err) == NRT_OK, err.msg);
  check_near("eigen.pair_re", re[0], -0.2, 1e-13, 0);
  check_near("eigen.pair_im_first_positive", im[0], sqrt(3.96), 1e-13, 0);
  check_near("eigen.pair_im_conj", im[1], -sqrt(3.96), 1e-13, 0);
  /* A v = lambda v for the right eigenvector v = vr[:,0] + j vr[:,1] */
  double v0r = vr[0], v0i = vr[2], v1r = vr[1], v1i = vr[3];
  double rr = b[2] * v0r + b[3] * v1r - (re[0] * v1r - im[0] * v1i);
  double ri = b[2] * v0i + b[3] * v1i - (re[0] * v1i + im[0] * v1r);
  check_near("eigen.right_vector", hypot(rr, ri), 0, 0, 1e-12);
  /* (1+j) x1 + 2 x2 = 5+j, x1 - j x2 = 1 - 2j: x1 = 1, x2 = 2 (put in: (1+j) + 4, 1 - 2j) */
  double m[8] = {1, 1, 2, 0, 1, 0, 0, -1}, rhs[4] = {5, 1, 1, -2};
  check_true("zsolve.status", nrt_zsolve(2, 1, m, rhs, NULL, &err) == NRT_OK, err.msg);
  check_near("zsolve.x1_re", rhs[0], 1, 1e-14, 1e-14);
  check_near("zsolve.x1_im", rhs[1], 0, 0, 1e-14);
  check_near("zsolve.x2_re", rhs[2], 2, 1e-14, 1e-14);
  check_near("zsolve.x2_im", rhs[3], 0, 0, 1e-14);
  check_near("zsolve.a_kept", m[0] + m[1] + m[2] + m[7], 3, 0, 0);
  double s[8] = {1, 0, 2, 0, 2, 0, 4, 0}, r2[4] = {1, 0, 2, 0};
  check_true("zsolve.singular", nrt_zsolve(2, 1, s, r2, NULL, &err) == NRT_ESINGULAR, "a singular matrix must be refused");
  CHECK_DONE();
}
