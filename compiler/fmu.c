/*
 * fmu.c — `nutc fmu FILE -t TASK -o NAME.fmu`: a transient task as an FMI
 * 2.0 FMU for Model Exchange and Co-Simulation in one archive.
 *
 * The FMU is
 *   modelDescription.xml      the variables and the model's structure
 *   binaries/linux64/NAME.so  the generated C, its wrapper and libnutrt
 *   sources/                  the same C and the runtime's sources, with
 *                             build.sh, to build the library elsewhere
 * The mapping: every state, its derivative, every `find` (an output),
 * every `given` signal (an input the FMU follows until the importer sets
 * it), every parameter and given number (a tunable parameter; one given
 * by an expression a calculated parameter), and the Co-Simulation's
 * settings (nutc.method, nutc.dt, nutc.rtol, nutc.atol).  What each output
 * and derivative depends on is read off the plan: the states and inputs
 * its steps read, through loops and methods (ModelStructure).  Start
 * values are the FMU's own at initialisation: nutc loads the library it
 * built and asks it, so the XML and the binary cannot disagree.
 */
#include "build.h"
#include "fmu.h"
#include "graph.h"
#include "units.h"
#include "fmi2FunctionTypes.h"

#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

enum { DEPS_CAP = 256 };   /* more states and inputs than this: "depends on all" */

/* Where a Real value reference keeps its value (as runtime/nutrt_fmu.h). */
enum { K_VAR, K_STATE, K_DER, K_PARAM, K_INPUT, K_SETTING, K_CALCULATED };

typedef struct FmuVar {
  const char *name;
  int kind, index;           /* K_*, its index (into v, y, p, the inputs, the settings) */
  int var;                   /* the model's variable, or -1 */
  int param;                 /* the model's parameter, or -1 */
  const char *causality, *variability, *initial;   /* initial NULL: none written */
  int derivative_of;         /* a derivative: the 1-based index of its state, else 0 */
  const Member *decl;        /* its declaration (description, unit), or NULL */
  const struct Unit *unit;   /* a derivative: its state's unit per second (else the declaration's) */
  const char *description;
  double start;              /* asked of the built library */
  bool has_start;
} FmuVar;

typedef struct Fmu {
  Model *m;
  Plan *p;
  const char *id;            /* modelIdentifier */
  VEC(FmuVar) vars;
  int *index_of_var;         /* model variable -> 1-based index in vars (0: not listed) */
  int *input_var, *input_value, *input_set; int ninputs;
  int *state_index;          /* per state (y order): its 1-based index */
  int *input_index;          /* per input: its 1-based index */
  int **deps; bool *all_deps;/* per model variable: the indices it depends on (sorted, -1 ended) */
  const char *dir;           /* the work directory */
  StrVec sources;            /* file names under sources/ */
  const char *guid;
  int nroots;                /* event indicators */
  int tangent_nv;            /* the variables lindiff.c's tangent was formed over (V[nv + v] is d V[v]) */
} Fmu;

/* ---- the work directory: removed on every way out -------------------------------------------- */
static char *work;      /* malloc'd: the exit handler runs after the arena is gone */
static char *part;      /* the archive being written, renamed onto NAME.fmu when whole */

static void remove_tree(const char *path) {
  struct stat st;
  if (lstat(path, &st) != 0) return;
  if (S_ISDIR(st.st_mode)) {
    DIR *d = opendir(path);
    struct dirent *e;
    while (d && (e = readdir(d))) {
      if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
      size_t n = strlen(path) + strlen(e->d_name) + 2;
      char *sub = malloc(n);
      if (!sub) break;
      snprintf(sub, n, "%s/%s", path, e->d_name);
      remove_tree(sub);
      free(sub);
    }
    if (d) closedir(d);
    rmdir(path);
  } else unlink(path);
}

static void remove_work(void) {
  if (work) remove_tree(work);
  if (part) unlink(part);
  free(work);
  free(part);
  work = part = NULL;
}

static const char *make_work(void) {
  const char *tmp = getenv("TMPDIR");
  char *dir = xprintf("%s/nutc-fmu-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  if (!mkdtemp(dir)) error_plain("cannot make a temporary directory in %s: %s", tmp && *tmp ? tmp : "/tmp", strerror(errno));
  work = strdup(dir);
  atexit(remove_work);
  return dir;
}

static void make_dir(const char *path) {
  if (mkdir(path, 0755) != 0 && errno != EEXIST) error_plain("cannot make '%s': %s", path, strerror(errno));
}

static void write_file(const char *path, const char *text, size_t len) {
  FILE *f = fopen(path, "w");
  if (!f || fwrite(text, 1, len, f) != len || fclose(f) != 0) error_plain("cannot write '%s': %s", path, strerror(errno));
}

static void copy_file(const char *from, const char *to) {
  SrcFile *f = srcfile_read(from);
  if (!f) error_plain("cannot read '%s' (the runtime's sources: is nutc installed whole?)", from);
  write_file(to, f->text, strlen(f->text));
}

/* ---- what can be exported --------------------------------------------------------------------- */
static void check_task(Model *m) {
  Task *t = m->task;
  const char *kind = m->optim ? "an optimisation" : m->analysis == AN_LINEAR ? "a linear analysis" :
                     m->analysis == AN_FREQUENCY ? "a frequency response" : m->kind == TASK_STATIC ? "a static task" :
                     m->kind == TASK_STEADY ? "a steady task" : NULL;
  if (kind)
    error_at(t->pos, "task '%s' is %s: nutc fmu exports transient tasks (transient(...)) as FMUs, "
             "whose states the importer integrates (Model Exchange) or steps (Co-Simulation)", t->name, kind);
  if (m->sweep_param >= 0) error_at(t->pos, "task '%s' sweeps a parameter: an FMU is one run; give it one value", t->name);
}

static bool valid_identifier(const char *s) {
  if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || *s == '_')) return false;
  for (; *s; s++)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') || *s == '_')) return false;
  return true;
}

