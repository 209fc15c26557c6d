/* lapack.c — the dense linear algebra of the linear analysis, by LAPACK
 * (Debian's liblapack): eigenvalues and eigenvectors of a real matrix
 * (dgeev; dgeevx with each eigenvalue's error bound), least squares of
 * minimum norm (dgelsd), the left null space (dgesvd), complex linear systems (zgesv; zgbtf2 and zgbtrs for band and
 * Hessenberg matrices), the Hessenberg form (dgehrd, dorghr).  The matrices of nutrt's callers
 * are row-major; LAPACK's are column-major, so each call transposes a copy. */
#include "nutrt.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Fortran LAPACK, as liblapack exports it (complex*16 as two doubles). */
void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda, double *wr,
            double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr, double *work,
            const int *lwork, int *info);
void dgeevx_(const char *balanc, const char *jobvl, const char *jobvr, const char *sense, const int *n, double *a,
             const int *lda, double *wr, double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr,
             int *ilo, int *ihi, double *scale, double *abnrm, double *rconde, double *rcondv, double *work,
             const int *lwork, int *iwork, int *info);
void dgelsd_(const int *m, const int *n, const int *nrhs, double *a, const int *lda, double *b, const int *ldb,
             double *s, const double *rcond, int *rank, double *work, const int *lwork, int *iwork, int *info);
void dgesvd_(const char *jobu, const char *jobvt, const int *m, const int *n, double *a, const int *lda, double *s,
             double *u, const int *ldu, double *vt, const int *ldvt, double *work, const int *lwork, int *info);
void zgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv, double *b,
            const int *ldb, int *info);
void dgebal_(const char *job, const int *n, double *a, const int *lda, int *ilo, int *ihi, double *scale,
             int *info);
void dgehrd_(const int *n, const int *ilo, const int *ihi, double *a, const int *lda, double *tau, double *work,
             const int *lwork, int *info);
void dorghr_(const int *n, const int *ilo, const int *ihi, double *a, const int *lda, const double *tau,
             double *work, const int *lwork, int *info);
void zgbtf2_(const int *m, const int *n, const int *kl, const int *ku, double *ab, const int *ldab, int *ipiv,
             int *info);
void zgbtrs_(const char *trans, const int *n, const int *kl, const int *ku, const int *nrhs, const double *ab,
             const int *ldab, const int *ipiv, double *b, const int *ldb, int *info);

