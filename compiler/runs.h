/*
 * runs.h — regular runs of generated statements as C loops (runs.c), for
 * emit.c.
 *
 * A `for` loop or an array of components flattens to many relations that
 * differ only in the variables, parameters and numbers they use.  Emit
 * writes each step as a statement: its code with every integer and every
 * double literal taken out (the key, one interned string per shape) and the
 * numbers in order (its slots).  Consecutive statements of one shape whose
 * integers advance by constant strides, and whose doubles are one number or
 * a simple function of an integer advancing so (i, 1/i, i*i, 1/(i*i): an
 * index used as a value), become one C loop over k, so that the generated C
 * and its compile time stay small for big regular models.
 */
#ifndef NUTC_RUNS_H
#define NUTC_RUNS_H

#include "model.h"

#define RUN_HOLE '\001'    /* an int's place in a key: never in generated code (c_string escapes it) */
#define RUN_DHOLE '\002'   /* a double literal's place */
#define RUN_PERIOD 8       /* statements repeating together */
#define RUN_MIN 4          /* repetitions that make a loop */

typedef struct Stmt Stmt;
struct Stmt {
  const char *key;       /* code shape, interned (runs_reset); NULL: a step emitted as it is */
  int *slot; int nslot;  /* the integers */
  double *dslot; int ndslot;  /* the double literals (malloc'ed with their texts, dtext) */
  char *dtext;           /* the literals as written, each NUL-terminated, in order */
  Step *step;            /* its comment comes from the step (or NULL) */
  const char *note;      /* trailing comment of the first line (a name), or NULL */
  char *comment;         /* without a step: the comment line before it (malloc'ed), or NULL */
};
typedef VEC(Stmt) StmtVec;

/* How a slot of a loop's statement advances with k: an int, base + stride*k;
 * a double, its first literal (fam RUN_CONST) or fam(a + b*k). */
enum { RUN_CONST, RUN_ID, RUN_REC, RUN_SQ, RUN_RECSQ, RUN_NFAM };
typedef struct RunForm {
  long long *stride;
  struct { int fam; long long a, b; } *d;
  int *carry;   /* per int slot: a V read there is the local carryN or nextN (run_carries), or 0 */
  int next;     /* its value is also kept in the local nextN, or 0 */
  bool carried; /* and the next k reads it, as carryN */
} RunForm;

void c_comment_text(Buf *b, const char *s);   /* text safe inside a C comment */
void runs_reset(void);     /* forget the shapes (once per generated file) */
Stmt stmt_of(const char *code, Step *s, const char *note);
void stmt_push(StmtVec *v, Stmt st);
void stmt_clear(Stmt *st);  /* its slots and comment */
void stmts_free(StmtVec *v);

/* How many repetitions of a period p start at st[i] (at least 2, or 0). */
int run_count(const Stmt *st, int i, int n, int p);
/* The forms of statement st[i + q] in a run of count repetitions of period p
 * (free with run_form_free). */
RunForm run_form(const Stmt *st, int i, int p, int q, int count);
void run_form_free(RunForm *f);
/* The code of st, its slots by form f (NULL: as they are); every line
 * indented, the note after the first. */
void stmt_code(Buf *b, const char *indent, const Stmt *st, const RunForm *f, const char *note);
/* Values the loop's iteration k reads from what iteration k-1 wrote (a
 * ladder's current) or read (its next state), kept in locals: run_carries
 * marks forms[0..p-1] (a run of p statements st[0..p-1], count times) and
 * writes the locals' declarations before the loop; run_carries_begin the
 * loads at the start of its body, run_carries_end the updates at its end. */
#define RUN_CARRIES 16
typedef struct RunCarries {
  int n;
  struct RunCarry { int id; char array; bool load; long long x, s; } c[RUN_CARRIES];  /* carryN = array[x] before k = 0 */
} RunCarries;
RunCarries run_carries(Buf *b, const char *indent, const Model *m, const Stmt *st, int p, int count, RunForm *forms);
void run_carries_begin(Buf *b, const char *indent, const RunCarries *rc);
void run_carries_end(Buf *b, const char *indent, const RunCarries *rc);
/* A run of "A[a + k] = B[b + k];" as one memcpy, if it is one. */
bool copy_run(Buf *b, const char *indent, const Stmt *a, const Stmt *c, int n);

/* The steps in an order that fuses runs: each assignment right after the
 * last step it reads, otherwise the plan's order (out: n steps). */
void runs_schedule(Model *m, Step **steps, int n, Step **out);

#endif
