/* jac.c — the partial derivatives of an FMU, asked of it and measured from
 * outside, for tests/e2e/fmu_jac.sh and bench/fmu/.  Knows nothing of nutc:
 * dlopen, the FMI 2.0 headers and the standard's Model Exchange sequence.
 *
 *   jac LIB GUID NX T N H UNKNOWNS KNOWNS [VR=X ...]
 *
 * instantiates for Model Exchange (logging on: the FMU's messages go to
 * stderr), sets VR=X in initialization mode, goes to continuous-time mode at
 * time T and takes N explicit Euler steps of H there (so that the point is
 * not where the model started), then prints for every unknown i and known j
 * (comma-separated value references; a state known written VR@I, I its
 * index in fmi2GetContinuousStates' vector)
 *
 *   exact i j  dUnknown_i/dKnown_j   fmi2GetDirectionalDerivative, seed e_j
 *   diff  i j  the same              central difference of fmi2GetReal (the
 *                                    derivatives and the outputs) with the
 *                                    known moved by +-h (states by
 *                                    fmi2SetContinuousStates, inputs by
 *                                    fmi2SetReal), h = REL max(|x_j|, FLOOR)
 *                                    (--rel REL, 1e-6; --floor FLOOR, 1)
 *
 * and then, with --refuse VR, asks for a column of VR (a parameter: it
 * must be refused, "refused 1"); with --after T2 VR, goes to time T2 and
 * prints "after VALUE", VR's value there (an input that followed its signal
 * before the directional derivatives must follow it still).
 *
 *   jac LIB GUID NX T N H UNKNOWNS KNOWNS --time REPEAT
 *
 * instead times REPEAT Jacobians d(der x)/dx at the point, each after
 * fmi2SetContinuousStates (so that the FMU evaluates its model afresh):
 * n columns by fmi2GetDirectionalDerivative against n + 1 fmi2GetDerivatives
 * (one-sided differences), and one fmi2GetDerivatives alone; prints the
 * processor seconds of each per Jacobian ("time dd", "time diff", "time rhs"). */
#include "fmi2FunctionTypes.h"

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { MAXV = 512 };

static fmi2InstantiateTYPE *instantiate;
static fmi2SetupExperimentTYPE *setup;
static fmi2EnterInitializationModeTYPE *enter_init;
static fmi2ExitInitializationModeTYPE *exit_init;
static fmi2NewDiscreteStatesTYPE *new_discrete;
static fmi2EnterContinuousTimeModeTYPE *enter_cont;
static fmi2SetTimeTYPE *set_time;
static fmi2GetRealTYPE *get_real;
static fmi2SetRealTYPE *set_real;
static fmi2GetContinuousStatesTYPE *get_x;
static fmi2SetContinuousStatesTYPE *set_x;
static fmi2GetDerivativesTYPE *get_dx;
static fmi2CompletedIntegratorStepTYPE *completed;
static fmi2GetDirectionalDerivativeTYPE *dir_der;
static fmi2TerminateTYPE *terminate;
static fmi2FreeInstanceTYPE *free_instance;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
  (void)env; (void)name;
  va_list ap;
  va_start(ap, message);
  fprintf(stderr, "jac: [%d %s] ", (int)status, category);
  vfprintf(stderr, message, ap);
  fputc('\n', stderr);
  va_end(ap);
}

static void *need(void *lib, const char *name) {
  void *f = dlsym(lib, name);
  if (!f) { fprintf(stderr, "jac: the FMU does not export %s\n", name); exit(2); }
  return f;
}

static void ok(fmi2Status s, const char *what) {
  if (s == fmi2OK) return;
  fprintf(stderr, "jac: %s returned %d\n", what, (int)s);
  exit(1);
}

