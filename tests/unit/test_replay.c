/* test_replay.c — the fuzzer's harness (fuzz/fuzz_nutc.c), without
 * libFuzzer, on every malformed input of tests/bad/ and every fuzzer find
 * of tests/fuzz/: parse, check each class, and flatten, plan and emit each
 * task in one process, errors caught by nutc_catch, the arena freed after
 * each input — as the fuzzer runs them, and unlike nutc, which exits at the
 * first error.
 *
 * Every input of tests/bad/ must end in a caught error, and the process must
 * get through all of them.  Under `make sanitize` LeakSanitizer looks at the
 * process's end: memory an error's unwinding left behind (a message built in
 * a malloc'ed buffer, as the inheritance-cycle message once was) shows there,
 * which a nutc process that exits on the error hides. */
#include "../../fuzz/fuzz_nutc.c"

#include <dirent.h>

#include "check.h"

static char root[4096];

/* The caught errors of one input: parse, then each class, then each task. */
static int caught_errors(const char *text, size_t len) {
  int errors = 0;
  Whole w = {{text, len}, NULL, NULL};
  if (nutc_catch(parse_only, &w) != 0) {
    errors++;
  } else {
    for (int i = 0; i < w.prog->classes.len; i++) {
      if (pos_file(w.prog->classes.data[i]->pos) != w.file) continue;
      ClassJob j = {w.prog, w.prog->classes.data[i]};
      errors += nutc_catch(check_class, &j) != 0;
    }
    for (int i = 0; i < w.prog->tasks.len; i++) {
      TaskJob j = {w.prog, w.prog->tasks.data[i]};
      errors += nutc_catch(do_task, &j) != 0;
    }
  }
  arena_free_all();
  return errors;
}

static char *read_file(const char *path, size_t *len) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 1 << 16, n = 0;
  char *s = malloc(cap);
  for (size_t k; s && (k = fread(s + n, 1, cap - n, f)) > 0;) {
    n += k;
    if (n == cap) s = realloc(s, cap *= 2);
  }
  fclose(f);
  *len = n;
  return s;
}

/* Each .nut file of root/dir through the harness; must_fail: each must end
 * in an error.  Returns how many were read. */
static int replay_dir(const char *dir, bool must_fail) {
  char path[8192];
  snprintf(path, sizeof path, "%s/%s", root, dir);
  DIR *d = opendir(path);
  if (!d) return 0;
  int n = 0;
  for (struct dirent *e; (e = readdir(d));) {
    size_t l = strlen(e->d_name);
    if (l < 5 || strcmp(e->d_name + l - 4, ".nut") != 0) continue;
    snprintf(path, sizeof path, "%s/%s/%s", root, dir, e->d_name);
    size_t len;
    char *text = read_file(path, &len);
    if (!text) continue;
    int errors = caught_errors(text, len);
    free(text);
    char name[512];
    snprintf(name, sizeof name, "replay.%s.%s", dir, e->d_name);
    if (must_fail) check_true(name, errors > 0, "no error caught");
    else printf("PASS %s\n", name);   /* it came back: no crash, no hang */
    n++;
  }
  closedir(d);
  return n;
}

int main(void) {
  /* run from tests/out/<build>.<pid> (tests/run.sh): the project is 3 up */
  const char *out = getenv("TEST_OUT");
  snprintf(root, sizeof root, "%s", out ? out : ".");
  strncat(root, out ? "/../../.." : "", sizeof root - strlen(root) - 1);
  char classes[8192];
  snprintf(classes, sizeof classes, "%s/classes", root);
  setenv("NUTPATH", classes, 1);
  LLVMFuzzerInitialize(NULL, NULL);
  int bad = replay_dir("tests/bad", true);
  int finds = replay_dir("tests/fuzz", false);
  check_true("replay.found_inputs", bad >= 50 && finds >= 1, "tests/bad or tests/fuzz not found");
  CHECK_DONE();
}
