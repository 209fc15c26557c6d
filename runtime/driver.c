/* driver.c — nrt_main: the whole life of a generated simulator.
 *
 * A generated simulator is a table of callbacks (nrt_model) and a main()
 * that calls nrt_main.  Here: the command line, one nrt_inst, the plot and
 * the statistics around one run of the model (run.c: the solve, the sweep
 * or the integration, and the CSV), or the optimisation (optim.c).
 *
 * Exit status: 0 success, 1 the computation failed (the CSV keeps the rows
 * written before the failure), 2 the command line is wrong.
 *
 * Error messages read "TASK: error: MESSAGE", MESSAGE being what the failing
 * callback or solver wrote into the nrt_err, with the time or the swept
 * value appended when the message does not say it. */
#include "study.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <unistd.h>

/* ---- small helpers ------------------------------------------------------- */
static int usage_error(const nrt_model *m, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static int usage_error(const nrt_model *m, const char *fmt, ...) {
  va_list ap;
  fprintf(stderr, "%s: error: ", m->task);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
  return EXIT_USAGE;
}

/* A whole string that is a finite number. */
static int parse_number(const char *s, double *x) {
  char *end;
  *x = strtod(s, &end);
  return end != s && *end == '\0' && isfinite(*x);
}

/* The shortest of %.15g / %.17g that reads back exactly. */
static const char *show_number(char *buf, size_t size, double x) {
  snprintf(buf, size, "%.15g", x);
  if (strtod(buf, NULL) != x) snprintf(buf, size, "%.17g", x);
  return buf;
}

static double wall_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}


/* ---- parameters on the command line ------------------------------------------ */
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

static const char *last_segment(const char *name) {
  const char *dot = strrchr(name, '.');
  return dot ? dot + 1 : name;
}

/* A typo (a couple of edits), the same last segment ("A" for "orifice.A"),
 * or a case slip. */
static int is_close(const char *want, const char *have) {
  int budget = strlen(want) < 4 ? 1 : 2;
  return edit_distance(want, have) <= budget || strcmp(last_segment(want), last_segment(have)) == 0 ||
         strcasecmp(want, have) == 0;
}

/* "; did you mean a, abc?" or the whole list when it is short. */
static void suggest(const nrt_model *m, const char *name, char *buf, size_t size) {
  size_t len = 0;
  int found = 0;
  buf[0] = '\0';
  for (int i = 0; i < m->nparams && len < size; i++)
    if (is_close(name, m->param_names[i]))
      len += (size_t)snprintf(buf + len, size - len, "%s%s", found++ ? ", " : "; did you mean ",
                              m->param_names[i]);
  if (found) { if (len < size) snprintf(buf + len, size - len, "?"); return; }
  if (m->nparams == 0) { snprintf(buf, size, "; the task has no parameters"); return; }
  if (m->nparams > 12) { snprintf(buf, size, "; --params lists them"); return; }
  for (int i = 0; i < m->nparams && len < size; i++)
    len += (size_t)snprintf(buf + len, size - len, "%s%s", i ? ", " : "; the parameters are: ",
                            m->param_names[i]);
}

static int find_param(const nrt_model *m, const char *name, size_t len) {
  for (int i = 0; i < m->nparams; i++)
    if (strlen(m->param_names[i]) == len && strncmp(m->param_names[i], name, len) == 0) return i;
  return -1;
}

/* A -p value: a number in SI, or a number in the unit the parameter was
 * declared in (210bar, 210 bar, 210[bar]); other units are nutc run's to
 * convert (it has the units database; the simulator does not). */
static int read_value(const nrt_model *m, int i, const char *arg, const char *text, double *x) {
  char *end;
  *x = strtod(text, &end);
  if (end == text || !isfinite(*x)) return usage_error(m, "-p %s: '%s' is not a number", arg, text);
  while (*end == ' ') end++;
  if (!*end) return 0;
  const nrt_unit *u = m->param_units ? &m->param_units[i] : NULL;
  size_t len = strlen(end);
  if (*end == '[' && end[len - 1] == ']') { end++; len -= 2; }
  if (u && u->text && strlen(u->text) == len && strncmp(u->text, end, len) == 0) {
    *x = u->scale * *x + u->offset;
    return 0;
  }
  if (u && u->text)
    return usage_error(m, "-p %s: '%s' is not a number in %s's unit, %s; give it in %s or in SI "
                          "(nutc run -p converts other units)", arg, text, m->param_names[i], u->text, u->text);
  return usage_error(m, "-p %s: '%s' is not a number; %s declares no unit: give it in SI "
                        "(nutc run -p converts units)", arg, text, m->param_names[i]);
}

