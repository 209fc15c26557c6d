/* util.c — arena, interned names, hash maps, buffers, source files,
 * diagnostics.  See util.h. */
#define _GNU_SOURCE   /* mremap */
#include "util.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/mman.h>

/* ---- arena ------------------------------------------------------------------
 * Big blocks chained together, from calloc, so that memory comes zeroed and
 * is never cleared twice (nothing is freed before arena_free_all).  Requests
 * of BIG bytes or more (the data of long vectors) are chunks of their own,
 * mapped with mmap and kept in a doubly linked list, that xrealloc_arr grows
 * with mremap: no copy left behind at every doubling, and the pages are zero
 * and mapped lazily, so that a vector's unused capacity costs no memory. */
typedef struct Block { struct Block *next; size_t used, cap; max_align_t data[]; } Block;
/* A chain of blocks: the arena's, and the scratch pool, which a pass gives
 * back whole (scratch_release) when what it built there is dead. */
typedef struct Pool { Block *blocks; size_t block; } Pool;
#define FIRST_BLOCK ((size_t)1 << 16)   /* blocks grow to 64 MiB with the pool */
static Pool heap = {NULL, FIRST_BLOCK}, scratch = {NULL, FIRST_BLOCK}, tree = {NULL, FIRST_BLOCK},
            eqs = {NULL, FIRST_BLOCK};
static unsigned generation;

typedef struct Big { struct Big *prev, *next; size_t size; max_align_t data[]; } Big;
static Big *bigs;
#define BIG ((size_t)1 << 16)
static size_t arena_bytes;   /* held from calloc and mmap: blocks and big chunks */

size_t arena_held(void) { return arena_bytes; }

/* What most likely made the model too big for memory, for the message
 * when it runs out (memory_blame): the biggest array flatten.c built. */
static Pos oom_pos;
static const char *oom_what;

void memory_blame(Pos p, const char *what) { oom_pos = p; oom_what = what; }

static void print_source_line(Pos p);

static noreturn void out_of_memory(void) {
  if (oom_pos.file) {   /* nothing allocated here: the memory is gone */
    fprintf(stderr, "%s:%d:%d: error: out of memory (%.1f MB held) for a model this big: %s\n", pos_file(oom_pos)->path,
            oom_pos.line, oom_pos.col, (double)arena_bytes / 1e6, oom_what);
    print_source_line(oom_pos);
  } else fputs("nutc: error: out of memory\n", stderr);
  exit(1);
}

static size_t big_total(size_t size) {   /* header + size, in whole pages */
  size_t page = 4096, t = sizeof(Big) + size;
  if (t < size) out_of_memory();
  return (t + page - 1) & ~(page - 1);
}

/* Zeroed pages; large mappings in huge pages where the system lends them
 * (transparent huge pages on madvise): a page fault per 2 MiB, not per 4 KiB. */
static void *map_zero(size_t total) {
  void *p = mmap(NULL, total, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) out_of_memory();
#ifdef MADV_HUGEPAGE
  if (total >= ((size_t)4 << 20)) madvise(p, total, MADV_HUGEPAGE);
#endif
  return p;
}

static void *big_alloc(size_t size) {
  size_t total = big_total(size);
  Big *b = map_zero(total);
  b->size = total - sizeof(Big);   /* the whole mapping is usable */
  arena_bytes += total;
  b->prev = NULL;
  b->next = bigs;
  if (bigs) bigs->prev = b;
  bigs = b;
  return b->data;
}

static void big_unlink(Big *b) {
  if (b->prev) b->prev->next = b->next; else bigs = b->next;
  if (b->next) b->next->prev = b->prev;
}

static void *pool_alloc(Pool *pl, size_t size) {
  Block *top = pl->blocks;
  if (!top || top->used + size > top->cap) {
    size_t cap = size > pl->block ? size : pl->block;
    Block *b = map_zero(sizeof(Block) + cap);
    b->next = top; b->used = 0; b->cap = cap;
    arena_bytes += cap;
    pl->blocks = top = b;
    if (pl->block < (64u << 20)) pl->block *= 2;
  }
  void *p = (char *)top->data + top->used;
  top->used += size;
  return p;
}

