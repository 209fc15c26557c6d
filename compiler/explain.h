/*
 * explain.h — what a plan decided, for people: the orientation of every
 * relation (which variable it computes), the multi-port forms of the
 * elements, the plan in words (explain.c) and as a Graphviz graph (graph.c),
 * and the structural diagnosis of tasks that cannot be planned (diagnose.c).
 */
#ifndef NUTC_EXPLAIN_H
#define NUTC_EXPLAIN_H

#include "graph.h"

/* The oriented graph of a plan.  Inside an algebraic loop the planner
 * computes some variables from the tears and keeps the other relations as
 * residuals; for the orientation every loop relation is given one variable
 * of the loop (a complete matching that keeps the planner's steps and lets
 * each residual take a tear, re-assigning along the shortest chain where a
 * residual does not hold one).  Arrays are indexed by variable or relation. */
typedef struct Orient {
  Plan *p;
  Graph *g;
  int *by;           /* var → relation computing it; -1: an input, or not computed */
  int *loop_of_var;  /* loop id, 0 outside loops */
  int *loop_of_rel;
  bool *rel_used;    /* the relation takes part in the plan */
  bool *rel_sub;     /* ... inside a subtask of a method */
  bool *rel_numeric; /* solved numerically (1-D Newton) */
  bool *var_used;    /* computed or read by the plan */
  bool *tear;
  bool *input;       /* known when the plan starts (given, held, der = 0, a state) */
  bool *goal;
  bool *state;       /* a state of a transient (integrated) */
  int *derived;      /* a given that follows from another's signal (der(x) = y, x given): x, else -1 */
  bool *elem_used;   /* per element (lazily): one of its relations is used */
} Orient;

Orient *plan_orient(Plan *p);

/* The form of an element in the paper's notation (Y, Z, G, H, then the
 * extra ports' letters C and D, left and right of '/'), or NULL when no
 * relation of the element takes part in the plan. */
const char *elem_form(Orient *o, Elem *el);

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