/* -p name=value */
static int set_param(Run *r, const char *arg) {
  const nrt_model *m = r->m;
  const char *eq = strchr(arg, '=');
  if (!eq || eq == arg) return usage_error(m, "-p expects name=value, got '%s'", arg);
  int i = find_param(m, arg, (size_t)(eq - arg));
  if (i < 0) {
    char name[256], hint[768];
    snprintf(name, sizeof name, "%.*s", (int)(eq - arg), arg);
    suggest(m, name, hint, sizeof hint);
    return usage_error(m, "-p %s: no parameter '%s'%s", arg, name, hint);
  }
  if (i == m->sweep_param || nrt_study_sets(m, i))
    return usage_error(m, "-p %s: '%s' is swept by the task; it cannot be set", arg, m->param_names[i]);
  double x;
  int st = read_value(m, i, arg, eq + 1, &x);
  if (st) return st;
  r->in.p[i] = x;
  r->in.pset[i] = 1;
  return 0;
}

/* ---- options ------------------------------------------------------------------ */
enum { OPT_P, OPT_T0, OPT_T1, OPT_DT, OPT_METHOD, OPT_RTOL, OPT_ATOL, OPT_OUT, OPT_PLOT,
       OPT_TRACE, OPT_RESPONSE, OPT_DATA, OPT_ALGORITHM, OPT_MAXEVAL, OPT_JACOBIAN, OPT_MATRICES,
       OPT_AMPLITUDE, OPT_START, OPT_JOBS, OPT_SAMPLES, OPT_SEED, OPT_SUMMARY };

static const struct {
  const char *name;
  int id, transient;         /* 1: transient tasks only, 2: optimisation tasks only, 3: linear/frequency,
                                4: studies only (study.c) */
} value_options[] = {
  {"-p", OPT_P, 0},          {"--t0", OPT_T0, 1},     {"--t1", OPT_T1, 1},
  {"--dt", OPT_DT, 1},       {"--method", OPT_METHOD, 1}, {"--rtol", OPT_RTOL, 1},
  {"--atol", OPT_ATOL, 1},   {"-o", OPT_OUT, 0},      {"--plot", OPT_PLOT, 0},
  {"--trace", OPT_TRACE, 2}, {"--response", OPT_RESPONSE, 2}, {"--data", OPT_DATA, 2},
  {"--algorithm", OPT_ALGORITHM, 2}, {"--maxeval", OPT_MAXEVAL, 2},
  {"--jacobian", OPT_JACOBIAN, 1}, {"--start", OPT_START, 1},
  {"--matrices", OPT_MATRICES, 3}, {"--amplitude", OPT_AMPLITUDE, 3},
  {"--jobs", OPT_JOBS, 0}, {"--samples", OPT_SAMPLES, 4}, {"--seed", OPT_SEED, 4}, {"--summary", OPT_SUMMARY, 4},
};
enum { NVALUE_OPTIONS = sizeof value_options / sizeof value_options[0] };

/* The option's index when arg is "NAME", "NAME=VALUE" (long ones) or
 * "-pVALUE"/"-oVALUE"; *attached receives an attached value. */
static int match_option(const char *arg, const char **attached) {
  for (int k = 0; k < NVALUE_OPTIONS; k++) {
    const char *name = value_options[k].name;
    size_t n = strlen(name);
    if (strncmp(arg, name, n) != 0) continue;
    if (arg[n] == '\0') { *attached = NULL; return k; }
    if (name[1] == '-' && arg[n] == '=') { *attached = arg + n + 1; return k; }
    if (name[1] != '-') { *attached = arg + n; return k; }
  }
  return -1;
}

static int positive(const nrt_model *m, const char *opt, const char *text, double *x) {
  if (!parse_number(text, x)) return usage_error(m, "%s: '%s' is not a number", opt, text);
  if (*x <= 0) return usage_error(m, "%s must be positive, got %s", opt, text);
  return 0;
}

