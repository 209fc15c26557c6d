/* study.h — the points of a study (study.c), for the simulator's command
 * line (driver.c: on threads) and the MPI build (mpi.c: on ranks); internal
 * to the runtime, not for generated code.
 *
 * A study's points are grouped in units, the pieces of work handed out: a
 * line of the innermost sweep of a static or steady grid (solved in order,
 * each point from the last one's solution, as a characteristic curve), or
 * up to 64 points of a Monte Carlo study or a transient grid, each from the
 * start values.  A unit's result depends on the unit
 * alone, so any number of workers gives the same rows; they are written in
 * point order. */
#ifndef NRT_STUDY_H
#define NRT_STUDY_H

#include "run.h"

/* The result of one unit: per point its dimensions' values, then its outputs. */
typedef struct Unit {
  long unit, first;          /* the unit's index, its first point (from 0) */
  int npts;
  double *vals;              /* npts x (ndims + nout) */
  int *status;               /* per point: 0 or NRT_E* */
  char *msgs;                /* per point a message ending in '\0' ("" when it succeeded) */
  size_t msgs_len;
  long fevals;               /* the loops' residual evaluations over its points (--stats) */
} Unit;

typedef struct Study {
  const nrt_model *m;
  const nrt_study *S;
  const Run *base;           /* the driver's run: parameters after -p, the options */
  nrt_ivp_opts ivp;          /* a transient point's settings */
  int ndims, nout, ncols;    /* ncols = ndims + nout */
  long samples;              /* Monte Carlo: the points; 0: a grid */
  uint64_t seed;
  long npoints, nunits, per_unit;
  int lines;                 /* 1: a unit is a line solved by continuation */
  /* the writer (one process) */
  nrt_wfile w;
  int writing;
  long written;              /* units written */
  long failed;
  long fevals;               /* the loops' residual evaluations, over the units written */
  double *kept;              /* per successful point the summarised columns */
  long nkept, kept_cap;
  int nsum, sum_from;        /* summarised columns: vals[sum_from .. ncols) */
  int poles;                 /* a linear task's study: the outputs are NRT_POLE_COLS numbers of the poles */
  /* a linear task's sweep of one parameter: where re_max changes sign
   * between two neighbouring points (refined when the study closes) */
  double prev_x, prev_re;
  int have_prev, ncross;
  double cross[4][2];
  nrt_err err;
} Study;

/* One worker's instance of the model: its own parameters, values, states. */
typedef struct Worker {
  const Study *s;
  nrt_inst in;
  double *y, *row;
  int have_row;
  double row_t;
  nrt_ivp_stats ivp;
} Worker;

/* Sets the study up from the driver's run (r->in has the -p values) for
 * that many workers (the size of the units); when write, opens the CSV.
 * 0 or an exit status, the error printed. */
int nrt_study_open(Study *s, const Run *r, int write, int workers);
int nrt_worker_init(Worker *w, const Study *s);
void nrt_worker_free(Worker *w);
/* Computes unit u into U (allocated here); NRT_ENOMEM when it cannot. */
int nrt_study_compute(Worker *w, long u, Unit *U);
void nrt_unit_free(Unit *U);
/* Writes the next unit's rows (units come in order) and keeps its values
 * for the summary; NRT_EIO when the output cannot be written. */
int nrt_study_write(Study *s, const Unit *U);
/* The summary, the statistics (how: "threads" or "ranks"), the file
 * closed; the exit status. */
int nrt_study_close(Study *s, int stats, double seconds, int workers, const char *how);
/* Packs a unit into bytes and back (MPI messages). */
size_t nrt_unit_pack(const Study *s, const Unit *U, char **bytes);
int nrt_unit_unpack(const Study *s, const char *bytes, size_t n, Unit *U);

/* The whole study on --jobs threads (driver.c). */
int nrt_study_run(const Run *r, double started);
/* Whether p[i] is set by the study (not settable with -p). */
int nrt_study_sets(const nrt_model *m, int i);

#endif
