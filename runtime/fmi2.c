/* fmi2.c — the FMI 2.0 functions of an FMU that `nutc fmu` made, for
 * Model Exchange and Co-Simulation, over the generated model (nrt_model,
 * described by nrt_fmu_describe(): nutrt_fmu.h) and the runtime's
 * integrators (nrt_integrate: RK4, Dormand–Prince, CVODE).
 *
 * Each instance owns all it uses (an nrt_inst, its states and settings):
 * several instances run side by side in one process.  A call the standard
 * does not allow in the instance's current state is refused with fmi2Error
 * and a message through the importer's logger, naming the call, the state
 * and the states where it is allowed.  Co-Simulation integrates each
 * communication step from its start with the task's (or the parameter
 * nutc.method's) integrator; the given signals are followed until the
 * importer sets the input, and the events between communication points are
 * located by the integrator as in `nutc run`.  Compiled only into FMUs'
 * shared libraries: the fmi2 functions are its only visible symbols. */
#include "nutrt_fmu.h"
#include "fmi2Functions.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The states of an instance (the standard's figures 3.3 and 4.3). */
enum {
  S_INSTANTIATED = 1, S_INIT = 2, S_STEP = 4 /* Co-Simulation: step complete */, S_EVENT = 8, S_CONT = 16,
  S_TERMINATED = 32, S_ERROR = 64
};
#define S_ANY (S_INSTANTIATED | S_INIT | S_STEP | S_EVENT | S_CONT | S_TERMINATED | S_ERROR)

typedef struct Fmu {
  const nrt_fmu *d;
  const nrt_model *m;
  fmi2CallbackFunctions cb;
  char *name;
  fmi2Type type;
  int logging;
  int state;
  nrt_inst in;
  double *y, *ydot, *g;          /* states, derivatives, event indicators */
  double *ystart;                /* states the importer set before initialisation */
  unsigned char *yset;
  double t, tstop;
  int method;                    /* Co-Simulation's integrator (NRT_RK4, ...) */
  double settings[3];            /* NRT_FMU_DT, _RTOL, _ATOL */
  int fresh;                     /* v and ydot hold the model at (t, y, inputs) */
  double stage_cap;              /* doStep: the integrator's stages sample before this time */
  int derived;                   /* the derived parameters follow the parameters */
  nrt_ivp_stats stats;
  nrt_tangent_ws tw;             /* the exact derivatives' workspace: ready while the point stays (stale) */
  double *seed;                  /* fmi2GetDirectionalDerivative: dy, du, dydot, dout */
  double *diff;                  /* ... its differences: 3 (nstates + nvars) */
  unsigned char *held;           /* ... the inputs held at their value while it asks */
} Fmu;

/* A saved state (fmi2GetFMUstate): copies of everything a step changes. */
typedef struct Saved {
  double *p, *v, *pre, *y, *ydot, *ystart;
  unsigned char *pset, *yset;
  double t;
  int state, fresh, derived, method;
  double settings[3];
} Saved;

static const char *state_name(int s) {
  switch (s) {
  case S_INSTANTIATED: return "instantiated";
  case S_INIT: return "initialization mode";
  case S_STEP: return "step complete";
  case S_EVENT: return "event mode";
  case S_CONT: return "continuous-time mode";
  case S_TERMINATED: return "terminated";
  default: return "error";
  }
}