/* A whole number in [lo, hi]. */
static int whole(const nrt_model *m, const char *opt, const char *text, double lo, double hi, double *x) {
  if (!parse_number(text, x) || *x != floor(*x) || *x < lo || *x > hi)
    return usage_error(m, "%s: '%s' is not a whole number from %.0f to %.0f", opt, text, lo, hi);
  return 0;
}

static int apply_option(Run *r, int id, const char *opt, const char *val) {
  const nrt_model *m = r->m;
  Options *o = &r->o;
  switch (id) {
  case OPT_P: return set_param(r, val);
  case OPT_T0:
    if (!parse_number(val, &o->t0)) return usage_error(m, "%s: '%s' is not a number", opt, val);
    return 0;
  case OPT_T1:
    if (!parse_number(val, &o->t1)) return usage_error(m, "%s: '%s' is not a number", opt, val);
    return 0;
  case OPT_DT: return positive(m, opt, val, &o->dt);
  case OPT_RTOL: return positive(m, opt, val, &o->rtol);
  case OPT_ATOL: return positive(m, opt, val, &o->atol);
  case OPT_METHOD:
    o->method = nrt_method_parse(val);
    if (o->method < 0) return usage_error(m, "--method: unknown method '%s' (rk4, dopri5, cvode, twolevel)", val);
    return 0;
  case OPT_JACOBIAN:
    o->linsol = nrt_linsol_parse(val);
    if (o->linsol < 0) return usage_error(m, "--jacobian: unknown kind '%s' (auto, dense, band, sparse)", val);
    return 0;
  case OPT_MATRICES: o->linear.matrices = val; return 0;
  case OPT_AMPLITUDE: return positive(m, opt, val, &o->linear.amplitude);
  case OPT_START:
    if (strcmp(val, "values") == 0) o->start = NRT_START_VALUES;
    else if (strcmp(val, "static") == 0) o->start = NRT_START_STATIC;
    else if (strcmp(val, "steady") == 0) o->start = NRT_START_STEADY;
    else return usage_error(m, "--start: unknown start '%s' (values, static, steady)", val);
    return 0;
  case OPT_OUT: o->out_path = val; return 0;
  case OPT_PLOT: o->plot_path = val; return 0;
  case OPT_TRACE: o->optim.trace = val; return 0;
  case OPT_RESPONSE: o->optim.response = val; return 0;
  case OPT_DATA: o->optim.data = val; return 0;
  case OPT_ALGORITHM:
    if (nrt_optim_algorithm(val, NULL, NULL, NULL) < 0)
      return usage_error(m, "--algorithm: unknown algorithm '%s' (%s)", val, nrt_optim_algorithms());
    o->optim.algorithm = val;
    return 0;
  case OPT_JOBS: {
    double x;
    if (whole(m, opt, val, 1, 1024, &x)) return EXIT_USAGE;
    o->study.jobs = (int)x;
    return 0;
  }
  case OPT_SAMPLES: {
    double x;
    if (whole(m, opt, val, 1, 1e7, &x)) return EXIT_USAGE;
    o->study.samples = (long)x;
    return 0;
  }
  case OPT_SEED:
    o->study.seed_set = 1;
    return whole(m, opt, val, 0, 9007199254740991.0, &o->study.seed) ? EXIT_USAGE : 0;
  case OPT_SUMMARY: o->study.summary = val; return 0;
  case OPT_MAXEVAL: {
    double x;
    if (positive(m, opt, val, &x)) return EXIT_USAGE;
    if (x != floor(x) || x > 1e12) return usage_error(m, "%s: '%s' is not a whole number", opt, val);
    o->optim.maxeval = (long)x;
    return 0;
  }
  }
  return 0;
}

static int parse_flag(Run *r, const char *arg) {
  Options *o = &r->o;
  if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) o->help = 1;
  else if (strcmp(arg, "--params") == 0) o->list_params = 1;
  else if (strcmp(arg, "--stats") == 0) o->stats = 1;
  else if (strcmp(arg, "--differences") == 0 && r->m->linear) o->linear.differences = 1;
  else return usage_error(r->m, "unknown option '%s' (--help lists the options)", arg);
  return 0;
}

