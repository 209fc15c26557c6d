/*
 * build.c — from a plan to a simulator that runs.
 *
 * The C compiler works in a directory of its own: in the cache directory,
 * so that the finished simulator is renamed into place whole, or in $TMPDIR
 * without a cache.  nutc removes it on every way out (done, an error,
 * SIGINT, SIGTERM, SIGHUP); one left by a nutc killed outright is removed by
 * the next nutc that finds its process gone.  Each C file the model uses is
 * compiled on its own and its symbols read (nm) before the link, so that a
 * method it does not define is an error at the method, not a message of ld.
 *
 * The cache (`nutc run`, $NUTC_CACHE, else $XDG_CACHE_HOME/nutc, else
 * ~/.cache/nutc; NUTC_CACHE=off: none).  An entry is a simulator NAME and
 * NAME.sum beside it.  NAME holds a hash of the generated C, the C
 * compiler (its path, size, time and `--version`), the flags, the runtime
 * library's path and the C methods' paths; NAME.sum records the simulator's
 * size and hash and every file the compiler read (cc -MD: the C methods,
 * the headers they include, nutrt.h, the system's headers) and the runtime
 * library, each with the hash of its contents.  An entry is run only when
 * all of them still match; otherwise, or when it cannot be executed, it is
 * built again.
 */
#include "build.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <utime.h>

#define CACHE_KEEP 200          /* simulators kept; the least recently used go first */
#define STALE_SECONDS 86400     /* a work directory this old is removed even if its pid lives */

/* ---- where nutc lives ----------------------------------------------------------------- */
const char *exe_dir(void) {
  static char dir[PATH_MAX];
  if (dir[0]) return dir;
  ssize_t n = readlink("/proc/self/exe", dir, sizeof dir - 1);
  if (n <= 0) { strcpy(dir, "."); return dir; }
  dir[n] = 0;
  char *slash = strrchr(dir, '/');
  if (slash) *slash = 0;
  return dir;
}

const char *home_dir(void) {
  const char *h = getenv("NUTC_HOME");
  if (h && *h) return h;
  return xprintf("%s/..", exe_dir());
}

/* An installed nutc (PREFIX/bin/nutc) finds the rest of its installation
 * beside it: PREFIX/lib, PREFIX/include, PREFIX/share/nutc (make install).
 * In its build tree (build/nutc) it finds ../runtime and ../classes, and
 * libnutrt.a beside itself.  NUTC_HOME names a tree instead. */
static bool installed(void) {
  static int known = -1;
  if (known < 0) {
    const char *h = getenv("NUTC_HOME");
    struct stat st;
    known = !(h && *h) && stat(xprintf("%s/../share/nutc/classes", exe_dir()), &st) == 0 && S_ISDIR(st.st_mode);
  }
  return known;
}

const char *classes_dir(void) {
  return installed() ? xprintf("%s/../share/nutc/classes", exe_dir()) : xprintf("%s/classes", home_dir());
}

const char *include_dir(void) {
  return installed() ? xprintf("%s/../include", exe_dir()) : xprintf("%s/runtime", home_dir());
}

const char *runtime_src_dir(void) {
  return installed() ? xprintf("%s/../share/nutc/runtime", exe_dir()) : xprintf("%s/runtime", home_dir());
}

const char *runtime_lib(void) {
  const char *d = getenv("NUTC_LIBDIR");
  if (d && *d) return xprintf("%s/libnutrt.a", d);
  return installed() ? xprintf("%s/../lib/libnutrt.a", exe_dir()) : xprintf("%s/libnutrt.a", exe_dir());
}

/* nutc build --mpi: mpicc, -DNRT_MPI, libnutrt_mpi.a; run under mpirun -np mpi_ranks */
static bool use_mpi;
static int mpi_ranks;

void build_mpi(int ranks) { use_mpi = true; mpi_ranks = ranks; }

static const char *mpi_lib(void) {   /* beside libnutrt.a */
  const char *rt = runtime_lib();
  return xprintf("%.*s_mpi.a", (int)strlen(rt) - 2, rt);
}

static const char *cc_name(void) {
  const char *cc = getenv(use_mpi ? "MPICC" : "CC");
  return cc && *cc ? cc : use_mpi ? "mpicc" : "cc";
}

/* ---- what a signal or an exit removes ---------------------------------------------------
 * Paths are made before they are needed, so that the handler only calls
 * unlink and rmdir (async-signal-safe); they are malloc'd, not in the
 * arena, which main gives back before the exit handlers run. */
static char *work_dir;                 /* the compiler's directory, or NULL */
static char **work_files; static int nwork_files;
static char *out_tmp, *out_target;     /* out_open's temporary file and where it goes */
static volatile pid_t child_pid;       /* the running child (leader of its own group), or 0 */
static volatile sig_atomic_t forwarding, got_signal;

static void remove_work(void) {
  if (!work_dir) return;
  for (int i = 0; i < nwork_files; i++) unlink(work_files[i]);
  rmdir(work_dir);
}

static void remove_out_tmp(void) {
  if (out_tmp) unlink(out_tmp);
}

static void free_work(void) {
  char *dir = work_dir;
  work_dir = NULL;
  for (int i = 0; i < nwork_files; i++) free(work_files[i]);
  free(work_files);
  work_files = NULL;
  nwork_files = 0;
  free(dir);
}

static void on_exit_remove(void) {
  remove_work();
  free_work();
  remove_out_tmp();
  free(out_tmp);
  free(out_target);
  out_tmp = out_target = NULL;
}