static void say(Fmu *f, fmi2Status status, const char *category, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static void say(Fmu *f, fmi2Status status, const char *category, const char *fmt, ...) {
  if (!f->cb.logger || (status == fmi2OK && !f->logging)) return;
  char msg[1400];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  f->cb.logger(f->cb.componentEnvironment, f->name, status, category, "%s", msg);
}

/* Whether fn may be called now; when not, an error naming the states where it may. */
static int allowed(Fmu *f, const char *fn, int states) {
  if (!f) return 0;
  if (f->state & states) return 1;
  char where[200] = "";
  for (int s = 1; s <= S_ERROR; s <<= 1)
    if (states & s) snprintf(where + strlen(where), sizeof where - strlen(where), "%s%s", where[0] ? ", " : "", state_name(s));
  say(f, fmi2Error, "logStatusError", "%s is not allowed in %s (the standard allows it in: %s)", fn, state_name(f->state),
      where);
  return 0;
}

/* A failure of the model or an integrator: the instance is in error. */
static fmi2Status failed(Fmu *f, const char *what, int status) {
  const char *msg = f->in.err.msg[0] ? f->in.err.msg : nrt_status_name(status);
  char at[64] = "";
  if (!isnan(f->in.err.t) && !strstr(msg, "t = ")) snprintf(at, sizeof at, " (at t = %.9g)", f->in.err.t);
  say(f, fmi2Error, "logStatusError", "%s: %s: %s%s", f->m->task, what, msg, at);
  f->state = S_ERROR;
  return fmi2Error;
}

/* ---- the model at (t, y) -------------------------------------------------------------------- */
static int derive(Fmu *f) {
  if (f->derived) return 0;
  int st = f->m->derive ? f->m->derive(&f->in) : 0;
  if (!st) f->derived = 1;
  return st;
}

static int refresh(Fmu *f) {
  if (f->fresh) return 0;
  int st = derive(f);
  if (st) return st;
  f->in.t = f->t;
  f->in.err.msg[0] = '\0';
  f->in.err.t = NAN;
  f->in.diagnose = 1;   /* values handed out are checked, as nutc run's rows: a NaN names its relation */
  st = f->m->rhs(&f->in, f->t, f->y, f->ydot);
  f->in.diagnose = 0;
  if (!st) f->fresh = 1;
  return st;
}

static void stale(Fmu *f) { f->fresh = 0; f->tw.ready = 0; }

/* ---- instances ------------------------------------------------------------------------------ */
static void *zeros(int n, size_t size) { return calloc(n > 0 ? (size_t)n : 1, size); }

static void defaults(Fmu *f) {
  const nrt_model *m = f->m;
  for (int i = 0; i < m->nparams + m->ncache; i++) f->in.p[i] = i < m->nparams ? m->param_defaults[i] : 0;
  memset(f->in.pset, 0, (size_t)(m->nparams > 0 ? m->nparams : 1));
  memset(f->in.v, 0, sizeof(double) * (size_t)(m->nvars > 0 ? m->nvars : 1));
  memset(f->in.pre, 0, sizeof(double) * (size_t)(m->npre > 0 ? m->npre : 1));
  memset(f->yset, 0, (size_t)(m->nstates > 0 ? m->nstates : 1));
  for (int i = 0; i < m->nstates; i++) f->y[i] = f->ydot[i] = f->ystart[i] = 0;
  f->in.t = f->t = m->t0;
  f->in.err = (nrt_err){.t = NAN};
  f->in.solver = (nrt_solver_opts){.maxit = 50, .rtol = 1e-10, .atol = 1e-12};
  f->in.diagnose = 0;
  f->method = m->method == NRT_TWOLEVEL ? NRT_RK4 : m->method;
  f->settings[NRT_FMU_DT] = m->dt;
  f->settings[NRT_FMU_RTOL] = m->rtol;
  f->settings[NRT_FMU_ATOL] = m->atol;
  f->tstop = m->t1;
  f->fresh = f->derived = 0;
  f->tw.ready = 0;
  f->stage_cap = INFINITY;
  f->state = S_INSTANTIATED;
}

static void free_fmu(Fmu *f) {
  if (!f) return;
  free(f->in.p); free(f->in.pset); free(f->in.v); free(f->in.pre);
  nrt_loops_free(&f->in);
  free(f->y); free(f->ydot); free(f->g); free(f->ystart); free(f->yset);
  free(f->tw.T); free(f->tw.lu); free(f->tw.piv); free(f->seed); free(f->diff); free(f->held);
  free(f->name);
  free(f);
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
  (void)fmuResourceLocation; (void)visible;
  const nrt_fmu *d = nrt_fmu_describe();
  Fmu probe = {.name = (char *)(instanceName ? instanceName : "?"), .logging = 1};
  if (functions) probe.cb = *functions;
  if (!instanceName || !*instanceName) { say(&probe, fmi2Error, "logStatusError", "fmi2Instantiate: an empty instance name"); return NULL; }
  if (!fmuGUID || strcmp(fmuGUID, d->guid) != 0) {
    say(&probe, fmi2Error, "logStatusError", "fmi2Instantiate: the GUID '%s' is not this FMU's (%s): modelDescription.xml and the binary differ",
        fmuGUID ? fmuGUID : "(null)", d->guid);
    return NULL;
  }
  if (fmuType != fmi2ModelExchange && fmuType != fmi2CoSimulation) {
    say(&probe, fmi2Error, "logStatusError", "fmi2Instantiate: unknown FMU type %d", (int)fmuType);
    return NULL;
  }
  const nrt_model *m = d->model;
  Fmu *f = calloc(1, sizeof *f);
  if (!f) return NULL;
  f->d = d;
  f->m = m;
  f->cb = probe.cb;
  f->type = fmuType;
  f->logging = loggingOn;
  f->name = strdup(instanceName);
  f->in.p = zeros(m->nparams + m->ncache, sizeof(double));
  f->in.pset = zeros(m->nparams, 1);
  f->in.v = zeros(m->nvars, sizeof(double));
  f->in.pre = zeros(m->npre, sizeof(double));
  f->y = zeros(m->nstates, sizeof(double));
  f->ydot = zeros(m->nstates, sizeof(double));
  f->ystart = zeros(m->nstates, sizeof(double));
  f->yset = zeros(m->nstates, 1);
  f->g = zeros(m->nroots, sizeof(double));
  const nrt_tangent *tg = d->tangent;
  f->tw.T = zeros(tg ? tg->nt : 0, sizeof(double));
  f->tw.lu = zeros(tg ? tg->nlu : 0, sizeof(double));
  f->tw.piv = zeros(tg ? tg->npiv : 0, sizeof(int));
  f->seed = zeros(2 * m->nstates + d->ninputs * (tg ? tg->nord : 1) + m->nout, sizeof(double));
  f->diff = zeros(3 * (m->nstates + m->nvars), sizeof(double));
  f->held = zeros(d->ninputs, 1);
  if (!f->name || !f->in.p || !f->in.pset || !f->in.v || !f->in.pre || !f->y || !f->ydot || !f->ystart || !f->yset || !f->g ||
      !f->tw.T || !f->tw.lu || !f->tw.piv || !f->seed || !f->diff || !f->held) {
    say(&probe, fmi2Error, "logStatusError", "fmi2Instantiate: out of memory");
    free_fmu(f);
    return NULL;
  }
  defaults(f);
  say(f, fmi2OK, "logAll", "instantiated %s (task %s) for %s", f->name, m->task,
      fmuType == fmi2CoSimulation ? "Co-Simulation" : "Model Exchange");
  return f;
}

void fmi2FreeInstance(fmi2Component c) { free_fmu(c); }

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[]) {
  (void)nCategories; (void)categories;
  Fmu *f = c;
  if (!allowed(f, "fmi2SetDebugLogging", S_ANY)) return fmi2Error;
  f->logging = loggingOn;
  return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  Fmu *f = c;
  if (!allowed(f, "fmi2SetupExperiment", S_INSTANTIATED)) return fmi2Error;
  if (toleranceDefined && tolerance > 0) f->settings[NRT_FMU_RTOL] = tolerance;
  f->t = f->in.t = startTime;
  f->tstop = stopTimeDefined ? stopTime : INFINITY;
  return fmi2OK;
}

