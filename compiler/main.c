/*
 * main.c — the nutc command line: check, plan, graph, emit, build, run.
 */
#include "explain.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <dirent.h>
#include <utime.h>
#include <time.h>
#include <unistd.h>

static const char usage[] =
  "usage: nutc COMMAND FILE [options]\n"
  "\n"
  "  nutc check FILE...                  parse and check every class and task\n"
  "  nutc plan  FILE [-t TASK] [--why X] the plan in words: steps, loops, multi-port forms;\n"
  "                                      --why X: how X is computed, or what to give for it\n"
  "  nutc graph FILE [-t TASK] [--all] [--svg] [-o OUT]   the oriented graph as Graphviz DOT\n"
  "                                      (--all: before planning; --svg: rendered by dot)\n"
  "  nutc emit  FILE [-t TASK] [-o X.c]  the generated C\n"
  "  nutc build FILE [-t TASK] -o X      a standalone simulator\n"
  "  nutc run   FILE [-t TASK] [simulator options]   build and run it; CSV on stdout\n"
  "\n"
  "simulator options: -p name=value, --t1 T, --dt DT, --method rk4|dopri5|cvode|twolevel,\n"
  "  --rtol R, --atol A, --jacobian auto|dense|band|sparse, -o FILE.csv, --plot FILE.svg,\n"
  "  --stats, --params, --help\n"
  "\n"
  "environment: NUTPATH (where `use` looks), NUTC_HOME (the nutc tree), CC, NUTC_SIM_CFLAGS\n";

typedef struct Args {
  const char *cmd;
  const char *files[64]; int nfiles;
  const char *task;
  const char *out;
  bool all, svg;
  const char *why;
  char **rest; int nrest;    /* passed to the simulator */
} Args;

/* ---- where nutc lives ----------------------------------------------------------------- */
static const char *exe_dir(void) {
  static char dir[PATH_MAX];
  if (dir[0]) return dir;
  ssize_t n = readlink("/proc/self/exe", dir, sizeof dir - 1);
  if (n <= 0) { strcpy(dir, "."); return dir; }
  dir[n] = 0;
  char *slash = strrchr(dir, '/');
  if (slash) *slash = 0;
  return dir;
}

/* The tree holding runtime/ and classes/: NUTC_HOME, else the parent of the binary's directory. */
static const char *home_dir(void) {
  const char *h = getenv("NUTC_HOME");
  if (h && *h) return h;
  return xprintf("%s/..", exe_dir());
}

/* ---- front end ------------------------------------------------------------------------- */
static void phase(const char *name);

static Program *load(Args *a) {
  phase(NULL);
  if (!getenv("NUTC_CLASSES")) setenv("NUTC_CLASSES", xprintf("%s/classes", home_dir()), 1);
  for (int i = 0; i < a->nfiles; i++) {
    struct stat st;
    if (stat(a->files[i], &st) != 0) error_plain("cannot read '%s': %s", a->files[i], strerror(errno));
    if (S_ISDIR(st.st_mode)) error_plain("'%s' is a directory, not a class file", a->files[i]);
  }
  return parse_program(a->files, a->nfiles);
}

static SrcFile *main_file(Program *prog) { return prog->files.data[0]; }

/* NUTC_TIMES=1 prints how long each pass took, wall clock and processor
 * time (for bench/; the second does not count other programs' load). */