/* A signal goes on to the child; unless the child is the simulator (which
 * stops by itself, keeping its rows), nutc cleans up and dies of it. */
static void on_signal(int sig) {
  got_signal = sig;
  if (child_pid > 0 && kill(-child_pid, sig) != 0) kill(child_pid, sig);
  if (forwarding) return;
  remove_work();
  remove_out_tmp();
  signal(sig, SIG_DFL);
  raise(sig);
}

static void install_handlers(void) {
  static bool done;
  if (done) return;
  done = true;
  atexit(on_exit_remove);
  struct sigaction sa = {0};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  int sigs[] = {SIGINT, SIGTERM, SIGHUP};
  for (int i = 0; i < 3; i++) {
    struct sigaction old;
    sigaction(sigs[i], NULL, &old);
    if (old.sa_handler != SIG_IGN) sigaction(sigs[i], &sa, NULL);   /* nohup stays nohup */
  }
}

/* ---- children ---------------------------------------------------------------------------
 * Each child leads its own process group (a signal forwarded to it reaches
 * what it starts, such as cc1) and gets SIGTERM when nutc dies.  An exec
 * that fails is reported through a close-on-exec pipe: *exec_errno. */
static int spawn(char **argv, bool search, const char *stdout_path, int *exec_errno) {
  int pfd[2];
  if (pipe(pfd) != 0) error_plain("cannot start %s: %s", argv[0], strerror(errno));
  fcntl(pfd[1], F_SETFD, FD_CLOEXEC);
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) error_plain("cannot start %s: %s", argv[0], strerror(errno));
  if (pid == 0) {
    close(pfd[0]);
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(128 + SIGTERM);
    if (stdout_path) {
      int fd = open(stdout_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0 || dup2(fd, 1) < 0) { int e = errno; (void)!write(pfd[1], &e, sizeof e); _exit(127); }
    }
    if (search) execvp(argv[0], argv);
    else execv(argv[0], argv);   /* never a shell's fallback for a file that is not a program */
    int e = errno;
    (void)!write(pfd[1], &e, sizeof e);
    _exit(127);
  }
  setpgid(pid, pid);
  child_pid = pid;
  close(pfd[1]);
  int e = 0;
  ssize_t n;
  while ((n = read(pfd[0], &e, sizeof e)) < 0 && errno == EINTR) {}
  close(pfd[0]);
  int status;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) { child_pid = 0; error_plain("waiting for %s: %s", argv[0], strerror(errno)); }
  child_pid = 0;
  *exec_errno = n == (ssize_t)sizeof e ? e : 0;
  if (*exec_errno) return 127;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

int run_argv(char **argv) {
  install_handlers();
  int e;
  int status = spawn(argv, true, NULL, &e);
  if (e) fprintf(stderr, "nutc: error: cannot run %s: %s\n", argv[0], strerror(e));
  return status;
}

/* ---- hashing ----------------------------------------------------------------------------
 * 64 bits a word at a time, each step mixed down (a corrupt or changed file
 * must not keep its hash; this is no defence against an attacker). */
static uint64_t mix(uint64_t h, uint64_t w) {
  h = (h ^ w) * 0x9e3779b97f4a7c15ull;
  return h ^ (h >> 29);
}

static uint64_t hash_bytes(uint64_t h, const void *data, size_t n) {
  const unsigned char *p = data;
  h = mix(h, n);
  for (; n >= 8; p += 8, n -= 8) {
    uint64_t w;
    memcpy(&w, p, 8);
    h = mix(h, w);
  }
  uint64_t tail = 0;
  memcpy(&tail, p, n);
  return mix(h, tail);
}

static uint64_t hash_str(uint64_t h, const char *s) { return hash_bytes(h, s ? s : "", s ? strlen(s) : 0); }

/* The hash of a file's contents (and its size); false when it cannot be read. */
static bool hash_file(const char *path, uint64_t *hash, long long *size) {
  int fd = open(path, O_RDONLY);
  if (fd < 0) return false;
  static char buf[1 << 16];
  uint64_t h = 1469598103934665603ull;
  long long total = 0;
  for (;;) {
    size_t have = 0;
    ssize_t n = 0;
    while (have < sizeof buf && (n = read(fd, buf + have, sizeof buf - have)) > 0) have += (size_t)n;
    if (n < 0) { close(fd); return false; }
    h = hash_bytes(h, buf, have);
    total += (long long)have;
    if (have < sizeof buf) break;
  }
  close(fd);
  *hash = h;
  *size = total;
  return true;
}

/* ---- the work directory ------------------------------------------------------------------ */
static const char *work_path(const char *name) { return xprintf("%s/%s", work_dir, name); }

static char *kept_path(const char *name) {
  char *p = strdup(work_path(name));
  if (!p) error_plain("out of memory");
  return p;
}

/* In `parent`, named PREFIX-PID-XXXXXX; the files it will hold, for the handler. */
static void make_work_dir(const char *parent, const char *prefix, int ncfiles) {
  install_handlers();
  char *dir = xprintf("%s/%s-%d-XXXXXX", parent, prefix, (int)getpid());
  if (!mkdtemp(dir)) error_plain("cannot make a directory in '%s': %s", parent, strerror(errno));
  static const char *names[] = {"sim.c", "sim.o", "sim.d", "sim.nm", "sim", "sim.sum", "cc.version", "methods.h"};
  int n = (int)(sizeof names / sizeof names[0]);
  char **files = calloc((size_t)(n + 3 * ncfiles), sizeof(char *));
  if (!files || !(work_dir = strdup(dir))) error_plain("out of memory");
  for (int i = 0; i < n; i++) files[i] = kept_path(names[i]);
  for (int i = 0; i < ncfiles; i++) {
    files[n + 3 * i] = kept_path(xprintf("m%d.o", i));
    files[n + 3 * i + 1] = kept_path(xprintf("m%d.d", i));
    files[n + 3 * i + 2] = kept_path(xprintf("m%d.nm", i));
  }
  work_files = files;
  nwork_files = n + 3 * ncfiles;
}