/* Derived parameters, start values (the importer's where it set them),
 * the equilibrium when the task starts there, the model at t. */
static fmi2Status initialize(Fmu *f, int at_rest) {
  const nrt_model *m = f->m;
  f->derived = 0;
  stale(f);
  int st = derive(f);
  if (st) return failed(f, "the derived parameters", st);
  f->in.t = f->t;
  st = m->start ? m->start(&f->in, f->y) : 0;
  if (st) return failed(f, "the start values", st);
  for (int i = 0; i < m->nstates; i++)
    if (f->yset[i]) f->y[i] = f->ystart[i];
  if (at_rest && m->start_kind != NRT_START_VALUES) {
    nrt_solver_stats stats = {0};
    st = nrt_equilibrium(m, &f->in, f->t, f->y, &stats, NULL, 0, &f->in.err);
    if (st) return failed(f, "the equilibrium the task starts at", st);
  }
  st = refresh(f);
  return st ? failed(f, "the model at the start", st) : fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  Fmu *f = c;
  if (!allowed(f, "fmi2EnterInitializationMode", S_INSTANTIATED)) return fmi2Error;
  fmi2Status s = initialize(f, 0);
  if (s == fmi2OK) f->state = S_INIT;
  return s;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  Fmu *f = c;
  if (!allowed(f, "fmi2ExitInitializationMode", S_INIT)) return fmi2Error;
  fmi2Status s = initialize(f, 1);
  if (s == fmi2OK) f->state = f->type == fmi2CoSimulation ? S_STEP : S_EVENT;
  return s;
}

fmi2Status fmi2Terminate(fmi2Component c) {
  Fmu *f = c;
  if (!allowed(f, "fmi2Terminate", S_STEP | S_EVENT | S_CONT)) return fmi2Error;
  f->state = S_TERMINATED;
  return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
  Fmu *f = c;
  if (!allowed(f, "fmi2Reset", S_ANY)) return fmi2Error;
  defaults(f);
  return fmi2OK;
}

/* ---- values by reference -------------------------------------------------------------------- */
static int bad_vr(Fmu *f, const char *fn, fmi2ValueReference vr, int n) {
  if ((long)vr < n) return 0;
  say(f, fmi2Error, "logStatusError", "%s: no value reference %u (this FMU has 0 to %d)", fn, vr, n - 1);
  return 1;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  Fmu *f = c;
  if (!allowed(f, "fmi2GetReal", S_INIT | S_STEP | S_EVENT | S_CONT | S_TERMINATED | S_ERROR)) return fmi2Error;
  const nrt_fmu *d = f->d;
  for (size_t k = 0; k < nvr; k++) {
    if (bad_vr(f, "fmi2GetReal", vr[k], d->nreal)) return fmi2Error;
    int kind = d->real_kind[vr[k]], i = d->real_index[vr[k]];
    if (kind == NRT_FMU_VAR || kind == NRT_FMU_DER || kind == NRT_FMU_INPUT) {
      int st = f->state == S_ERROR ? 0 : refresh(f);
      if (st) return failed(f, "the model's values", st);
    } else if (kind == NRT_FMU_PARAM || kind == NRT_FMU_CALCULATED) {
      int st = derive(f);
      if (st) return failed(f, "the derived parameters", st);
    }
    switch (kind) {
    case NRT_FMU_VAR: value[k] = f->in.v[i]; break;
    case NRT_FMU_STATE: value[k] = f->y[i]; break;
    case NRT_FMU_DER: value[k] = f->ydot[i]; break;
    case NRT_FMU_PARAM: case NRT_FMU_CALCULATED: value[k] = f->in.p[i]; break;
    case NRT_FMU_INPUT: value[k] = f->in.v[d->input_var[i]]; break;
    default: value[k] = f->settings[i]; break;
    }
  }
  return fmi2OK;
}