static void pool_free(Pool *pl) {
  while (pl->blocks) {
    Block *n = pl->blocks->next;
    arena_bytes -= pl->blocks->cap;
    munmap(pl->blocks, sizeof(Block) + pl->blocks->cap);
    pl->blocks = n;
  }
  pl->block = FIRST_BLOCK;
}

static size_t align8(size_t size) { return (size + 7) & ~(size_t)7; }   /* nothing in nutc needs more */

void *xalloc(size_t size) {
  size = align8(size);
  if (size >= BIG) return big_alloc(size);
  return pool_alloc(&heap, size);
}

void *scratch_alloc(size_t size) { return pool_alloc(&scratch, align8(size)); }
void scratch_release(void) { pool_free(&scratch); }
void *tree_alloc(size_t size) { return pool_alloc(&tree, align8(size)); }
void tree_release(void) { pool_free(&tree); }
void *eq_alloc(size_t size) { return pool_alloc(&eqs, align8(size)); }

void eq_release(void) {   /* no unmapping and mapping again for each of 10^6 equations */
  while (eqs.blocks && eqs.blocks->next) {
    Block *b = eqs.blocks;
    eqs.blocks = b->next;
    arena_bytes -= b->cap;
    munmap(b, sizeof(Block) + b->cap);
  }
  if (eqs.blocks) {
    memset(eqs.blocks->data, 0, eqs.blocks->used);
    eqs.blocks->used = 0;
  }
}

unsigned arena_generation(void) { return generation; }

/* old held at least oldn elements; when oldn*elem >= BIG it is a Big chunk
 * (every request that large is one) and is grown in place. */
void *xrealloc_arr(void *old, size_t oldn, size_t newn, size_t elem) {
  if (newn && elem > SIZE_MAX / newn) out_of_memory();
  size_t size = (newn * elem + 15) & ~(size_t)15;
  if (old && oldn * elem >= BIG && size >= BIG) {
    Big *b = (Big *)((char *)old - offsetof(Big, data));
    if (size <= b->size) return old;
    size_t oldtotal = b->size + sizeof(Big), total = big_total(size);
    big_unlink(b);
#ifdef MREMAP_MAYMOVE
    Big *nb = mremap(b, oldtotal, total, MREMAP_MAYMOVE);   /* the new pages are zero */
    if (nb == MAP_FAILED) out_of_memory();
#ifdef MADV_HUGEPAGE
    if (total >= ((size_t)4 << 20)) madvise(nb, total, MADV_HUGEPAGE);
#endif
#else
    Big *nb = map_zero(total);
    memcpy(nb, b, oldtotal);
    munmap(b, oldtotal);
#endif
    arena_bytes += total - oldtotal;
    nb->size = total - sizeof(Big);
    nb->prev = NULL;
    nb->next = bigs;
    if (bigs) bigs->prev = nb;
    bigs = nb;
    return nb->data;
  }
  void *p = xalloc(newn * elem);
  if (old) memcpy(p, old, (oldn < newn ? oldn : newn) * elem);
  return p;
}

void xfree(void *p) {
  for (Big *b = bigs; p && b; b = b->next)   /* few chunks: the long vectors */
    if ((void *)b->data == p) {
      big_unlink(b);
      arena_bytes -= b->size + sizeof(Big);
      munmap(b, b->size + sizeof(Big));
      return;
    }
}

static HashMap interned;
/* The files positions name, by number (Pos.file - 1), numbered as the first
 * position in each is made and forgotten with the arena.  A path read again
 * (view --serve reloads its model) keeps its number, for its newest text. */
static VEC(SrcFile *) pos_files;

static int pos_file_id(SrcFile *f) {
  for (int i = 0; i < pos_files.len; i++)
    if (strcmp(pos_files.data[i]->path, f->path) == 0) { pos_files.data[i] = f; return i + 1; }
  if (pos_files.len >= POS_FILES_MAX) error_plain("more than %d source files in one run", POS_FILES_MAX);
  vec_push(&pos_files, f);
  return pos_files.len;
}

