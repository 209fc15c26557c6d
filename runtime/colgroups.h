/* colgroups.h — inside the runtime: the columns of a sparse structure in
 * groups that share no row (Curtis–Powell–Reid), so that a finite-difference
 * Jacobian costs one function evaluation per group, not per column.  Used by
 * sparse.c and kinsol.c (big loops), cvode.c (sparse d(ydot)/dy) and
 * linear.c (the columns of [A; C]); colgroups.c. */
#ifndef NRT_COLGROUPS_H
#define NRT_COLGROUPS_H

#include "nutrt.h"

typedef struct nrt_colgroups {
  int ngroups;
  int *start;   /* group g: cols[start[g] .. start[g+1]) */
  int *cols;
} nrt_colgroups;

int nrt_colgroups_make(const nrt_sparsity *S, nrt_colgroups *g);   /* NRT_OK or NRT_ENOMEM */
/* The same for a structure of S->n columns whose rows run to nrows (not S->n):
 * a rectangular one, [A; C] of a linear model. */
int nrt_colgroups_rows(const nrt_sparsity *S, int nrows, nrt_colgroups *g);
void nrt_colgroups_free(nrt_colgroups *g);

/* The Jacobian of f at x (f0 = f(x)) into Ax, in S's order, by one
 * evaluation per group: the columns j of a group are stepped together by
 * sqrt(eps) * max(|x_j|, scale_j).  xt and ft are work vectors of n
 * (xt must be the vector f reads when f reads a fixed one), inc one of n.
 * Returns f's first non-zero status. */
typedef int (*nrt_colfn)(void *ctx, const double *x, double *f);
int nrt_colgroups_fd(const nrt_colgroups *g, const nrt_sparsity *S, nrt_colfn f, void *ctx,
                     const double *x, const double *f0, const double *scale, double *xt,
                     double *ft, double *inc, double *Ax);

#endif