static fmi2Status set_real(Fmu *f, fmi2ValueReference vr, double x) {
  const nrt_fmu *d = f->d;
  int kind = d->real_kind[vr], i = d->real_index[vr];
  int before_start = f->state & (S_INSTANTIATED | S_INIT);
  switch (kind) {
  case NRT_FMU_PARAM:
    f->in.p[i] = x;
    f->in.pset[i] = 1;
    f->derived = 0;
    stale(f);
    return fmi2OK;
  case NRT_FMU_INPUT:
    f->in.p[d->input_value[i]] = x;
    f->in.p[d->input_set[i]] = 1;
    f->derived = 0;
    stale(f);
    return fmi2OK;
  case NRT_FMU_STATE:
    if (!before_start) break;
    f->ystart[i] = f->y[i] = x;
    f->yset[i] = 1;
    stale(f);
    return fmi2OK;
  case NRT_FMU_SETTING:
    if (!before_start) break;
    if (!(x > 0)) {
      say(f, fmi2Error, "logStatusError", "fmi2SetReal: value reference %u (a step or a tolerance) must be positive, not %g", vr, x);
      return fmi2Error;
    }
    f->settings[i] = x;
    return fmi2OK;
  default: break;
  }
  say(f, fmi2Error, "logStatusError", "fmi2SetReal: value reference %u is %s: it cannot be set%s", vr,
      kind == NRT_FMU_VAR ? "computed by the model" : kind == NRT_FMU_DER ? "a derivative" :
      kind == NRT_FMU_CALCULATED ? "a calculated parameter" : kind == NRT_FMU_STATE ? "a state" : "fixed",
      kind == NRT_FMU_STATE || kind == NRT_FMU_SETTING ? " after initialization (a state: fmi2SetContinuousStates in Model Exchange)" : "");
  return fmi2Error;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  Fmu *f = c;
  if (!allowed(f, "fmi2SetReal", S_INSTANTIATED | S_INIT | S_STEP | S_EVENT | S_CONT)) return fmi2Error;
  for (size_t k = 0; k < nvr; k++) {
    if (bad_vr(f, "fmi2SetReal", vr[k], f->d->nreal)) return fmi2Error;
    int kind = f->d->real_kind[vr[k]];
    if (f->state == S_CONT && kind != NRT_FMU_INPUT) {
      say(f, fmi2Error, "logStatusError", "fmi2SetReal: in continuous-time mode only inputs can be set, not value reference %u", vr[k]);
      return fmi2Error;
    }
    if (set_real(f, vr[k], value[k]) != fmi2OK) return fmi2Error;
  }
  return fmi2OK;
}

/* Integer value reference 0: the Co-Simulation's integrator (nrt_method_name). */
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
  Fmu *f = c;
  if (!allowed(f, "fmi2GetInteger", S_INIT | S_STEP | S_EVENT | S_CONT | S_TERMINATED | S_ERROR)) return fmi2Error;
  for (size_t k = 0; k < nvr; k++) {
    if (bad_vr(f, "fmi2GetInteger", vr[k], 1)) return fmi2Error;
    value[k] = f->method;
  }
  return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
  Fmu *f = c;
  if (!allowed(f, "fmi2SetInteger", S_INSTANTIATED | S_INIT)) return fmi2Error;
  for (size_t k = 0; k < nvr; k++) {
    if (bad_vr(f, "fmi2SetInteger", vr[k], 1)) return fmi2Error;
    if (value[k] != NRT_RK4 && value[k] != NRT_DOPRI5 && value[k] != NRT_CVODE) {
      say(f, fmi2Error, "logStatusError", "fmi2SetInteger: nutc.method is 0 (rk4), 1 (dopri5) or 2 (cvode), not %d", value[k]);
      return fmi2Error;
    }
    f->method = value[k];
  }
  return fmi2OK;
}

static fmi2Status no_values(Fmu *f, const char *fn, size_t nvr) {
  if (!f) return fmi2Error;
  if (nvr == 0) return fmi2OK;
  say(f, fmi2Error, "logStatusError", "%s: this FMU has no variables of that type", fn);
  return fmi2Error;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
  (void)vr; (void)value;
  return no_values(c, "fmi2GetBoolean", nvr);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
  (void)vr; (void)value;
  return no_values(c, "fmi2GetString", nvr);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
  (void)vr; (void)value;
  return no_values(c, "fmi2SetBoolean", nvr);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
  (void)vr; (void)value;
  return no_values(c, "fmi2SetString", nvr);
}

/* ---- saved states --------------------------------------------------------------------------- */
static void *copy_of(const void *from, size_t n) {
  void *to = malloc(n ? n : 1);
  if (to && n) memcpy(to, from, n);
  return to;
}

static void free_saved(Saved *s) {
  if (!s) return;
  free(s->p); free(s->v); free(s->pre); free(s->y); free(s->ydot); free(s->ystart); free(s->pset); free(s->yset);
  free(s);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
  Fmu *f = c;
  if (!allowed(f, "fmi2GetFMUstate", S_ANY & ~S_ERROR)) return fmi2Error;
  const nrt_model *m = f->m;
  size_t ny = sizeof(double) * (size_t)m->nstates;
  Saved *s = *FMUstate ? *FMUstate : calloc(1, sizeof *s);   /* an old one is overwritten */
  if (!s) return fmi2Error;
  free(s->p); free(s->v); free(s->pre); free(s->y); free(s->ydot); free(s->ystart); free(s->pset); free(s->yset);
  s->p = copy_of(f->in.p, sizeof(double) * (size_t)(m->nparams + m->ncache));
  s->pset = copy_of(f->in.pset, (size_t)m->nparams);
  s->v = copy_of(f->in.v, sizeof(double) * (size_t)m->nvars);
  s->pre = copy_of(f->in.pre, sizeof(double) * (size_t)m->npre);
  s->y = copy_of(f->y, ny);
  s->ydot = copy_of(f->ydot, ny);
  s->ystart = copy_of(f->ystart, ny);
  s->yset = copy_of(f->yset, (size_t)m->nstates);
  s->t = f->t;
  s->state = f->state;
  s->fresh = f->fresh;
  s->derived = f->derived;
  s->method = f->method;
  memcpy(s->settings, f->settings, sizeof s->settings);
  *FMUstate = s;
  if (!s->p || !s->pset || !s->v || !s->pre || !s->y || !s->ydot || !s->ystart || !s->yset) {
    free_saved(s);
    *FMUstate = NULL;
    say(f, fmi2Error, "logStatusError", "fmi2GetFMUstate: out of memory");
    return fmi2Error;
  }
  return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  Fmu *f = c;
  if (!allowed(f, "fmi2SetFMUstate", S_ANY)) return fmi2Error;
  Saved *s = FMUstate;
  if (!s) { say(f, fmi2Error, "logStatusError", "fmi2SetFMUstate: no state (NULL)"); return fmi2Error; }
  const nrt_model *m = f->m;
  size_t ny = sizeof(double) * (size_t)m->nstates;
  memcpy(f->in.p, s->p, sizeof(double) * (size_t)(m->nparams + m->ncache));
  memcpy(f->in.pset, s->pset, (size_t)m->nparams);
  memcpy(f->in.v, s->v, sizeof(double) * (size_t)m->nvars);
  memcpy(f->in.pre, s->pre, sizeof(double) * (size_t)m->npre);
  memcpy(f->y, s->y, ny);
  memcpy(f->ydot, s->ydot, ny);
  memcpy(f->ystart, s->ystart, ny);
  memcpy(f->yset, s->yset, (size_t)m->nstates);
  f->t = f->in.t = s->t;
  f->state = s->state;
  f->fresh = s->fresh;
  f->tw.ready = 0;   /* another point */
  f->derived = s->derived;
  f->method = s->method;
  memcpy(f->settings, s->settings, sizeof s->settings);
  return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
  if (!c || !FMUstate) return fmi2Error;
  free_saved(*FMUstate);
  *FMUstate = NULL;
  return fmi2OK;
}

