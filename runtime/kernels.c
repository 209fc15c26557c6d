/* kernels.c — SUNDIALS' inner loops compiled with the runtime: the serial
 * N_Vector's arithmetic, the band matrix's operations and its LU.
 *
 * Debian's SUNDIALS 6.4 is built without optimisation (-O0: every loop
 * index and pointer goes through the stack), so that on the RC ladder at
 * n = 1000 CVODE spent 42 % of its instructions in N_VLinearSum, 10 % in
 * the norms and 18 % in the band LU (callgrind, docs/performance.md).
 * nrt_nvec_fast puts these kernels into a serial vector's table of
 * operations, as SUNDIALS lets any vector implementation do; N_VClone
 * copies the table, so every vector CVODE makes from it uses them.  Each computes what SUNDIALS' serial
 * vector computes, operation for operation (the same special cases of
 * N_VLinearSum, the same order of the sums), so the results are the same
 * to the last bit; the fused operations do what SUNDIALS' generic
 * fallbacks do when a vector has none (N_VScale, then N_VLinearSum per
 * term), in one call. */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include "kernels.h"

#define LEN(v) NV_LENGTH_S(v)
#define DATA(v) NV_DATA_S(v)

/* y += a*x (SUNDIALS' axpy, with its cases a = 1 and a = -1) */
static void axpy(double a, N_Vector x, N_Vector y) {
  sunindextype n = LEN(x);
  const double *xd = DATA(x);
  double *yd = DATA(y);
  if (a == 1) for (sunindextype i = 0; i < n; i++) yd[i] += xd[i];
  else if (a == -1) for (sunindextype i = 0; i < n; i++) yd[i] -= xd[i];
  else for (sunindextype i = 0; i < n; i++) yd[i] += a * xd[i];
}

static void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  if (b == 1 && z == y) { axpy(a, x, y); return; }
  if (a == 1 && z == x) { axpy(b, y, x); return; }
  sunindextype n = LEN(x);
  const double *xd = DATA(x), *yd = DATA(y);
  double *zd = DATA(z);
  if (a == 1 && b == 1) { for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] + yd[i]; return; }
  if (a == 1 && b == -1) { for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] - yd[i]; return; }
  if (a == -1 && b == 1) { for (sunindextype i = 0; i < n; i++) zd[i] = yd[i] - xd[i]; return; }
  if (a == 1 || b == 1) {   /* c*v1 + v2 */
    double c = a == 1 ? b : a;
    const double *v1 = a == 1 ? yd : xd, *v2 = a == 1 ? xd : yd;
    for (sunindextype i = 0; i < n; i++) zd[i] = (c * v1[i]) + v2[i];
    return;
  }
  if (a == -1 || b == -1) {   /* c*v1 - v2 */
    double c = a == -1 ? b : a;
    const double *v1 = a == -1 ? yd : xd, *v2 = a == -1 ? xd : yd;
    for (sunindextype i = 0; i < n; i++) zd[i] = (c * v1[i]) - v2[i];
    return;
  }
  if (a == b) { for (sunindextype i = 0; i < n; i++) zd[i] = a * (xd[i] + yd[i]); return; }
  if (a == -b) { for (sunindextype i = 0; i < n; i++) zd[i] = a * (xd[i] - yd[i]); return; }
  for (sunindextype i = 0; i < n; i++) zd[i] = (a * xd[i]) + (b * yd[i]);
}

static void constant(double c, N_Vector z) {
  double *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(z); i < n; i++) zd[i] = c;
}

static void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = DATA(x), *yd = DATA(y);
  double *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++) zd[i] = xd[i] * yd[i];
}

static void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = DATA(x), *yd = DATA(y);
  double *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++) zd[i] = xd[i] / yd[i];
}

static void scale(double c, N_Vector x, N_Vector z) {
  const double *xd = DATA(x);
  double *zd = DATA(z);
  sunindextype n = LEN(x);
  if (z == x) for (sunindextype i = 0; i < n; i++) zd[i] *= c;
  else if (c == 1) for (sunindextype i = 0; i < n; i++) zd[i] = xd[i];
  else if (c == -1) for (sunindextype i = 0; i < n; i++) zd[i] = -xd[i];
  else for (sunindextype i = 0; i < n; i++) zd[i] = c * xd[i];
}

