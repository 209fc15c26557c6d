/*
 * main.c — the nutc command line: check, plan, graph, emit, build, run.
 */
#include "build.h"
#include "explain.h"
#include "fmu.h"
#include "unitcheck.h"
#include "units.h"
#include "view.h"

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
  "  nutc fmu   FILE [-t TASK] -o NAME.fmu   an FMI 2.0 FMU (Model Exchange and Co-Simulation)\n"
  "  nutc view  FILE [-t TASK] [-o view.html] [--run | --data F.csv] [--serve [--port N]]\n"
  "                                      every task as one HTML page: block schemes, forms, plan, why, plots\n"
  "  build, run: --mpi [-np N]             a study's points on N MPI ranks (mpicc, mpirun)\n"
  "  any command: --units=strict (warn of what declares no unit), --units=off (no unit check)\n"
  "\n"
  "simulator options: -p name=value, --t0 T, --t1 T, --dt DT, --method rk4|dopri5|cvode|twolevel,\n"
  "  --rtol R, --atol A, --jacobian auto|dense|band|sparse, --start values|static|steady,\n"
  "  -o FILE.csv, --plot FILE.svg, --stats, --params, --help (the simulator's own list);\n"
  "  studies: --jobs N, --samples N, --seed S, --summary FILE.csv\n"
  "\n"
  "environment: NUTPATH (where `use` looks), NUTC_HOME (a nutc tree instead of this installation), NUTC_CLASSES (the\n"
  "  knowledge base), NUTC_LIBDIR (where libnutrt.a is), CC, NUTC_SIM_CFLAGS, NM,\n"
  "  NUTC_CACHE (run's simulators; default $XDG_CACHE_HOME/nutc, else ~/.cache/nutc; off: none),\n"
  "  NUTC_TIMES=1 (each pass's time and memory), TMPDIR\n";

typedef struct Args {
  const char *cmd;
  const char *files[64]; int nfiles;
  const char *task;
  const char *out;
  bool all, svg;
  const char *why;
  bool view_run, serve;      /* nutc view --run, --serve */
  const char *data; int port;
  char **rest; int nrest;    /* passed to the simulator */
  bool mpi; int np;          /* --mpi [-np N]: a study on MPI ranks (docs/studies.md) */
} Args;

/* ---- front end ------------------------------------------------------------------------- */
static void phase(const char *name);