static fmi2Status unsupported(fmi2Component c, const char *fn, const char *capability) {
  Fmu *f = c;
  if (f) say(f, fmi2Error, "logStatusError", "%s: not supported (modelDescription.xml: %s=\"false\")", fn, capability);
  return fmi2Error;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
  (void)FMUstate; (void)size;
  return unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
  (void)FMUstate; (void)serializedState; (void)size;
  return unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size, fmi2FMUstate *FMUstate) {
  (void)serializedState; (void)size; (void)FMUstate;
  return unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate");
}

/* ---- directional derivatives (FMI 2.0, 2.1.9) ----------------------------------------------
 * dvUnknown = J dvKnown, J the partial derivatives of the unknowns (derivatives, outputs) with
 * respect to the knowns (states, inputs) at the instance's (t, y, inputs, parameters).  Exact
 * where the compiler could differentiate (d->tangent: forward mode through the plan's steps and,
 * by the implicit-function theorem, through its loops; loop Jacobians factored once per point);
 * where it gives no finite number (a C method, pre(), a signal whose arguments move) the unknown
 * is taken by a central difference along the direction instead. */

/* What a value reference may be, as bits: 1 a known (a state, an input), 2 an unknown (those,
 * a derivative, an output); 0 neither (a parameter, a setting). */
static int dd_role(int kind) {
  if (kind == NRT_FMU_STATE || kind == NRT_FMU_INPUT) return 3;
  if (kind == NRT_FMU_VAR || kind == NRT_FMU_DER) return 2;
  return 0;
}

static const char *kind_words(int kind) {
  switch (kind) {
  case NRT_FMU_PARAM: return "a parameter";
  case NRT_FMU_CALCULATED: return "a calculated parameter";
  case NRT_FMU_SETTING: return "a setting of the Co-Simulation";
  case NRT_FMU_VAR: return "an output";
  default: return "a derivative";
  }
}

/* Every input that still follows its signal is held at its present value
 * (the given's `if set` then takes the importer's value, whose seed is du):
 * the model's values do not change; dd_release lets them follow again. */
static void dd_hold(Fmu *f) {
  const nrt_fmu *d = f->d;
  for (int k = 0; k < d->ninputs; k++) {
    f->held[k] = !(f->in.p[d->input_set[k]] > 0.5);
    if (!f->held[k]) continue;
    f->in.p[d->input_value[k]] = f->in.v[d->input_var[k]];
    f->in.p[d->input_set[k]] = 1;
  }
}

static void dd_release(Fmu *f) {
  const nrt_fmu *d = f->d;
  for (int k = 0; k < d->ninputs; k++)
    if (f->held[k]) f->in.p[d->input_value[k]] = f->in.p[d->input_set[k]] = 0;
}

/* The central difference along (dy, du): the right-hand side at x + h d and at x - h d, with
 * h = cbrt(eps) max(1, |x_i| where d_i != 0) / max |d_i| (the truncation error O(h^2) against
 * the rounding O(eps/h) balanced).  Into dydot and dv (every variable); in->v is given back. */
static int dd_differences(Fmu *f, const double *dy, const double *du, double *dydot, double *dv) {
  const nrt_model *m = f->m;
  const nrt_fmu *d = f->d;
  int ny = m->nstates, nv = m->nvars;
  double *yp = f->diff, *ydm = yp + ny, *vsave = ydm + ny, *vp = vsave + nv;
  double scale = 1, dmax = 0;
  for (int i = 0; i < ny; i++)
    if (dy[i] != 0) { scale = fmax(scale, fabs(f->y[i])); dmax = fmax(dmax, fabs(dy[i])); }
  for (int k = 0; k < d->ninputs; k++)
    if (du[k] != 0) { scale = fmax(scale, fabs(f->in.v[d->input_var[k]])); dmax = fmax(dmax, fabs(du[k])); }
  if (dmax == 0) {   /* no direction: nothing moves */
    memset(dydot, 0, sizeof(double) * (size_t)ny);
    memset(dv, 0, sizeof(double) * (size_t)nv);
    return 0;
  }
  double h = cbrt(DBL_EPSILON) * scale / dmax;
  memcpy(vsave, f->in.v, sizeof(double) * (size_t)nv);
  int st = 0;
  for (int side = 1; side >= -1 && !st; side -= 2) {
    for (int i = 0; i < ny; i++) yp[i] = f->y[i] + side * h * dy[i];
    for (int k = 0; k < d->ninputs; k++) f->in.p[d->input_value[k]] = vsave[d->input_var[k]] + side * h * du[k];
    f->in.t = f->t;
    st = m->rhs(&f->in, f->t, yp, side > 0 ? dydot : ydm);
    if (side > 0) memcpy(vp, f->in.v, sizeof(double) * (size_t)nv);
  }
  if (!st) {
    for (int i = 0; i < ny; i++) dydot[i] = (dydot[i] - ydm[i]) / (2 * h);
    for (int v = 0; v < nv; v++) dv[v] = (vp[v] - f->in.v[v]) / (2 * h);
  }
  for (int k = 0; k < d->ninputs; k++) f->in.p[d->input_value[k]] = vsave[d->input_var[k]];
  memcpy(f->in.v, vsave, sizeof(double) * (size_t)nv);
  return st;
}

