/*
 * fuzz_nutc.c — libFuzzer harness over the whole front end of nutc:
 * lexing, parsing, flattening every class with its defaults (what `nutc
 * check` does), and for every task flattening, planning, the plan in words
 * and the generated C (written to /dev/null).
 *
 * Errors unwind through nutc_catch (util.h) instead of exiting; the arena is
 * freed after every input, so that LeakSanitizer sees only real leaks.
 * nutc's own messages go to /dev/null (the stdio stream `stderr` is
 * replaced; the sanitizers and libFuzzer write to file descriptor 2).
 *
 *   make fuzz                 build build/fuzz_nutc and run it (FUZZ_TIME s)
 *   build/fuzz_nutc CRASH     replay one input
 *   FUZZ_VERBOSE=1 ...        show nutc's messages
 */
#define _GNU_SOURCE 1   /* memmem */
#include "graph.h"
#include "unitcheck.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static FILE *devnull;

/* nutc allocates from its arena, freed whole after every input, so that
 * ASan's quarantine of freed memory (256 MB by default) would only hand out
 * fresh pages each time: a small one makes runs 1.3-1.8x faster.  The
 * environment's ASAN_OPTIONS still win. */
const char *__asan_default_options(void);
const char *__asan_default_options(void) { return "quarantine_size_mb=1"; }

typedef struct Input { const char *text; size_t len; } Input;

/* One class checked with its defaults, errors caught. */
typedef struct ClassJob { Program *prog; Class *cls; } ClassJob;
static void check_class(void *arg) {
  ClassJob *j = arg;
  flatten_check_class(j->prog, j->cls);
  units_check_class(j->prog, j->cls);
}

/* One task: flatten, plan, explain, emit. */
typedef struct TaskJob { Program *prog; Task *task; } TaskJob;
static void do_task(void *arg) {
  TaskJob *j = arg;
  Model *m = flatten_task(j->prog, j->task);
  units_check_task(j->prog, j->task);
  Plan *p = plan_task(m);
  emit_check_params(m);
  plan_print(p, devnull);
  emit_c(p, devnull);
}

typedef struct Whole { Input in; Program *prog; SrcFile *file; } Whole;
static void parse_only(void *arg) {
  Whole *w = arg;
  char *text = xalloc(w->in.len + 1);
  memcpy(text, w->in.text, w->in.len);
  SrcFile *f = srcfile_from_string("fuzz-input.nut", text);
  f->len = w->in.len;
  w->file = f;
  w->prog = xalloc(sizeof *w->prog);
  parse_file_into(w->prog, f);
}

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc; (void)argv;
  devnull = fopen("/dev/null", "w");
  if (!getenv("FUZZ_VERBOSE")) stderr = devnull;
  /* `use` finds the knowledge base as nutc would */
  if (!getenv("NUTPATH")) setenv("NUTPATH", "classes", 1);
  nutc_limits = (NutcLimits){200, 5000, 20000};   /* small models: many runs a second */
  return 0;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size) {
  if (size > 1 << 16) return 0;
  /* keep the fuzzer away from device and process files through `use` */
  if (memmem(data, size, "/proc", 5) || memmem(data, size, "/dev", 4) || memmem(data, size, "/sys", 4))
    return 0;
  Whole w = {{(const char *)data, size}, NULL, NULL};
  if (nutc_catch(parse_only, &w) == 0) {
    Program *prog = w.prog;
    /* the classes of the input itself; those of the files it uses (the
     * knowledge base) are the same in every run and flattened through its
     * tasks anyway */
    for (int i = 0; i < prog->classes.len; i++) {
      if (pos_file(prog->classes.data[i]->pos) != w.file) continue;
      ClassJob j = {prog, prog->classes.data[i]};
      nutc_catch(check_class, &j);
    }
    for (int i = 0; i < prog->tasks.len; i++) {
      TaskJob j = {prog, prog->tasks.data[i]};
      nutc_catch(do_task, &j);
    }
  }
  arena_free_all();
  return 0;
}