/* NAME of NAME.fmu: the modelIdentifier, the library's and the functions' prefix. */
static const char *model_identifier(const char *out) {
  const char *base = strrchr(out, '/');
  base = base ? base + 1 : out;
  size_t n = strlen(base);
  if (n < 5 || strcmp(base + n - 4, ".fmu") != 0) error_plain("fmu writes NAME.fmu: '%s' does not end in .fmu", out);
  const char *id = xstrndup(base, n - 4);
  if (!valid_identifier(id))
    error_plain("'%s': the FMU's name '%s' is its modelIdentifier, which must be a C identifier (letters, digits, _)", out, id);
  return id;
}

/* ---- inputs: a given signal becomes IF(set > 0.5, value, signal) ------------------------------- */
static bool is_signal(const FExpr *e) { return e && e->kind != FX_NUM && e->kind != FX_PARAM; }

static int add_param(Model *m, const char *name, double value, Pos pos) {
  FParam p = {.name = intern_str(name), .pos = pos, .value = fx_num(value, pos), .num = value, .is_num = true};
  vec_push(&m->params, p);
  return m->params.len - 1;
}

static FExpr *param_ref(int id, Pos pos) {
  FExpr *e = xalloc(sizeof *e);
  e->kind = FX_PARAM;
  e->id = id;
  e->pos = pos;
  return e;
}

static void make_inputs(Fmu *F) {
  Model *m = F->m;
  int n = 0;
  for (int v = 0; v < m->vars.len; v++) n += is_signal(m->vars.data[v].given);
  F->input_var = xalloc(sizeof(int) * (size_t)(n + 1));
  F->input_value = xalloc(sizeof(int) * (size_t)(n + 1));
  F->input_set = xalloc(sizeof(int) * (size_t)(n + 1));
  for (int v = 0; v < m->vars.len; v++) {
    FVar *x = &m->vars.data[v];
    if (!is_signal(x->given)) continue;
    Pos pos = x->given->pos;
    int k = F->ninputs++;
    F->input_var[k] = v;
    F->input_value[k] = add_param(m, xprintf("%s (fmu input)", x->name), 0, pos);
    F->input_set[k] = add_param(m, xprintf("%s (fmu input set)", x->name), 0, pos);
    FExpr *e = xalloc(sizeof *e);
    e->kind = FX_IF;
    e->cond_ = fx_bin(OP_GT, param_ref(F->input_set[k], pos), fx_num(0.5, pos), pos);
    e->a = param_ref(F->input_value[k], pos);
    e->b = x->given;
    e->pos = pos;
    x->given = e;
  }
}

/* ---- declarations: descriptions and units ---------------------------------------------------- */
static const char *pos_key(Pos p) { return xprintf("%d:%d:%d", p.file, p.line, p.col); }

static void index_members(HashMap *decls, Member **ms, int n) {
  for (int i = 0; i < n; i++) {
    Member *me = ms[i];
    if (me->kind == M_VAR || me->kind == M_PARAM) hashmap_put(decls, intern_str(pos_key(me->pos)), me);
    else if (me->kind == M_FOR) index_members(decls, me->body, me->nbody);
  }
}

static const char *description_of(const Member *me) {
  if (!me) return NULL;
  return me->descr ? me->descr : me->doc;
}

/* ---- the variables, in the order of modelDescription.xml --------------------------------------- */
static FmuVar *add_var(Fmu *F, const char *name, int kind, int index) {
  FmuVar x = {.name = name, .kind = kind, .index = index, .var = -1, .param = -1};
  vec_push(&F->vars, x);
  return &F->vars.data[F->vars.len - 1];
}

/* The find computing variable v (finds name any variable of a merged set;
 * v is its representative), or -1. */
static int find_of(Model *m, int v) {
  for (int i = 0; i < m->nfinds; i++)
    if (var_rep(m, m->finds[i]) == v) return i;
  return -1;
}