static void absolute(N_Vector x, N_Vector z) {
  const double *xd = DATA(x);
  double *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++) zd[i] = fabs(xd[i]);
}

static void inverse(N_Vector x, N_Vector z) {
  const double *xd = DATA(x);
  double *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++) zd[i] = 1.0 / xd[i];
}

static void add_const(N_Vector x, double b, N_Vector z) {
  const double *xd = DATA(x);
  double *zd = DATA(z);
  for (sunindextype i = 0, n = LEN(x); i < n; i++) zd[i] = xd[i] + b;
}

static double max_norm(N_Vector x) {
  const double *xd = DATA(x);
  double max = 0;
  for (sunindextype i = 0, n = LEN(x); i < n; i++)
    if (fabs(xd[i]) > max) max = fabs(xd[i]);
  return max;
}

/* sum of (x_i w_i)^2, in index order */
static double wsqr_sum(N_Vector x, N_Vector w) {
  const double *xd = DATA(x), *wd = DATA(w);
  double sum = 0;
  for (sunindextype i = 0, n = LEN(x); i < n; i++) {
    double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

static double wrms_norm(N_Vector x, N_Vector w) { return sqrt(wsqr_sum(x, w) / (double)LEN(x)); }

static double minimum(N_Vector x) {
  const double *xd = DATA(x);
  double min = xd[0];
  for (sunindextype i = 1, n = LEN(x); i < n; i++)
    if (xd[i] < min) min = xd[i];
  return min;
}

/* z = c0 X0 + c1 X1 + ..., as N_VScale then N_VLinearSum(ci, Xi, 1, z, z) */
static int linear_combination(int nvec, double *c, N_Vector *X, N_Vector z) {
  scale(c[0], X[0], z);
  for (int i = 1; i < nvec; i++) linear_sum(c[i], X[i], 1, z, z);
  return 0;
}

/* Z_i = a_i x + Y_i, as N_VLinearSum(ai, x, 1, Yi, Zi) */
static int scale_add_multi(int nvec, double *a, N_Vector x, N_Vector *Y, N_Vector *Z) {
  for (int i = 0; i < nvec; i++) linear_sum(a[i], x, 1, Y[i], Z[i]);
  return 0;
}

void nrt_nvec_fast(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = quotient;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = add_const;
  o->nvmaxnorm = max_norm;
  o->nvmaxnormlocal = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvmin = minimum;
  o->nvminlocal = minimum;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
}

/* ---- the band matrix and its LU ----
 * SUNDIALS' band storage: column j at cols[j], element (i, j) at
 * cols[j][i - j + smu], smu = mu + ml stored upper diagonals (the LU's
 * fill-in).  The same operations in the same order as SUNDIALS' band
 * routines (partial pivoting, multipliers -a(i,k)/a(k,k)), so the same bits. */

static int band_zero(SUNMatrix A) {
  memset(SM_DATA_B(A), 0, sizeof(double) * (size_t)SM_LDATA_B(A));
  return 0;
}

/* B = A where both have the same shape (otherwise SUNDIALS' own, which
 * widens B) */
static int band_copy(SUNMatrix A, SUNMatrix B) {
  if (SM_COLUMNS_B(A) != SM_COLUMNS_B(B) || SM_UBAND_B(A) != SM_UBAND_B(B) || SM_LBAND_B(A) != SM_LBAND_B(B) ||
      SM_SUBAND_B(A) != SM_SUBAND_B(B))
    return SUNMatCopy_Band(A, B);
  band_zero(B);
  sunindextype mu = SM_UBAND_B(A), ml = SM_LBAND_B(A);
  for (sunindextype j = 0; j < SM_COLUMNS_B(A); j++)
    memcpy(SM_COLUMN_B(B, j) - mu, SM_COLUMN_B(A, j) - mu, sizeof(double) * (size_t)(mu + ml + 1));
  return 0;
}

/* A = c A + I */
static int band_scale_add_identity(double c, SUNMatrix A) {
  sunindextype mu = SM_UBAND_B(A), ml = SM_LBAND_B(A);
  for (sunindextype j = 0; j < SM_COLUMNS_B(A); j++) {
    double *col = SM_COLUMN_B(A, j);
    for (sunindextype i = -mu; i <= ml; i++) col[i] *= c;
    col[0] += 1;
  }
  return 0;
}

/* LU of the band in place, pivots p; 0, or k + 1 for a zero pivot in column k */
static sunindextype band_factor(double **a, sunindextype n, sunindextype mu, sunindextype ml, sunindextype smu,
                                sunindextype *p) {
  for (sunindextype c = 0; c < n; c++)   /* the fill-in rows start at zero */
    for (sunindextype r = 0; r < smu - mu; r++) a[c][r] = 0;
  for (sunindextype k = 0; k < n - 1; k++) {
    double *col = a[k], *diag = col + smu;
    sunindextype last = n - 1 < k + ml ? n - 1 : k + ml, l = k;
    double max = fabs(*diag);
    for (sunindextype i = k + 1; i <= last; i++)
      if (fabs(diag[i - k]) > max) { l = i; max = fabs(diag[i - k]); }
    p[k] = l;
    sunindextype sl = l - k + smu;
    if (col[sl] == 0) return k + 1;
    bool swap = l != k;
    if (swap) { double t = col[sl]; col[sl] = *diag; *diag = t; }
    double mult = -1.0 / *diag;
    for (sunindextype i = k + 1; i <= last; i++) diag[i - k] *= mult;
    sunindextype last_col = k + smu < n - 1 ? k + smu : n - 1;
    for (sunindextype j = k + 1; j <= last_col; j++) {
      double *cj = a[j], akj = cj[l - j + smu];
      if (swap) { cj[l - j + smu] = cj[k - j + smu]; cj[k - j + smu] = akj; }
      if (akj != 0) {
        double *below = cj + (k + 1 - j + smu);
        for (sunindextype i = k + 1; i <= last; i++) below[i - k - 1] += akj * diag[i - k];
      }
    }
  }
  p[n - 1] = n - 1;
  return a[n - 1][smu] == 0 ? n : 0;
}

/* b = (LU)^-1 b */
static void band_back(double **a, sunindextype n, sunindextype smu, sunindextype ml, const sunindextype *p, double *b) {
  for (sunindextype k = 0; k < n - 1; k++) {
    sunindextype l = p[k], last = n - 1 < k + ml ? n - 1 : k + ml;
    double mult = b[l];
    if (l != k) { b[l] = b[k]; b[k] = mult; }
    const double *diag = a[k] + smu;
    for (sunindextype i = k + 1; i <= last; i++) b[i] += mult * diag[i - k];
  }
  for (sunindextype k = n - 1; k >= 0; k--) {
    const double *diag = a[k] + smu;
    sunindextype first = k - smu > 0 ? k - smu : 0;
    b[k] /= *diag;
    double mult = -b[k];
    for (sunindextype i = first; i <= k - 1; i++) b[i] += mult * diag[i - k];
  }
}

/* SUNLinSol_Band's setup and solve, as it does them */
static int band_setup(SUNLinearSolver S, SUNMatrix A) {
  SUNLinearSolverContent_Band c = S->content;
  if (SM_SUBAND_B(A) < SM_UBAND_B(A) + SM_LBAND_B(A)) return c->last_flag = SUNLS_ILL_INPUT;
  c->last_flag = band_factor(SM_COLS_B(A), SM_COLUMNS_B(A), SM_UBAND_B(A), SM_LBAND_B(A), SM_SUBAND_B(A), c->pivots);
  return c->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int band_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, double tol) {
  (void)tol;
  SUNLinearSolverContent_Band c = S->content;
  N_VScale(1, b, x);
  band_back(SM_COLS_B(A), SM_COLUMNS_B(A), SM_SUBAND_B(A), SM_LBAND_B(A), c->pivots, N_VGetArrayPointer(x));
  c->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

void nrt_band_fast(SUNMatrix A, SUNLinearSolver S) {
  A->ops->zero = band_zero;
  A->ops->copy = band_copy;
  A->ops->scaleaddi = band_scale_add_identity;
  S->ops->setup = band_setup;
  S->ops->solve = band_solve;
}