static int parse_options(Run *r, int argc, char **argv) {
  const nrt_model *m = r->m;
  for (int i = 1; i < argc; i++) {
    const char *arg = argv[i], *val;
    int k = match_option(arg, &val);
    int st = k < 0 ? parse_flag(r, arg) : 0;
    if (st) return st;
    if (k < 0) continue;
    if (!val) {
      if (i + 1 >= argc) return usage_error(m, "option %s needs a value", value_options[k].name);
      val = argv[++i];
    }
    if (value_options[k].transient == 1 && !r->o.transient_opt) r->o.transient_opt = value_options[k].name;
    if (value_options[k].transient == 2 && !r->o.optim_opt) r->o.optim_opt = value_options[k].name;
    if (value_options[k].transient == 3 && !r->o.linear_opt) r->o.linear_opt = value_options[k].name;
    if (value_options[k].transient == 4 && !r->o.study_opt) r->o.study_opt = value_options[k].name;
    st = apply_option(r, value_options[k].id, value_options[k].name, val);
    if (st) return st;
  }
  return 0;
}

/* Settings that only make sense together. */
static int check_options(Run *r) {
  const nrt_model *m = r->m;
  const Options *o = &r->o;
  if (!m->optim && o->optim_opt)
    return usage_error(m, "%s is an option of optimisation tasks (with 'vary'); task '%s' has none", o->optim_opt, m->task);
  if (!m->linear && o->linear_opt)
    return usage_error(m, "%s is an option of linear and frequency tasks; task '%s' is neither", o->linear_opt, m->task);
  if (!m->study && o->study_opt)
    return usage_error(m, "%s is an option of studies (several sweeps, a sweep of a transient, or random givens); "
                          "task '%s' is none", o->study_opt, m->task);
  if (o->study_opt && strcmp(o->study_opt, "--summary") != 0 && !m->study->samples)
    return usage_error(m, "%s is an option of Monte Carlo studies (random givens); task '%s' is a grid",
                       o->study_opt, m->task);
  if (m->kind != NRT_TRANSIENT && o->transient_opt)
    return usage_error(m, "%s is a setting of transient tasks; task '%s' is %s", o->transient_opt, m->task,
                       m->kind == NRT_STEADY ? "steady" : "static");
  if (m->kind != NRT_TRANSIENT) return 0;
  if (o->t1 < o->t0) return usage_error(m, "t1 = %.9g is before t0 = %.9g", o->t1, o->t0);
  if (o->linsol != NRT_LS_AUTO && o->method != NRT_CVODE)
    return usage_error(m, "--jacobian %s is a setting of method cvode; this run's method is %s",
                       nrt_linsol_name(o->linsol), nrt_method_name(o->method));
  if (o->method == NRT_TWOLEVEL && m->nsubsys == 0)
    return usage_error(m, "method twolevel is not available for this task: it has no subsystems "
                          "(generate it with method = twolevel, or keep it small)");
  return 0;
}

/* ---- --help and --params ------------------------------------------------------- */
static const char *kind_name(int kind) {
  return kind == NRT_TRANSIENT ? "transient" : kind == NRT_STEADY ? "steady" : "static";
}

