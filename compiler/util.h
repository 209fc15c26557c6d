/*
 * util.h — the bottom layer of nutc: memory, growable arrays, interned
 * names, hash maps, source files and diagnostics.  Every pass includes it.
 */
#ifndef NUTC_UTIL_H
#define NUTC_UTIL_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdnoreturn.h>

#define NUTC_VERSION "0.1.0"

/* ---- memory ---------------------------------------------------------------
 * The compiler allocates from one arena and frees it whole at the end
 * (or when a fatal error unwinds to nutc_catch).  Never returns NULL. */
void *xalloc(size_t size);                 /* zeroed arena memory */
void *xrealloc_arr(void *old, size_t oldn, size_t newn, size_t elem);
char *xstrdup(const char *s);
char *xstrndup(const char *s, size_t n);
char *xprintf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void arena_free_all(void);
/* Give back memory from xalloc/xrealloc_arr before the end: a big chunk (a
 * long vector's data) is unmapped, anything else stays till the end. */
void xfree(void *p);
size_t arena_held(void);                   /* bytes the arena holds (NUTC_TIMES) */
/* Zeroed memory from a second pool, for what a pass needs only while it
 * runs (flatten.c's instances and symbols); scratch_release gives it all
 * back at once, arena_free_all too. */
void *scratch_alloc(size_t size);
void scratch_release(void);
/* Zeroed memory from a third pool, for the nodes of the classes' bodies
 * (parse.c): tree_release gives it all back once no pass will read them
 * again (main.c, when the one task is flattened), arena_free_all too. */
void *tree_alloc(size_t size);
void tree_release(void);
/* Zeroed memory for one equation's syntax at a time (parse.c reads an
 * equation's sides again from its text when a pass needs them): eq_release
 * empties it, keeping its first block for the next. */
void *eq_alloc(size_t size);
void eq_release(void);
/* Counts arena_free_all's: what was interned before a change is gone. */
unsigned arena_generation(void);

/* Growable array of T: declare `VEC(T) v = {0};`, push with vec_push. */
#define VEC(T) struct { T *data; int len, cap; }
#define vec_push(v, x)                                                        \
  do {                                                                        \
    if ((v)->len == (v)->cap) {                                               \
      int nc_ = (v)->cap ? 2 * (v)->cap : 8;                                  \
      (v)->data = xrealloc_arr((v)->data, (v)->cap, nc_, sizeof *(v)->data);  \
      (v)->cap = nc_;                                                         \
    }                                                                         \
    (v)->data[(v)->len++] = (x);                                              \
  } while (0)

/* Named vectors, for passing to functions (each VEC() is its own type). */
typedef VEC(int) IntVec;
typedef VEC(const char *) StrVec;

/* ---- interned names: equal names are equal pointers ---------------------- */
const char *intern(const char *s, size_t len);
const char *intern_str(const char *s);

/* ---- hash map from interned (or any stable) pointer / string to pointer -- */
typedef struct HashEntry { const char *key; void *val; } HashEntry;
typedef struct HashMap { HashEntry *buckets; int cap, used; } HashMap;
void *hashmap_get(HashMap *m, const char *key);        /* string compare */
void hashmap_put(HashMap *m, const char *key, void *val);

/* ---- growable string buffer ---------------------------------------------- */
typedef struct Buf { char *data; size_t len, cap; } Buf;
void buf_grow(Buf *b, size_t extra);      /* room for extra more bytes and the NUL */
static inline void buf_putc(Buf *b, char c) {   /* inline: emit.c puts 10^8 characters */
  if (b->len + 2 > b->cap) buf_grow(b, 1);
  b->data[b->len++] = c;
  b->data[b->len] = 0;
}
void buf_puts(Buf *b, const char *s);
void buf_printf(Buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* The shortest of %.15g, %.16g, %.17g that reads back as the same double. */
void buf_number(Buf *b, double v);
/* For generated C: s as a string literal (escaped: quotes, backslashes,
 * control and non-ASCII bytes, no trigraphs); v as a double literal
 * (NAN, INFINITY; negative ones in parentheses). */
void buf_c_string(Buf *b, const char *s);
void buf_c_number(Buf *b, double v);

/* ---- source files and positions ------------------------------------------ */
typedef struct SrcFile {
  const char *path;     /* as given / resolved, used in messages */
  const char *dir;      /* directory part, for resolving `use` */
  const char *text;     /* NUL-terminated contents */
  size_t len;
  int id;               /* its number in positions (Pos.file), given by the first pos_at; 0: none yet */
} SrcFile;

/* A place in a source file, in 8 bytes: every syntax node, flat expression,
 * variable and relation has one, millions in a big model.  file numbers the
 * SrcFile (pos_file gives it back; 0: a compiler-made node, no file); line
 * and col are 1-based, col counts bytes.  Make one with pos_at, which keeps
 * a column past POS_COL_MAX (a line longer than a MB) at the limit. */
typedef struct Pos {
  int line;
  unsigned col : 20;
  unsigned file : 12;
} Pos;
#define POS_COL_MAX ((1 << 20) - 1)
#define POS_FILES_MAX ((1 << 12) - 1)   /* distinct paths in one run */
Pos pos_at(SrcFile *f, long line, long col);
SrcFile *pos_file(Pos p);                  /* NULL for compiler-made nodes */
static inline bool pos_same(Pos a, Pos b) { return a.file == b.file && a.line == b.line && a.col == b.col; }
/* Where "out of memory" points, and why (flatten.c: the biggest array of
 * components); the message allocates nothing. */
void memory_blame(Pos p, const char *what);

SrcFile *srcfile_read(const char *path);   /* NULL when it cannot be read */
SrcFile *srcfile_from_string(const char *path, const char *text);
const char *pos_str(Pos p);                /* "file:line" */

/* ---- diagnostics -----------------------------------------------------------
 * error_at prints
 *     file:line:col: error: message
 *       <the source line>
 *       ^
 * to stderr and unwinds: to the innermost nutc_catch if one is active,
 * otherwise exit(1).  note_at / warn_at print and return. */
noreturn void error_at(Pos p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
noreturn void error_plain(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "; did you mean 'x'?" for the name of names[0..n) nearest to want (a
 * couple of edits, or the same letters but for case), else "" (arena). */
const char *did_you_mean(const char *want, const char *const *names, int n);
void warn_at(Pos p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void note_at(Pos p, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Print without unwinding; the caller decides (used for lists of problems). */
void report_at(Pos p, const char *kind, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
extern int nutc_error_count;
/* After report_at(..., "error", ...) and notes: unwind as error_at does. */
noreturn void nutc_unwind(void);

/* Run fn(arg) so that error_at returns here with status 1 instead of
 * exiting (used by tests and the fuzzer).  Returns 0 when fn returned. */
int nutc_catch(void (*fn)(void *), void *arg);

#endif
