/* test_rt_kernels.c — runtime/kernels.c against SUNDIALS itself: the serial
 * vector's operations and the band LU that CVODE uses, computed by the
 * runtime's kernels and by SUNDIALS' own (a vector and a solver without
 * them), must agree to the last bit, in every special case N_VLinearSum
 * and N_VScale have and with the output aliasing an input; the band
 * solution must also solve A x = b. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include "check.h"
#include "kernels.h"

enum { N = 37 };
static SUNContext ctx;
static unsigned long long seed = 12345;

static double uniform(void) {   /* in (-1, 1), a fixed sequence */
  seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(seed >> 11) / (double)(1ULL << 52) - 1;
}

/* the same vectors twice: [0] with SUNDIALS' operations, [1] with the runtime's */
typedef struct Pair { N_Vector v[2]; } Pair;

static Pair pair(void) {
  Pair p;
  for (int k = 0; k < 2; k++) p.v[k] = N_VNew_Serial(N, ctx);
  nrt_nvec_fast(p.v[1]);
  for (int i = 0; i < N; i++) NV_Ith_S(p.v[0], i) = NV_Ith_S(p.v[1], i) = uniform() * (i % 5 ? 1 : 1e3);
  return p;
}

static int same(Pair p) { return memcmp(N_VGetArrayPointer(p.v[0]), N_VGetArrayPointer(p.v[1]), sizeof(double) * N) == 0; }

static void check_same(const char *name, Pair p) { check_true(name, same(p), "the runtime's kernel and SUNDIALS' differ"); }