/* "3@0,5@1,7" -> value references (and, after @, a state's index, else -1); their number */
static int refs(const char *s, fmi2ValueReference *vr, int *state) {
  int n = 0;
  while (*s && n < MAXV) {
    char *end;
    vr[n] = (fmi2ValueReference)strtoul(s, &end, 10);
    if (end == s) { fprintf(stderr, "jac: bad value references\n"); exit(2); }
    state[n] = -1;
    if (*end == '@') state[n] = (int)strtol(end + 1, &end, 10);
    n++;
    s = *end == ',' ? end + 1 : end;
  }
  return n;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);   /* processor time: the machine may be shared */
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv) {
  if (argc < 9) { fprintf(stderr, "usage: jac LIB GUID NX T N H UNKNOWNS KNOWNS [VR=X ...] [--time REPEAT]\n"); return 2; }
  void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib) { fprintf(stderr, "jac: %s\n", dlerror()); return 2; }
  instantiate = need(lib, "fmi2Instantiate");
  setup = need(lib, "fmi2SetupExperiment");
  enter_init = need(lib, "fmi2EnterInitializationMode");
  exit_init = need(lib, "fmi2ExitInitializationMode");
  new_discrete = need(lib, "fmi2NewDiscreteStates");
  enter_cont = need(lib, "fmi2EnterContinuousTimeMode");
  set_time = need(lib, "fmi2SetTime");
  get_real = need(lib, "fmi2GetReal");
  set_real = need(lib, "fmi2SetReal");
  get_x = need(lib, "fmi2GetContinuousStates");
  set_x = need(lib, "fmi2SetContinuousStates");
  get_dx = need(lib, "fmi2GetDerivatives");
  completed = need(lib, "fmi2CompletedIntegratorStep");
  dir_der = need(lib, "fmi2GetDirectionalDerivative");
  terminate = need(lib, "fmi2Terminate");
  free_instance = need(lib, "fmi2FreeInstance");

  int nx = atoi(argv[3]), steps = atoi(argv[5]);
  double t = atof(argv[4]), h = atof(argv[6]);
  static fmi2ValueReference unk[MAXV], kn[MAXV];
  static int unk_state[MAXV], kn_state[MAXV];
  int nu = refs(argv[7], unk, unk_state), nk = refs(argv[8], kn, kn_state);
  int repeat = 0;
  double rel = 1e-6, floor_ = 1, after_t = NAN;
  long refuse = -1, after_vr = -1;
  const fmi2CallbackFunctions cb = {.logger = logger, .allocateMemory = calloc, .freeMemory = free};
  fmi2Component c = instantiate("jac", fmi2ModelExchange, argv[2], "", &cb, fmi2False, fmi2True);
  if (!c) { fprintf(stderr, "jac: fmi2Instantiate failed\n"); return 1; }
  ok(setup(c, fmi2False, 0, 0, fmi2False, 0), "fmi2SetupExperiment");
  ok(enter_init(c), "fmi2EnterInitializationMode");
  for (int i = 9; i < argc; i++) {
    if (!strcmp(argv[i], "--time") && i + 1 < argc) { repeat = atoi(argv[++i]); continue; }
    if (!strcmp(argv[i], "--rel") && i + 1 < argc) { rel = atof(argv[++i]); continue; }
    if (!strcmp(argv[i], "--floor") && i + 1 < argc) { floor_ = atof(argv[++i]); continue; }
    if (!strcmp(argv[i], "--refuse") && i + 1 < argc) { refuse = atol(argv[++i]); continue; }
    if (!strcmp(argv[i], "--after") && i + 2 < argc) { after_t = atof(argv[++i]); after_vr = atol(argv[++i]); continue; }
    const char *eq = strchr(argv[i], '=');
    if (!eq) { fprintf(stderr, "jac: VR=X, not %s\n", argv[i]); return 2; }
    fmi2ValueReference vr = (fmi2ValueReference)atoi(argv[i]);
    double x = atof(eq + 1);
    ok(set_real(c, &vr, 1, &x), "fmi2SetReal");
  }
  ok(exit_init(c), "fmi2ExitInitializationMode");
  fmi2EventInfo info = {.newDiscreteStatesNeeded = fmi2True};
  while (info.newDiscreteStatesNeeded) ok(new_discrete(c, &info), "fmi2NewDiscreteStates");
  ok(enter_cont(c), "fmi2EnterContinuousTimeMode");
  ok(set_time(c, t), "fmi2SetTime");
  double *x = calloc((size_t)nx + 1, sizeof *x), *dx = calloc((size_t)nx + 1, sizeof *dx);
  ok(get_x(c, x, (size_t)nx), "fmi2GetContinuousStates");
  for (int k = 0; k < steps; k++) {   /* explicit Euler, off the starting point */
    ok(get_dx(c, dx, (size_t)nx), "fmi2GetDerivatives");
    for (int i = 0; i < nx; i++) x[i] += h * dx[i];
    t += h;
    ok(set_time(c, t), "fmi2SetTime");
    ok(set_x(c, x, (size_t)nx), "fmi2SetContinuousStates");
    fmi2Boolean enter = fmi2False, stop = fmi2False;
    ok(completed(c, fmi2True, &enter, &stop), "fmi2CompletedIntegratorStep");
  }

  static double col[MAXV], plus[MAXV], minus[MAXV], seed[MAXV];
  if (repeat > 0) {   /* the cost of a Jacobian of the states, both ways */
    fmi2ValueReference dvr[MAXV];   /* the derivatives: the first nx unknowns */
    for (int i = 0; i < nx; i++) dvr[i] = unk[i];
    double t0 = now();
    for (int r = 0; r < repeat; r++) {
      ok(set_x(c, x, (size_t)nx), "fmi2SetContinuousStates");
      for (int j = 0; j < nx; j++) {
        double one = 1;
        ok(dir_der(c, dvr, (size_t)nx, &kn[j], 1, &one, col), "fmi2GetDirectionalDerivative");
      }
    }
    double t1 = now();
    for (int r = 0; r < repeat; r++) {
      ok(set_x(c, x, (size_t)nx), "fmi2SetContinuousStates");
      ok(get_dx(c, plus, (size_t)nx), "fmi2GetDerivatives");
      for (int j = 0; j < nx; j++) {
        double keep = x[j];
        x[j] += 1e-7 * fmax(1, fabs(keep));
        ok(set_x(c, x, (size_t)nx), "fmi2SetContinuousStates");
        ok(get_dx(c, minus, (size_t)nx), "fmi2GetDerivatives");
        x[j] = keep;
      }
    }
    double t2 = now();
    for (int r = 0; r < repeat; r++) {
      ok(set_x(c, x, (size_t)nx), "fmi2SetContinuousStates");
      ok(get_dx(c, plus, (size_t)nx), "fmi2GetDerivatives");
    }
    double t3 = now();
    printf("time dd %.6g\ntime diff %.6g\ntime rhs %.6g\n", (t1 - t0) / repeat, (t2 - t1) / repeat, (t3 - t2) / repeat);
    return 0;
  }
  for (int j = 0; j < nk; j++) {
    double one = 1;
    ok(dir_der(c, unk, (size_t)nu, &kn[j], 1, &one, col), "fmi2GetDirectionalDerivative");
    for (int i = 0; i < nu; i++) printf("exact %d %d %.17g\n", i, j, col[i]);
  }
  if (refuse >= 0) {
    fmi2ValueReference p = (fmi2ValueReference)refuse;
    double one = 1;
    printf("refused %d\n", dir_der(c, unk, (size_t)nu, &p, 1, &one, col) == fmi2Error);
  }
  if (after_vr >= 0) {   /* before the differences below set the inputs */
    fmi2ValueReference vr = (fmi2ValueReference)after_vr;
    double v = NAN;
    ok(set_time(c, after_t), "fmi2SetTime");
    ok(get_real(c, &vr, 1, &v), "fmi2GetReal");
    printf("after %.17g\n", v);
    ok(set_time(c, t), "fmi2SetTime");
  }
  /* the differences, from outside: each known moved by +-h, the unknowns read back */
  ok(get_real(c, kn, (size_t)nk, seed), "fmi2GetReal");
  for (int j = 0; j < nk; j++) {
    double hj = rel * fmax(fabs(seed[j]), floor_);
    int state = kn_state[j];
    for (int side = 1; side >= -1; side -= 2) {
      double moved = seed[j] + side * hj;
      if (state >= 0) { x[state] = moved; ok(set_x(c, x, (size_t)nx), "fmi2SetContinuousStates"); }
      else ok(set_real(c, &kn[j], 1, &moved), "fmi2SetReal");
      ok(get_real(c, unk, (size_t)nu, side > 0 ? plus : minus), "fmi2GetReal");
    }
    if (state >= 0) { x[state] = seed[j]; ok(set_x(c, x, (size_t)nx), "fmi2SetContinuousStates"); }
    else ok(set_real(c, &kn[j], 1, &seed[j]), "fmi2SetReal");
    for (int i = 0; i < nu; i++) printf("diff %d %d %.17g\n", i, j, (plus[i] - minus[i]) / (2 * hj));
  }
  ok(terminate(c), "fmi2Terminate");
  free_instance(c);
  free(x); free(dx);
  dlclose(lib);
  return 0;
}