/* The unknown u's entry of (dydot, dv), or of the seeds (dy, du) for a known. */
static double dd_pick(const nrt_fmu *d, fmi2ValueReference u, const double *dy, const double *du, const double *dydot,
                      const double *dv) {
  int i = d->real_index[u];
  switch (d->real_kind[u]) {
  case NRT_FMU_DER: return dydot[i];
  case NRT_FMU_STATE: return dy[i];
  case NRT_FMU_INPUT: return du[i];
  default: return dv[i];
  }
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
  Fmu *f = c;
  const char *fn = "fmi2GetDirectionalDerivative";
  if (!allowed(f, fn, S_INIT | S_STEP | S_EVENT | S_CONT | S_TERMINATED)) return fmi2Error;
  const nrt_fmu *d = f->d;
  const nrt_model *m = f->m;
  for (size_t k = 0; k < nKnown; k++) {
    if (bad_vr(f, fn, vKnown_ref[k], d->nreal)) return fmi2Error;
    int kind = d->real_kind[vKnown_ref[k]];
    if (!(dd_role(kind) & 1)) {
      say(f, fmi2Error, "logStatusError", "%s: known value reference %u is %s; the knowns are the states and the inputs",
          fn, vKnown_ref[k], kind_words(kind));
      return fmi2Error;
    }
  }
  for (size_t k = 0; k < nUnknown; k++) {
    if (bad_vr(f, fn, vUnknown_ref[k], d->nreal)) return fmi2Error;
    int kind = d->real_kind[vUnknown_ref[k]];
    if (!(dd_role(kind) & 2)) {
      say(f, fmi2Error, "logStatusError", "%s: unknown value reference %u is %s; the unknowns are the derivatives and "
          "the outputs (or a state, an input)", fn, vUnknown_ref[k], kind_words(kind));
      return fmi2Error;
    }
  }
  int st = refresh(f);
  if (st) return failed(f, "the model's values", st);
  int ny = m->nstates, nu = d->ninputs;
  const nrt_tangent *tg = d->tangent;
  double *dy = f->seed, *du = dy + ny, *dydot = du + nu * (tg ? tg->nord : 1), *dout = dydot + ny;
  memset(f->seed, 0, sizeof(double) * (size_t)(2 * ny + nu * (tg ? tg->nord : 1) + m->nout));
  for (size_t k = 0; k < nKnown; k++) {   /* a known named twice counts twice */
    int kind = d->real_kind[vKnown_ref[k]], i = d->real_index[vKnown_ref[k]];
    (kind == NRT_FMU_STATE ? dy : du)[i] += dvKnown[k];
  }
  dd_hold(f);
  /* exact: V[nv + v] of the tangent's array is d v */
  int exact = tg && !tg->fn(&f->in, &f->tw, f->y, f->ydot, dy, du, dydot, dout);
  const double *dv = exact ? f->tw.T + d->tangent_nv : NULL;
  int missing = !exact;
  for (size_t k = 0; k < nUnknown && exact; k++) {
    dvUnknown[k] = dd_pick(d, vUnknown_ref[k], dy, du, dydot, dv);
    if (!isfinite(dvUnknown[k])) missing = 1;
  }
  if (missing) {   /* by differences, only what the exact part could not tell */
    double *dvd = f->diff + 2 * (ny + m->nvars), *ddot = dvd + m->nvars;
    f->in.err.msg[0] = '\0';
    st = dd_differences(f, dy, du, ddot, dvd);
    if (st) {
      dd_release(f);
      say(f, fmi2Error, "logStatusError", "%s: the model fails beside the point (t = %.9g), where the differences "
          "look: %s", fn, f->t, f->in.err.msg[0] ? f->in.err.msg : nrt_status_name(st));
      return fmi2Error;
    }
    int n = 0;
    for (size_t k = 0; k < nUnknown; k++)
      if (!exact || !isfinite(dvUnknown[k])) { dvUnknown[k] = dd_pick(d, vUnknown_ref[k], dy, du, ddot, dvd); n++; }
    say(f, fmi2OK, "logAll", "%s: %d of %zu unknowns by central differences (%s)", fn, n, nUnknown,
        !tg ? "no exact derivatives" : !exact ? "the exact derivatives failed" : tg->note ? tg->note : "not finite");
  }
  dd_release(f);
  for (size_t k = 0; k < nUnknown; k++)
    if (!isfinite(dvUnknown[k])) {
      say(f, fmi2Error, "logStatusError", "%s: the derivative of value reference %u is not a number, even by differences",
          fn, vUnknown_ref[k]);
      return fmi2Error;
    }
  return fmi2OK;
}