Pos pos_at(SrcFile *f, long line, long col) {
  if (!f) return (Pos){0};
  if (!f->id) f->id = pos_file_id(f);
  return (Pos){line < 0 ? 0 : line > INT_MAX ? INT_MAX : (int)line, col < 0 ? 0 : col > POS_COL_MAX ? POS_COL_MAX : (unsigned)col,
               (unsigned)f->id};
}

SrcFile *pos_file(Pos p) { return p.file && p.file <= pos_files.len ? pos_files.data[p.file - 1] : NULL; }


/* Everything allocated goes, interned names included. */
void arena_free_all(void) {
  pool_free(&heap);
  pool_free(&scratch);
  pool_free(&tree);
  pool_free(&eqs);
  generation++;
  while (bigs) { Big *n = bigs->next; munmap(bigs, bigs->size + sizeof(Big)); bigs = n; }
  arena_bytes = 0;
  oom_pos = (Pos){0};   /* its file and words were in the arena */
  oom_what = NULL;
  interned = (HashMap){0};
  pos_files.data = NULL; pos_files.len = pos_files.cap = 0;
}

char *xstrndup(const char *s, size_t n) {
  char *p = xalloc(n + 1);
  memcpy(p, s, n);
  return p;
}

char *xstrdup(const char *s) { return xstrndup(s, strlen(s)); }

char *xprintf(const char *fmt, ...) {
  char tmp[256];   /* names and messages nearly always fit: one vsnprintf */
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(tmp, sizeof tmp, fmt, ap);
  va_end(ap);
  if (n < 0) n = 0;
  char *p = xalloc((size_t)n + 1);
  if ((size_t)n < sizeof tmp) { memcpy(p, tmp, (size_t)n + 1); return p; }
  va_start(ap, fmt);
  vsnprintf(p, (size_t)n + 1, fmt, ap);
  va_end(ap);
  return p;
}

/* ---- hash map (open addressing, FNV-1a) ------------------------------------ */
static uint64_t hash_str(const char *s, size_t len) {
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < len; i++) h = (h ^ (unsigned char)s[i]) * 1099511628211ull;
  return h;
}

static void hashmap_grow(HashMap *m) {
  int cap = m->cap ? 2 * m->cap : 8;   /* small first: one map per instance */
  HashMap nm = {xalloc(sizeof(HashEntry) * (size_t)cap), cap, 0};
  for (int i = 0; i < m->cap; i++)
    if (m->buckets[i].key) hashmap_put(&nm, m->buckets[i].key, m->buckets[i].val);
  xfree(m->buckets);   /* a big table's pages go back; small ones stay in the arena */
  *m = nm;
}

void *hashmap_get(HashMap *m, const char *key) {
  if (!m->cap) return NULL;
  uint64_t h = hash_str(key, strlen(key));
  for (int i = 0; i < m->cap; i++) {
    HashEntry *e = &m->buckets[(h + (uint64_t)i) & (uint64_t)(m->cap - 1)];
    if (!e->key) return NULL;
    if (e->key == key || strcmp(e->key, key) == 0) return e->val;
  }
  return NULL;
}

void hashmap_put(HashMap *m, const char *key, void *val) {
  if ((m->used + 1) * 10 >= m->cap * 7) hashmap_grow(m);
  uint64_t h = hash_str(key, strlen(key));
  for (int i = 0;; i++) {
    HashEntry *e = &m->buckets[(h + (uint64_t)i) & (uint64_t)(m->cap - 1)];
    if (!e->key) { e->key = key; e->val = val; m->used++; return; }
    if (e->key == key || strcmp(e->key, key) == 0) { e->val = val; return; }
  }
}

/* ---- interning ---------------------------------------------------------------- */

const char *intern(const char *s, size_t len) {
  char tmp[256];
  char *k = len < sizeof tmp ? tmp : xstrndup(s, len);
  if (k == tmp) { memcpy(tmp, s, len); tmp[len] = 0; }
  const char *found = hashmap_get(&interned, k);
  if (found) return found;
  char *copy = k == tmp ? xstrndup(s, len) : k;
  hashmap_put(&interned, copy, copy);
  return copy;
}