static void drop_work_dir(void) {
  remove_work();
  free_work();
}

static bool pid_alive(long pid) { return pid > 0 && (kill((pid_t)pid, 0) == 0 || errno != ESRCH); }

static void remove_dir_files(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return;
  struct dirent *e;
  while ((e = readdir(d)))
    if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0) unlink(xprintf("%s/%s", dir, e->d_name));
  closedir(d);
  rmdir(dir);
}

/* Work directories PREFIX-PID-* of nutcs killed outright (SIGKILL, a power cut). */
static void sweep_dead_work(const char *parent, const char *prefix) {
  DIR *d = opendir(parent);
  if (!d) return;
  size_t np = strlen(prefix);
  struct dirent *e;
  time_t now = time(NULL);
  while ((e = readdir(d))) {
    if (strncmp(e->d_name, prefix, np) != 0 || e->d_name[np] != '-') continue;
    char *end;
    long pid = strtol(e->d_name + np + 1, &end, 10);
    if (end == e->d_name + np + 1 || *end != '-') continue;
    const char *path = xprintf("%s/%s", parent, e->d_name);
    struct stat st;
    if (lstat(path, &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != getuid()) continue;
    if (pid_alive(pid) && now - st.st_mtime < STALE_SECONDS) continue;
    remove_dir_files(path);
  }
  closedir(d);
}

/* ---- compiling ----------------------------------------------------------------------------- */
typedef VEC(char *) ArgVec;

static void push_words(ArgVec *argv, const char *s) {
  while (s && *s) {
    while (*s == ' ') s++;
    const char *e = s;
    while (*e && *e != ' ') e++;
    if (e > s) vec_push(argv, xstrndup(s, (size_t)(e - s)));
    s = e;
  }
}

static void push_cc(ArgVec *argv) {
  vec_push(argv, xstrdup(cc_name()));
  push_words(argv, NUTC_CFLAGS);
}

/* cc -c src -o obj, with its dependencies in dep; its exit status. */
static int cc_compile(const char *src, const char *obj, const char *dep, const char *incdir, const char *first) {
  ArgVec argv = {0};
  push_cc(&argv);
  if (first) {   /* a header read before the file */
    vec_push(&argv, xstrdup("-include"));
    vec_push(&argv, xstrdup(first));
  }
  vec_push(&argv, xstrdup("-std=c11"));
  vec_push(&argv, xstrdup("-fno-math-errno"));   /* lets cc share repeated sqrt/exp of inlined funs */
  vec_push(&argv, xstrdup("-D_POSIX_C_SOURCE=200809L"));
  push_words(&argv, getenv("NUTC_SIM_CFLAGS"));
  if (use_mpi) vec_push(&argv, xstrdup("-DNRT_MPI"));   /* main calls nrt_mpi_main */
  vec_push(&argv, xprintf("-I%s", include_dir()));
  if (incdir) vec_push(&argv, xprintf("-I%s", incdir));
  vec_push(&argv, xstrdup("-MD"));
  vec_push(&argv, xstrdup("-MF"));
  vec_push(&argv, xstrdup(dep));
  vec_push(&argv, xstrdup("-c"));
  vec_push(&argv, xstrdup(src));
  vec_push(&argv, xstrdup("-o"));
  vec_push(&argv, xstrdup(obj));
  vec_push(&argv, NULL);
  int e;
  int status = spawn(argv.data, true, NULL, &e);
  if (e) error_plain("cannot run the C compiler '%s': %s (set CC to one)", argv.data[0], strerror(e));
  return status;
}

/* The files a dependency file (cc -MD) names after its target, made absolute. */
static void read_deps(const char *dep, StrVec *deps) {
  SrcFile *f = srcfile_read(dep);
  if (!f) return;
  Buf word = {0};
  bool target = true;
  for (const char *s = f->text;; s++) {
    if (*s == '\\' && (s[1] == '\n' || s[1] == ' ' || s[1] == '#')) {
      if (s[1] != '\n') buf_putc(&word, s[1]);
      s++;
      continue;
    }
    if (*s && *s != ' ' && *s != '\t' && *s != '\n') {
      if (*s == '$' && s[1] == '$') s++;
      buf_putc(&word, *s);
      continue;
    }
    if (word.len) {
      if (target) target = word.data[word.len - 1] != ':';
      else if (strncmp(word.data, work_dir, strlen(work_dir)) != 0) {
        char *real = realpath(word.data, NULL);
        vec_push(deps, xstrdup(real ? real : word.data));
        free(real);
      }
      word.len = 0;
      word.data[0] = 0;
    }
    if (!*s) break;
  }
  free(word.data);
}

/* The symbols an object defines (nm -P), global ones or all: name -> its
 * type letter; false when nm cannot be run. */
static bool object_symbols(const char *obj, const char *listing, bool locals, HashMap *defs) {
  const char *nm = getenv("NM");
  char *argv[] = {(char *)(nm && *nm ? nm : "nm"), "-P", "--defined-only", (char *)obj, NULL};
  int e;
  if (spawn(argv, true, listing, &e) != 0) return false;
  SrcFile *f = srcfile_read(listing);
  if (!f) return false;
  for (const char *s = f->text; *s;) {
    const char *end = strchr(s, '\n');
    if (!end) end = s + strlen(s);
    const char *sp = memchr(s, ' ', (size_t)(end - s));
    if (sp && sp + 1 < end && sp[1] != 'U' && sp[1] != 'u' && (locals || (sp[1] >= 'A' && sp[1] <= 'Z'))) {
      char *type = xalloc(2);
      type[0] = sp[1];
      hashmap_put(defs, intern(s, (size_t)(sp - s)), type);
    }
    s = *end ? end + 1 : end;
  }
  return true;
}

/* Every method a C function of the C files, and those files free of the
 * simulator's own names: checked on the objects, before ld sees them. */
static void check_symbols(Model *m, int nobjs) {
  HashMap defs = {0}, from = {0};
  for (int i = 0; i < nobjs; i++) {
    const char *cfile = m->cfiles.data[i];
    HashMap one = {0};
    if (!object_symbols(work_path(xprintf("m%d.o", i)), work_path(xprintf("m%d.nm", i)), false, &one))
      return;   /* no nm: ld will tell */
    for (int b = 0; b < one.cap; b++) {
      HashEntry *h = &one.buckets[b];
      if (!h->key) continue;
      if (strcmp(h->key, "main") == 0 || strncmp(h->key, "nrt_", 4) == 0)
        error_plain("%s defines '%s', a name the simulator itself defines%s: rename it", cfile, h->key,
                    strcmp(h->key, "main") == 0 ? "" : " (the runtime's prefix is nrt_)");
      const char *prev = hashmap_get(&from, h->key);
      if (prev) error_plain("'%s' is defined twice: in %s and in %s", h->key, prev, cfile);
      hashmap_put(&from, h->key, (void *)cfile);
      hashmap_put(&defs, h->key, h->val);
    }
  }
  /* the generated C's own names: a method's C name is an alias that one of them would capture
   * (listed at the first method: nm costs as much as a link where it loads its plugins) */
  HashMap own = {0};
  bool have_own = false, listed = false;
  for (int r = 0; r < m->rels.len; r++) {
    FRel *rel = &m->rels.data[r];
    if (rel->kind != REL_METHOD || strcmp(rel->meth->fn, "wegstein") == 0) continue;
    if (!listed) have_own = object_symbols(work_path("sim.o"), work_path("sim.nm"), true, &own), listed = true;
    const char *fn = rel->meth->fn;
    if (have_own && hashmap_get(&own, intern_str(fn)))
      error_at(rel->meth->fn_pos, "'%s' is a name the generated C uses for its own: a method's C function needs another", fn);
    const char *type = hashmap_get(&defs, intern_str(fn));
    if (!type)
      error_at(rel->meth->fn_pos, "no C file the model uses defines the method '%s'%s", fn,
               nobjs ? "" : " (it uses none: `use \"file.c\";`, or a .c file beside the .nut file)");
    if (type[0] != 'T' && type[0] != 'W')
      error_at(rel->meth->fn_pos, "'%s' is defined by %s, but not as a function", fn, (char *)hashmap_get(&from, intern_str(fn)));
  }
}

/* "int name(const nrt_subtask *, ..., double, ..., double *, ...)": how the
 * generated C calls a method. */
static void method_prototype(Buf *b, const FMethod *me) {
  buf_printf(b, "int %s(", me->fn);
  int k = 0;
  for (int i = 0; i < me->nsubs; i++) buf_printf(b, "%sconst nrt_subtask *", k++ ? ", " : "");
  for (int i = 0; i < me->nins; i++) buf_printf(b, "%sdouble", k++ ? ", " : "");
  for (int i = 0; i < me->nouts; i++) buf_printf(b, "%sdouble *", k++ ? ", " : "");
  if (!k) buf_puts(b, "void");
  buf_puts(b, ")");
}

/* A header of the methods' prototypes, read before each C file: a method
 * defined with other types (an output by value) is then the C compiler's
 * error in that file, not a wrong number at run time.  Its path. */
static const char *method_prototypes(Model *m) {
  Buf b = {0};
  HashMap seen = {0};
  buf_puts(&b, "/* nutc: the C methods as the model calls them */\ntypedef struct nrt_subtask nrt_subtask;\n");
  for (int r = 0; r < m->rels.len; r++) {
    FRel *rel = &m->rels.data[r];
    if (rel->kind != REL_METHOD || strcmp(rel->meth->fn, "wegstein") == 0 || hashmap_get(&seen, rel->meth->fn)) continue;
    hashmap_put(&seen, rel->meth->fn, rel);
    method_prototype(&b, rel->meth);
    buf_puts(&b, ";\n");
  }
  const char *path = work_path("methods.h");
  FILE *f = fopen(path, "w");
  if (!f || fwrite(b.data, 1, b.len, f) != b.len || fclose(f) != 0)
    error_plain("cannot write '%s': %s", path, strerror(errno));
  free(b.data);
  return path;
}

/* Compiles the generated C and the C methods in the work directory and
 * links them into work/sim; the files the compiler read go to deps. */
static void compile_in_work(Plan *p, const char *text, size_t len, StrVec *deps) {
  Model *m = p->m;
  const char *csrc = work_path("sim.c");
  FILE *f = fopen(csrc, "w");
  if (!f || fwrite(text, 1, len, f) != len || fclose(f) != 0)
    error_plain("cannot write '%s': %s", csrc, strerror(errno));
  if (cc_compile(csrc, work_path("sim.o"), work_path("sim.d"), NULL, NULL) != 0)
    error_plain("the C compiler failed on the generated code of task '%s' (`nutc emit` shows it)", m->task->name);
  read_deps(work_path("sim.d"), deps);
  const char *protos = m->cfiles.len ? method_prototypes(m) : NULL;
  for (int i = 0; i < m->cfiles.len; i++) {
    const char *cfile = m->cfiles.data[i];
    if (cc_compile(cfile, work_path(xprintf("m%d.o", i)), work_path(xprintf("m%d.d", i)),
                   srcfile_from_string(cfile, "")->dir, protos) != 0)
      error_plain("the C compiler failed on %s, a C file the model uses (its messages above; each method is declared "
                  "to it first as the model calls it: inputs by value, outputs by pointer)", cfile);
    read_deps(work_path(xprintf("m%d.d", i)), deps);
  }
  check_symbols(m, m->cfiles.len);
  ArgVec argv = {0};
  push_cc(&argv);
  push_words(&argv, getenv("NUTC_SIM_CFLAGS"));
  vec_push(&argv, (char *)work_path("sim.o"));
  for (int i = 0; i < m->cfiles.len; i++) vec_push(&argv, (char *)work_path(xprintf("m%d.o", i)));
  if (use_mpi) vec_push(&argv, (char *)mpi_lib());
  vec_push(&argv, (char *)runtime_lib());
  push_words(&argv, NUTC_RT_LIBS);
  vec_push(&argv, xstrdup("-o"));
  vec_push(&argv, (char *)work_path("sim"));
  vec_push(&argv, NULL);
  int e;
  if (spawn(argv.data, true, NULL, &e) != 0)
    error_plain("linking the simulator of task '%s' failed (%s)", m->task->name, e ? strerror(e) : "the linker's messages above");
  vec_push(deps, (char *)runtime_lib());
  if (use_mpi) vec_push(deps, (char *)mpi_lib());
}

/* ---- the cache ---------------------------------------------------------------------------- */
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

/* The C compiler as the key sees it: its resolved path, size and time, and
 * its `--version` (asked once per compiler binary, kept in the cache). */
static const char *cc_identity(const char *dir) {
  const char *cc = cc_name();
  const char *found = cc;
  if (!strchr(cc, '/')) {
    found = NULL;
    for (const char *s = getenv("PATH"); s && *s && !found;) {
      const char *colon = strchr(s, ':');
      size_t n = colon ? (size_t)(colon - s) : strlen(s);
      const char *cand = xprintf("%.*s/%s", (int)n, n ? s : ".", cc);
      if (access(cand, X_OK) == 0) found = cand;
      s = colon ? colon + 1 : s + n;
    }
    if (!found) return cc;
  }
  char *real = realpath(found, NULL);
  struct stat st;
  const char *id = real && stat(real, &st) == 0
                       ? xprintf("%s %s %lld %lld", cc, real, (long long)st.st_size, (long long)st.st_mtime)
                       : cc;
  free(real);
  const char *vfile = xprintf("%s/cc-%016llx.version", dir, (unsigned long long)hash_str(0, id));
  SrcFile *v = srcfile_read(vfile);
  if (!v) {
    char *argv[] = {(char *)cc, "--version", NULL};
    int e;
    const char *tmp = work_path("cc.version");
    if (spawn(argv, true, tmp, &e) != 0 || rename(tmp, vfile) != 0 || !(v = srcfile_read(vfile))) return id;
  }
  return xprintf("%s\n%s", id, v->text);
}

static const char *entry_name(Plan *p, const char *dir, const char *text, size_t len) {
  Model *m = p->m;
  uint64_t h = hash_str(0, "nutc " NUTC_VERSION " cache 2");
  h = hash_bytes(h, text, len);
  h = hash_str(h, cc_identity(dir));
  h = hash_str(h, NUTC_CFLAGS);
  h = hash_str(h, getenv("NUTC_SIM_CFLAGS"));
  h = hash_str(h, NUTC_RT_LIBS);
  h = hash_str(h, include_dir());
  h = hash_str(h, runtime_lib());
  if (use_mpi) h = hash_str(h, mpi_lib());
  for (int i = 0; i < m->cfiles.len; i++) h = hash_str(h, m->cfiles.data[i]);
  /* the task's name shortened (the hash covers it whole: it is in the C) */
  return xprintf("%s/%.40s-%016llx", dir, m->task->name, (unsigned long long)h);
}

/* NAME.sum: "exe SIZE HASH", then "dep HASH SIZE PATH" per file read. */
static bool write_sum(const char *exe, const char *sum, StrVec *deps) {
  uint64_t h;
  long long size;
  if (!hash_file(exe, &h, &size)) return false;
  FILE *f = fopen(sum, "w");
  if (!f) return false;
  fprintf(f, "nutc-cache 2\nexe %lld %016llx\n", size, (unsigned long long)h);
  for (int i = 0; i < deps->len; i++) {
    if (strchr(deps->data[i], '\n')) { fclose(f); return false; }
    uint64_t dh = 0;
    long long ds = -1;
    if (!hash_file(deps->data[i], &dh, &ds)) ds = -1;
    fprintf(f, "dep %016llx %lld %s\n", (unsigned long long)dh, ds, deps->data[i]);
  }
  return fclose(f) == 0;
}

/* The entry is whole and up to date: the simulator has the size and hash
 * recorded for it, and every file the compiler read is as it was. */
static bool entry_whole(const char *exe, const char *sum) {
  SrcFile *f = srcfile_read(sum);
  if (!f || strncmp(f->text, "nutc-cache 2\n", 13) != 0) return false;
  bool exe_ok = false;
  for (const char *s = f->text + 13; *s;) {
    const char *end = strchr(s, '\n');
    if (!end) return false;   /* a torn file */
    const char *line = xstrndup(s, (size_t)(end - s));
    s = end + 1;
    unsigned long long want;
    long long want_size, size;
    uint64_t h;
    int at = 0;
    if (sscanf(line, "exe %lld %llx", &want_size, &want) == 2) {
      struct stat st;
      if (stat(exe, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size != want_size) return false;
      if (!hash_file(exe, &h, &size) || h != want || size != want_size) return false;
      exe_ok = true;
    } else if (sscanf(line, "dep %llx %lld %n", &want, &want_size, &at) == 2 && at > 0) {
      if (!hash_file(line + at, &h, &size) || h != want || size != want_size) return false;
    } else return false;
  }
  return exe_ok;
}

static void cache_drop(const char *exe) {
  unlink(xprintf("%s.sum", exe));
  unlink(exe);
}

/* Keep the cache to CACHE_KEEP simulators, dropping the least recently used;
 * clear the work of killed builds (and the .c and .part files older nutcs left). */
static void cache_trim(const char *dir) {
  sweep_dead_work(dir, "tmp");
  DIR *d = opendir(dir);
  if (!d) return;
  VEC(const char *) names = {0};
  VEC(long) times = {0};
  struct dirent *e;
  while ((e = readdir(d))) {
    const char *name = e->d_name;
    if (name[0] == '.') continue;
    const char *path = xprintf("%s/%s", dir, name);
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode)) continue;
    size_t n = strlen(name);
    if ((n > 2 && strcmp(name + n - 2, ".c") == 0) || (n > 5 && strcmp(name + n - 5, ".part") == 0)) {
      const char *dot = strrchr(name, '.'), *pid = dot;
      while (pid > name && pid[-1] != '.') pid--;
      if (pid > name && !pid_alive(strtol(pid, NULL, 10))) unlink(path);
      continue;
    }
    if (strchr(name, '.') || strncmp(name, "cc-", 3) == 0) continue;
    vec_push(&names, path);
    vec_push(&times, (long)st.st_atime);
  }
  closedir(d);
  while (names.len > CACHE_KEEP) {
    int old = 0;
    for (int i = 1; i < names.len; i++)
      if (times.data[i] < times.data[old]) old = i;
    cache_drop(names.data[old]);
    names.data[old] = names.data[names.len - 1];
    times.data[old] = times.data[names.len - 1];
    names.len--;
    times.len--;
  }
}

