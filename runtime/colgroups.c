/* colgroups.c — the columns of a sparse structure in groups that share no
 * row (Curtis, Powell and Reid 1974): a finite-difference Jacobian then
 * costs one evaluation per group, not per column.  sparse.c and kinsol.c
 * (big loops), cvode.c (d(ydot)/dy) and linear.c (the columns of [A; C] by
 * differences with step control) take their groups from here. */
#include "colgroups.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Greedy colouring in column order: a column takes the smallest group that
 * no earlier column sharing one of its rows holds. */
int nrt_colgroups_rows(const nrt_sparsity *S, int nrows, nrt_colgroups *g) {
  int n = S->n, nnz = S->nnz;
  g->ngroups = 0;
  g->start = g->cols = NULL;
  int *rowptr = calloc((size_t)nrows + 1, sizeof *rowptr), *colind = malloc(sizeof *colind * (size_t)(nnz ? nnz : 1));
  int *color = malloc(sizeof *color * (size_t)(n ? n : 1)), *mark = malloc(sizeof *mark * (size_t)(n + 1));
  int *fill = calloc((size_t)(nrows > n ? nrows : n) + 1, sizeof *fill);
  int st = NRT_ENOMEM;
  if (!rowptr || !colind || !color || !mark || !fill) goto done;
  for (int k = 0; k < nnz; k++) rowptr[S->rowind[k] + 1]++;
  for (int i = 0; i < nrows; i++) rowptr[i + 1] += rowptr[i];
  for (int j = 0; j < n; j++)
    for (int k = S->colptr[j]; k < S->colptr[j + 1]; k++) {
      int i = S->rowind[k];
      colind[rowptr[i] + fill[i]++] = j;
    }
  for (int c = 0; c <= n; c++) mark[c] = -1;
  int ncolors = 0;
  for (int j = 0; j < n; j++) {
    for (int k = S->colptr[j]; k < S->colptr[j + 1]; k++) {
      int i = S->rowind[k];
      for (int q = rowptr[i]; q < rowptr[i + 1]; q++) {
        int c2 = colind[q];
        if (c2 < j) mark[color[c2]] = j;
      }
    }
    int c = 0;
    while (mark[c] == j) c++;
    color[j] = c;
    if (c + 1 > ncolors) ncolors = c + 1;
  }
  g->start = calloc((size_t)ncolors + 1, sizeof *g->start);
  g->cols = malloc(sizeof *g->cols * (size_t)(n ? n : 1));
  if (!g->start || !g->cols) { nrt_colgroups_free(g); goto done; }
  g->ngroups = ncolors;
  for (int j = 0; j < n; j++) g->start[color[j] + 1]++;
  for (int c = 0; c < ncolors; c++) g->start[c + 1] += g->start[c];
  memset(fill, 0, sizeof *fill * (size_t)(n + 1));
  for (int j = 0; j < n; j++) g->cols[g->start[color[j]] + fill[color[j]]++] = j;
  st = NRT_OK;
done:
  free(rowptr); free(colind); free(color); free(mark); free(fill);
  return st;
}

int nrt_colgroups_make(const nrt_sparsity *S, nrt_colgroups *g) {
  return nrt_colgroups_rows(S, S->n, g);
}

void nrt_colgroups_free(nrt_colgroups *g) {
  free(g->start);
  free(g->cols);
  g->start = g->cols = NULL;
  g->ngroups = 0;
}

int nrt_colgroups_fd(const nrt_colgroups *g, const nrt_sparsity *S, nrt_colfn f, void *ctx,
                     const double *x, const double *f0, const double *scale, double *xt,
                     double *ft, double *inc, double *Ax) {
  const double srur = 1.4901161193847656e-08;   /* sqrt(DBL_EPSILON) */
  memcpy(xt, x, sizeof *xt * (size_t)S->n);
  for (int c = 0; c < g->ngroups; c++) {
    for (int q = g->start[c]; q < g->start[c + 1]; q++) {
      int j = g->cols[q];
      xt[j] = x[j] + srur * fmax(fabs(x[j]), scale[j]);
      inc[j] = xt[j] - x[j];   /* the step as represented */
    }
    int st = f(ctx, xt, ft);
    if (st) return st;
    for (int q = g->start[c]; q < g->start[c + 1]; q++) {
      int j = g->cols[q];
      for (int k = S->colptr[j]; k < S->colptr[j + 1]; k++) Ax[k] = (ft[S->rowind[k]] - f0[S->rowind[k]]) / inc[j];
      xt[j] = x[j];
    }
  }
  return NRT_OK;
}
