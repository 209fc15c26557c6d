/* la.c — dense LU with partial pivoting (row-major n×n). */
#include <float.h>
#include <math.h>

#include "nutrt.h"

/* Largest |a_ij| in column j: the yardstick a pivot is measured against, so
 * that a column of pressures (1e7) and one of flows (1e-4) are each judged
 * in their own units. */
static double column_scale(int n, const double *a, int j) {
  double s = 0;
  for (int i = 0; i < n; i++) s = fmax(s, fabs(a[i * n + j]));
  return s;
}

static void swap_rows(int n, double *a, int r1, int r2) {
  if (r1 == r2) return;
  for (int j = 0; j < n; j++) {
    double tmp = a[r1 * n + j];
    a[r1 * n + j] = a[r2 * n + j];
    a[r2 * n + j] = tmp;
  }
}

/* Row of the largest |a_ik| for i >= k. */
static int pivot_row(int n, const double *a, int k) {
  int best = k;
  for (int i = k + 1; i < n; i++)
    if (fabs(a[i * n + k]) > fabs(a[best * n + k])) best = i;
  return best;
}

/* On NRT_ESINGULAR, piv[0] holds the column whose pivot vanished (see nutrt.h). */
int nrt_lu_factor(int n, double *a, int *piv) {
  for (int k = 0; k < n; k++) {
    /* The whole column as it stands (its U part above, the rest below): a
     * pivot that elimination has cancelled down to rounding noise of that
     * size means the column depends on the previous ones. */
    double scale = column_scale(n, a, k);
    int p = pivot_row(n, a, k);
    piv[k] = p;
    swap_rows(n, a, k, p);
    double pivot = a[k * n + k];
    if (scale == 0 || !(fabs(pivot) > 4 * n * DBL_EPSILON * scale)) {
      piv[0] = k;
      return NRT_ESINGULAR;
    }
    for (int i = k + 1; i < n; i++) {
      double m = a[i * n + k] / pivot;
      a[i * n + k] = m;
      if (m == 0) continue;
      for (int j = k + 1; j < n; j++) a[i * n + j] -= m * a[k * n + j];
    }
  }
  return NRT_OK;
}

void nrt_lu_solve(int n, const double *lu, const int *piv, double *b) {
  for (int k = 0; k < n; k++) {
    double tmp = b[k];
    b[k] = b[piv[k]];
    b[piv[k]] = tmp;
  }
  for (int i = 1; i < n; i++)          /* L y = P b, unit diagonal */
    for (int j = 0; j < i; j++) b[i] -= lu[i * n + j] * b[j];
  for (int i = n - 1; i >= 0; i--) {   /* U x = y */
    for (int j = i + 1; j < n; j++) b[i] -= lu[i * n + j] * b[j];
    b[i] /= lu[i * n + i];
  }
}