static void print_help(const Run *r) {
  const nrt_model *m = r->m;
  char num[40];
  printf("usage: %s [options]\n\n", m->task);
  printf("Simulator of task '%s'%s%s, %s.\n", m->task, m->where ? " at " : "", m->where ? m->where : "",
         !m->linear ? kind_name(m->kind) : m->linear->kind == NRT_AN_LINEAR ? "linear" : "frequency");
  if (m->optim) {   /* the result is the optimum; the outputs are its --response */
    printf("Optimises (CSV columns):");
    for (int i = 0; i < m->optim->nvary; i++) printf(" %s", m->param_names[m->optim->vary_param[i]]);
    printf(" objective\nResponse (--response):");
  } else {
    printf("Outputs (CSV columns):");
  }
  printf("%s", m->kind == NRT_TRANSIENT ? " t" : "");
  if (m->sweep_param >= 0) printf(" %s", m->param_names[m->sweep_param]);
  for (int i = 0; i < m->nout; i++) printf(" %s", m->out_names[i]);
  printf("\n\noptions:\n");
  printf("  -p name=value    set a parameter (repeatable); see below\n");
  if (m->kind == NRT_TRANSIENT) {
    printf("  --t0 X           start time [s] (%s)\n", show_number(num, sizeof num, m->t0));
    printf("  --t1 X           end time [s] (%s)\n", show_number(num, sizeof num, m->t1));
    printf("  --dt X           step of rk4 and twolevel's coupling step, output interval of the others [s] (%s)\n",
           show_number(num, sizeof num, m->dt));
    printf("  --method M       rk4 | dopri5 | cvode%s (%s)\n",
           m->nsubsys ? " | twolevel" : "; twolevel needs a simulator generated with method = twolevel",
           nrt_method_name(m->method));
    printf("  --rtol X         relative tolerance of dopri5, cvode%s (%s)\n", m->nsubsys ? ", twolevel's coupling" : "",
           show_number(num, sizeof num, m->rtol > 0 ? m->rtol : 1e-6));
    printf("  --atol X         absolute tolerance of dopri5, cvode (%s)", show_number(num, sizeof num, m->atol > 0 ? m->atol : 1e-9));
    if (m->nsubsys) printf("; twolevel's coupling (%s)", show_number(num, sizeof num, m->atol > 0 ? m->atol : 1e-12));
    printf("\n");
    printf("  --jacobian K     cvode's Jacobian and linear solver: auto | dense | band | sparse\n"
           "                   (auto: %s for this model)\n", nrt_linsol_name(nrt_linsol_auto(m->nstates, m->jac, m->band, m->band_ml, m->band_mu)));
    printf("  --start S        the states start at their start values, or at the static or steady\n"
           "                   point at t0: values | static | steady (%s)\n",
           m->start_kind == NRT_START_STATIC ? "static" : m->start_kind == NRT_START_STEADY ? "steady" : "values");
  }
  printf("  -o FILE.csv      the results (default: %s; - is standard output)\n",
         m->output_path ? m->output_path : "standard output");
  printf("  --plot FILE.svg  an SVG plot of the outputs%s\n", m->linear ? " (frequency: a Bode plot)" : "");
  if (m->linear) {
    printf("  --matrices F.mtx the linear model [A B; C D] at the operating point (Matrix Market)\n");
    printf("  --differences    A, B, C, D by differences only, not by the compiler's exact derivatives\n");
    if (m->linear->kind == NRT_AN_FREQUENCY && m->linear->method == NRT_FR_SINE)
      printf("  --amplitude X    the sine's amplitude on each input (%s)\n", show_number(num, sizeof num, m->linear->amplitude));
  }
  if (m->optim) {
    printf("  --trace FILE.csv every simulation of the optimisation: vary values, objective, constraints\n");
    printf("  --response FILE.csv  the outputs of the run at the optimum\n");
    if (m->optim->nfit) printf("  --data FILE.csv  the measured data to fit (%s)\n", m->optim->fit_path);
    printf("  --algorithm A    %s (%s)\n", nrt_optim_algorithms(), m->optim->algorithm);
    printf("  --maxeval N      at most N evaluations of the objective (%ld)\n", m->optim->maxeval);
  }
  if (m->study) {
    printf("  --jobs N         the study's points on N threads (default: the number of cores)\n");
    if (m->study->samples) {
      printf("  --samples N      the Monte Carlo points (%ld)\n", m->study->samples);
      printf("  --seed S         the random numbers' seed (%llu); point k depends on (S, k) only\n",
             (unsigned long long)m->study->seed);
    }
    printf("  --summary F.csv  mean, sd, min, max, quantiles of each output (default: beside -o)\n");
  }
  printf("  --stats          solver statistics on standard error\n");
  printf("  --params         list the parameters with their values and stop\n");
  printf("  --help           this text\n");
  printf("\nparameters:%s\n", m->nparams ? "" : " none");
  for (int i = 0; i < m->nparams; i++)
    printf("  %s = %s%s\n", m->param_names[i], show_number(num, sizeof num, m->param_defaults[i]),
           i == m->sweep_param ? "  (swept)" : "");
}

/* After derive: the values the run would use (derived ones included). */
static void print_params(const Run *r) {
  const nrt_model *m = r->m;
  int width = 0;
  char num[40];
  for (int i = 0; i < m->nparams; i++)
    if ((int)strlen(m->param_names[i]) > width) width = (int)strlen(m->param_names[i]);
  for (int i = 0; i < m->nparams; i++) {
    const nrt_unit *u = m->param_units ? &m->param_units[i] : NULL;
    printf("%-*s = %s", width, m->param_names[i], show_number(num, sizeof num, r->in.p[i]));
    if (u && u->text && (u->scale != 1 || u->offset != 0))   /* SI, and in its own unit */
      printf("  (%s %s)", show_number(num, sizeof num, nrt_unit_show(u, r->in.p[i])), u->text);
    else if (u && u->text)
      printf(" %s", u->text);
    printf("\n");
  }
}