static void list_variables(Fmu *F, HashMap *decls) {
  Model *m = F->m;
  Plan *p = F->p;
  bool at_rest = m->start && strcmp(m->start, "values") != 0;
  F->index_of_var = xalloc(sizeof(int) * (size_t)(m->vars.len + 1));
  F->state_index = xalloc(sizeof(int) * (size_t)(p->nstates + 1));
  F->input_index = xalloc(sizeof(int) * (size_t)(F->ninputs + 1));
  for (int i = 0; i < p->nstates; i++) {
    int v = p->states[i];
    int found = find_of(m, v);
    FmuVar *x = add_var(F, found >= 0 ? m->find_names[found] : m->vars.data[v].name, K_STATE, i);
    x->var = v;
    x->causality = found >= 0 ? "output" : "local";
    x->variability = "continuous";
    x->initial = at_rest ? "approx" : "exact";   /* start = static: the start values are the guess */
    F->index_of_var[v] = F->state_index[i] = F->vars.len;
  }
  for (int i = 0; i < p->nstates; i++) {
    int v = m->vars.data[p->states[i]].der;
    int found = find_of(m, v);
    FmuVar *x = add_var(F, found >= 0 ? m->find_names[found] : m->vars.data[v].name, K_DER, i);
    x->var = v;
    x->causality = found >= 0 ? "output" : "local";
    x->variability = "continuous";
    x->derivative_of = F->state_index[i];
    F->index_of_var[v] = F->vars.len;
  }
  for (int i = 0; i < m->nfinds; i++) {
    int v = var_rep(m, m->finds[i]);
    if (F->index_of_var[v]) continue;   /* a state or a derivative, above */
    FmuVar *x = add_var(F, m->find_names[i], K_VAR, v);
    x->var = v;
    x->causality = "output";
    x->variability = "continuous";
    F->index_of_var[v] = F->vars.len;
  }
  for (int k = 0; k < F->ninputs; k++) {
    int v = F->input_var[k];
    FmuVar *x = add_var(F, m->vars.data[v].name, K_INPUT, k);
    x->var = v;
    x->causality = "input";
    x->variability = "continuous";
    F->index_of_var[v] = F->input_index[k] = F->vars.len;
  }
  for (int v = 0; v < m->vars.len; v++) {
    FmuVar *x = NULL;
    for (int i = 0; i < F->vars.len && !x; i++)
      if (F->vars.data[i].var == v) x = &F->vars.data[i];
    if (x) x->decl = hashmap_get(decls, intern_str(pos_key(m->vars.data[v].pos)));
  }
  bool *internal = xalloc((size_t)m->params.len + 1);
  for (int k = 0; k < F->ninputs; k++) internal[F->input_value[k]] = internal[F->input_set[k]] = true;
  for (int i = 0; i < m->params.len; i++) {
    FParam *q = &m->params.data[i];
    if (internal[i] || q->structural) continue;   /* a size is fixed in the C */
    FmuVar *x = add_var(F, q->name, q->is_num ? K_PARAM : K_CALCULATED, i);
    x->param = i;
    x->causality = q->is_num ? "parameter" : "calculatedParameter";
    x->variability = "tunable";
    x->initial = q->is_num ? "exact" : "calculated";
    x->decl = hashmap_get(decls, intern_str(pos_key(q->pos)));
    if (q->is_num) { x->start = q->num; x->has_start = true; }
  }
  static const char *settings[] = {"nutc.dt", "nutc.rtol", "nutc.atol"};
  static const char *said[] = {"Co-Simulation: the RK4 step, the adaptive integrators' largest step [s]",
                               "Co-Simulation: the adaptive integrators' relative tolerance",
                               "Co-Simulation: the adaptive integrators' absolute tolerance"};
  for (int i = 0; i < 3; i++) {
    FmuVar *x = add_var(F, settings[i], K_SETTING, i);
    x->causality = "parameter";
    x->variability = "fixed";
    x->initial = "exact";
    x->description = said[i];
    x->start = i == 0 ? m->dt : i == 1 ? m->rtol : m->atol;
    x->has_start = true;
  }
}

/* ---- dependencies, off the plan ----------------------------------------------------------------- */
typedef VEC(int) Set;   /* in the arena, like every VEC */

/* a ∪= b, both sorted; false when it grows past DEPS_CAP */
static bool set_union(Set *a, const int *b) {
  if (!b) return true;
  Set r = {0};
  int i = 0;
  const int *q = b;
  while (i < a->len || *q >= 0) {
    int x;
    if (*q < 0 || (i < a->len && a->data[i] < *q)) x = a->data[i++];
    else if (i < a->len && a->data[i] == *q) { x = *q++; i++; }
    else x = *q++;
    vec_push(&r, x);
  }
  *a = r;
  return a->len <= DEPS_CAP;
}

static int *set_done(Set *s) {
  vec_push(s, -1);
  int *r = xalloc(sizeof(int) * (size_t)s->len);
  memcpy(r, s->data, sizeof(int) * (size_t)s->len);
  return r;
}

/* The union of what the variables of relation rel other than `skip` (a
 * block: in_block[v]) depend on. */
static bool rel_deps(Fmu *F, Graph *g, int rel, const bool *in_block, int skip, Set *s) {
  bool ok = true;
  RelVars *rv = &g->rv[rel];
  for (int i = 0; i < rv->n; i++) {
    int v = rv->occ[i].var;
    if (v == skip || (in_block && in_block[v])) continue;
    if (F->all_deps[v]) ok = false;
    else if (!set_union(s, F->deps[v])) ok = false;
  }
  return ok;
}

static void set_deps(Fmu *F, int v, Set *s, bool ok) {
  F->all_deps[v] = !ok;
  F->deps[v] = ok ? set_done(s) : NULL;
}

static void loop_rels(Loop *L, IntVec *rels) {
  for (int i = 0; i < L->nresid; i++) vec_push(rels, L->resid[i]);
  for (int i = 0; i < L->ninner; i++) {
    Step *s = L->inner[i];
    if (s->kind == ST_LOOP) loop_rels(s->loop, rels);
    else if (s->rel >= 0) vec_push(rels, s->rel);
  }
}

static void plan_deps(Fmu *F) {
  Model *m = F->m;
  Plan *p = F->p;
  Graph *g = graph_build(m, false);
  int nv = m->vars.len;
  F->deps = xalloc(sizeof(int *) * (size_t)(nv + 1));
  F->all_deps = xalloc((size_t)nv + 1);
  for (int i = 0; i < p->nstates; i++) {
    int *d = xalloc(2 * sizeof(int));
    d[0] = F->state_index[i];
    d[1] = -1;
    F->deps[p->states[i]] = d;
  }
  int *input_of = xalloc(sizeof(int) * (size_t)(nv + 1));
  for (int k = 0; k < F->ninputs; k++) input_of[F->input_var[k]] = F->input_index[k];
  bool *in_block = xalloc((size_t)nv + 1);
  for (int si = 0; si < p->steps.len; si++) {
    Step *s = p->steps.data[si];
    Set set = {0};
    if (s->kind == ST_LOOP) {
      Loop *L = s->loop;
      IntVec rels = {0};
      loop_rels(L, &rels);
      for (int i = 0; i < L->nvars; i++) in_block[L->vars[i]] = true;
      bool ok = true;
      for (int i = 0; i < rels.len; i++) ok = rel_deps(F, g, rels.data[i], in_block, -1, &set) && ok;
      for (int i = 0; i < L->nvars; i++) in_block[L->vars[i]] = false;
      int *shared = ok ? set_done(&set) : NULL;
      for (int i = 0; i < L->nvars; i++) { F->deps[L->vars[i]] = shared; F->all_deps[L->vars[i]] = !ok; }
    } else if (s->kind == ST_METHOD) {
      FMethod *me = m->rels.data[s->rel].meth;
      for (int i = 0; i < me->nouts; i++) in_block[me->outs[i]] = true;
      bool ok = rel_deps(F, g, s->rel, in_block, -1, &set);
      for (int i = 0; i < me->nouts; i++) in_block[me->outs[i]] = false;
      int *shared = ok ? set_done(&set) : NULL;
      for (int i = 0; i < me->nouts; i++) { F->deps[me->outs[i]] = shared; F->all_deps[me->outs[i]] = !ok; }
    } else if (s->rel < 0) {   /* a given: an input depends on itself, a number on nothing */
      if (input_of[s->var]) vec_push(&set, input_of[s->var]);
      set_deps(F, s->var, &set, true);
    } else {
      bool ok = rel_deps(F, g, s->rel, NULL, s->var, &set);
      set_deps(F, s->var, &set, ok);
    }
  }
  graph_free(g);
}

