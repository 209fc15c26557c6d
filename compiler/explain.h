/*
 * explain.h — what a plan decided, for people: the plan in words
 * (explain.c), over the orientation and the multi-port forms (forms.h), and
 * the structural diagnosis of tasks that cannot be planned (diagnose.c).
 */
#ifndef NUTC_EXPLAIN_H
#define NUTC_EXPLAIN_H

#include "forms.h"

/* Expression as nut source with only the parentheses it needs. */
void pp_expr(Model *m, Buf *b, const FExpr *e);

/* nutc plan --why NAME: how NAME is computed, or why it cannot be. */
void plan_why(Model *m, const char *name, FILE *out);

/* The structural diagnosis (diagnose.c), called by the planner with what it
 * knew when it stopped; prints the report and unwinds (error exit). */
typedef struct DiagInput {
  Model *m;
  Graph *g;
  Plan *p;                 /* steps so far (not pruned); is_input */
  const bool *known;       /* per var, at the end of planning */
  const bool *fired;       /* per relation */
  const bool *excluded;
  const int *computed_by;  /* per var: relation, -1 input/none, -2 loop tear */
  const int *goals; int ngoals;
  /* a maximum matching of the relations left to the unknown variables:
   * slot s belongs to relation slot_rel[s]; slot_fix[s] >= 0 is the output
   * a method slot must compute; slot_var[s] / var_slot[v]: -1 unmatched */
  int nslots;
  const int *slot_rel, *slot_fix, *slot_var, *var_slot;
  int unused_rel;          /* >= 0: this equation's variables are all known
                              but it was never used (over-determined) */
} DiagInput;

_Noreturn void diagnose_report(const DiagInput *d);

#endif
