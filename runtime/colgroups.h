/* colgroups.h — inside the runtime: the columns of a sparse structure in
 * groups that share no row (Curtis–Powell–Reid), so that a finite-difference
 * Jacobian costs one function evaluation per group, not per column.  Used by
 * sparse.c (big loops) and cvode.c (sparse d(ydot)/dy). */
#ifndef NRT_COLGROUPS_H
#define NRT_COLGROUPS_H

#include "nutrt.h"

typedef struct nrt_colgroups {
  int ngroups;
  int *start;   /* group g: cols[start[g] .. start[g+1]) */
  int *cols;
} nrt_colgroups;

int nrt_colgroups_make(const nrt_sparsity *S, nrt_colgroups *g);   /* NRT_OK or NRT_ENOMEM */
void nrt_colgroups_free(nrt_colgroups *g);

#endif