static char *emit_to_memory(Plan *p, size_t *len) {
  char *text = NULL;
  FILE *mem = open_memstream(&text, len);
  if (!mem) error_plain("out of memory");
  emit_c(p, mem);
  if (fclose(mem) != 0) error_plain("out of memory");
  return text;
}

/* The simulator for plan p: from the cache (*cached), built into it, or
 * without a cache built into a work directory removed when nutc exits. */
static const char *simulator_for(Plan *p, const char *text, size_t len, bool *cached) {
  const char *dir = cache_dir();
  *cached = false;
  if (!dir) {
    const char *tmp = getenv("TMPDIR");
    tmp = tmp && *tmp ? tmp : "/tmp";
    sweep_dead_work(tmp, "nutc");
    make_work_dir(tmp, "nutc", p->m->cfiles.len);
    StrVec deps = {0};
    compile_in_work(p, text, len, &deps);
    return work_path("sim");
  }
  make_work_dir(dir, "tmp", p->m->cfiles.len);
  const char *exe = entry_name(p, dir, text, len);
  const char *sum = xprintf("%s.sum", exe);
  if (entry_whole(exe, sum)) {
    utime(exe, NULL);   /* recently used */
    drop_work_dir();
    *cached = true;
    return exe;
  }
  StrVec deps = {0};
  compile_in_work(p, text, len, &deps);
  /* the simulator first, then the record that vouches for it: a reader
   * between the two finds a mismatch and builds again */
  if (rename(work_path("sim"), exe) != 0) error_plain("cannot write '%s': %s", exe, strerror(errno));
  if (write_sum(exe, work_path("sim.sum"), &deps)) rename(work_path("sim.sum"), sum);
  drop_work_dir();
  cache_trim(dir);
  return exe;
}