static Program *load(Args *a) {
  phase(NULL);
  if (!getenv("NUTC_CLASSES")) setenv("NUTC_CLASSES", classes_dir(), 1);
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

/* The flat model of a task whose relations are checked in units. */
static Model *flatten_checked(Program *prog, Task *t) {
  Model *m = flatten_task(prog, t);
  units_check_task(prog, t);
  return m;
}

static Plan *plan_for(Args *a, Program *prog) {
  phase("parse");
  Task *t = find_task(prog, a->task, main_file(prog));
  Model *m = flatten_checked(prog, t);
  check_methods(m);
  program_drop_bodies(prog);   /* the one task is flat: the plan and the C need only the model */
  phase("flatten");
  Plan *p = plan_task(m);
  lindiff_emit(p);   /* a linear or frequency task's exact derivatives (for emit_c) */
  phase("plan");
  return p;
}

static int cmd_check(Args *a) {
  Program *prog = load(a);
  for (int i = 0; i < prog->classes.len; i++) flatten_check_class(prog, prog->classes.data[i]);
  units_check_program(prog);   /* before the plans: a wrong join is the cause of what they would say */
  for (int i = 0; i < prog->tasks.len; i++) {
    Model *m = flatten_task(prog, prog->tasks.data[i]);
    check_methods(m);
    lindiff_emit(plan_task(m));   /* what a linear or frequency task refuses, as nutc run does */
    emit_check_params(m);
  }
  for (int i = 0; i < a->nfiles; i++) printf("%s%s", i ? ", " : "", a->files[i]);   /* every file checked */
  printf(": %d classes, %d tasks: ok\n", prog->classes.len, prog->tasks.len);
  return 0;
}

static int cmd_plan(Args *a) {
  if (a->why) {
    Program *prog = load(a);
    Model *m = flatten_checked(prog, find_task(prog, a->task, main_file(prog)));
    plan_why(m, a->why, stdout);
    return out_commit(stdout, NULL);
  }
  Plan *p = plan_for(a, load(a));
  plan_print(p, stdout);
  lindiff_print(p, stdout);
  return out_commit(stdout, NULL);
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

static int cmd_graph(Args *a) {
  Program *prog = load(a);
  Task *t = find_task(prog, a->task, main_file(prog));
  Model *m = flatten_checked(prog, t);
  const char *dot = NULL;
  if (a->svg && !(dot = in_path("dot")))
    error_plain("--svg renders the graph with Graphviz, but 'dot' is not installed (Debian: apt-get install graphviz);\n"
                "  without --svg, nutc graph writes the DOT text, which any Graphviz viewer reads");
  Plan *p = a->all ? NULL : plan_task(m);
  if (!a->svg) {
    FILE *f = out_open(a->out);
    graph_print_dot(m, p, a->all, f);
    return out_commit(f, a->out);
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
  FILE *f = out_open(a->out);
  emit_c(p, f);
  int status = out_commit(f, a->out);
  phase("emit");
  return status;
}

static int cmd_build(Args *a) {
  if (!a->out) error_plain("build needs -o SIMULATOR");
  build_simulator(plan_for(a, load(a)), a->out);
  return 0;
}

/* The parameter of m named name (len bytes), or NULL. */
static const FParam *param_named(Model *m, const char *name, size_t len) {
  for (int k = 0; k < m->params.len; k++)
    if (strlen(m->params.data[k].name) == len && strncmp(m->params.data[k].name, name, len) == 0)
      return &m->params.data[k];
  return NULL;
}

/* -p name=210bar (210[bar], "210 bar"): nutc has the units database, the
 * simulator knows only each parameter's own unit, so the value goes on in
 * SI, checked against the parameter's dimension.  Anything else goes on as
 * written, for the simulator to judge. */
static void params_in_si(Model *m, char **rest, int nrest) {
  for (int i = 0; i + 1 < nrest; i++) {
    if (strcmp(rest[i], "-p") != 0) continue;
    char *arg = rest[++i], *eq = strchr(arg, '='), *end;
    if (!eq) continue;
    double x = strtod(eq + 1, &end);
    const FParam *p = param_named(m, arg, (size_t)(eq - arg));
    if (end == eq + 1 || !p) continue;
    while (*end == ' ') end++;
    size_t len = strlen(end);
    if (!len) continue;
    SrcFile *src = xalloc(sizeof *src);
    src->path = "-p"; src->text = arg; src->len = strlen(arg);
    Pos pos = pos_at(src, 1, (int)(end - arg) + 1);
    if (*end == '[' && end[len - 1] == ']') { end++; len -= 2; }
    const Unit *u = unit_parse(xstrndup(end, len), pos);
    if (p->unit && !dim_equal(u->dim, p->unit->dim))
      error_at(pos, "a value in %s (%s) for %s, which is in %s (%s)", u->text, dim_text(u->dim), p->name,
               p->unit->text, dim_text(p->unit->dim));
    rest[i] = xprintf("%.*s=%.17g", (int)(eq - arg), arg, unit_to_si(u, x));
  }
}

static int cmd_fmu(Args *a) {
  if (!a->out) error_plain("fmu needs -o NAME.fmu");
  Program *prog = load(a);
  phase("parse");
  Model *m = flatten_checked(prog, find_task(prog, a->task, main_file(prog)));
  check_methods(m);
  fmu_export(m, a->out);
  phase("fmu");
  return 0;
}

static int cmd_run(Args *a) {
  Plan *p = plan_for(a, load(a));
  params_in_si(p->m, a->rest, a->nrest);
  return run_simulator(p, a->rest, a->nrest);
}

static int cmd_view(Args *a) {
  if (a->view_run && a->data) error_plain("view takes --run or --data, not both");
  ViewOpts o = {a->files[0], a->task, a->view_run, a->data, a->serve};
  Program *prog = load(a);
  if (a->serve) return view_serve(prog, &o, a->port);
  if (!a->out) a->out = "view.html";
  const char *page = view_page(prog, &o);
  FILE *f = out_open(a->out);
  fputs(page, f);
  int status = out_commit(f, a->out);
  phase("view");
  if (status == 0 && strcmp(a->out, "-") != 0) fprintf(stderr, "nutc: wrote %s (%zu bytes): open it in a browser\n", a->out, strlen(page));
  return status;
}

/* ---- arguments ----------------------------------------------------------------------------- */
static int port_number(const char *s) {
  char *end;
  long n = strtol(s, &end, 10);
  if (*end || n < 1 || n > 65535) error_plain("--port takes a port number from 1 to 65535, not '%s'", s);
  return (int)n;
}

/* An option that takes a value, written last without one: say what it
 * takes, not that the option is unknown (nutc plan f.nut --why). */
static void missing_value(const char *s, bool run, bool view) {
  static const char *const takes[][2] = {
    {"-t", "a task's name: -t TASK"}, {"--why", "a variable's name: --why NAME"},
    {"-o", "a file's name: -o FILE"}, {"--data", "a CSV file's name: --data FILE"},
    {"--port", "a port number: --port N"}, {"-np", "a number of MPI ranks: -np N"},
  };
  for (size_t k = 0; k < sizeof takes / sizeof *takes; k++)
    if (strcmp(s, takes[k][0]) == 0 && (k == 0 || (run ? k == 5 : k < 3 || (view && k < 5))))
      error_plain("'%s' takes %s", s, takes[k][1]);
}

static Args parse_args(int argc, char **argv) {
  Args a = {0};
  a.cmd = argv[1];
  bool run = strcmp(a.cmd, "run") == 0, view = strcmp(a.cmd, "view") == 0;
  a.rest = xalloc(sizeof(char *) * (size_t)argc);
  for (int i = 2; i < argc; i++) {
    const char *s = argv[i];
    bool has_next = i + 1 < argc;
    if (strcmp(s, "-t") == 0 && has_next) { a.task = argv[++i]; continue; }
    if (strcmp(s, "--units=strict") == 0) { units_strict = true; continue; }
    if (strcmp(s, "--units=off") == 0) { units_off = true; continue; }
    if (strcmp(s, "--mpi") == 0 && (run || strcmp(a.cmd, "build") == 0)) { a.mpi = true; continue; }
    if (strcmp(s, "-np") == 0 && has_next && run) {
      char *end;
      long n = strtol(argv[++i], &end, 10);
      if (*end || n < 1 || n > 100000) error_plain("-np takes a number of MPI ranks, not '%s'", argv[i]);
      a.np = (int)n;
      continue;
    }
    if (strcmp(s, "--all") == 0 && !run) { a.all = true; continue; }
    if (strcmp(s, "--svg") == 0 && !run) { a.svg = true; continue; }
    if (strcmp(s, "--why") == 0 && has_next && !run) { a.why = argv[++i]; continue; }
    if (strcmp(s, "-o") == 0 && has_next && !run) { a.out = argv[++i]; continue; }
    if (view && strcmp(s, "--run") == 0) { a.view_run = true; continue; }
    if (view && strcmp(s, "--serve") == 0) { a.serve = true; continue; }
    if (view && strcmp(s, "--data") == 0 && has_next) { a.data = argv[++i]; continue; }
    if (view && strcmp(s, "--port") == 0 && has_next) { a.port = port_number(argv[++i]); continue; }
    if (!has_next) missing_value(s, run, view);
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
  if (a.np && !a.mpi) error_plain("-np N is the number of MPI ranks of --mpi");
  if (a.mpi) build_mpi(a.np);   /* 0: as many as cores */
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
    {"emit", cmd_emit}, {"build", cmd_build}, {"run", cmd_run}, {"fmu", cmd_fmu}, {"view", cmd_view},
  };
  for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
    if (strcmp(argv[1], cmds[i].name) == 0) {
      Args a = parse_args(argc, argv);
      int status = cmds[i].fn(&a);
      if (status == 0 && out_commit(stdout, NULL) != 0) status = 1;   /* nutc plan > /dev/full */
      arena_free_all();
      return status;
    }
  fprintf(stderr, "nutc: error: unknown command '%s'\n%s", argv[1], usage);
  return 2;
}