/* ---- directional derivatives: lindiff.c's forward mode over the FMU's knowns --------------------- */
/* The knowns of fmi2GetDirectionalDerivative are the states and the inputs:
 * lindiff.c seeds the states and the parameters m->input_params, here the
 * importer's value of each input (input_value).  The runtime holds an input
 * that still follows its signal at its present value while it asks
 * (fmi2.c), so that the given's `if set` takes that parameter and its seed. */
static void exact_derivatives(Fmu *F) {
  Model *m = F->m;
  const char **names = xalloc(sizeof(char *) * (size_t)(F->ninputs + 1));
  for (int k = 0; k < F->ninputs; k++) names[k] = m->vars.data[F->input_var[k]].name;
  m->fmu = true;
  m->input_params = F->input_value;
  m->input_names = names;
  m->ninputs = F->ninputs;
  F->tangent_nv = m->vars.len;
  lindiff_emit(F->p);   /* into m->lin_c, which the wrapper copies in after model.c */
}

/* ---- the C: the generated model, its wrapper, the build script --------------------------------- */
static void source(Fmu *F, const char *name) { vec_push(&F->sources, intern_str(name)); }

static void write_wrapper(Fmu *F, const char *path) {
  Buf b = {0};
  int n = F->vars.len;
  buf_printf(&b, "/* The model of FMU %s (task %s): the generated simulator without its\n"
                 " * command line, and where each Real value reference of modelDescription.xml\n"
                 " * keeps its value (runtime/nutrt_fmu.h).  Written by nutc %s fmu. */\n"
                 "#include \"nutrt_fmu.h\"\n\n#include <pthread.h>\n\n"
                 "/* no command line in an FMU: main() only fills the model's big tables */\n"
                 "#define nrt_main(m, argc, argv) ((void)(m), (void)(argc), (void)(argv), 0)\n"
                 "#define main nrt_fmu_tables_\n#include \"model.c\"\n#undef main\n#undef nrt_main\n\n",
             F->id, F->m->task->name, NUTC_VERSION);
  if (F->m->lin_c) buf_puts(&b, F->m->lin_c);   /* tangent: fmi2GetDirectionalDerivative's exact part */
  buf_printf(&b, "static const unsigned char real_kind[%d] = {", n);
  for (int i = 0; i < n; i++) buf_printf(&b, "%s%d", !i ? "\n  " : i % 32 ? ", " : ",\n  ", F->vars.data[i].kind);
  buf_printf(&b, "\n};\nstatic const int real_index[%d] = {", n);
  for (int i = 0; i < n; i++) buf_printf(&b, "%s%d", !i ? "\n  " : i % 16 ? ", " : ",\n  ", F->vars.data[i].index);
  const char *names[3] = {"input_var", "input_value", "input_set"};
  int *tabs[3] = {F->input_var, F->input_value, F->input_set};
  buf_puts(&b, "\n};\n");
  for (int t = 0; t < 3; t++) {
    buf_printf(&b, "static const int %s[%d] = {", names[t], F->ninputs ? F->ninputs : 1);
    for (int k = 0; k < F->ninputs; k++) buf_printf(&b, "%s%d", k ? ", " : "", tabs[t][k]);
    buf_puts(&b, F->ninputs ? "};\n" : "0};\n");
  }
  buf_printf(&b, "\nstatic const nrt_fmu fmu = {\n  .model = &model, .guid = \"%s\",\n"
                 "  .nreal = %d, .real_kind = real_kind, .real_index = real_index,\n"
                 "  .ninputs = %d, .input_var = input_var, .input_value = input_value, .input_set = input_set,\n"
                 "  .tangent = %s, .tangent_nv = %d,\n};\n\n"
                 "static pthread_once_t tables_once = PTHREAD_ONCE_INIT;\n"
                 "static void fill_tables(void) { nrt_fmu_tables_(0, NULL); }\n\n"
                 "const nrt_fmu *nrt_fmu_describe(void) {\n  pthread_once(&tables_once, fill_tables);\n  return &fmu;\n}\n",
             F->guid, n, F->ninputs, F->m->lin_c ? "&tangent" : "NULL", F->tangent_nv);
  write_file(path, b.data, b.len);
  free(b.data);
}

static const char *cc_flags = "-std=c11 -O2 -fPIC -fvisibility=hidden -fno-math-errno -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE";