static double now(clockid_t clock) {
  struct timespec ts;
  clock_gettime(clock, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double phase_start, phase_cpu;

/* Resident memory now (peak is getrusage's): what a pass gave back shows here. */
static long resident_kb(void) {
  long pages = 0, resident = 0;
  FILE *f = fopen("/proc/self/statm", "r");
  if (!f) return -1;
  if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = -1;
  fclose(f);
  return resident < 0 ? -1 : resident * (sysconf(_SC_PAGESIZE) >> 10);
}

static void phase(const char *name) {
  const char *env = getenv("NUTC_TIMES");
  bool on = env && *env && *env != '0';
  double t = now(CLOCK_MONOTONIC), c = now(CLOCK_PROCESS_CPUTIME_ID);
  if (on && name) {
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    fprintf(stderr, "nutc: %-8s %.3f s  (cpu %.3f s)  arena %zu KB  resident %ld KB  peak %ld KB\n", name,
            t - phase_start, c - phase_cpu, arena_held() >> 10, resident_kb(), ru.ru_maxrss);
  }
  phase_start = t;
  phase_cpu = c;
}

static Plan *plan_for(Args *a, Program *prog) {
  phase("parse");
  Task *t = find_task(prog, a->task, main_file(prog));
  Model *m = flatten_task(prog, t);
  phase("flatten");
  Plan *p = plan_task(m);
  phase("plan");
  return p;
}

static int cmd_check(Args *a) {
  Program *prog = load(a);
  for (int i = 0; i < prog->classes.len; i++) flatten_check_class(prog, prog->classes.data[i]);
  for (int i = 0; i < prog->tasks.len; i++) {
    Model *m = flatten_task(prog, prog->tasks.data[i]);
    plan_task(m);
    emit_check_params(m);
  }
  printf("%s: %d classes, %d tasks: ok\n", a->files[0], prog->classes.len, prog->tasks.len);
  return 0;
}

static FILE *open_out(const char *path) {
  if (!path || strcmp(path, "-") == 0) return stdout;
  FILE *f = fopen(path, "w");
  if (!f) error_plain("cannot write '%s': %s", path, strerror(errno));
  return f;
}

static int close_out(FILE *f, const char *path) {
  if (f == stdout) return fflush(f) == 0 ? 0 : 1;
  if (fclose(f) != 0) error_plain("cannot write '%s': %s", path, strerror(errno));
  return 0;
}

static int cmd_plan(Args *a) {
  if (a->why) {
    Program *prog = load(a);
    Model *m = flatten_task(prog, find_task(prog, a->task, main_file(prog)));
    plan_why(m, a->why, stdout);
    return 0;
  }
  Plan *p = plan_for(a, load(a));
  plan_print(p, stdout);
  return 0;
}

/* The directory of PATH that holds an executable `name`, or NULL. */
static const char *in_path(const char *name) {
  const char *path = getenv("PATH");
  while (path && *path) {
    const char *colon = strchr(path, ':');
    size_t n = colon ? (size_t)(colon - path) : strlen(path);
    const char *cand = xprintf("%.*s/%s", (int)n, n ? path : ".", name);
    if (access(cand, X_OK) == 0) return cand;
    path += n + (colon ? 1 : 0);
    if (!colon) break;
  }
  return NULL;
}

static int run_argv(char **argv);

static int cmd_graph(Args *a) {
  Program *prog = load(a);
  Task *t = find_task(prog, a->task, main_file(prog));
  Model *m = flatten_task(prog, t);
  const char *dot = NULL;
  if (a->svg && !(dot = in_path("dot")))
    error_plain("--svg renders the graph with Graphviz, but 'dot' is not installed (Debian: apt-get install graphviz);\n"
                "  without --svg, nutc graph writes the DOT text, which any Graphviz viewer reads");
  Plan *p = a->all ? NULL : plan_task(m);
  if (!a->svg) {
    FILE *f = open_out(a->out);
    graph_print_dot(m, p, a->all, f);
    return close_out(f, a->out);
  }
  const char *tmp = getenv("TMPDIR");
  char *gv = xprintf("%s/nutc-graph-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  int fd = mkstemp(gv);
  if (fd < 0) error_plain("cannot make a temporary file: %s", strerror(errno));
  FILE *f = fdopen(fd, "w");
  graph_print_dot(m, p, a->all, f);
  if (fclose(f) != 0) { unlink(gv); error_plain("cannot write '%s': %s", gv, strerror(errno)); }
  char *argv[] = {(char *)dot, "-Tsvg", gv, a->out ? "-o" : NULL, (char *)a->out, NULL};
  fflush(stdout);
  int status = run_argv(argv);
  unlink(gv);
  if (status != 0) error_plain("dot failed (status %d) rendering the graph", status);
  return 0;
}

static int cmd_emit(Args *a) {
  Plan *p = plan_for(a, load(a));
  FILE *f = open_out(a->out);
  emit_c(p, f);
  int status = close_out(f, a->out);
  phase("emit");
  return status;
}

/* ---- building a simulator -------------------------------------------------------------- */
static int run_argv(char **argv) {
  pid_t pid = fork();
  if (pid < 0) error_plain("cannot start %s: %s", argv[0], strerror(errno));
  if (pid == 0) {
    execvp(argv[0], argv);
    fprintf(stderr, "nutc: error: cannot run %s: %s\n", argv[0], strerror(errno));
    _exit(127);
  }
  int status;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) error_plain("waiting for %s: %s", argv[0], strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

typedef VEC(char *) ArgVec;

/* Splits a space-separated flag list into argv words. */
static void push_words(ArgVec *argv, const char *s) {
  while (s && *s) {
    while (*s == ' ') s++;
    const char *e = s;
    while (*e && *e != ' ') e++;
    if (e > s) vec_push(argv, xstrndup(s, (size_t)(e - s)));
    s = e;
  }
}

static void compile(Plan *p, const char *csrc, const char *exe) {
  const char *home = home_dir();
  ArgVec argv = {0};
  const char *cc = getenv("CC");
  vec_push(&argv, xstrdup(cc && *cc ? cc : "cc"));
  push_words(&argv, NUTC_CFLAGS);
  vec_push(&argv, xstrdup("-std=c11"));
  vec_push(&argv, xstrdup("-fno-math-errno"));   /* lets cc share repeated sqrt/exp of inlined funs */
  vec_push(&argv, xstrdup("-D_POSIX_C_SOURCE=200809L"));
  push_words(&argv, getenv("NUTC_SIM_CFLAGS"));
  vec_push(&argv, xprintf("-I%s/runtime", home));
  vec_push(&argv, xstrdup(csrc));
  for (int i = 0; i < p->m->cfiles.len; i++) {
    vec_push(&argv, xprintf("-I%s", srcfile_from_string(p->m->cfiles.data[i], "")->dir));
    vec_push(&argv, xstrdup(p->m->cfiles.data[i]));
  }
  vec_push(&argv, xprintf("%s/libnutrt.a", getenv("NUTC_LIBDIR") ? getenv("NUTC_LIBDIR") : exe_dir()));
  push_words(&argv, NUTC_RT_LIBS);
  vec_push(&argv, xstrdup("-o"));
  vec_push(&argv, xstrdup(exe));
  vec_push(&argv, NULL);
  if (run_argv(argv.data) != 0) error_plain("the C compiler failed on the generated code (%s)", csrc);
}

static char *temp_dir(void) {
  const char *tmp = getenv("TMPDIR");
  char *dir = xprintf("%s/nutc-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  if (!mkdtemp(dir)) error_plain("cannot make a temporary directory: %s", strerror(errno));
  return dir;
}

/* ---- the simulator cache --------------------------------------------------------------------
 * `nutc run` of an unchanged task reuses the simulator it built before:
 * the key hashes the generated C, the compiler and its flags, the runtime
 * library and the C methods' sources.  $NUTC_CACHE (else
 * $XDG_CACHE_HOME/nutc, else ~/.cache/nutc); NUTC_CACHE=off disables it. */
#define CACHE_KEEP 200   /* simulators kept; the oldest go first */

static uint64_t fnv(uint64_t h, const void *data, size_t n) {
  const unsigned char *p = data;
  for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

static uint64_t fnv_str(uint64_t h, const char *s) { return fnv(h, s ? s : "", s ? strlen(s) + 1 : 1); }

static uint64_t fnv_file(uint64_t h, const char *path) {
  SrcFile *f = srcfile_read(path);
  return f ? fnv(h, f->text, f->len) : fnv_str(h, path);
}

static const char *cache_dir(void) {
  const char *c = getenv("NUTC_CACHE");
  if (c && strcmp(c, "off") == 0) return NULL;
  const char *dir = c && *c ? c : NULL;
  if (!dir && getenv("XDG_CACHE_HOME") && *getenv("XDG_CACHE_HOME")) dir = xprintf("%s/nutc", getenv("XDG_CACHE_HOME"));
  if (!dir && getenv("HOME") && *getenv("HOME")) dir = xprintf("%s/.cache/nutc", getenv("HOME"));
  if (!dir) return NULL;
  char *p = xstrdup(dir);   /* mkdir -p */
  for (char *s = p + 1; *s; s++)
    if (*s == '/') { *s = 0; mkdir(p, 0755); *s = '/'; }
  mkdir(p, 0755);
  struct stat st;
  return stat(p, &st) == 0 && S_ISDIR(st.st_mode) && access(p, W_OK) == 0 ? p : NULL;
}

static uint64_t cache_key(Plan *p, const char *csrc, size_t len) {
  uint64_t h = fnv(1469598103934665603ull, csrc, len);
  h = fnv_str(h, getenv("CC"));
  h = fnv_str(h, NUTC_CFLAGS);
  h = fnv_str(h, getenv("NUTC_SIM_CFLAGS"));
  h = fnv_str(h, NUTC_RT_LIBS);
  struct stat st;
  const char *lib = xprintf("%s/libnutrt.a", getenv("NUTC_LIBDIR") ? getenv("NUTC_LIBDIR") : exe_dir());
  if (stat(lib, &st) == 0) {
    h = fnv(h, &st.st_size, sizeof st.st_size);
    h = fnv(h, &st.st_mtime, sizeof st.st_mtime);
  }
  for (int i = 0; i < p->m->cfiles.len; i++) h = fnv_file(h, p->m->cfiles.data[i]);
  return h;
}

/* Keep the cache to CACHE_KEEP simulators, dropping the least recently used. */
static void cache_trim(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return;
  VEC(const char *) names = {0};
  VEC(long) times = {0};
  struct dirent *e;
  while ((e = readdir(d))) {
    if (e->d_name[0] == '.') continue;
    const char *path = xprintf("%s/%s", dir, e->d_name);
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
    vec_push(&names, path);
    vec_push(&times, (long)st.st_atime);
  }
  closedir(d);
  while (names.len > CACHE_KEEP) {
    int old = 0;
    for (int i = 1; i < names.len; i++)
      if (times.data[i] < times.data[old]) old = i;
    unlink(names.data[old]);
    names.data[old] = names.data[names.len - 1]; times.data[old] = times.data[names.len - 1];
    names.len--; times.len--;
  }
}

/* The simulator for plan p: from the cache, or built into it (or into a
 * temporary directory when there is no cache: *tmpdir is then set). */
static const char *simulator_for(Args *a, Plan *p, char **tmpdir) {
  char *text = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&text, &len);
  if (!mem) error_plain("out of memory");
  emit_c(p, mem);
  fclose(mem);
  phase("emit");
  const char *dir = cache_dir();
  *tmpdir = NULL;
  if (!dir) { *tmpdir = temp_dir(); dir = *tmpdir; }
  uint64_t key = cache_key(p, text, len);
  const char *exe = xprintf("%s/%s-%016llx", dir, p->m->task->name, (unsigned long long)key);
  if (!*tmpdir && access(exe, X_OK) == 0) {
    utime(exe, NULL);   /* recently used */
    free(text);
    phase("cache");
    return exe;
  }
  const char *csrc = xprintf("%s.%d.c", exe, (int)getpid());
  const char *part = xprintf("%s.%d.part", exe, (int)getpid());
  FILE *f = open_out(csrc);
  fwrite(text, 1, len, f);
  close_out(f, csrc);
  free(text);
  compile(p, csrc, part);
  unlink(csrc);
  if (rename(part, exe) != 0) error_plain("cannot write '%s': %s", exe, strerror(errno));
  phase("cc");
  if (!*tmpdir) cache_trim(dir);
  (void)a;
  return exe;
}

static void remove_tree(const char *dir, const char *const *files, int n) {
  for (int i = 0; i < n; i++) unlink(files[i]);
  rmdir(dir);
}

static int copy_file(const char *from, const char *to) {
  FILE *in = fopen(from, "rb");
  if (!in) error_plain("cannot read '%s': %s", from, strerror(errno));
  const char *part = xprintf("%s.part", to);
  FILE *out = fopen(part, "wb");
  if (!out) error_plain("cannot write '%s': %s", to, strerror(errno));
  char buf[65536];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, in)) > 0)
    if (fwrite(buf, 1, n, out) != n) error_plain("cannot write '%s': %s", to, strerror(errno));
  fclose(in);
  if (fclose(out) != 0 || chmod(part, 0755) != 0 || rename(part, to) != 0)
    error_plain("cannot write '%s': %s", to, strerror(errno));
  return 0;
}

static void drop_tmp(char *tmpdir, const char *exe) {
  if (!tmpdir) return;
  const char *files[] = {exe};
  remove_tree(tmpdir, files, 1);
}

static int cmd_build(Args *a) {
  if (!a->out) error_plain("build needs -o SIMULATOR");
  Plan *p = plan_for(a, load(a));
  char *tmpdir;
  const char *exe = simulator_for(a, p, &tmpdir);
  copy_file(exe, a->out);
  drop_tmp(tmpdir, exe);
  return 0;
}

static int cmd_run(Args *a) {
  Plan *p = plan_for(a, load(a));
  char *tmpdir;
  const char *exe = simulator_for(a, p, &tmpdir);
  ArgVec argv = {0};
  vec_push(&argv, (char *)exe);
  for (int i = 0; i < a->nrest; i++) vec_push(&argv, a->rest[i]);
  vec_push(&argv, NULL);
  fflush(stdout);
  int status = run_argv(argv.data);
  drop_tmp(tmpdir, exe);
  return status;
}

/* ---- arguments ----------------------------------------------------------------------------- */
static Args parse_args(int argc, char **argv) {
  Args a = {0};
  a.cmd = argv[1];
  bool run = strcmp(a.cmd, "run") == 0;
  a.rest = xalloc(sizeof(char *) * (size_t)argc);
  for (int i = 2; i < argc; i++) {
    const char *s = argv[i];
    bool has_next = i + 1 < argc;
    if (strcmp(s, "-t") == 0 && has_next) { a.task = argv[++i]; continue; }
    if (strcmp(s, "--all") == 0 && !run) { a.all = true; continue; }
    if (strcmp(s, "--svg") == 0 && !run) { a.svg = true; continue; }
    if (strcmp(s, "--why") == 0 && has_next && !run) { a.why = argv[++i]; continue; }
    if (strcmp(s, "-o") == 0 && has_next && !run) { a.out = argv[++i]; continue; }
    if (s[0] == '-' && !run) error_plain("unknown option '%s' for '%s' (see nutc --help)", s, a.cmd);
    if (s[0] != '-' && a.nfiles == 0) { a.files[a.nfiles++] = s; continue; }
    if (s[0] != '-' && !run) {
      if (a.nfiles == 64) error_plain("too many files");
      a.files[a.nfiles++] = s;
      continue;
    }
    a.rest[a.nrest++] = argv[i];
  }
  if (a.nfiles == 0) error_plain("'%s' needs a class file (see nutc --help)", a.cmd);
  if (a.nfiles > 1 && strcmp(a.cmd, "check") != 0) error_plain("'%s' takes one class file", a.cmd);
  return a;
}

int main(int argc, char **argv) {
  if (argc < 2 || strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "help") == 0) {
    fputs(usage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  if (strcmp(argv[1], "--version") == 0) { printf("nutc %s\n", NUTC_VERSION); return 0; }
  static const struct { const char *name; int (*fn)(Args *); } cmds[] = {
    {"check", cmd_check}, {"plan", cmd_plan}, {"graph", cmd_graph},
    {"emit", cmd_emit}, {"build", cmd_build}, {"run", cmd_run},
  };
  for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
    if (strcmp(argv[1], cmds[i].name) == 0) {
      Args a = parse_args(argc, argv);
      int status = cmds[i].fn(&a);
      arena_free_all();
      return status;
    }
  fprintf(stderr, "nutc: error: unknown command '%s'\n%s", argv[1], usage);
  return 2;
}