/* ---- Model Exchange ------------------------------------------------------------------------- */
static int is_me(Fmu *f, const char *fn) {
  if (!f) return 0;
  if (f->type == fmi2ModelExchange) return 1;
  say(f, fmi2Error, "logStatusError", "%s is a Model Exchange function; this instance is Co-Simulation", fn);
  return 0;
}

/* The next time a given signal jumps after t (the task's stops), or none. */
static int next_stop(const nrt_model *m, double t, double *at) {
  for (int i = 0; i < m->ntstops; i++)
    if (m->tstops[i] > t) { *at = m->tstops[i]; return 1; }
  return 0;
}

fmi2Status fmi2EnterEventMode(fmi2Component c) {
  Fmu *f = c;
  if (!is_me(f, "fmi2EnterEventMode") || !allowed(f, "fmi2EnterEventMode", S_EVENT | S_CONT)) return fmi2Error;
  f->state = S_EVENT;
  return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *info) {
  Fmu *f = c;
  if (!is_me(f, "fmi2NewDiscreteStates") || !allowed(f, "fmi2NewDiscreteStates", S_EVENT)) return fmi2Error;
  /* the model has no discrete states of its own: its switches are read off
   * the values, and pre() and sample() are updated after each step */
  stale(f);
  int st = refresh(f);
  if (st) return failed(f, "the model at the event", st);
  double at = 0;
  *info = (fmi2EventInfo){.nextEventTimeDefined = next_stop(f->m, f->t, &at), .nextEventTime = at};
  return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  Fmu *f = c;
  if (!is_me(f, "fmi2EnterContinuousTimeMode") || !allowed(f, "fmi2EnterContinuousTimeMode", S_EVENT)) return fmi2Error;
  f->state = S_CONT;
  return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
  (void)noSetFMUStatePriorToCurrentPoint;
  Fmu *f = c;
  if (!is_me(f, "fmi2CompletedIntegratorStep") || !allowed(f, "fmi2CompletedIntegratorStep", S_CONT)) return fmi2Error;
  const nrt_model *m = f->m;
  int st = refresh(f);
  if (!st && m->step_done) st = m->step_done(&f->in, f->t, f->y);   /* pre() takes the step's values */
  if (!st && m->sample_take && m->sample_take(&f->in, f->t) > 0) stale(f);
  if (st) return failed(f, "the completed step", st);
  *enterEventMode = fmi2False;
  *terminateSimulation = fmi2False;
  return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
  Fmu *f = c;
  if (!is_me(f, "fmi2SetTime") || !allowed(f, "fmi2SetTime", S_EVENT | S_CONT)) return fmi2Error;
  f->t = f->in.t = time;
  stale(f);
  return fmi2OK;
}

static int sizes_match(Fmu *f, const char *fn, size_t n, int want, const char *what) {
  if ((long)n == want) return 1;
  say(f, fmi2Error, "logStatusError", "%s: %zu %s asked for; this FMU has %d", fn, n, what, want);
  return 0;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
  Fmu *f = c;
  if (!is_me(f, "fmi2SetContinuousStates") || !allowed(f, "fmi2SetContinuousStates", S_CONT)) return fmi2Error;
  if (!sizes_match(f, "fmi2SetContinuousStates", nx, f->m->nstates, "states")) return fmi2Error;
  memcpy(f->y, x, sizeof(double) * nx);
  stale(f);
  return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
  Fmu *f = c;
  if (!is_me(f, "fmi2GetDerivatives") || !allowed(f, "fmi2GetDerivatives", S_INIT | S_EVENT | S_CONT | S_TERMINATED | S_ERROR))
    return fmi2Error;
  if (!sizes_match(f, "fmi2GetDerivatives", nx, f->m->nstates, "derivatives")) return fmi2Error;
  int st = refresh(f);
  if (st) return failed(f, "the derivatives", st);
  memcpy(derivatives, f->ydot, sizeof(double) * nx);
  return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
  Fmu *f = c;
  if (!is_me(f, "fmi2GetEventIndicators") || !allowed(f, "fmi2GetEventIndicators", S_INIT | S_EVENT | S_CONT | S_TERMINATED | S_ERROR))
    return fmi2Error;
  const nrt_model *m = f->m;
  int n = m->roots ? m->nroots : 0;
  if (!sizes_match(f, "fmi2GetEventIndicators", ni, n, "event indicators")) return fmi2Error;
  if (!n) return fmi2OK;
  int st = refresh(f);
  if (!st) st = m->roots(&f->in, f->t, f->y, f->g);
  if (st) return failed(f, "the event indicators", st);
  memcpy(eventIndicators, f->g, sizeof(double) * ni);
  return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
  Fmu *f = c;
  if (!is_me(f, "fmi2GetContinuousStates") || !allowed(f, "fmi2GetContinuousStates", S_INIT | S_EVENT | S_CONT | S_TERMINATED | S_ERROR))
    return fmi2Error;
  if (!sizes_match(f, "fmi2GetContinuousStates", nx, f->m->nstates, "states")) return fmi2Error;
  memcpy(x, f->y, sizeof(double) * nx);
  return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
  Fmu *f = c;
  if (!is_me(f, "fmi2GetNominalsOfContinuousStates") ||
      !allowed(f, "fmi2GetNominalsOfContinuousStates", S_INSTANTIATED | S_EVENT | S_CONT | S_TERMINATED | S_ERROR))
    return fmi2Error;
  if (!sizes_match(f, "fmi2GetNominalsOfContinuousStates", nx, f->m->nstates, "states")) return fmi2Error;
  for (size_t i = 0; i < nx; i++) x_nominal[i] = 1;
  return fmi2OK;
}