static void write_build_script(Fmu *F, const char *path, StrVec *runtime_c) {
  Buf b = {0};
  buf_printf(&b, "#!/bin/sh\n# Builds binaries/linux64/%s.so from these sources (run it in sources/):\n"
                 "# the runtime, the model and its FMI functions, with SUNDIALS, KLU, NLopt, LAPACK.\nset -e\n"
                 "mkdir -p ../binaries/linux64\n${CC:-cc} %s -shared -I. -I/usr/include/suitesparse -o ../binaries/linux64/%s.so \\\n  fmu.c",
             F->id, cc_flags, F->id);
  for (int i = 0; i < F->m->cfiles.len; i++) buf_printf(&b, " m%d.c", i);
  for (int i = 0; i < runtime_c->len; i++) buf_printf(&b, " %s", runtime_c->data[i]);
  buf_printf(&b, " \\\n  %s -lpthread\n", NUTC_RT_LIBS);
  write_file(path, b.data, b.len);
  chmod(path, 0755);
  free(b.data);
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* sources/: model.c, fmu.c, the C methods (mN.c), the runtime's files, build.sh */
static void write_sources(Fmu *F, const char *c_text, size_t c_len) {
  const char *src = xprintf("%s/sources", F->dir);
  make_dir(src);
  write_file(xprintf("%s/model.c", src), c_text, c_len);
  source(F, "model.c");
  write_wrapper(F, xprintf("%s/fmu.c", src));
  source(F, "fmu.c");
  for (int i = 0; i < F->m->cfiles.len; i++) {
    copy_file(F->m->cfiles.data[i], xprintf("%s/m%d.c", src, i));
    source(F, xprintf("m%d.c", i));
  }
  const char *rt = runtime_src_dir();
  DIR *d = opendir(rt);
  if (!d) error_plain("cannot read the runtime's sources in %s: %s", rt, strerror(errno));
  StrVec files = {0}, runtime_c = {0};
  struct dirent *e;
  while ((e = readdir(d))) {
    size_t n = strlen(e->d_name);
    if (strcmp(e->d_name, "mpi.c") == 0) continue;   /* MPI builds only (libnutrt_mpi.a), not in libnutrt */
    if (n > 2 && (strcmp(e->d_name + n - 2, ".c") == 0 || strcmp(e->d_name + n - 2, ".h") == 0))
      vec_push(&files, xstrdup(e->d_name));
  }
  closedir(d);
  qsort(files.data, (size_t)files.len, sizeof *files.data, by_name);
  for (int i = 0; i < files.len; i++) {
    copy_file(xprintf("%s/%s", rt, files.data[i]), xprintf("%s/%s", src, files.data[i]));
    source(F, files.data[i]);
    if (files.data[i][strlen(files.data[i]) - 1] == 'c') vec_push(&runtime_c, files.data[i]);
  }
  write_build_script(F, xprintf("%s/build.sh", src), &runtime_c);
  source(F, "build.sh");
}

typedef VEC(char *) Argv;

static void push_words(Argv *a, const char *s) {
  while (s && *s) {
    while (*s == ' ') s++;
    const char *e = s;
    while (*e && *e != ' ') e++;
    if (e > s) vec_push(a, xstrndup(s, (size_t)(e - s)));
    s = e;
  }
}

/* binaries/linux64/ID.so: the wrapper (which includes model.c), the C
 * methods, libnutrt.a (position independent; the fmi2 functions pulled in
 * by one of their names) and the libraries a simulator links. */
static const char *build_library(Fmu *F) {
  const char *bin = xprintf("%s/binaries", F->dir);
  make_dir(bin);
  make_dir(xprintf("%s/linux64", bin));
  const char *so = xprintf("%s/linux64/%s.so", bin, F->id);
  const char *cc = getenv("CC");
  const char *extra = getenv("NUTC_SIM_CFLAGS");
  Argv a = {0};
  vec_push(&a, xstrdup(cc && *cc ? cc : "cc"));
  push_words(&a, cc_flags);
  push_words(&a, NUTC_CFLAGS);   /* nutc's own (a sanitizer build's), as for simulators */
  push_words(&a, extra);
  vec_push(&a, xstrdup("-shared"));
  vec_push(&a, xprintf("-I%s", include_dir()));
  vec_push(&a, xprintf("-I%s/sources", F->dir));
  if (!strstr(NUTC_CFLAGS, "sanitize") && !(extra && strstr(extra, "sanitize")))
    vec_push(&a, xstrdup("-Wl,--no-undefined"));   /* a sanitizer's names come with its runtime */
  vec_push(&a, xprintf("%s/sources/fmu.c", F->dir));
  for (int i = 0; i < F->m->cfiles.len; i++)   /* the headers beside a C method */
    vec_push(&a, xprintf("-I%s", srcfile_from_string(F->m->cfiles.data[i], "")->dir));
  for (int i = 0; i < F->m->cfiles.len; i++) vec_push(&a, xprintf("%s/sources/m%d.c", F->dir, i));
  vec_push(&a, xstrdup("-Wl,-u,fmi2GetVersion"));
  vec_push(&a, (char *)runtime_lib());
  push_words(&a, NUTC_RT_LIBS);
  vec_push(&a, xstrdup("-lpthread"));
  vec_push(&a, xstrdup("-o"));
  vec_push(&a, (char *)so);
  vec_push(&a, NULL);
  fflush(stdout);
  int status = run_argv(a.data);
  if (status != 0)
    error_plain("the C compiler failed (status %d) building the FMU's library for task '%s' (`nutc emit` shows the model's C)",
                status, F->m->task->name);
  return so;
}

/* ---- start values: asked of the library just built ------------------------------------------- */
static void quiet_logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                         fmi2String message, ...) {
  (void)env; (void)category;
  if (status == fmi2OK) return;
  char text[2000];
  va_list ap;
  va_start(ap, message);
  vsnprintf(text, sizeof text, message, ap);
  va_end(ap);
  fprintf(stderr, "nutc: %s: %s\n", name, text);
}