/* ---- the instance ------------------------------------------------------------------ */
static int alloc_run(Run *r) {
  const nrt_model *m = r->m;
  nrt_inst *in = &r->in;
  in->p = alloc_array(m->nparams + m->ncache, sizeof *in->p);   /* the cache follows the parameters */
  in->pset = alloc_array(m->nparams, sizeof *in->pset);
  in->v = alloc_array(m->nvars, sizeof *in->v);
  in->pre = alloc_array(m->npre, sizeof *in->pre);
  r->y = alloc_array(m->nstates, sizeof *r->y);
  r->scratch = alloc_array(m->nstates, sizeof *r->scratch);
  r->row = alloc_array(m->nout + 1, sizeof *r->row);
  r->plot_out = alloc_array(m->nout, sizeof *r->plot_out);
  if (!in->p || !in->pset || !in->v || !in->pre || !r->y || !r->scratch || !r->row || !r->plot_out) {
    fprintf(stderr, "%s: error: out of memory\n", m->task);
    return EXIT_FAILED;
  }
  for (int i = 0; i < m->nparams; i++) in->p[i] = m->param_defaults[i];
  in->t = m->t0;
  in->err.t = NAN;
  in->solver.maxit = 50;
  in->solver.rtol = 1e-10;
  in->solver.atol = 1e-12;
  in->solver.careful = m->kind != NRT_TRANSIENT;   /* static points to the last digit (nrt_solver_opts) */
  r->o = (Options){.method = m->method, .t0 = m->t0, .t1 = m->t1, .dt = m->dt, .rtol = m->rtol,
                   .atol = m->atol, .out_path = m->output_path, .start = m->start_kind};
  return 0;
}

static void free_run(Run *r) {
  free(r->in.p);
  free(r->in.pset);
  if (r->m->ntables && r->in.user) {   /* the tables start() loaded */
    nrt_table **tab = r->in.user;
    for (int i = 0; i < r->m->ntables; i++) nrt_table_free(tab[i]);
    free(tab);
  }
  free(r->in.v);
  free(r->in.pre);
  nrt_loops_free(&r->in);
  free(r->y);
  free(r->scratch);
  free(r->row);
  free(r->plot_out);
  free(r->plot_file);
  for (int c = 0; c < r->keep.ncols && r->keep.cols; c++) free(r->keep.cols[c]);
  free(r->keep.cols);
  nrt_csv_close(r->csv);
}

/* ---- plot ---------------------------------------------------------------------------------------- */
/* FILE.csv → FILE.svg; standard output → TASK.svg; /dev/null → /dev/null
 * (not a /dev/null.svg beside it). */
static char *plot_file_for(const Run *r) {
  const char *out = r->o.out_path;
  if (out && strcmp(out, "/dev/null") == 0) return strdup(out);
  if (!out || strcmp(out, "-") == 0) out = r->m->task;
  size_t n = strlen(out);
  if (n > 4 && strcmp(out + n - 4, ".csv") == 0) n -= 4;
  char *path = malloc(n + 5);
  if (path) { memcpy(path, out, n); strcpy(path + n, ".svg"); }
  return path;
}

/* Which outputs are plotted and where; allocates the kept columns. */
static int plan_plot(Run *r) {
  const nrt_model *m = r->m;
  if (!r->o.plot_path && m->nplot <= 0) return 0;
  if (m->kind != NRT_TRANSIENT && m->sweep_param < 0) {
    fprintf(stderr, "%s: note: a single static point has nothing to plot; no plot written\n", m->task);
    return 0;
  }
  r->plot_file = r->o.plot_path ? strdup(r->o.plot_path) : plot_file_for(r);
  if (!r->plot_file) return nrt_fail(&r->in.err, NRT_ENOMEM, NAN, "out of memory");
  r->nplot = 0;
  for (int s = 0; s < (m->nplot > 0 ? m->nplot : m->nout); s++) {
    int idx = m->nplot > 0 ? m->plot_out[s] : s;
    if (idx >= 0 && idx < m->nout) r->plot_out[r->nplot++] = idx;
  }
  r->keep.ncols = 1 + r->nplot;
  r->keep.cols = calloc((size_t)r->keep.ncols, sizeof *r->keep.cols);
  if (!r->keep.cols) { r->keep.ncols = 0; return nrt_fail(&r->in.err, NRT_ENOMEM, NAN, "out of memory"); }
  return 0;
}

