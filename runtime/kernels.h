/* kernels.h — inside the runtime: SUNDIALS' inner loops compiled with the
 * runtime (kernels.c), for cvode.c: the same results, bit for bit. */
#ifndef NRT_KERNELS_H
#define NRT_KERNELS_H

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

/* Put the runtime's kernels into v's operations (before CVODE clones it). */
void nrt_nvec_fast(N_Vector v);
/* The same for a band matrix A (SUNBandMatrix) and its SUNLinSol_Band S. */
void nrt_band_fast(SUNMatrix A, SUNLinearSolver S);

#endif