/* ---- the commands ------------------------------------------------------------------------ */
static void copy_whole(const char *from, const char *to) {
  int in = open(from, O_RDONLY);
  if (in < 0) error_plain("cannot read '%s': %s", from, strerror(errno));
  FILE *out = out_open(to);
  char buf[65536];
  ssize_t n;
  while ((n = read(in, buf, sizeof buf)) > 0)
    if (fwrite(buf, 1, (size_t)n, out) != (size_t)n) break;
  close(in);
  if (out != stdout && out_tmp) chmod(out_tmp, 0755);
  if (n < 0) error_plain("cannot read '%s': %s", from, strerror(errno));
  out_commit(out, to);
}

/* An MPI build needs a study, mpicc and libnutrt_mpi.a. */
static void check_mpi(Plan *p) {
  if (!use_mpi) return;
  if (p->m->optim)
    error_plain("--mpi: task '%s' optimises, and NLopt asks for its objective one point at a time (no batch "
                "interface, also for the population methods crs and isres): there is nothing to spread over ranks "
                "(docs/studies.md, Optimisation)", p->m->task->name);
  if (!p->m->study)
    error_plain("--mpi spreads a study's points over MPI ranks; task '%s' is not a study (several sweeps, a "
                "swept transient, or random givens: docs/studies.md)", p->m->task->name);
  if (access(mpi_lib(), R_OK) != 0)
    error_plain("--mpi needs %s, which make builds when mpicc is installed (Debian: libopenmpi-dev openmpi-bin)", mpi_lib());
}

