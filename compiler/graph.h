/*
 * graph.h — the bipartite variable/relation graph of one task (graph.c),
 * shared by the planner (plan.c).
 */
#ifndef NUTC_GRAPH_H
#define NUTC_GRAPH_H

#include "model.h"

typedef struct Occ {
  int var;          /* representative */
  bool solvable;    /* occurs outside conditions: the relation may compute it */
  bool is_out;      /* a method's output */
} Occ;

typedef struct RelVars { Occ *occ; int n, cap; } RelVars;

typedef struct Graph {
  Model *m;
  bool pre_is_var;
  int nrels, nvars;
  RelVars *rv;        /* per relation (their occ in one array, occ) */
  Occ *occ;
  int *vr_start, *vr; /* per variable: the relations holding it (CSR) */
  long nocc;
} Graph;

Graph *graph_build(Model *m, bool pre_is_var);
/* Gives back the big arrays of g (planning is done with it). */
void graph_free(Graph *g);


#endif
