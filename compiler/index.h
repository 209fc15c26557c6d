/*
 * index.h — structural index reduction of a transient task (index.c):
 * constraints between states are differentiated (Pantelides) and the
 * states they tie are split into those the integrator moves and those that
 * follow from the constraints (dummy derivatives, Mattsson–Söderlind).
 */
#ifndef NUTC_INDEX_H
#define NUTC_INDEX_H

#include "model.h"

/* The planner calls this when a transient task does not plan as written.
 * True when the model had constraints between states and was reduced: new
 * relations (time derivatives of the constraints), new variables
 * (derivatives) and states that became dependent, all recorded in
 * m->index; the task is then planned again.  False, with the model as it
 * was, when there is no constraint between states to differentiate: the
 * planner's diagnosis then says what is wrong.  A constraint that needs a
 * relation nutc cannot differentiate (a C method, a table, pre()) is an
 * error naming that relation. */
bool index_reduce(Model *m);

#endif