const char *intern_str(const char *s) { return intern(s, strlen(s)); }

/* ---- buffers ------------------------------------------------------------------ */
void buf_grow(Buf *b, size_t extra) {
  if (b->len + extra + 1 <= b->cap) return;
  size_t nc = b->cap ? b->cap : 256;
  while (nc < b->len + extra + 1) nc *= 2;
  char *d = realloc(b->data, nc);
  if (!d) out_of_memory();
  b->data = d; b->cap = nc;
}


void buf_puts(Buf *b, const char *s) {
  size_t n = strlen(s);
  buf_grow(b, n);
  memcpy(b->data + b->len, s, n + 1);
  b->len += n;
}

/* One vsnprintf when the text fits in the room left (nearly always: emit.c
 * prints millions of short pieces), a second after growing when not. */
void buf_printf(Buf *b, const char *fmt, ...) {
  buf_grow(b, 64);
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(b->data + b->len, b->cap - b->len, fmt, ap);
  va_end(ap);
  if (n < 0) return;
  if ((size_t)n >= b->cap - b->len) {
    buf_grow(b, (size_t)n);
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
  }
  b->len += (size_t)n;
}

void buf_number(Buf *b, double v) {
  char s[40];
  if (fabs(v) < 1e15 && v == (double)(long long)v && !(v == 0 && signbit(v))) {   /* range first: the cast of a bigger one is undefined */
    snprintf(s, sizeof s, "%lld", (long long)v);   /* what %.15g prints for it, sooner */
  } else {
    for (int prec = 15; prec <= 17; prec++) {
      snprintf(s, sizeof s, "%.*g", prec, v);
      if (strtod(s, NULL) == v) break;
    }
  }
  buf_puts(b, s);
}

void buf_c_string(Buf *b, const char *s) {
  buf_putc(b, '"');
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\') { buf_putc(b, '\\'); buf_putc(b, (char)c); }
    else if (c == '\n') buf_puts(b, "\\n");
    else if (c < 32 || c >= 127) buf_printf(b, "\\%03o", c);
    else if (c == '?' ) buf_puts(b, "\\?");   /* no trigraphs */
    else buf_putc(b, (char)c);
  }
  buf_putc(b, '"');
}

void buf_c_number(Buf *b, double v) {
  if (isnan(v)) { buf_puts(b, "NAN"); return; }
  if (isinf(v)) { buf_puts(b, v > 0 ? "INFINITY" : "(-INFINITY)"); return; }
  char digits[48];
  Buf s = {digits, 0, sizeof digits};   /* buf_number's 25 bytes at most: no malloc */
  buf_number(&s, v);
  const char *dot = strpbrk(s.data, ".eE") ? "" : ".0";   /* a double literal, not an int */
  if (v < 0) buf_putc(b, '(');
  buf_puts(b, s.data);
  buf_puts(b, dot);
  if (v < 0) buf_putc(b, ')');
}

/* ---- source files ---------------------------------------------------------------- */
static const char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  return slash ? xstrndup(path, (size_t)(slash - path)) : ".";
}

SrcFile *srcfile_from_string(const char *path, const char *text) {
  SrcFile *f = xalloc(sizeof *f);
  f->path = xstrdup(path);
  f->dir = dir_of(path);
  f->text = text;
  f->len = strlen(text);
  return f;
}

SrcFile *srcfile_read(const char *path) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  Buf b = {0};
  char chunk[65536];
  size_t n;
  while ((n = fread(chunk, 1, sizeof chunk, fp)) > 0) {
    buf_grow(&b, n);
    memcpy(b.data + b.len, chunk, n);
    b.len += n;
  }
  bool bad = ferror(fp);
  fclose(fp);
  if (bad) { free(b.data); return NULL; }
  char *text = xalloc(b.len + 1);
  if (b.len) memcpy(text, b.data, b.len);
  free(b.data);
  SrcFile *f = srcfile_from_string(path, text);
  f->len = b.len;   /* may hold NUL bytes: the lexer reports them */
  return f;
}