static void ask_start_values(Fmu *F, const char *so) {
  void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
  if (!lib) error_plain("cannot load the FMU's library just built: %s", dlerror());
  fmi2InstantiateTYPE *inst = (fmi2InstantiateTYPE *)dlsym(lib, "fmi2Instantiate");
  fmi2EnterInitializationModeTYPE *enter = (fmi2EnterInitializationModeTYPE *)dlsym(lib, "fmi2EnterInitializationMode");
  fmi2GetRealTYPE *get = (fmi2GetRealTYPE *)dlsym(lib, "fmi2GetReal");
  fmi2FreeInstanceTYPE *done = (fmi2FreeInstanceTYPE *)dlsym(lib, "fmi2FreeInstance");
  if (!inst || !enter || !get || !done) error_plain("the FMU's library does not export the FMI 2.0 functions");
  fmi2CallbackFunctions cb = {.logger = quiet_logger, .allocateMemory = calloc, .freeMemory = free};
  fmi2Component c = inst(F->id, fmi2ModelExchange, F->guid, "", &cb, fmi2False, fmi2False);
  if (!c || enter(c) != fmi2OK)
    error_at(F->m->task->pos, "task '%s' cannot start (above): its FMU would fail at initialisation", F->m->task->name);
  for (int i = 0; i < F->vars.len; i++) {
    FmuVar *x = &F->vars.data[i];
    if (x->kind != K_STATE && x->kind != K_INPUT) continue;
    fmi2ValueReference vr = (fmi2ValueReference)i;
    if (get(c, &vr, 1, &x->start) == fmi2OK && isfinite(x->start)) x->has_start = true;
  }
  done(c);
  dlclose(lib);
}

/* ---- modelDescription.xml ---------------------------------------------------------------------- */
static void xml_text(Buf *b, const char *s) {
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '&') buf_puts(b, "&amp;");
    else if (c == '<') buf_puts(b, "&lt;");
    else if (c == '>') buf_puts(b, "&gt;");
    else if (c == '"') buf_puts(b, "&quot;");
    else if (c < 0x20) buf_putc(b, ' ');
    else buf_putc(b, (char)c);
  }
}

static void xml_attr(Buf *b, const char *name, const char *value) {
  if (!value) return;
  buf_printf(b, " %s=\"", name);
  xml_text(b, value);
  buf_putc(b, '"');
}

/* The shortest of %.15g, %.16g, %.17g that reads back as x. */
static const char *number(double x) {
  for (int digits = 15; digits < 17; digits++) {
    const char *s = xprintf("%.*g", digits, x);
    if (strtod(s, NULL) == x) return s;
  }
  return xprintf("%.17g", x);
}

/* The SI unit a declared unit's values are in: "kg.m-1.s-2" (whole exponents only), or NULL. */
static const char *si_name(const Dim *d) {
  static const char *base[DIM_COUNT] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
  Buf b = {0};
  for (int i = 0; i < DIM_COUNT; i++) {
    if (!d->e[i]) continue;
    if (d->e[i] % DIM_DEN) { free(b.data); return NULL; }
    int e = d->e[i] / DIM_DEN;
    buf_printf(&b, "%s%s", b.len ? "." : "", base[i]);
    if (e != 1) buf_printf(&b, "%d", e);
  }
  if (!b.len) { free(b.data); return "1"; }
  const char *r = xstrdup(b.data);
  free(b.data);
  return r;
}

static const Unit *unit_of(const FmuVar *x);

/* A unit's name in the FMU: the text of a declared unit that is SI as
 * written ("Pa", "m3/s"), else the SI base units ("kg.m-1.s-2"). */
static HashMap si_text;   /* si_name -> the first SI text declared with it */
static void note_si_texts(Fmu *F) {
  for (int i = 0; i < F->vars.len; i++) {
    const Unit *u = unit_of(&F->vars.data[i]);
    const char *si = u ? si_name(&u->dim) : NULL;
    if (si && u->identity && !hashmap_get(&si_text, intern_str(si))) hashmap_put(&si_text, intern_str(si), (void *)u->text);
  }
}
static const char *unit_name(const Unit *u) {
  const char *si = u ? si_name(&u->dim) : NULL;
  if (!si) return NULL;
  const char *text = hashmap_get(&si_text, intern_str(si));
  return text ? text : si;
}

static const Unit *unit_of(const FmuVar *x) {
  if (x->unit) return x->unit;
  return x->decl && (x->decl->kind == M_VAR || x->decl->kind == M_PARAM) ? x->decl->unit.unit : NULL;
}

/* A derivative's unit: its state's per second, named in SI. */
static void derivative_units(Fmu *F) {
  for (int i = 0; i < F->vars.len; i++) {
    FmuVar *x = &F->vars.data[i];
    if (x->kind != K_DER) continue;
    const Unit *u = unit_of(&F->vars.data[x->derivative_of - 1]);
    if (!u) continue;
    Unit *d = xalloc(sizeof *d);
    d->dim = u->dim;
    d->dim.e[DIM_S] -= DIM_DEN;
    d->scale = 1;
    d->identity = true;
    d->text = si_name(&d->dim);
    if (d->text) x->unit = d;
  }
}

/* <UnitDefinitions>: each SI unit used once, the declared units as its display units. */
static void unit_definitions(Fmu *F, Buf *b) {
  static const char *base[DIM_COUNT] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
  VEC(const char *) names = {0};
  note_si_texts(F);
  for (int i = 0; i < F->vars.len; i++) {
    const Unit *u = unit_of(&F->vars.data[i]);
    const char *si = unit_name(u);
    if (!si) continue;
    bool seen = false;
    for (int k = 0; k < names.len && !seen; k++) seen = strcmp(names.data[k], si) == 0;
    if (!seen) vec_push(&names, si);
  }
  if (!names.len) return;
  buf_puts(b, "  <UnitDefinitions>\n");
  for (int k = 0; k < names.len; k++) {
    buf_puts(b, "    <Unit");
    xml_attr(b, "name", names.data[k]);
    buf_puts(b, ">\n      <BaseUnit");
    const Unit *first = NULL;
    VEC(const Unit *) shown = {0};
    for (int i = 0; i < F->vars.len; i++) {
      const Unit *u = unit_of(&F->vars.data[i]);
      const char *si = unit_name(u);
      if (!si || strcmp(si, names.data[k]) != 0) continue;
      if (!first) first = u;
      bool seen = u->identity || strcmp(u->text, names.data[k]) == 0;
      for (int j = 0; j < shown.len && !seen; j++) seen = strcmp(shown.data[j]->text, u->text) == 0;
      if (!seen) vec_push(&shown, u);
    }
    for (int d = 0; d < DIM_COUNT; d++)
      if (first->dim.e[d]) buf_printf(b, " %s=\"%d\"", base[d], first->dim.e[d] / DIM_DEN);
    buf_puts(b, "/>\n");
    for (int j = 0; j < shown.len; j++) {   /* display = (SI - offset)/scale */
      buf_puts(b, "      <DisplayUnit");
      xml_attr(b, "name", shown.data[j]->text);
      buf_printf(b, " factor=\"%s\" offset=\"%s\"/>\n", number(1 / shown.data[j]->scale),
                 number(-shown.data[j]->offset / shown.data[j]->scale));
    }
    buf_puts(b, "    </Unit>\n");
  }
  buf_puts(b, "  </UnitDefinitions>\n");
}

