/* test_runs.c — runs of generated statements as loops (compiler/runs.c):
 * the values a loop carries from one k to the next in locals (run_carries),
 * and where it must not (a loop that writes the array it would carry, an
 * address taken, a read of a value stored later).  Each case is the C text
 * a model's steps give, repeated with advancing indices. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "runs.h"

/* The loop emit.c writes for reps repetitions of the period p statements
 * fmt[0..p-1] (each with one %d per int, given by base + step*rep). */
static char *loop_text(int p, int reps, const char *const *fmt, const int (*base)[4], const int (*step)[4]) {
  runs_reset();
  StmtVec st = {0};
  for (int r = 0; r < reps; r++)
    for (int q = 0; q < p; q++) {
      char code[256];
      int a[4];
      for (int i = 0; i < 4; i++) a[i] = base[q][i] + step[q][i] * r;
      snprintf(code, sizeof code, fmt[q], a[0], a[1], a[2], a[3]);
      stmt_push(&st, stmt_of(code, NULL, NULL));
    }
  int count = run_count(st.data, 0, st.len, p);
  Buf b = {0};
  if (count != reps) { buf_printf(&b, "run of %d, not %d", count, reps); return b.data; }
  RunForm forms[RUN_PERIOD];
  for (int q = 0; q < p; q++) forms[q] = run_form(st.data, 0, p, q, count);
  Model m = {0};
  RunCarries rc = run_carries(&b, "", &m, st.data, p, count, forms);
  buf_puts(&b, "for {\n");
  run_carries_begin(&b, "  ", &rc);
  for (int q = 0; q < p; q++) {
    Buf code = {0};
    stmt_code(&code, "  ", &st.data[q], &forms[q], NULL);
    buf_puts(&b, code.data);
    free(code.data);
    run_form_free(&forms[q]);
  }
  run_carries_end(&b, "  ", &rc);
  buf_puts(&b, "}\n");
  for (int i = 0; i < st.len; i++) stmt_clear(&st.data[i]);
  stmts_free(&st);
  return b.data;
}

int main(void) {
  /* the ladder: each current stored, read back by the next k; each state
   * read again by the next k */
  {
    const char *fmt[] = {"V[%d] = ((y[%d] - y[%d]) * P[%d]);\n", "ydot[%d] = ((V[%d] - V[%d]) * P[%d]);\n"};
    const int base[][4] = {{8, 1, 2, 2007}, {1, 4, 8, 2008}}, step[][4] = {{4, 1, 1, 2}, {1, 4, 4, 2}};
    char *t = loop_text(2, 6, fmt, base, step);
    check_str("runs.carry_ladder", t,
              "double carry1 = V[4];  /* then what the k before stored in V[8 + 4*k] */\n"
              "double carry2 = y[1];  /* then y[2 + k] of the k before */\n"
              "for {\n"
              "  double next2 = y[2 + k];\n"
              "  double next1 = V[8 + 4*k] = ((carry2 - next2) * P[2007 + 2*k]);\n"
              "  ydot[1 + k] = ((carry1 - next1) * P[2008 + 2*k]);\n"
              "  carry1 = next1;\n"
              "  carry2 = next2;\n"
              "}\n");
    free(t);
  }
  /* a recurrence through V: V[10 + k] = 2*V[9 + k], the k before's value */
  {
    const char *fmt[] = {"V[%d] = (2.0 * V[%d]);\n"};
    const int base[][4] = {{10, 9}}, step[][4] = {{1, 1}};
    char *t = loop_text(1, 5, fmt, base, step);
    check_str("runs.carry_recurrence", t,
              "double carry1 = V[9];  /* then what the k before stored in V[10 + k] */\n"
              "for {\n"
              "  double next1 = V[10 + k] = (2.0 * carry1);\n"
              "  carry1 = next1;\n"
              "}\n");
    free(t);
  }
  /* the loop writes y: y[1 + k] = y[0 + k] + 1 reads what the k before
   * wrote, so the y read at k-1 is stale: nothing carried */
  {
    const char *fmt[] = {"y[%d] = (y[%d] + y[%d]);\n"};
    const int base[][4] = {{1, 0, 1}}, step[][4] = {{1, 1, 1}};
    char *t = loop_text(1, 5, fmt, base, step);
    check_true("runs.no_carry_written", strstr(t, "carry") == NULL, t);
    free(t);
  }
  /* an address taken: the callee may write anything */
  {
    const char *fmt[] = {"V[%d] = f_(&V[%d], y[%d], y[%d]);\n"};
    const int base[][4] = {{10, 0, 0, 1}}, step[][4] = {{1, 1, 1, 1}};
    char *t = loop_text(1, 5, fmt, base, step);
    check_true("runs.no_carry_address", strstr(t, "carry") == NULL, t);
    free(t);
  }
  /* V[9], the start of what the second statement carries, is stored by
   * the loop too (V[6 + k] at k = 3): not carried (the plan assigns each
   * variable once; a loop that stores it twice is left as it is) */
  {
    const char *fmt[] = {"V[%d] = y[%d];\n", "V[%d] = (2.0 * V[%d]);\n"};
    const int base[][4] = {{6, 0}, {10, 9}}, step[][4] = {{1, 1}, {1, 1}};
    char *t = loop_text(2, 5, fmt, base, step);
    check_true("runs.no_carry_stored_later", strstr(t, "carry") == NULL, t);
    free(t);
  }
  /* a three-point stencil y[k], y[1 + k], y[2 + k]: the middle read is the
   * last one of the k before, the first stays a load */
  {
    const char *fmt[] = {"ydot[%d] = ((y[%d] - (2.0 * y[%d])) + y[%d]);\n"};
    const int base[][4] = {{1, 0, 1, 2}}, step[][4] = {{1, 1, 1, 1}};
    char *t = loop_text(1, 5, fmt, base, step);
    check_str("runs.carry_stencil", t,
              "double carry1 = y[1];  /* then y[2 + k] of the k before */\n"
              "for {\n"
              "  double next1 = y[2 + k];\n"
              "  ydot[1 + k] = ((y[0 + k] - (2.0 * carry1)) + next1);\n"
              "  carry1 = next1;\n"
              "}\n");
    free(t);
  }
  CHECK_DONE();
}