/* ---- Co-Simulation -------------------------------------------------------------------------- */
static int is_cs(Fmu *f, const char *fn) {
  if (!f) return 0;
  if (f->type == fmi2CoSimulation) return 1;
  say(f, fmi2Error, "logStatusError", "%s is a Co-Simulation function; this instance is Model Exchange", fn);
  return 0;
}

/* The integrator's callbacks: ctx is the instance. */
static int cs_rhs(void *ctx, double t, const double *y, double *ydot) {
  Fmu *f = ctx;
  if (t > f->stage_cap) t = f->stage_cap;
  f->in.t = t;
  int st = f->m->rhs(&f->in, t, y, ydot);
  if (st && isnan(f->in.err.t)) f->in.err.t = t;
  return st;
}

/* At every output point, as `nutc run` writes a row: a sample() instant due
 * here is taken, so that what follows holds its value. */
static int cs_out(void *ctx, double t, const double *y) {
  Fmu *f = ctx;
  if (!f->m->sample_take) return 0;
  f->in.t = t;
  int st = f->m->rhs(&f->in, t, y, f->ydot);   /* at the point itself, as nutc run's rows */
  if (!st) f->m->sample_take(&f->in, t);
  return st;
}

static int cs_step(void *ctx, double t, const double *y) {
  Fmu *f = ctx;
  f->in.t = t;
  return f->m->step_done(&f->in, t, y);
}

static int cs_roots(void *ctx, double t, const double *y, double *g) {
  Fmu *f = ctx;
  f->in.t = t;
  return f->m->roots(&f->in, t, y, g);
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
  (void)noSetFMUStatePriorToCurrentPoint;
  Fmu *f = c;
  if (!is_cs(f, "fmi2DoStep") || !allowed(f, "fmi2DoStep", S_STEP)) return fmi2Error;
  const nrt_model *m = f->m;
  double t0 = currentCommunicationPoint, h = communicationStepSize;
  if (!(h > 0)) {
    say(f, fmi2Error, "logStatusError", "fmi2DoStep: the communication step must be positive, not %g", h);
    return fmi2Error;
  }
  if (fabs(t0 - f->t) > 1e-9 * fmax(1, fabs(f->t))) {
    say(f, fmi2Error, "logStatusError", "fmi2DoStep from t = %.17g, but the FMU is at t = %.17g", t0, f->t);
    return fmi2Error;
  }
  int st = derive(f);
  if (st) return failed(f, "the derived parameters", st);
  double dt = f->settings[NRT_FMU_DT];
  nrt_ivp_opts opts = {
    .method = f->method, .t0 = t0, .t1 = t0 + h,
    .dt = f->method == NRT_RK4 ? fmin(dt, h) : h,   /* RK4: its step; adaptive: the output interval */
    .rtol = f->settings[NRT_FMU_RTOL], .atol = f->settings[NRT_FMU_ATOL],
    .hmax = f->method == NRT_RK4 ? 0 : dt,
    .tstops = m->tstops, .ntstops = m->ntstops,
    .nroots = m->roots ? m->nroots : 0, .roots = m->roots ? cs_roots : NULL, .root_names = m->root_names,
    .on_step = m->step_done ? cs_step : NULL,
    .band = m->band, .band_ml = m->band_ml, .band_mu = m->band_mu, .jac = m->jac,
  };
  /* a step that ends where a given signal jumps sees the signal before the
   * jump, as nutc run's steps do (ode.c): its last stage one ulp early */
  f->stage_cap = INFINITY;
  for (int i = 0; i < m->ntstops; i++)
    if (fabs(m->tstops[i] - opts.t1) <= 1e-12 * fmax(1, fabs(opts.t1))) f->stage_cap = nextafter(m->tstops[i], -INFINITY);
  f->in.err.msg[0] = '\0';
  f->in.err.t = NAN;
  st = nrt_integrate(&opts, cs_rhs, cs_out, f, m->nstates, f->y, &f->stats, &f->in.err);
  f->stage_cap = INFINITY;
  f->t = f->in.t = t0 + h;
  stale(f);
  if (!st) st = refresh(f);
  if (st) return failed(f, "fmi2DoStep", st);
  return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  Fmu *f = c;
  if (!is_cs(f, "fmi2CancelStep")) return fmi2Error;
  say(f, fmi2Error, "logStatusError", "fmi2CancelStep: doStep is never pending (it returns when the step is done)");
  return fmi2Error;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
  (void)vr; (void)nvr; (void)order; (void)value;
  return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
  (void)vr; (void)nvr; (void)order; (void)value;
  return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
  Fmu *f = c;
  if (!is_cs(f, "fmi2GetStatus")) return fmi2Error;
  if (s != fmi2DoStepStatus) return unsupported(c, "fmi2GetStatus of a pending step", "canRunAsynchronuously");
  *value = f->state == S_ERROR ? fmi2Error : fmi2OK;
  return fmi2OK;
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
  Fmu *f = c;
  if (!is_cs(f, "fmi2GetRealStatus")) return fmi2Error;
  if (s != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus", "canRunAsynchronuously");
  *value = f->t;
  return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
  (void)s; (void)value;
  return unsupported(c, "fmi2GetIntegerStatus", "canRunAsynchronuously");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
  Fmu *f = c;
  if (!is_cs(f, "fmi2GetBooleanStatus")) return fmi2Error;
  if (s != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus", "canRunAsynchronuously");
  *value = f->state == S_TERMINATED;
  return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
  (void)s; (void)value;
  return unsupported(c, "fmi2GetStringStatus", "canRunAsynchronuously");
}
