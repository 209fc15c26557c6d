/*
 * runs.c — regular runs of generated statements as C loops (see runs.h).
 *
 * A statement's key is its code with each integer replaced by RUN_HOLE and
 * each double literal by RUN_DHOLE; the numbers are its slots.  A run is a
 * period of up to RUN_PERIOD statements repeating with equal keys, each int
 * slot advancing by a constant stride, each double slot either one number
 * throughout or fam(a + b*k) for one of a few functions fam, bit for bit (a
 * `for` index used as a value, k or 1/k folded to a number by flattening,
 * comes back as the same arithmetic on the loop variable: the results do not
 * change by one ulp).
 */
#include "runs.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static HashMap run_keys;   /* shapes of the current file */
static int carries;        /* locals carryN of the current file (run_carries) */

void runs_reset(void) { run_keys = (HashMap){0}; carries = 0; }

static bool ident_char(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

/* Text safe inside a C comment. */
void c_comment_text(Buf *b, const char *s) {
  for (; s && *s; s++) {
    if (s[0] == '*' && s[1] == '/') { buf_puts(b, "* /"); s++; continue; }
    if (s[0] == '/' && s[1] == '*') { buf_puts(b, "/ *"); s++; continue; }
    unsigned char c = (unsigned char)*s;
    buf_putc(b, c < 32 ? ' ' : (char)c);
  }
}

static void *grow(void *p, int *cap, size_t size) {
  *cap = *cap ? 2 * *cap : 4;
  if (!(p = realloc(p, size * (size_t)*cap))) error_plain("out of memory");
  return p;
}

Stmt stmt_of(const char *code, Step *s, const char *note) {
  size_t len = strlen(code);
  char small[512], *key = len < sizeof small ? small : malloc(len + 1);   /* no longer than code */
  if (!key) error_plain("out of memory");
  char *k = key;
  int *slot = NULL, nslot = 0, cap = 0;
  double *dslot = NULL;
  int ndslot = 0, dcap = 0;
  Buf dtext = {0};
  for (const char *c = code; *c;) {
    if (*c == '"') {   /* a string literal: as it is */
      *k++ = *c++;
      while (*c && *c != '"') { if (*c == '\\' && c[1]) *k++ = *c++; *k++ = *c++; }
      if (*c) *k++ = *c++;
      continue;
    }
    if (*c >= '0' && *c <= '9' && (c == code || (!ident_char(c[-1]) && c[-1] != '.'))) {
      const char *e = c;
      int v = 0;
      while (*e >= '0' && *e <= '9') { if (e - c < 9) v = 10 * v + (*e - '0'); e++; }
      if (!ident_char(*e) && *e != '.' && e - c <= 9) {   /* an int */
        if (nslot == cap) slot = grow(slot, &cap, sizeof *slot);
        slot[nslot++] = v;
        *k++ = RUN_HOLE;
        c = e;
        continue;
      }
      while (ident_char(*e) || *e == '.' || ((*e == '+' || *e == '-') && (e[-1] == 'e' || e[-1] == 'E'))) e++;
      char *end;
      double d = strtod(c, &end);
      if (end == e) {   /* a double literal, as cc reads it */
        if (ndslot == dcap) dslot = grow(dslot, &dcap, sizeof *dslot);
        dslot[ndslot++] = d;
        buf_printf(&dtext, "%.*s", (int)(e - c), c);
        buf_putc(&dtext, 0);
        *k++ = RUN_DHOLE;
        c = e;
        continue;
      }
      while (c < e) *k++ = *c++;
      continue;
    }
    *k++ = *c++;
  }
  *k = 0;
  const char *shape = hashmap_get(&run_keys, key);
  if (!shape) { shape = xstrdup(key); hashmap_put(&run_keys, shape, (void *)shape); }
  if (key != small) free(key);
  if (dtext.data && dtext.cap > dtext.len + 1) {   /* exact: emit holds a statement per variable at once */
    char *d = realloc(dtext.data, dtext.len + 1);
    if (d) dtext.data = d;
  }
  return (Stmt){shape, slot, nslot, dslot, ndslot, dtext.data, s, note, NULL};
}

void stmt_push(StmtVec *v, Stmt st) {
  if (v->len == v->cap) {
    int nc = v->cap ? 2 * v->cap : 16;
    Stmt *d = realloc(v->data, sizeof *d * (size_t)nc);
    if (!d) error_plain("out of memory");
    v->data = d; v->cap = nc;
  }
  v->data[v->len++] = st;
}

void stmt_clear(Stmt *st) {
  free(st->slot); free(st->dslot); free(st->dtext); free(st->comment);
  st->slot = NULL; st->dslot = NULL; st->dtext = NULL; st->comment = NULL;
}

void stmts_free(StmtVec *v) { free(v->data); *v = (StmtVec){0}; }

/* ---- doubles as functions of the loop variable ---- */
static bool same_double(double a, double b) {
  uint64_t x, y;
  memcpy(&x, &a, sizeof x);
  memcpy(&y, &b, sizeof y);
  return x == y;
}

/* fam(i), as the generated C computes it (see fam_code) */
static double fam_value(int fam, long long i) {
  double x = (double)i;
  switch (fam) {
  case RUN_ID: return x;
  case RUN_REC: return 1.0 / x;
  case RUN_SQ: return x * x;
  default: return 1.0 / (x * x);
  }
}

/* The integer i with fam(i) == d exactly, if there is one (|i| < 2^24). */
static bool fam_index(int fam, double d, long long *i) {
  double x = fam == RUN_ID ? d : fam == RUN_REC ? 1 / d : fam == RUN_SQ ? sqrt(d) : 1 / sqrt(d);
  if (!(fabs(x) < (double)(1 << 24))) return false;   /* NaN too */
  long long r = llround(x);
  if ((r == 0 && fam != RUN_ID && fam != RUN_SQ) || !same_double(fam_value(fam, r), d)) return false;
  *i = r;
  return true;
}

/* Does double slot j of statement a (rep 0), b (rep 1) reach c at rep r by fam? */
static bool fam_holds(int fam, double a, double b, double c, int r) {
  if (fam == RUN_CONST) return same_double(a, c);
  long long i0, i1;
  if (!fam_index(fam, a, &i0) || !fam_index(fam, b, &i1)) return false;
  return same_double(fam_value(fam, i0 + (long long)r * (i1 - i0)), c);
}

int run_count(const Stmt *st, int i, int n, int p) {
  if (i + 2 * p > n) return 0;
  int nd = 0;
  for (int q = 0; q < p; q++) {
    const Stmt *a = &st[i + q], *b = &st[i + p + q];
    if (!a->key || a->key != b->key || a->nslot != b->nslot || a->ndslot != b->ndslot) return 0;
    nd += a->ndslot;
  }
  /* the families each double slot may still follow (a bit each) */
  unsigned small[64], *alive = nd <= 64 ? small : malloc(sizeof *alive * (size_t)nd);
  if (!alive) error_plain("out of memory");
  for (int q = 0, at = 0; q < p; q++) {
    const Stmt *a = &st[i + q], *b = &st[i + p + q];
    for (int j = 0; j < a->ndslot; j++, at++) {
      alive[at] = 0;
      for (int f = 0; f < RUN_NFAM; f++)
        if (fam_holds(f, a->dslot[j], b->dslot[j], b->dslot[j], 1)) alive[at] |= 1u << f;
      if (!alive[at]) { if (alive != small) free(alive); return 0; }
      /* one number twice: any other family holding has stride 0 and holds
       * exactly when RUN_CONST does, which run_form picks first */
      if (alive[at] & 1u << RUN_CONST) alive[at] = 1u << RUN_CONST;
    }
  }
  int k = 2;
  for (; i + (k + 1) * p <= n; k++) {
    bool ok = true;
    for (int q = 0, at = 0; q < p && ok; q++) {
      const Stmt *a = &st[i + q], *b = &st[i + p + q], *c = &st[i + k * p + q];
      if (c->key != a->key) { ok = false; break; }
      for (int j = 0; j < a->nslot && ok; j++)
        ok = (long long)c->slot[j] == a->slot[j] + (long long)k * ((long long)b->slot[j] - a->slot[j]);
      for (int j = 0; j < a->ndslot && ok; j++, at++) {
        unsigned still = 0;
        for (int f = 0; f < RUN_NFAM; f++)
          if ((alive[at] >> f & 1) && fam_holds(f, a->dslot[j], b->dslot[j], c->dslot[j], k)) still |= 1u << f;
        ok = still != 0;
        if (ok) alive[at] = still;
      }
    }
    if (!ok) break;   /* a failed rep may have narrowed some masks: only reps before it count, and they hold */
  }
  if (alive != small) free(alive);
  return k;
}

RunForm run_form(const Stmt *st, int i, int p, int q, int count) {
  const Stmt *a = &st[i + q], *b = &st[i + p + q];
  RunForm f = {malloc(sizeof *f.stride * (size_t)(a->nslot + 1)), malloc(sizeof *f.d * (size_t)(a->ndslot + 1)), NULL, 0, false};
  if (!f.stride || !f.d) error_plain("out of memory");
  for (int j = 0; j < a->nslot; j++) f.stride[j] = (long long)b->slot[j] - a->slot[j];
  for (int j = 0; j < a->ndslot; j++) {
    int fam = 0;
    for (; fam < RUN_NFAM; fam++) {   /* the first that holds for every rep */
      int r = 2;
      while (r < count && fam_holds(fam, a->dslot[j], b->dslot[j], st[i + r * p + q].dslot[j], r)) r++;
      if (r >= count) break;
    }
    long long i0 = 0, i1 = 0;
    if (fam < RUN_NFAM && fam != RUN_CONST) { fam_index(fam, a->dslot[j], &i0); fam_index(fam, b->dslot[j], &i1); }
    if (fam >= RUN_NFAM) fam = RUN_CONST;   /* cannot be: run_count checked */
    f.d[j].fam = fam; f.d[j].a = i0; f.d[j].b = i1 - i0;
  }
  return f;
}

void run_form_free(RunForm *f) { free(f->stride); free(f->d); free(f->carry); *f = (RunForm){0}; }

/* k-th value of a slot: base + stride*k, as C text */
static void run_index(Buf *b, long long base, long long stride) {
  if (!stride) buf_printf(b, "%lld", base);
  else if (stride == 1) buf_printf(b, "%lld + k", base);
  else if (stride == -1) buf_printf(b, "%lld - k", base);
  else buf_printf(b, "%lld %c %lld*k", base, stride < 0 ? '-' : '+', stride < 0 ? -stride : stride);
}

/* fam(a + b*k) in C, computed as fam_value computes it */
static void fam_code(Buf *b, int fam, long long a, long long s) {
  Buf i = {0};
  run_index(&i, a, s);
  switch (fam) {
  case RUN_ID: buf_printf(b, "(double)(%s)", i.data); break;
  case RUN_REC: buf_printf(b, "(1.0 / (%s))", i.data); break;
  case RUN_SQ: buf_printf(b, "((double)(%s) * (%s))", i.data, i.data); break;
  default: buf_printf(b, "(1.0 / ((double)(%s) * (%s)))", i.data, i.data); break;
  }
  free(i.data);
}

static bool carry_slot(const char *key, const char *c);

void stmt_code(Buf *b, const char *indent, const Stmt *st, const RunForm *f, const char *note) {
  int j = 0, d = 0;
  const char *text = st->dtext;
  bool first = true;
  buf_puts(b, indent);
  if (f && f->next) buf_printf(b, "double next%d = ", f->next);
  for (const char *c = st->key; *c; c++) {
    if (f && f->carry && carry_slot(st->key, c) && f->carry[j]) {   /* V[..], y[..], P[..] in a local */
      buf_printf(b, "%s%d", f->carry[j] > 0 ? "carry" : "next", abs(f->carry[j]));
      j++;
      c += 3;
      continue;
    }
    if (*c == RUN_HOLE) { run_index(b, st->slot[j], f ? f->stride[j] : 0); j++; continue; }
    if (*c == RUN_DHOLE) {
      if (f && f->d[d].fam != RUN_CONST) fam_code(b, f->d[d].fam, f->d[d].a, f->d[d].b);
      else buf_puts(b, text);
      text += strlen(text) + 1;
      d++;
      continue;
    }
    if (*c == '\n') {
      if (first && note) { buf_puts(b, "  /* "); c_comment_text(b, note); buf_puts(b, " */"); }
      first = false;
      buf_putc(b, '\n');
      if (c[1]) buf_puts(b, indent);
      continue;
    }
    buf_putc(b, *c);
  }
}

/* ---- values carried from one k to the next ----
 * In a ladder's loop iteration k stores the current of its resistor,
 * V[8 + 4*k], and iteration k+1 reads it back as the current coming in,
 * V[4 + 4*(k+1)]; it reads the states y[1 + k] and y[2 + k], and k+1 reads
 * y[2 + k] again.  cc keeps such values in memory (the stores to V and ydot
 * between them might alias y and V) and loads them again.  Held in locals
 * instead (scalar replacement: carryN, the value of the k before, nextN,
 * this k's), the loop loads two values fewer a segment: the ladder's rhs
 * went from 1.6x to about 1.0x the plain hand-written C (docs/performance.md).
 * V is still stored: the outputs, the checks of diagnosis and the messages
 * read it there.  Only V, y and P are carried, and a read only where the
 * loop writes nothing to its array (a store through another name, or an
 * address taken, and the loop carries nothing). */

/* Is c the start of "A[<int>]", A one of V, y, P (not the end of a longer name)? */
static bool carry_slot(const char *key, const char *c) {
  return (c[0] == 'V' || c[0] == 'y' || c[0] == 'P') && c[1] == '[' && c[2] == RUN_HOLE && c[3] == ']' &&
         (c == key || (!ident_char(c[-1]) && c[-1] != '&'));
}

/* Is c (just after a ']') the start of an assignment to what is before? */
static bool assigns(const char *c) {
  while (*c == ' ') c++;
  if (c[0] == '=') return c[1] != '=';
  return (strchr("+-*/", c[0]) && c[0] && c[1] == '=') || (c[0] == '+' && c[1] == '+') || (c[0] == '-' && c[1] == '-');
}

/* An index read or written in a statement's first line. */
typedef struct RunRef { int r, slot; char array; bool store; long long x, s; } RunRef;

/* The first lines' V, y and P indices (false: the run must carry nothing) */
static bool run_refs(const Stmt *st, int p, const RunForm *forms, RunRef *refs, int *n, int cap, bool written[128]) {
  *n = 0;
  for (int r = 0; r < p; r++) {
    const char *key = st[r].key;
    int j = 0;
    for (const char *c = key; *c && *c != '\n'; c++) {
      if (*c == '&' || (c[0] == '-' && c[1] == '>' && (c[2] == 'v' || c[2] == 'p' || c[2] == 'y'))) return false;
      if (ident_char(*c) && c[1] == '[' && (c == key || !ident_char(c[-1]))) {   /* A[..]: written? */
        const char *e = strchr(c, ']');
        if (e && assigns(e + 1)) written[(unsigned char)*c & 127] = true;
      }
      if (*c == RUN_DHOLE) continue;
      bool ref = carry_slot(key, c);
      if (*c != RUN_HOLE && !ref) continue;
      int slot = j++;
      if (!ref) continue;
      if (*n == cap) return false;
      refs[(*n)++] = (RunRef){r, slot, c[0], c == key && assigns(c + 4), st[r].slot[slot], forms[r].stride[slot]};
      c += 3;
    }
  }
  return true;
}

/* Does a store of the run write V[x] at some k? */
static bool run_writes(const RunRef *refs, int n, int count, long long x) {
  for (int i = 0; i < n; i++) {
    if (!refs[i].store) continue;
    long long w = refs[i].x, s = refs[i].s;
    if (s == 0 ? x == w : (x - w) % s == 0 && (x - w) / s >= 0 && (x - w) / s < count) return true;
  }
  return false;
}

static bool has_ref(const RunRef *refs, int n, char array, long long x, long long s) {
  for (int i = 0; i < n; i++)
    if (!refs[i].store && refs[i].array == array && refs[i].x == x && refs[i].s == s) return true;
  return false;
}

static void mark(RunForm *f, const Stmt *st, int slot, int v) {
  if (!f->carry && !(f->carry = calloc((size_t)st->nslot + 1, sizeof(int)))) error_plain("out of memory");
  f->carry[slot] = v;
}

static int add_carry(RunCarries *rc, char array, bool load, long long x, long long s) {
  if (rc->n == RUN_CARRIES) return 0;
  rc->c[rc->n] = (struct RunCarry){++carries, array, load, x, s};
  return rc->c[rc->n++].id;
}

RunCarries run_carries(Buf *b, const char *indent, const Model *m, const Stmt *st, int p, int count, RunForm *forms) {
  RunCarries rc = {0};
  enum { CAP = 256 };
  RunRef refs[CAP];
  int n;
  bool written[128] = {0};
  if (!run_refs(st, p, forms, refs, &n, CAP, written)) return rc;
  for (int i = 0; i < n; i++) {   /* a V a store of the run wrote at k-1, or before it at k */
    RunRef *u = &refs[i];
    if (u->array != 'V' || u->store || !u->s) continue;
    for (int w = 0; w < n; w++) {
      RunRef *v = &refs[w];
      if (!v->store || v->array != 'V' || v->slot || v->s != u->s) continue;
      bool before = u->x == v->x - v->s, now = u->x == v->x && v->r < u->r;
      if (!before && !now) continue;
      if (before && (u->x < 0 || run_writes(refs, n, count, u->x))) break;
      RunForm *f = &forms[v->r];
      if (!f->next) f->next = ++carries;
      if (before && !f->carried) {
        if (rc.n == RUN_CARRIES) break;
        f->carried = true;
        rc.c[rc.n++] = (struct RunCarry){f->next, 'V', false, u->x, u->s};
      }
      mark(&forms[u->r], &st[u->r], u->slot, before ? f->next : -f->next);
      break;
    }
  }
  for (int i = 0; i < n; i++) {   /* a read of what the k before read: y[1 + k] of y[2 + k] */
    RunRef *u = &refs[i];
    if (u->store || !u->s || written[(unsigned char)u->array] || (forms[u->r].carry && forms[u->r].carry[u->slot]))
      continue;
    long long x = u->x + u->s;   /* the next k's read, this k */
    if (!has_ref(refs, n, u->array, x, u->s) || has_ref(refs, n, u->array, x + u->s, u->s)) continue;
    int id = 0;
    for (int c = 0; c < rc.n && !id; c++)
      if (rc.c[c].load && rc.c[c].array == u->array && rc.c[c].x == u->x && rc.c[c].s == u->s) id = rc.c[c].id;
    if (!id && !(id = add_carry(&rc, u->array, true, u->x, u->s))) continue;
    for (int w = 0; w < n; w++)   /* the reads of the next value */
      if (!refs[w].store && refs[w].array == u->array && refs[w].x == x && refs[w].s == u->s)
        mark(&forms[refs[w].r], &st[refs[w].r], refs[w].slot, -id);
    mark(&forms[u->r], &st[u->r], u->slot, id);
  }
  for (int c = 0; c < rc.n; c++) {   /* the values before k = 0 */
    struct RunCarry *k = &rc.c[c];
    buf_printf(b, "%sdouble carry%d = %c[%lld];  /* ", indent, k->id, k->array, k->x);
    if (k->array == 'V' && k->x < m->vars.len) { c_comment_text(b, m->vars.data[k->x].name); buf_puts(b, ", then "); }
    else buf_puts(b, "then ");
    buf_printf(b, k->load ? "%c[" : "what the k before stored in %c[", k->array);
    run_index(b, k->x + k->s, k->s);
    buf_puts(b, k->load ? "] of the k before */\n" : "] */\n");
  }
  return rc;
}

void run_carries_begin(Buf *b, const char *indent, const RunCarries *rc) {
  for (int c = 0; c < rc->n; c++) {
    if (!rc->c[c].load) continue;
    buf_printf(b, "%sdouble next%d = %c[", indent, rc->c[c].id, rc->c[c].array);
    run_index(b, rc->c[c].x + rc->c[c].s, rc->c[c].s);
    buf_puts(b, "];\n");
  }
}

void run_carries_end(Buf *b, const char *indent, const RunCarries *rc) {
  for (int c = 0; c < rc->n; c++) buf_printf(b, "%scarry%d = next%d;\n", indent, rc->c[c].id, rc->c[c].id);
}

/* The libc memcpy is vectorised; -O2 leaves such a loop scalar. */
bool copy_run(Buf *b, const char *indent, const Stmt *a, const Stmt *c, int n) {
  const char *k = a->key, *eq = strstr(k, "[\001] = ");
  if (a->nslot != 2 || a->ndslot || c->slot[0] - a->slot[0] != 1 || c->slot[1] - a->slot[1] != 1 || !eq) return false;
  const char *src = eq + 6, *close = strstr(src, "[\001];\n");
  if (!close || close[5] || src == close || eq == k) return false;
  for (const char *p = k; p < eq; p++) if (!(ident_char(*p) || *p == '-' || *p == '>')) return false;
  for (const char *p = src; p < close; p++) if (!ident_char(*p)) return false;
  buf_printf(b, "%smemcpy(&%.*s[%d], &%.*s[%d], %d * sizeof(double));", indent, (int)(eq - k), k, a->slot[0],
             (int)(close - src), src, a->slot[1], n);
  if (a->note) { buf_puts(b, "  /* "); c_comment_text(b, a->note); buf_puts(b, " .. */"); }
  buf_putc(b, '\n');
  return true;
}

/* ---- an order of the steps that makes runs fuse ----
 * The planner orders a ladder's steps as every current, then every
 * derivative: two runs, two C loops, the second reading back what the first
 * stored.  Emitting each assignment as soon as the steps it reads are done
 * (a consumer right after its last producer, otherwise the plan's order)
 * interleaves them, current k+1 then derivative k: one run of period 2, one
 * loop.  Only assignments move; every step still follows what it reads, so
 * the values are the same. */
static int *prod_of, *prod_stamp, prod_cap, prod_gen;

static void read_vars(Model *m, const FExpr *e, IntVec *vars) {
  if (!e) return;
  if (e->kind == FX_VAR) vec_push(vars, var_rep(m, e->id));
  read_vars(m, e->a, vars);
  read_vars(m, e->b, vars);
  read_vars(m, fx_cond(e), vars);
  for (int i = 0; i < e->nargs; i++) read_vars(m, e->args[i], vars);
}

static void produce(int v, int j) {
  prod_of[v] = j;
  prod_stamp[v] = prod_gen;
}

void runs_schedule(Model *m, Step **steps, int n, Step **out) {
  if (m->vars.len > prod_cap) {
    free(prod_of); free(prod_stamp);
    prod_cap = m->vars.len;
    prod_of = malloc(sizeof *prod_of * (size_t)prod_cap);
    prod_stamp = calloc((size_t)prod_cap, sizeof *prod_stamp);
    if (!prod_of || !prod_stamp) error_plain("out of memory");
  }
  prod_gen++;
  for (int j = 0; j < n; j++) {
    Step *s = steps[j];
    if (s->kind == ST_ASSIGN || s->kind == ST_SOLVE1) produce(s->var, j);
    else if (s->kind == ST_LOOP) for (int i = 0; i < s->loop->nvars; i++) produce(var_rep(m, s->loop->vars[i]), j);
    else {
      FRel *r = &m->rels.data[s->rel];
      for (int i = 0; i < r->meth->nouts; i++) produce(var_rep(m, r->meth->outs[i]), j);
    }
  }
  /* missing[j]: producers of assignment j not yet emitted (-1: not an
   * assignment, never pulled forward); the consumers of each step, CSR */
  int *missing = malloc(sizeof *missing * (size_t)(n + 1)), *last = malloc(sizeof *last * (size_t)(n + 1));
  int *cstart = calloc((size_t)n + 2, sizeof *cstart);
  bool *done = calloc((size_t)n + 1, 1);
  IntVec edges = {0}, reads = {0};   /* pairs (producer, consumer) */
  if (!missing || !last || !cstart || !done) error_plain("out of memory");
  for (int j = 0; j < n; j++) last[j] = -1;
  for (int j = 0; j < n; j++) {
    missing[j] = -1;
    if (steps[j]->kind != ST_ASSIGN || !steps[j]->expr) continue;
    missing[j] = 0;
    reads.len = 0;
    read_vars(m, steps[j]->expr, &reads);
    for (int i = 0; i < reads.len; i++) {
      int v = reads.data[i];
      if (prod_stamp[v] != prod_gen) continue;   /* known before these steps */
      int p = prod_of[v];
      if (p >= j || last[p] == j) continue;
      last[p] = j;
      missing[j]++;
      vec_push(&edges, p);
      vec_push(&edges, j);
      cstart[p + 1]++;
    }
  }
  for (int j = 0; j < n; j++) cstart[j + 1] += cstart[j];
  int *cons = malloc(sizeof *cons * (size_t)(edges.len / 2 + 1)), *fill = last;
  if (!cons) error_plain("out of memory");
  for (int j = 0; j < n; j++) fill[j] = cstart[j];
  for (int e = 0; e < edges.len; e += 2) cons[fill[edges.data[e]]++] = edges.data[e + 1];
  /* the plan's order, each step followed at once by the assignments it
   * completes (depth first, an explicit stack: chains may be long) */
  int len = 0, *stack = malloc(sizeof *stack * (size_t)(n + 1)), top = 0;
  if (!stack) error_plain("out of memory");
  for (int i = 0; i < n; i++) {
    if (done[i]) continue;
    stack[top++] = i;
    done[i] = true;
    while (top) {
      int x = stack[--top];
      out[len++] = steps[x];
      for (int c = cstart[x + 1] - 1; c >= cstart[x]; c--) {   /* the first consumer on top */
        int y = cons[c];
        if (--missing[y] == 0 && !done[y] && y > i) { done[y] = true; stack[top++] = y; }
      }
    }
  }
  free(missing); free(last); free(cstart); free(done); free(cons); free(stack);
  xfree(edges.data); xfree(reads.data);
}