int main(void) {
  if (SUNContext_Create(NULL, &ctx)) { printf("FAIL kernels.context: no SUNDIALS context\n"); return 1; }
  Pair x = pair(), y = pair(), z = pair();
  /* N_VLinearSum: every case SUNDIALS tells apart, into z, into x, into y */
  const double ab[][2] = {{1, 1}, {1, -1}, {-1, 1}, {1, 0.3}, {0.3, 1}, {-1, 0.7}, {0.7, -1},
                          {0.4, 0.4}, {0.4, -0.4}, {0.25, 3.5}, {-1, -1}, {2, 0}};
  int ok = 1;
  for (size_t c = 0; c < sizeof ab / sizeof ab[0]; c++)
    for (int into = 0; into < 3; into++) {
      for (int k = 0; k < 2; k++) {
        N_Vector out = into == 0 ? z.v[k] : into == 1 ? x.v[k] : y.v[k];
        N_VLinearSum(ab[c][0], x.v[k], ab[c][1], y.v[k], out);
      }
      ok &= same(x) && same(y) && same(z);
      for (int k = 0; k < 2; k++) N_VScale(1e-3, x.v[k], x.v[k]), N_VAddConst(y.v[k], 0.125, y.v[k]);
    }
  check_true("kernels.linear_sum", ok, "N_VLinearSum differs in some case");
  /* N_VScale: in place, copy, negate, general */
  const double cs[] = {1, -1, 0.3};
  ok = 1;
  for (int c = 0; c < 3; c++) {
    for (int k = 0; k < 2; k++) { N_VScale(cs[c], x.v[k], z.v[k]); N_VScale(cs[c] * 1.5, y.v[k], y.v[k]); }
    ok &= same(z) && same(y);
  }
  check_true("kernels.scale", ok, "N_VScale differs");
  for (int k = 0; k < 2; k++) N_VProd(x.v[k], y.v[k], z.v[k]);
  check_same("kernels.prod", z);
  for (int k = 0; k < 2; k++) N_VDiv(x.v[k], y.v[k], z.v[k]);
  check_same("kernels.div", z);
  for (int k = 0; k < 2; k++) N_VAbs(x.v[k], z.v[k]);
  check_same("kernels.abs", z);
  for (int k = 0; k < 2; k++) N_VInv(y.v[k], z.v[k]);
  check_same("kernels.inv", z);
  for (int k = 0; k < 2; k++) N_VConst(0.7, z.v[k]);
  check_same("kernels.const", z);
  double norm[2], mx[2], mn[2];
  for (int k = 0; k < 2; k++) {
    norm[k] = N_VWrmsNorm(x.v[k], y.v[k]);
    mx[k] = N_VMaxNorm(x.v[k]);
    mn[k] = N_VMin(x.v[k]);
  }
  check_true("kernels.wrms_norm", norm[0] == norm[1] && norm[0] > 0, "N_VWrmsNorm differs");
  check_true("kernels.max_norm_min", mx[0] == mx[1] && mn[0] == mn[1], "N_VMaxNorm or N_VMin differs");
  /* the fused operations against SUNDIALS' fallbacks (a plain serial vector has none) */
  Pair w = pair();
  ok = 1;
  for (int nvec = 1; nvec <= 4; nvec++) {
    double c[4] = {1, -0.5, 2.5, 1};
    for (int alias = 0; alias < 2; alias++) {
      for (int k = 0; k < 2; k++) {
        N_Vector X[4] = {alias ? w.v[k] : x.v[k], y.v[k], z.v[k], x.v[k]};
        N_VLinearCombination(nvec, c, X, w.v[k]);
      }
      ok &= same(w);
      c[0] = 0.75;
    }
  }
  check_true("kernels.linear_combination", ok, "N_VLinearCombination differs");
  ok = 1;
  {
    double a[3] = {0.5, -1, 1};
    for (int k = 0; k < 2; k++) {
      N_Vector Y[3] = {y.v[k], z.v[k], w.v[k]}, Z[3] = {z.v[k], z.v[k], w.v[k]};
      N_VScaleAddMulti(3, a, x.v[k], Y, Z);
    }
    ok = same(z) && same(w);
  }
  check_true("kernels.scale_add_multi", ok, "N_VScaleAddMulti differs");

  /* the band LU: a random band (ml = 2, mu = 1), diagonally weak so that it
   * pivots; SUNDIALS' solver and the runtime's, the same b */
  sunindextype ml = 2, mu = 1;
  SUNMatrix A[2];
  SUNLinearSolver S[2];
  Pair b = pair(), sol = pair();
  for (int k = 0; k < 2; k++) {
    A[k] = SUNBandMatrix(N, mu, ml, ctx);
    S[k] = SUNLinSol_Band(b.v[k], A[k], ctx);
  }
  nrt_band_fast(A[1], S[1]);
  double dense[N][N] = {{0}};
  for (int j = 0; j < N; j++)
    for (int i = j - (int)mu; i <= j + (int)ml; i++)
      if (i >= 0 && i < N) dense[i][j] = uniform() + (i == j ? 0.1 : 0);
  for (int k = 0; k < 2; k++) {
    SUNMatZero(A[k]);
    for (int j = 0; j < N; j++)
      for (int i = j - (int)mu; i <= j + (int)ml; i++)
        if (i >= 0 && i < N) SM_ELEMENT_B(A[k], i, j) = dense[i][j];
    SUNMatScaleAddI(-0.3, A[k]);   /* A = -0.3 A + I, as CVODE forms I - gamma J */
  }
  for (int j = 0; j < N; j++)
    for (int i = 0; i < N; i++) dense[i][j] = -0.3 * dense[i][j] + (i == j);
  int st[2];
  for (int k = 0; k < 2; k++) {
    st[k] = SUNLinSolSetup(S[k], A[k]);
    if (!st[k]) st[k] = SUNLinSolSolve(S[k], A[k], sol.v[k], b.v[k], 0);
  }
  check_true("kernels.band_status", st[0] == 0 && st[1] == 0, "a band solve failed");
  check_same("kernels.band_same_bits", sol);
  double res = 0;
  for (int i = 0; i < N; i++) {
    double r = -NV_Ith_S(b.v[1], i);
    for (int j = 0; j < N; j++) r += dense[i][j] * NV_Ith_S(sol.v[1], j);
    res = fmax(res, fabs(r));
  }
  check_near("kernels.band_residual", res, 0, 0, 1e-12);
  /* a copy of the factored matrix's shape (CVODE's saved Jacobian) */
  SUNMatrix B[2];
  for (int k = 0; k < 2; k++) { B[k] = SUNMatClone(A[k]); SUNMatCopy(A[k], B[k]); }
  check_true("kernels.band_copy", memcmp(SM_DATA_B(B[0]), SM_DATA_B(B[1]), sizeof(double) * (size_t)SM_LDATA_B(B[0])) == 0,
             "SUNMatCopy differs");
  /* a zero pivot: both say which column */
  for (int k = 0; k < 2; k++) {
    SUNMatZero(A[k]);
    for (int j = 0; j < N; j++) SM_ELEMENT_B(A[k], j, j) = j == 5 ? 0 : 1;
    st[k] = SUNLinSolSetup(S[k], A[k]);
  }
  check_true("kernels.band_zero_pivot", st[0] == st[1] && st[0] != 0 && SUNLinSolLastFlag(S[0]) == 6 && SUNLinSolLastFlag(S[1]) == 6,
             "the zero pivot is reported differently");
  for (int k = 0; k < 2; k++) {
    SUNLinSolFree(S[k]);
    SUNMatDestroy(A[k]);
    SUNMatDestroy(B[k]);
    N_Vector all[] = {x.v[k], y.v[k], z.v[k], w.v[k], b.v[k], sol.v[k]};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) N_VDestroy(all[i]);
  }
  SUNContext_Free(&ctx);
  CHECK_DONE();
}