static void scalar_variable(Fmu *F, Buf *b, int i) {
  FmuVar *x = &F->vars.data[i];
  buf_puts(b, "    <ScalarVariable");
  xml_attr(b, "name", x->name);
  buf_printf(b, " valueReference=\"%d\"", i);
  const char *descr = x->description ? x->description : description_of(x->decl);
  if (x->kind == K_DER && !descr) descr = xprintf("the derivative of %s", F->vars.data[x->derivative_of - 1].name);
  xml_attr(b, "description", descr);
  xml_attr(b, "causality", x->causality);
  xml_attr(b, "variability", x->variability);
  xml_attr(b, "initial", x->initial);
  buf_puts(b, ">\n      <Real");
  const Unit *u = unit_of(x);
  const char *si = unit_name(u);
  if (si) {
    xml_attr(b, "unit", si);
    if (!u->identity && strcmp(u->text, si) != 0) xml_attr(b, "displayUnit", u->text);
  }
  if (x->derivative_of) buf_printf(b, " derivative=\"%d\"", x->derivative_of);
  bool wants_start = x->kind == K_INPUT || (x->initial && strcmp(x->initial, "calculated") != 0);
  if (wants_start && x->has_start) buf_printf(b, " start=\"%s\"", number(x->start));
  buf_puts(b, "/>\n    </ScalarVariable>\n");
}

static void unknown(Fmu *F, Buf *b, int index, bool with_deps) {
  buf_printf(b, "      <Unknown index=\"%d\"", index);
  int v = F->vars.data[index - 1].var;
  if (with_deps && v >= 0 && !F->all_deps[v]) {
    buf_puts(b, " dependencies=\"");
    int n = 0;
    for (const int *d = F->deps[v]; d && *d >= 0; d++) buf_printf(b, "%s%d", n++ ? " " : "", *d);
    buf_putc(b, '"');
  }
  buf_puts(b, "/>\n");
}

static void model_structure(Fmu *F, Buf *b) {
  buf_puts(b, "  <ModelStructure>\n");
  bool any = false;
  for (int i = 0; i < F->vars.len; i++)
    if (!strcmp(F->vars.data[i].causality, "output")) {
      if (!any) buf_puts(b, "    <Outputs>\n");
      any = true;
      unknown(F, b, i + 1, true);
    }
  if (any) buf_puts(b, "    </Outputs>\n");
  any = false;
  for (int i = 0; i < F->vars.len; i++)
    if (F->vars.data[i].kind == K_DER) {
      if (!any) buf_puts(b, "    <Derivatives>\n");
      any = true;
      unknown(F, b, i + 1, true);
    }
  if (any) buf_puts(b, "    </Derivatives>\n");
  /* at initialisation each unknown may also depend on the parameters: no
   * dependencies attribute, which says "on every known" */
  any = false;
  for (int i = 0; i < F->vars.len; i++) {
    FmuVar *x = &F->vars.data[i];
    bool initial_unknown = x->kind == K_DER || x->kind == K_CALCULATED ||
                           (!strcmp(x->causality, "output") && (!x->initial || strcmp(x->initial, "exact") != 0)) ||
                           (x->kind == K_STATE && !strcmp(x->initial, "approx"));
    if (!initial_unknown) continue;
    if (!any) buf_puts(b, "    <InitialUnknowns>\n");
    any = true;
    unknown(F, b, i + 1, false);
  }
  if (any) buf_puts(b, "    </InitialUnknowns>\n");
  buf_puts(b, "  </ModelStructure>\n");
}

static void interface(Fmu *F, Buf *b, const char *element, const char *extra) {
  buf_printf(b, "  <%s modelIdentifier=\"%s\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"false\" "
                "canNotUseMemoryManagementFunctions=\"true\" providesDirectionalDerivative=\"true\"%s>\n"
                "    <SourceFiles>\n", element, F->id, extra);
  for (int i = 0; i < F->sources.len; i++) {
    const char *s = F->sources.data[i];
    size_t n = strlen(s);
    if (n > 2 && !strcmp(s + n - 2, ".c") && strcmp(s, "model.c") != 0)   /* model.c: fmu.c includes it */
      buf_printf(b, "      <File name=\"%s\"/>\n", s);
  }
  buf_printf(b, "    </SourceFiles>\n  </%s>\n", element);
}