void build_simulator(Plan *p, const char *out) {
  check_mpi(p);
  size_t len;
  char *text = emit_to_memory(p, &len);
  bool cached;
  const char *exe = simulator_for(p, text, len, &cached);
  free(text);
  copy_whole(exe, out);
}

/* mpirun -np N: --oversubscribe when N exceeds the cores (said so), and as
 * root --allow-run-as-root (OpenMPI refuses root otherwise). */
static void push_mpirun(ArgVec *argv) {
  const char *mpirun = getenv("MPIRUN");
  vec_push(argv, xstrdup(mpirun && *mpirun ? mpirun : "mpirun"));
  vec_push(argv, xstrdup("--quiet"));   /* OpenMPI's banners; errors still show */
  vec_push(argv, xstrdup("-np"));
  long cores = sysconf(_SC_NPROCESSORS_ONLN);
  int ranks = mpi_ranks > 0 ? mpi_ranks : cores > 0 ? (int)cores : 1;
  vec_push(argv, xprintf("%d", ranks));
  if (ranks > cores) {
    fprintf(stderr, "nutc: note: %d MPI ranks on %ld cores: oversubscribed (--oversubscribe)\n", ranks, cores);
    vec_push(argv, xstrdup("--oversubscribe"));
  }
  if (geteuid() == 0) vec_push(argv, xstrdup("--allow-run-as-root"));
}

