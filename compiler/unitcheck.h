/*
 * unitcheck.h — the dimensional check (unitcheck.c): every relation of a
 * class, once per class however many instances it has, with the units its
 * variables and parameters declare; and the task's givens, finds and plots.
 * A mismatch is an error at the relation; a quantity without a declared
 * unit is not checked (a warning with --units=strict).
 */
#ifndef NUTC_UNITCHECK_H
#define NUTC_UNITCHECK_H

#include "ast.h"

extern bool units_strict;        /* --units=strict: warn about undeclared units */
extern bool units_off;           /* --units=off: no check (values are converted all the same) */

/* The classes the task reaches (its class, their supers, components and
 * class choices) and the task itself; reports every mismatch, then unwinds
 * if there was one. */
void units_check_task(Program *prog, Task *task);
/* One class and what it reaches (the fuzzer's harness). */
void units_check_class(Program *prog, Class *cls);
/* Every class of the program (nutc check). */
void units_check_program(Program *prog);

#endif