static char *model_description(Fmu *F, size_t *len) {
  Model *m = F->m;
  Buf b = {0};
  buf_puts(&b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\"");
  xml_attr(&b, "modelName", m->task->name);
  xml_attr(&b, "guid", F->guid);
  xml_attr(&b, "description", m->task->doc ? m->task->doc : xprintf("task %s of %s", m->task->name, pos_file(m->task->pos)->path));
  xml_attr(&b, "generationTool", "nutc " NUTC_VERSION);
  buf_printf(&b, " variableNamingConvention=\"flat\" numberOfEventIndicators=\"%d\">\n", F->nroots);
  interface(F, &b, "ModelExchange", " completedIntegratorStepNotNeeded=\"false\"");
  interface(F, &b, "CoSimulation", " canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" "
                                  "maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\"");
  unit_definitions(F, &b);
  buf_puts(&b, "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"errors: calls the standard forbids "
               "in the instance's state, failures of the model or its integrator\"/>\n"
               "    <Category name=\"logAll\" description=\"every call that changes the instance's state\"/>\n  </LogCategories>\n");
  buf_printf(&b, "  <DefaultExperiment startTime=\"%s\"", number(m->t0));
  buf_printf(&b, " stopTime=\"%s\"", number(m->t1));
  buf_printf(&b, " tolerance=\"%s\"", number(m->rtol));
  buf_printf(&b, " stepSize=\"%s\"/>\n", number(m->dt));
  buf_puts(&b, "  <ModelVariables>\n");
  for (int i = 0; i < F->vars.len; i++) scalar_variable(F, &b, i);
  buf_printf(&b, "    <ScalarVariable name=\"nutc.method\" valueReference=\"0\" description=\"Co-Simulation: the "
                 "integrator, 0 rk4, 1 dopri5, 2 cvode (the task's: %s)\" causality=\"parameter\" variability=\"fixed\" "
                 "initial=\"exact\">\n      <Integer start=\"%d\"/>\n    </ScalarVariable>\n",
             strcmp(m->method, "twolevel") == 0 ? "twolevel, which an FMU runs as rk4" : m->method,
             !strcmp(m->method, "dopri5") ? 1 : !strcmp(m->method, "cvode") ? 2 : 0);
  buf_puts(&b, "  </ModelVariables>\n");
  model_structure(F, &b);
  buf_puts(&b, "</fmiModelDescription>\n");
  *len = b.len;
  return b.data;
}

/* ---- the archive (libzip) ------------------------------------------------------------------- */
static void zip_add_file(zip_t *z, const char *path, const char *name, const char *out) {
  zip_source_t *s = zip_source_file(z, path, 0, -1);
  if (!s || zip_file_add(z, name, s, ZIP_FL_OVERWRITE | ZIP_FL_ENC_UTF_8) < 0) {
    if (s) zip_source_free(s);
    error_plain("cannot add %s to '%s': %s", name, out, zip_strerror(z));
  }
}

static void write_archive(Fmu *F, const char *out) {
  int err = 0;
  const char *tmp = xprintf("%s.%d.part", out, (int)getpid());
  part = strdup(tmp);
  zip_t *z = zip_open(tmp, ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (!z) {
    zip_error_t ze;
    zip_error_init_with_code(&ze, err);
    error_plain("cannot write '%s': %s", out, zip_error_strerror(&ze));
  }
  zip_add_file(z, xprintf("%s/modelDescription.xml", F->dir), "modelDescription.xml", out);
  zip_add_file(z, xprintf("%s/binaries/linux64/%s.so", F->dir, F->id), xprintf("binaries/linux64/%s.so", F->id), out);
  for (int i = 0; i < F->sources.len; i++)
    zip_add_file(z, xprintf("%s/sources/%s", F->dir, F->sources.data[i]), xprintf("sources/%s", F->sources.data[i]), out);
  if (zip_close(z) != 0) {
    error_plain("cannot write '%s': %s", out, zip_strerror(z));
  }
  if (rename(tmp, out) != 0) error_plain("cannot write '%s': %s", out, strerror(errno));
  free(part);
  part = NULL;
}

/* The model's event functions, as the generated C counts them (.nroots,
 * unless it has no roots function). */
static int event_count(const char *c_text) {
  const char *n = strstr(c_text, "  .nroots = ");
  if (!n || strstr(c_text, ".roots = NULL")) return 0;
  return atoi(n + strlen("  .nroots = "));
}

/* ---- the command ---------------------------------------------------------------------------- */
static uint64_t fnv(uint64_t h, const char *s, size_t n) {
  for (size_t i = 0; i < n; i++) h = (h ^ (unsigned char)s[i]) * 0x100000001b3ull;
  return h;
}

static const char *guid_of(const char *c_text, size_t len, const char *id) {
  uint64_t a = fnv(0xcbf29ce484222325ull, c_text, len), b = fnv(a ^ 0x9e3779b97f4a7c15ull, id, strlen(id));
  return xprintf("{%08x-%04x-%04x-%04x-%012llx}", (unsigned)(a >> 32), (unsigned)(a >> 16) & 0xffff, (unsigned)a & 0xffff,
                 (unsigned)(b >> 48), (unsigned long long)(b & 0xffffffffffffull));
}

void fmu_export(Model *m, const char *out) {
  check_task(m);
  Fmu F = {.m = m, .id = model_identifier(out)};
  make_inputs(&F);
  F.p = plan_task(m);
  HashMap decls = {0};
  for (int i = 0; i < m->prog->classes.len; i++) {
    Class *c = m->prog->classes.data[i];
    index_members(&decls, c->members, c->nmembers);
  }
  list_variables(&F, &decls);
  derivative_units(&F);
  plan_deps(&F);
  exact_derivatives(&F);
  char *c_text = NULL;
  size_t c_len = 0;
  FILE *mem = open_memstream(&c_text, &c_len);
  if (!mem) error_plain("out of memory");
  emit_c(F.p, mem);
  if (fclose(mem) != 0) error_plain("out of memory");
  F.nroots = event_count(c_text);
  F.guid = guid_of(c_text, c_len, F.id);
  F.dir = make_work();
  write_sources(&F, c_text, c_len);
  free(c_text);
  const char *so = build_library(&F);
  ask_start_values(&F, so);
  size_t xlen;
  char *xml = model_description(&F, &xlen);
  write_file(xprintf("%s/modelDescription.xml", F.dir), xml, xlen);
  free(xml);
  write_archive(&F, out);
  remove_work();
}