int run_simulator(Plan *p, char **args, int nargs) {
  check_mpi(p);
  size_t len;
  char *text = emit_to_memory(p, &len);
  for (int attempt = 0;; attempt++) {
    bool cached;
    const char *exe = simulator_for(p, text, len, &cached);
    ArgVec argv = {0};
    if (use_mpi) push_mpirun(&argv);
    vec_push(&argv, (char *)exe);
    for (int i = 0; i < nargs; i++) vec_push(&argv, args[i]);
    vec_push(&argv, NULL);
    fflush(stdout);
    int e;
    forwarding = 1;
    int status = spawn(argv.data, use_mpi, NULL, &e);   /* mpirun: looked for in PATH */
    forwarding = 0;
    if (!e) {
      free(text);
      return status == 0 && got_signal ? 128 + got_signal : status;
    }
    if (use_mpi) error_plain("cannot run %s: %s (Debian: openmpi-bin; MPIRUN names another)", argv.data[0], strerror(e));
    if (cached && attempt == 0) { cache_drop(exe); continue; }   /* built again */
    error_plain("cannot run the simulator %s: %s", exe, strerror(e));
  }
}

/* ---- whole output files ------------------------------------------------------------------ */
FILE *out_open(const char *path) {
  if (!path || strcmp(path, "-") == 0) return stdout;
  char *real = realpath(path, NULL);   /* through a symbolic link, not onto it */
  const char *target = real ? xstrdup(real) : path;
  free(real);
  struct stat st;
  if (stat(target, &st) == 0 && !S_ISREG(st.st_mode)) {   /* /dev/null, a pipe: as it is */
    FILE *f = fopen(path, "w");
    if (!f) error_plain("cannot write '%s': %s", path, strerror(errno));
    return f;
  }
  install_handlers();
  const char *slash = strrchr(target, '/');
  char *tmp = slash ? xprintf("%.*s/.nutc-%d-XXXXXX", (int)(slash - target), target, (int)getpid())
                    : xprintf(".nutc-%d-XXXXXX", (int)getpid());
  int fd = mkstemp(tmp);
  if (fd < 0) error_plain("cannot write '%s': %s", path, strerror(errno));
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  out_tmp = strdup(tmp);
  out_target = strdup(target);
  if (!out_tmp || !out_target) error_plain("out of memory");
  FILE *f = fdopen(fd, "w");
  if (!f) error_plain("cannot write '%s': %s", path, strerror(errno));
  return f;
}

int out_commit(FILE *f, const char *path) {
  if (f == stdout) {
    if (fflush(stdout) != 0 || ferror(stdout)) {
      fprintf(stderr, "nutc: error: cannot write the standard output: %s\n", strerror(errno));
      return 1;
    }
    return 0;
  }
  bool bad = ferror(f) != 0;
  if (fclose(f) != 0 || bad) error_plain("cannot write '%s': %s", path, strerror(errno ? errno : EIO));
  if (out_tmp) {
    if (rename(out_tmp, out_target) != 0) error_plain("cannot write '%s': %s", path, strerror(errno));
    free(out_tmp);
    free(out_target);
    out_tmp = out_target = NULL;
  }
  return 0;
}

