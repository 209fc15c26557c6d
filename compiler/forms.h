/*
 * forms.h — the oriented plan (orient.c) and the multi-port forms read from
 * it (forms.c): what `nutc plan` (explain.c), `nutc graph` (dot.c) and the
 * other views of a plan show.
 */
#ifndef NUTC_FORMS_H
#define NUTC_FORMS_H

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

Orient *plan_orient(Plan *p);   /* orient.c */

/* The form of an element in the paper's notation (Y, Z, G, H, then the
 * extra ports' letters C and D, left and right of '/'), or NULL when no
 * relation of the element takes part in the plan. */
const char *elem_form(Orient *o, Elem *el);

/* A port's direction of one variable: in (known to the element), out
 * (computed by it), or not reached. */
enum { D_NONE, D_IN, D_OUT };
/* Per port: its side (0 left, 1 right), its kind ('a' potential in, 'b'
 * flow in, 'I' both in, 'O' both out, '-' not reached, '?'), and the
 * directions of its two variables. */
typedef struct PortInfo { int side; int kind; int dirA, dirB; } PortInfo;
/* The ports of el (at most 8) into pi. */
void elem_port_kinds(Orient *o, Elem *el, PortInfo *pi);

#endif