static int write_plot(Run *r, const char *xname) {
  if (!r->plot_file || r->keep.n < 1) return 0;
  const nrt_model *m = r->m;
  const char **names = alloc_array(r->nplot, sizeof *names);
  if (!names) return nrt_fail(&r->in.err, NRT_ENOMEM, NAN, "out of memory");
  const char **units = alloc_array(r->nplot, sizeof *units);
  if (!units) { free(names); return nrt_fail(&r->in.err, NRT_ENOMEM, NAN, "out of memory"); }
  for (int s = 0; s < r->nplot; s++) {
    names[s] = m->out_names[r->plot_out[s]];
    units[s] = plot_unit(m, s, r->plot_out[s])->text;
  }
  const char *xunit = m->kind == NRT_TRANSIENT ? "s"
                    : m->sweep_param >= 0 && m->param_units ? m->param_units[m->sweep_param].text : NULL;
  nrt_err err = {.t = NAN};
  int st = nrt_plot_svg_units(r->plot_file, m->task, xname, xunit, (int)r->keep.n, r->keep.cols[0], r->nplot,
                              names, units, (const double *const *)(r->keep.cols + 1), &err);
  free(names);
  free(units);
  if (st) fprintf(stderr, "%s: error: %s\n", m->task, err.msg);
  return st ? EXIT_FAILED : 0;
}

/* ---- statistics ---------------------------------------------------------------------------------------- */
static void print_stats(const Run *r, double seconds) {
  const nrt_model *m = r->m;
  const nrt_ivp_stats *s = &r->ivp;
  FILE *f = stderr;
  fprintf(f, "%s: statistics\n", m->task);
  if (m->kind == NRT_TRANSIENT) {
    fprintf(f, "  method             %s\n", nrt_method_name(r->o.method));
    fprintf(f, "  steps              %ld\n", s->steps);
    fprintf(f, "  rejected steps     %ld\n", s->rejected);
    fprintf(f, "  rhs evaluations    %ld\n", s->rhs_evals);
    fprintf(f, "  Jacobians          %ld\n", s->jacobians);
    if (s->linsol == NRT_LS_SPARSE)
      fprintf(f, "  linear solver      sparse (KLU), %ld right-hand sides per Jacobian\n", s->jac_groups);
    else if (s->linsol)
      fprintf(f, "  linear solver      %s%s\n", nrt_linsol_name(s->linsol),
              s->linsol == NRT_LS_BAND ? " (band LU)" : " (dense LU)");
    fprintf(f, "  Newton iterations  %ld (integrator), %ld (loops in the model)\n", s->newton_iters,
            r->in.newton.iterations);
    fprintf(f, "  loop residuals     %ld evaluations, %ld solves, %ld failed\n", r->in.newton.fevals, r->in.newton.calls,
            r->in.newton.failures);
    fprintf(f, "  events             %ld\n", s->events);
    if (r->o.method == NRT_TWOLEVEL) {
      const nrt_twolevel_stats *tl = &r->tl;
      fprintf(f, "  two-level          %d subsystems, %d coupling variables\n", m->nsubsys, m->ncoup);
      fprintf(f, "  coupling           mean %.3f iterations per step, max %ld, %ld iterations in all\n",
              tl->steps ? (double)tl->iterations / (double)tl->steps : 0.0, tl->max_iterations, tl->iterations);
      fprintf(f, "  steps by iterations  1: %ld  2: %ld  3: %ld  4: %ld  5: %ld  >5: %ld\n", tl->hist[0],
              tl->hist[1], tl->hist[2], tl->hist[3], tl->hist[4], tl->hist[5]);
    }
  } else {
    fprintf(f, "  task               %s%s\n", kind_name(m->kind), m->sweep_param >= 0 ? " sweep" : "");
    fprintf(f, "  points             %ld\n", r->points);
    fprintf(f, "  Newton iterations  %ld (loops in the model, %ld solves, %ld Jacobians)\n",
            r->in.newton.iterations, r->in.newton.calls, r->in.newton.jacobians);
    fprintf(f, "  loop residuals     %ld evaluations\n", r->in.newton.fevals);
  }
  fprintf(f, "  wall time          %.3g s\n", seconds);
}