/* ---- C methods, checked before cc ---------------------------------------------------------
 * A method's function must be defined by a C file the model uses, with one
 * parameter per subtask, input and output, and must not have the name of
 * a function of the C library or the runtime (it would replace it in the
 * simulator).  The definitions are read from the C text here (a
 * definition a macro makes is found only on the object, when building). */
typedef struct CDef { int nparams, line; const char *file; } CDef;

static const char *skip_space_comments(const char *s, int *line) {
  for (;;) {
    if (*s == '\n') (*line)++;
    if (*s == ' ' || *s == '\t' || *s == '\n' || *s == '\r' || *s == '\f' || *s == '\v') s++;
    else if (s[0] == '/' && s[1] == '/') { while (*s && *s != '\n') s++; }
    else if (s[0] == '/' && s[1] == '*') {
      s += 2;
      while (*s && !(s[0] == '*' && s[1] == '/')) { if (*s == '\n') (*line)++; s++; }
      if (*s) s += 2;
    } else return s;
  }
}

static bool ident_char(char c) { return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

/* The functions a C file defines at file scope, `NAME(params) {`: their
 * parameter counts and lines, into defs. */
static void scan_definitions(const char *path, const char *text, HashMap *defs) {
  int depth = 0, line = 1;
  bool line_start = true;
  for (const char *s = text; *s;) {
    const char *t = skip_space_comments(s, &line);
    if (t != s) { line_start = line_start || memchr(s, '\n', (size_t)(t - s)); s = t; continue; }
    if (line_start && *s == '#') {   /* a preprocessor line, with its continuations */
      while (*s && *s != '\n') { if (s[0] == '\\' && s[1] == '\n') { s++; line++; } s++; }
      continue;
    }
    line_start = false;
    if (*s == '"' || *s == '\'') {
      char q = *s++;
      while (*s && *s != q && *s != '\n') s += s[0] == '\\' && s[1] ? 2 : 1;
      if (*s == q) s++;
      continue;
    }
    if (*s == '{') depth++;
    else if (*s == '}') depth -= depth > 0;
    if (!ident_char(*s) || (*s >= '0' && *s <= '9')) { s++; continue; }
    const char *name = s;
    while (ident_char(*s)) s++;
    size_t n = (size_t)(s - name);
    int at = line;
    const char *p = skip_space_comments(s, &line);
    if (depth != 0 || *p != '(') continue;
    /* the parameter list: commas at its own level, and whether it is empty or void */
    int parens = 0, commas = 0;
    Buf params = {0};
    for (; *p; p++) {
      if (*p == '\n') line++;
      if (*p == '(') parens++;
      else if (*p == ')' && --parens == 0) break;
      else if (*p == ',' && parens == 1) commas++;
      if (parens >= 1 && !(*p == '(' && parens == 1) && *p != ' ' && *p != '\t' && *p != '\n' && params.len < 8) buf_putc(&params, *p);
    }
    if (!*p) return;
    s = p + 1;
    const char *after = skip_space_comments(s, &line);
    if (*after != '{') { free(params.data); continue; }
    CDef *d = xalloc(sizeof *d);
    bool none = params.len == 0 || strcmp(params.data, "void") == 0;
    d->nparams = none ? 0 : commas + 1;
    d->line = at;
    d->file = path;
    hashmap_put(defs, intern(name, n), d);
    free(params.data);
  }
}

static bool c_library_name(const char *name) {
  static const char *keywords[] = {"auto", "break", "case", "char", "const", "continue", "default", "do", "double",
    "else", "enum", "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict",
    "return", "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void",
    "volatile", "while", "main"};
  for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; i++)
    if (strcmp(name, keywords[i]) == 0) return true;
  if (strncmp(name, "nrt_", 4) == 0 || name[0] == '_') return true;
  static void *self, *libm;
  if (!self) self = dlopen(NULL, RTLD_LAZY);
  if (!libm) libm = dlopen("libm.so.6", RTLD_LAZY);
  return (self && dlsym(self, name)) || (libm && dlsym(libm, name));
}

void check_methods(Model *m) {
  HashMap defs = {0}, seen = {0};
  for (int i = 0; i < m->cfiles.len; i++) {
    SrcFile *f = srcfile_read(m->cfiles.data[i]);
    if (f) scan_definitions(m->cfiles.data[i], f->text, &defs);
  }
  for (int r = 0; r < m->rels.len; r++) {
    FRel *rel = &m->rels.data[r];
    if (rel->kind != REL_METHOD) continue;
    FMethod *me = rel->meth;
    if (strcmp(me->fn, "wegstein") == 0 || hashmap_get(&seen, me->fn)) continue;
    hashmap_put(&seen, me->fn, rel);
    Buf proto = {0};
    method_prototype(&proto, me);
    int want = me->nsubs + me->nins + me->nouts;
    CDef *d = hashmap_get(&defs, intern_str(me->fn));
    if (c_library_name(me->fn))
      error_at(me->fn_pos, "'%s' is a name of the C library or of the simulator itself: a method's C function needs a name of its own",
               me->fn);
    if (!d)
      error_at(me->fn_pos, "no C file the model uses defines the method '%s' (%s)%s", me->fn, proto.data,
               m->cfiles.len ? "" : ": it uses none (`use \"file.c\";`, or a .c file beside the .nut file)");
    if (d->nparams != want)
      error_at(me->fn_pos, "%s:%d defines '%s' with %d parameter%s, but the method calls it with %d: %s", d->file,
               d->line, me->fn, d->nparams, d->nparams == 1 ? "" : "s", want, proto.data);
    free(proto.data);
  }
}