int nrt_eigen(int n, const double *a, double *re, double *im, double *vl, double *vr, nrt_err *err) {
  if (n <= 0) return NRT_OK;
  if (n > 46340) return nrt_fail(err, NRT_EARG, NAN, "eigenvalues of %d states: too many for a dense matrix", n);
  double *at = malloc(sizeof *at * (size_t)n * (size_t)n);
  if (!at) return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (eigenvalues of %d states)", n);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) at[(size_t)j * n + i] = a[(size_t)i * n + j];
  int lwork = -1, info = 0, one = 1;
  double query;
  const char *jl = vl ? "V" : "N", *jr = vr ? "V" : "N";
  double dummy;
  dgeev_(jl, jr, &n, at, &n, re, im, vl ? vl : &dummy, vl ? &n : &one, vr ? vr : &dummy, vr ? &n : &one,
         &query, &lwork, &info);
  lwork = info == 0 && query >= 1 ? (int)query : 4 * n;
  double *work = malloc(sizeof *work * (size_t)lwork);
  if (!work) { free(at); return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (eigenvalues of %d states)", n); }
  dgeev_(jl, jr, &n, at, &n, re, im, vl ? vl : &dummy, vl ? &n : &one, vr ? vr : &dummy, vr ? &n : &one,
         work, &lwork, &info);
  free(work);
  free(at);
  if (info < 0) return nrt_fail(err, NRT_EARG, NAN, "dgeev: argument %d is wrong", -info);
  if (info > 0) return nrt_fail(err, NRT_ENOCONV, NAN, "dgeev: the QR algorithm did not converge (%d eigenvalues left)", info);
  return NRT_OK;
}

/* The same with each eigenvalue's error bound (LAPACK Users' Guide,
 * "Error bounds for the nonsymmetric eigenproblem"): the computed lambda_k
 * is within eps ||A'|| / s_k of the exact one, A' the balanced matrix and
 * s_k the reciprocal condition number |w_k^H v_k| of unit vectors (RCONDE),
 * capped at sqrt(eps) ||A'||.  A zero eigenvalue comes out as a tiny
 * number of either sign; the bound says whether it can be told from zero. */
int nrt_eigen_bounds(int n, const double *a, double *re, double *im, double *vl, double *vr, double *bound,
                     nrt_err *err) {
  if (n <= 0) return NRT_OK;
  if (n > 46340) return nrt_fail(err, NRT_EARG, NAN, "eigenvalues of %d states: too many for a dense matrix", n);
  double *at = malloc(sizeof *at * (size_t)n * (size_t)n), *scale = malloc(sizeof *scale * (size_t)n);
  double *rconde = malloc(sizeof *rconde * (size_t)n), *rcondv = malloc(sizeof *rcondv * (size_t)n);
  double *own_l = vl ? NULL : malloc(sizeof *own_l * (size_t)n * (size_t)n);
  double *own_r = vr ? NULL : malloc(sizeof *own_r * (size_t)n * (size_t)n);
  double *work = NULL, query = 0, abnrm = 0;
  int lwork = -1, info = 0, ilo, ihi, iwork = 0;
  int st = at && scale && rconde && rcondv && (vl || own_l) && (vr || own_r) ? NRT_OK : NRT_ENOMEM;
  if (!st) {
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) at[(size_t)j * n + i] = a[(size_t)i * n + j];
    double *l = vl ? vl : own_l, *r = vr ? vr : own_r;
    dgeevx_("B", "V", "V", "E", &n, at, &n, re, im, l, &n, r, &n, &ilo, &ihi, scale, &abnrm, rconde, rcondv,
            &query, &lwork, &iwork, &info);
    lwork = info == 0 && query >= 1 ? (int)query : n * (n + 6);
    work = malloc(sizeof *work * (size_t)lwork);
    if (!work) st = NRT_ENOMEM;
    else dgeevx_("B", "V", "V", "E", &n, at, &n, re, im, l, &n, r, &n, &ilo, &ihi, scale, &abnrm, rconde, rcondv,
                 work, &lwork, &iwork, &info);
  }
  /* at most sqrt(eps) ||A'||: a far from normal A (a cascade of lags,
   * triangular, its poles exact on the diagonal) has tiny s_k and bounds
   * far above its poles, which are nevertheless no zeros; sqrt(eps) still
   * covers a double zero, which rounding moves by that much */
  for (int k = 0; k < n && !st && info == 0; k++)
    bound[k] = fmin(rconde[k] > 0 ? DBL_EPSILON * abnrm / rconde[k] : INFINITY, sqrt(DBL_EPSILON) * abnrm);
  free(at); free(scale); free(rconde); free(rcondv); free(own_l); free(own_r); free(work);
  if (st) return nrt_fail(err, st, NAN, "out of memory (eigenvalues of %d states)", n);
  if (info < 0) return nrt_fail(err, NRT_EARG, NAN, "dgeevx: argument %d is wrong", -info);
  if (info > 0) return nrt_fail(err, NRT_ENOCONV, NAN, "dgeevx: the QR algorithm did not converge (%d eigenvalues left)", info);
  return NRT_OK;
}