const char *pos_str(Pos p) {
  if (!p.file) return "<builtin>";
  return xprintf("%s:%d", pos_file(p)->path, p.line);
}

/* ---- diagnostics ------------------------------------------------------------------ */
int nutc_error_count;
static jmp_buf *catch_point;

static void print_source_line(Pos p) {
  if (!p.file || p.line <= 0) return;
  const char *s = pos_file(p)->text, *end = s + pos_file(p)->len;
  for (int line = 1; line < p.line && s < end; s++)
    if (*s == '\n') line++;
  const char *e = s;
  while (e < end && *e != '\n') e++;
  /* at most 200 bytes, from 100 before the caret on a long line; control
   * bytes (binary junk) as blanks, so that the terminal sees none */
  int col = p.col, skip = col > 160 ? col - 100 : 0;
  if (skip > e - s) skip = (int)(e - s);
  s += skip; col -= skip;
  if (e - s > 200) e = s + 200;
  fputs(skip ? "  ..." : "  ", stderr);
  for (const char *c = s; c < e; c++) fputc((unsigned char)*c < 32 || *c == 0x7f ? ' ' : *c, stderr);
  fputs(skip ? "\n     " : "\n  ", stderr);
  for (int i = 1; i < col && i < 201; i++) fputc(' ', stderr);
  fputs("^\n", stderr);
}

static void vreport(Pos p, const char *kind, const char *fmt, va_list ap) {
  if (p.file) fprintf(stderr, "%s:%d:%d: %s: ", pos_file(p)->path, p.line, p.col, kind);
  else fprintf(stderr, "nutc: %s: ", kind);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  print_source_line(p);
}

void report_at(Pos p, const char *kind, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vreport(p, kind, fmt, ap);
  va_end(ap);
  if (strcmp(kind, "error") == 0) nutc_error_count++;
}

void nutc_unwind(void) {
  fflush(stderr);
  if (catch_point) longjmp(*catch_point, 1);
  exit(1);
}

void error_at(Pos p, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vreport(p, "error", fmt, ap);
  va_end(ap);
  nutc_error_count++;
  nutc_unwind();
}

/* Levenshtein distance, or 99 when either name is long (a typo of a
 * 64-character name is not what this is for). */
static int edit_distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b);
  if (la > 64 || lb > 64) return 99;
  int d[65][65];
  for (size_t i = 0; i <= la; i++) d[i][0] = (int)i;
  for (size_t j = 0; j <= lb; j++) d[0][j] = (int)j;
  for (size_t i = 1; i <= la; i++)
    for (size_t j = 1; j <= lb; j++) {
      int best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
      if (d[i - 1][j] + 1 < best) best = d[i - 1][j] + 1;
      if (d[i][j - 1] + 1 < best) best = d[i][j - 1] + 1;
      d[i][j] = best;
    }
  return d[la][lb];
}

const char *did_you_mean(const char *want, const char *const *names, int n) {
  int budget = strlen(want) < 4 ? 1 : 2, best = budget + 1;
  const char *pick = NULL;
  for (int i = 0; i < n && i < 100000; i++) {
    if (!names[i] || strcmp(names[i], want) == 0) continue;
    int d = strcasecmp(names[i], want) == 0 ? 0 : edit_distance(want, names[i]);
    if (d < best && d < (int)strlen(want)) { best = d; pick = names[i]; }   /* 'y' is no typo of 'x' */
  }
  return pick ? xprintf("; did you mean '%s'?", pick) : "";
}

void error_plain(const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fputs("nutc: error: ", stderr);
  vfprintf(stderr, fmt, ap);
  fputc('\n', stderr);
  va_end(ap);
  nutc_error_count++;
  nutc_unwind();
}

void warn_at(Pos p, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vreport(p, "warning", fmt, ap);
  va_end(ap);
}

void note_at(Pos p, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vreport(p, "note", fmt, ap);
  va_end(ap);
}

int nutc_catch(void (*fn)(void *), void *arg) {
  jmp_buf here, *outer = catch_point;
  catch_point = &here;
  if (setjmp(here)) { catch_point = outer; return 1; }
  fn(arg);
  catch_point = outer;
  return 0;
}
