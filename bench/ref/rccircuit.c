/* bench/ref/rccircuit.c — the SciMLBenchmarks RC circuit (bench/gen.sh
 * rccircuit N) in closed form, as the reference of its simulations.
 *
 * With w_k = v_k/k the circuit is w' = -M w + e_1 u(t), u = sin(2 pi 10 t),
 * M symmetric tridiagonal: M_kk = k^2 (2k + 1) (N^3 for k = N), M_k,k+1 =
 * -k (k + 1)^2 (C^-1/2 of the conductance matrix, C^-1/2).  In the eigenbasis
 * M = Q L Q^T each mode z_j = (Q^T w)_j is a scalar linear ODE with a sine
 * forcing g_j sin(wt), g_j = Q_1j, solved exactly:
 *   z_j(t) = (z_j(0) + g w/(l^2 + w^2)) e^(-l t) + g (l sin wt - w cos wt)/(l^2 + w^2).
 * The eigenpairs by LAPACK's dstev (implicit QL/QR) and, as a check of their
 * accuracy, dstevr (MRRR, another algorithm): the program prints both
 * solutions' largest difference.
 *   cc -O2 bench/ref/rccircuit.c -llapack -lm -o rcref && ./rcref N T [k...]
 *   → "w[k] value" at t = T for each k (default 1 and N), and the check. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void dstev_(const char *jobz, const int *n, double *d, double *e, double *z, const int *ldz, double *work, int *info);
void dstevr_(const char *jobz, const char *range, const int *n, double *d, double *e, const double *vl,
             const double *vu, const int *il, const int *iu, const double *abstol, int *m, double *w, double *z,
             const int *ldz, int *isuppz, double *work, const int *lwork, int *iwork, const int *liwork, int *info);

static void matrix(int n, double *d, double *e) {
  for (int k = 1; k <= n; k++) {
    d[k - 1] = k < n ? (double)k * k * (2.0 * k + 1) : (double)n * n * n;
    if (k < n) e[k - 1] = -(double)k * (k + 1.0) * (k + 1.0);
  }
}

/* w(t) from eigenvalues l and eigenvectors z (column j at z + j*n) */
static void solve(int n, const double *l, const double *z, double t, double *w) {
  const double om = 2 * 3.141592653589793 * 10;
  double *c = calloc((size_t)n, sizeof *c);
  for (int j = 0; j < n; j++) {
    const double *q = z + (size_t)j * n;
    double z0 = 0;   /* w(0) = 1 everywhere */
    for (int k = 0; k < n; k++) z0 += q[k];
    double g = q[0], lj = l[j], den = lj * lj + om * om;
    c[j] = (z0 + g * om / den) * exp(-lj * t) + g * (lj * sin(om * t) - om * cos(om * t)) / den;
  }
  for (int k = 0; k < n; k++) {
    double s = 0;
    for (int j = 0; j < n; j++) s += z[(size_t)j * n + k] * c[j];
    w[k] = s;
  }
  free(c);
}

int main(int argc, char **argv) {
  int n = argc > 1 ? atoi(argv[1]) : 1000;
  double t = argc > 2 ? atof(argv[2]) : 10;
  double *d = malloc(sizeof *d * n), *e = malloc(sizeof *e * n), *z = malloc(sizeof *z * (size_t)n * n);
  double *work = malloc(sizeof *work * (size_t)(20 * n + 2)), *w1 = malloc(sizeof *w1 * n), *w2 = malloc(sizeof *w2 * n);
  int info, ldz = n;
  matrix(n, d, e);
  dstev_("V", &n, d, e, z, &ldz, work, &info);
  if (info) { fprintf(stderr, "rccircuit: dstev info %d\n", info); return 1; }
  solve(n, d, z, t, w1);
  /* the check: MRRR */
  double *l = malloc(sizeof *l * n), vl = 0, vu = 0, tol = 0;
  int il = 1, iu = n, m, *isuppz = malloc(sizeof *isuppz * 2 * n), lwork = 20 * n, liwork = 10 * n;
  int *iwork = malloc(sizeof *iwork * (size_t)liwork);
  matrix(n, d, e);
  dstevr_("V", "A", &n, d, e, &vl, &vu, &il, &iu, &tol, &m, l, z, &ldz, isuppz, work, &lwork, iwork, &liwork, &info);
  if (info || m != n) { fprintf(stderr, "rccircuit: dstevr info %d\n", info); return 1; }
  solve(n, l, z, t, w2);
  double diff = 0, big = 0;
  for (int k = 0; k < n; k++) { diff = fmax(diff, fabs(w1[k] - w2[k])); big = fmax(big, fabs(w1[k])); }
  if (argc > 3)
    for (int i = 3; i < argc; i++) { int k = atoi(argv[i]); if (k >= 1 && k <= n) printf("w[%d] %.17g\n", k, w1[k - 1]); }
  else printf("w[1] %.17g\nw[%d] %.17g\n", w1[0], n, w1[n - 1]);
  printf("check: dstev and dstevr differ by %.3g at most (largest |w| %.3g)\n", diff, big);
  return 0;
}