/* ---- the simulator --------------------------------------------------------------------------------------- */
static int optimise(Run *r, double started);

static int simulate(Run *r) {
  const nrt_model *m = r->m;
  nrt_inst *in = &r->in;
  double started = wall_seconds();
  in->t = r->o.t0;
  int st = m->derive ? m->derive(in) : 0;
  if (st) return nrt_report_failure(r, nrt_callback_failed(in, st, "derive"), NULL);
  if (r->o.list_params) { print_params(r); return DONE; }
  if (m->optim) return optimise(r, started);
  if (m->study) return nrt_study_run(r, started);
  if (m->linear) {
    nrt_linear_args a = r->o.linear;
    a.out_path = r->o.out_path;
    char *plot = r->o.plot_path || m->nplot <= 0 ? NULL : plot_file_for(r);
    a.plot_path = r->o.plot_path ? r->o.plot_path : plot;
    a.stats = r->o.stats;
    a.method = -1;
    st = nrt_linear_run(m, in, &a);
    free(plot);
    if (r->o.stats) fprintf(stderr, "  wall time          %.3g s\n", wall_seconds() - started);
    return st;
  }
  st = m->start ? m->start(in, r->y) : 0;
  if (st) return nrt_report_failure(r, nrt_callback_failed(in, st, "start"), NULL);
  st = plan_plot(r);
  if (st) return nrt_report_failure(r, st, NULL);
  const char *xname = m->kind == NRT_TRANSIENT ? "t" : m->sweep_param >= 0 ? m->param_names[m->sweep_param] : NULL;
  int failed = nrt_run_task(r);
  /* the plot shows what was computed, also the way into a failure */
  int plot_failed = xname ? write_plot(r, xname) : 0;
  if (r->o.stats) print_stats(r, wall_seconds() - started);
  return failed ? failed : plot_failed;
}

/* ---- optimisation (optim.c, which runs the model with nrt_run_model) --------------------------------- */
static nrt_ivp_opts base_opts(const Options *o) {
  return (nrt_ivp_opts){.method = o->method, .t0 = o->t0, .t1 = o->t1, .dt = o->dt, .rtol = o->rtol, .atol = o->atol,
                        .linsol = o->linsol};
}

static int optimise(Run *r, double started) {
  if (r->o.study.jobs > 1)   /* docs/studies.md, "Optimisation" */
    fprintf(stderr, "%s: note: --jobs %d is not used: NLopt asks for one point at a time (its objective "
                    "callback has no batch form, also for the population methods crs and isres), so an optimisation "
                    "runs its evaluations one after another\n", r->m->task, r->o.study.jobs);
  nrt_ivp_opts base = base_opts(&r->o);
  nrt_optim_args args = r->o.optim;
  args.out_path = r->o.out_path;
  args.stats = r->o.stats;
  args.plot_path = r->o.plot_path;
  char *plot = NULL;
  if (!args.plot_path && r->m->nplot > 0) args.plot_path = plot = plot_file_for(r);
  int st = nrt_optimize(r->m, &r->in, &base, &args);
  free(plot);
  if (r->o.stats) fprintf(stderr, "  wall time          %.3g s\n", wall_seconds() - started);
  return st;
}

/* The run set up from the command line (r->m set): nrt_main's first half,
 * and mpi.c's on every rank. */
int nrt_setup(Run *r, int argc, char **argv) {
  nrt_stop_on_signals();   /* stop after a whole row, keeping the rows so far */
  int st = alloc_run(r);
  if (!st) st = parse_options(r, argc, argv);
  if (!st && r->o.help) { print_help(r); st = DONE; }
  if (!st) st = check_options(r);
  return st;
}

void nrt_teardown(Run *r) { free_run(r); }
void nrt_print_params(const Run *r) { print_params(r); }

int nrt_main(const nrt_model *m, int argc, char **argv) {
  Run run = {.m = m};
  int st = nrt_setup(&run, argc, argv);
  if (!st) st = simulate(&run);
  free_run(&run);
  if (nrt_stopped()) return 128 + nrt_stopped();
  return st == DONE ? 0 : st;
}