int nrt_lstsq(int m, int n, const double *a, double *b, double rcond, int *rank, nrt_err *err) {
  if (m <= 0 || n <= 0) { if (rank) *rank = 0; return NRT_OK; }
  int ldb = m > n ? m : n, lwork = -1, info = 0, one = 1, r = 0, liwork = 0;
  double query = 0;
  double *at = malloc(sizeof *at * (size_t)m * (size_t)n), *s = malloc(sizeof *s * (size_t)(m < n ? m : n));
  if (!at || !s) { free(at); free(s); return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (least squares of %d)", n); }
  for (int i = 0; i < m; i++)
    for (int j = 0; j < n; j++) at[(size_t)j * m + i] = a[(size_t)i * n + j];
  dgelsd_(&m, &n, &one, at, &m, b, &ldb, s, &rcond, &r, &query, &lwork, &liwork, &info);
  lwork = info == 0 && query >= 1 ? (int)query : 12 * ldb + 64 * ldb;
  if (liwork < 1) liwork = 11 * ldb + 64;
  double *work = malloc(sizeof *work * (size_t)lwork);
  int *iwork = malloc(sizeof *iwork * (size_t)liwork);
  if (work && iwork) dgelsd_(&m, &n, &one, at, &m, b, &ldb, s, &rcond, &r, work, &lwork, iwork, &info);
  int oom = !work || !iwork;
  free(at); free(s); free(work); free(iwork);
  if (oom) return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (least squares of %d)", n);
  if (info < 0) return nrt_fail(err, NRT_EARG, NAN, "dgelsd: argument %d is wrong", -info);
  if (info > 0) return nrt_fail(err, NRT_ENOCONV, NAN, "dgelsd: the SVD did not converge");
  if (rank) *rank = r;
  return NRT_OK;
}

int nrt_left_null(int n, const double *a, double rcond, double *w, int *k, nrt_err *err) {
  *k = 0;
  if (n <= 0) return NRT_OK;
  int lwork = -1, info = 0, one = 1;
  double query = 0, dummy = 0;
  double *at = malloc(sizeof *at * (size_t)n * (size_t)n), *u = malloc(sizeof *u * (size_t)n * (size_t)n);
  double *s = malloc(sizeof *s * (size_t)n);
  if (!at || !u || !s) { free(at); free(u); free(s); return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (SVD of %d)", n); }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) at[(size_t)j * n + i] = a[(size_t)i * n + j];
  dgesvd_("A", "N", &n, &n, at, &n, s, u, &n, &dummy, &one, &query, &lwork, &info);
  lwork = info == 0 && query >= 1 ? (int)query : 5 * n + 64;
  double *work = malloc(sizeof *work * (size_t)lwork);
  if (work) dgesvd_("A", "N", &n, &n, at, &n, s, u, &n, &dummy, &one, work, &lwork, &info);
  int st = !work ? nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (SVD of %d)", n)
         : info < 0 ? nrt_fail(err, NRT_EARG, NAN, "dgesvd: argument %d is wrong", -info)
         : info > 0 ? nrt_fail(err, NRT_ENOCONV, NAN, "dgesvd: the SVD did not converge") : NRT_OK;
  for (int c = 0; c < n && !st; c++)   /* s falls: the null space is the last columns of U */
    if (!(s[c] > rcond * s[0])) { memcpy(w + (size_t)*k * n, u + (size_t)c * n, sizeof *w * (size_t)n); ++*k; }
  free(at); free(u); free(s); free(work);
  return st;
}

int nrt_zsolve(int n, int nrhs, double *a, double *b, int *piv, nrt_err *err) {
  if (n <= 0 || nrhs <= 0) return NRT_OK;
  /* in place: row-major (re, im) pairs → column-major, by a transposed copy */
  double *at = malloc(sizeof *at * 2 * (size_t)n * (size_t)n);
  double *bt = malloc(sizeof *bt * 2 * (size_t)n * (size_t)nrhs);
  int *ipiv = piv ? piv : malloc(sizeof *ipiv * (size_t)n);
  if (!at || !bt || !ipiv) {
    free(at); free(bt); if (!piv) free(ipiv);
    return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (complex system of %d)", n);
  }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      at[2 * ((size_t)j * n + i)] = a[2 * ((size_t)i * n + j)];
      at[2 * ((size_t)j * n + i) + 1] = a[2 * ((size_t)i * n + j) + 1];
    }
  for (int i = 0; i < n; i++)
    for (int k = 0; k < nrhs; k++) {
      bt[2 * ((size_t)k * n + i)] = b[2 * ((size_t)i * nrhs + k)];
      bt[2 * ((size_t)k * n + i) + 1] = b[2 * ((size_t)i * nrhs + k) + 1];
    }
  int info = 0;
  zgesv_(&n, &nrhs, at, &n, ipiv, bt, &n, &info);
  if (info == 0)
    for (int i = 0; i < n; i++)
      for (int k = 0; k < nrhs; k++) {
        b[2 * ((size_t)i * nrhs + k)] = bt[2 * ((size_t)k * n + i)];
        b[2 * ((size_t)i * nrhs + k) + 1] = bt[2 * ((size_t)k * n + i) + 1];
      }
  free(at); free(bt); if (!piv) free(ipiv);
  if (info < 0) return nrt_fail(err, NRT_EARG, NAN, "zgesv: argument %d is wrong", -info);
  if (info > 0) return nrt_fail(err, NRT_ESINGULAR, NAN, "singular complex matrix (pivot %d is zero)", info - 1);
  return NRT_OK;
}

/* ab in LAPACK's band layout, factorised in place by zgbtf2, the unblocked
 * factorisation: O(n kl (kl + ku)), which for a Hessenberg matrix (kl = 1)
 * is O(n^2) (zgbsv's blocked one spends O(n ku nb) there); then zgbtrs. */
int nrt_zsolve_band(int n, int kl, int ku, int nrhs, double *ab, double *b, nrt_err *err) {
  if (n <= 0 || nrhs <= 0) return NRT_OK;
  int ldab = 2 * kl + ku + 1;
  double *bt = malloc(sizeof *bt * 2 * (size_t)n * (size_t)nrhs);
  int *ipiv = malloc(sizeof *ipiv * (size_t)n);
  if (!bt || !ipiv) {
    free(bt); free(ipiv);
    return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (band complex system of %d)", n);
  }
  for (int i = 0; i < n; i++)
    for (int k = 0; k < nrhs; k++) {
      bt[2 * ((size_t)k * n + i)] = b[2 * ((size_t)i * nrhs + k)];
      bt[2 * ((size_t)k * n + i) + 1] = b[2 * ((size_t)i * nrhs + k) + 1];
    }
  int info = 0;
  zgbtf2_(&n, &n, &kl, &ku, ab, &ldab, ipiv, &info);
  if (info == 0) zgbtrs_("N", &n, &kl, &ku, &nrhs, ab, &ldab, ipiv, bt, &n, &info);
  if (info == 0)
    for (int i = 0; i < n; i++)
      for (int k = 0; k < nrhs; k++) {
        b[2 * ((size_t)i * nrhs + k)] = bt[2 * ((size_t)k * n + i)];
        b[2 * ((size_t)i * nrhs + k) + 1] = bt[2 * ((size_t)k * n + i) + 1];
      }
  free(bt); free(ipiv);
  if (info < 0) return nrt_fail(err, NRT_EARG, NAN, "zgbtf2/zgbtrs: argument %d is wrong", -info);
  if (info > 0) return nrt_fail(err, NRT_ESINGULAR, NAN, "singular complex matrix (pivot %d is zero)", info - 1);
  return NRT_OK;
}

/* A = Q H Q^T with H upper Hessenberg and Q orthogonal (dgehrd, dorghr);
 * a and q row-major, h column-major (the frequencies read it by columns). */
int nrt_hessenberg(int n, const double *a, double *h, double *q, double *scale, nrt_err *err) {
  if (n <= 0) return NRT_OK;
  double *at = malloc(sizeof *at * (size_t)n * (size_t)n), *tau = malloc(sizeof *tau * (size_t)n);
  if (!at || !tau) { free(at); free(tau); return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (Hessenberg form of %d)", n); }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) at[(size_t)j * n + i] = a[(size_t)i * n + j];
  int one = 1, info = 0, lwork = -1, ilo = 1, ihi = n;
  if (scale) dgebal_("S", &n, at, &n, &ilo, &ihi, scale, &info);   /* D^-1 A D, powers of 2: exact */
  if (info) { free(at); free(tau); return nrt_fail(err, NRT_EARG, NAN, "dgebal: argument %d is wrong", -info); }
  double query = 0;
  dgehrd_(&n, &one, &n, at, &n, tau, &query, &lwork, &info);
  lwork = info == 0 && query >= n ? (int)query : 64 * n;
  double *work = malloc(sizeof *work * (size_t)lwork);
  if (!work) { free(at); free(tau); return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (Hessenberg form of %d)", n); }
  dgehrd_(&n, &one, &n, at, &n, tau, work, &lwork, &info);
  if (info == 0) {
    for (size_t k = 0; k < (size_t)n * n; k++) {   /* H: on and above the first subdiagonal */
      size_t i = k % (size_t)n, j = k / (size_t)n;
      h[k] = i <= j + 1 ? at[k] : 0;
    }
    dorghr_(&n, &one, &n, at, &n, tau, work, &lwork, &info);
  }
  if (info == 0)
    for (int i = 0; i < n; i++)
      for (int j = 0; j < n; j++) q[(size_t)i * n + j] = at[(size_t)j * n + i];
  free(work); free(at); free(tau);
  return info ? nrt_fail(err, NRT_EARG, NAN, "dgehrd/dorghr: argument %d is wrong", -info) : NRT_OK;
}
