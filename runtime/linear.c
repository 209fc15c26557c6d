/* linear.c — a transient model linearised at its operating point.
 *
 * The operating point: the states where every derivative is zero (rhs = 0)
 * with the inputs at their given values, by the runtime's Newton from the
 * start values (at = steady: a state whose derivative is a non-zero
 * constant, a coordinate moving at a given velocity, is held where it
 * starts and left out).  There the model is
 *     dx = A x + B u,   y = C x + D u
 * with A = d(ydot)/dy, B = d(ydot)/du, C = d(out)/dy, D = d(out)/du, each
 * column exactly (the compiler's forward-mode tangent, nrt_tangent) where it
 * gives numbers, else by central differences extrapolated (Richardson: error
 * O(h^4)), each column's step chosen where two extrapolations agree best;
 * columns that share no row of [A; C] (the band or m->jac, the outputs'
 * states) are stepped together, one evaluation for the group, and each
 * keeps its own step.  Algebraic loops inside the
 * right-hand side are solved again at every perturbed point to 1e-13, so a
 * column is the derivative of the loop's solution (the implicit function),
 * not of an iteration.
 *
 * The `linear` task then reports the poles (eigenvalues of A by LAPACK),
 * each with natural frequency, damping ratio and the subsystems whose states
 * take part in it most (participation factors |w_i v_i| of the left and
 * right eigenvectors), and writes the matrices in Matrix Market on request. */
#include "colgroups.h"

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

/* ---- evaluation at (x, u) ---------------------------------------------------- */
typedef struct Eval {
  const nrt_model *m;
  nrt_inst *in;
  const nrt_linear *lin;
  double t0;
  double *y, *ydot;            /* the model's whole state vector, its derivative */
  const int *state; int n;     /* the active states */
  long fevals;
  int named;                   /* the state the operating point's Newton named last, or -1 */
  int drifts;                  /* Newton's Jacobian was singular, and no point of least squares either */
} Eval;

/* The inputs' values into p, then derive(): a parameter-only value the model
 * computed once from an input follows it. */
static int set_inputs(Eval *e, const double *u) {
  for (int k = 0; k < e->lin->ninputs; k++) e->in->p[e->lin->input_param[k]] = u[k];
  int st = e->m->derive ? e->m->derive(e->in) : 0;
  return st;
}

/* ydot and the outputs at the current y and p. */
static int eval_model(Eval *e, double *out) {
  e->fevals++;
  e->in->t = e->t0;
  int st = e->m->rhs(e->in, e->t0, e->y, e->ydot);
  if (st) return st;
  if (out) e->m->output(e->in, out);
  return 0;
}

/* Newton's residual: the active states' derivatives. */
static int op_residual(void *ctx, const double *x, double *r) {
  Eval *e = ctx;
  for (int i = 0; i < e->n; i++) e->y[e->state[i]] = x[i];
  int st = eval_model(e, NULL);
  if (st) return st;
  for (int i = 0; i < e->n; i++) r[i] = e->ydot[e->state[i]];
  return 0;
}

/* Newton's words for op_residual's residual i, der(x), and unknown i, x. */
static const char *op_name(void *ctx, int unknown, int i, char *buf, size_t size) {
  Eval *e = ctx;
  if (!e->lin->state_names || i < 0 || i >= e->n) return NULL;
  e->named = e->state[i];
  if (unknown) return e->lin->state_names[e->named];
  snprintf(buf, size, "der(%s)", e->lin->state_names[e->named]);
  return buf;
}

/* at = steady: the states whose derivative is a non-zero value that no
 * state changes (a coordinate moving at a given velocity) are held. */
static int find_held(Eval *e, int nall, int *held) {
  double *f0 = malloc(sizeof *f0 * (size_t)(nall + 1));
  if (!f0) return NRT_ENOMEM;
  int st = eval_model(e, NULL);
  if (!st) memcpy(f0, e->ydot, sizeof *f0 * (size_t)nall);
  for (int i = 0; i < nall; i++) held[i] = !st && f0[i] != 0;
  for (int j = 0; j < nall && !st; j++) {
    double yj = e->y[j], h = 1e-6 * fmax(fabs(yj), 1e-6);
    e->y[j] = yj + h;
    st = eval_model(e, NULL);
    e->y[j] = yj;
    for (int i = 0; i < nall && !st; i++)
      if (e->ydot[i] != f0[i]) held[i] = 0;
  }
  free(f0);
  return st;
}

/* ---- the linear model ------------------------------------------------------------ */
void nrt_lin_free(nrt_lin *L) {
  free(L->x0); free(L->u0); free(L->y0); free(L->state);
  free(L->A); free(L->B); free(L->C); free(L->D); free(L->Ab);
  free(L->Hh); free(L->Qh); free(L->Bh); free(L->Ch); free(L->Bd); free(L->Dd); free(L->Bdh);
  memset(L, 0, sizeof *L);
}

/* A band model too big for dense LU: its band as a sparse structure (for
 * the operating point's Newton by KLU), or NULL. */
static const nrt_sparsity *band_structure(const nrt_model *m, nrt_sparsity *S) {
  int n = m->nstates, kl = m->band_ml, ku = m->band_mu;
  if (!m->band || n < NRT_LIN_BANDPOINT) return NULL;
  int *colptr = malloc(sizeof *colptr * ((size_t)n + 1));
  int *rowind = malloc(sizeof *rowind * (size_t)n * (size_t)(kl + ku + 1));
  if (!colptr || !rowind) { free(colptr); free(rowind); return NULL; }
  int nnz = 0;
  for (int j = 0; j < n; j++) {
    colptr[j] = nnz;
    for (int i = j - ku; i <= j + kl; i++)
      if (i >= 0 && i < n) rowind[nnz++] = i;
  }
  colptr[n] = nnz;
  *S = (nrt_sparsity){n, nnz, colptr, rowind};
  return S;
}

/* A singular Jacobian: the operating points form a line (or more), as when
 * nothing fixes a conserved amount (two tanks joined, nothing flowing in or
 * out).  The point taken is the one the model itself would settle at from
 * its start values: Gauss–Newton steps (the Jacobian by central
 * differences, rows and states scaled) that keep what the linearised model
 * conserves: each left null vector c of J (c^T J = 0, by LAPACK's SVD) is
 * an amount c^T x that no derivative changes, so the step keeps c^T dx = 0;
 * the rest by least squares of minimum norm (dgelsd).  The point counts
 * when every derivative is below 1e-9 of its row's scale.  Central, not
 * nrt_fd_jacobian's forward differences: the null space is told at 1e-9
 * of the largest singular value, below forward differences' error (~1e-8). */
static int nearest_point(Eval *e, double *x, int *rank, nrt_err *err) {
  int n = e->n, st = 0, k = 0;
  size_t nn = (size_t)n * (size_t)n;
  double *M = malloc(sizeof *M * (nn + nn + (size_t)n * (size_t)n * 2) + 1);
  double *r = malloc(sizeof *r * ((size_t)n * 6 + 1));   /* r, sc, rp, R, then b of n + k */
  if (!M || !r) { free(M); free(r); return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory"); }
  double *W = M + nn, *aug = W + nn, *sc = r + n, *rp = sc + n, *R = rp + n, *b = R + n;
  for (int i = 0; i < n; i++) sc[i] = fmax(fabs(x[i]), 1e-6);
  bool done = false;
  for (int it = 0; it < 50 && !st && !done; it++) {
    st = op_residual(e, x, r);
    for (int j = 0; j < n && !st; j++) {   /* M = J S: column j in the scaled state z_j = x_j / sc_j */
      double keep = x[j], h = 1e-6 * sc[j];
      x[j] = keep + h; st = op_residual(e, x, rp);
      for (int i = 0; i < n && !st; i++) M[(size_t)i * n + j] = rp[i];
      x[j] = keep - h; if (!st) st = op_residual(e, x, rp);
      for (int i = 0; i < n && !st; i++) M[(size_t)i * n + j] = (M[(size_t)i * n + j] - rp[i]) / 2e-6;
      x[j] = keep;
    }
    if (st) break;
    done = true;
    for (int i = 0; i < n; i++) {   /* rows scaled: M = R J S */
      double row = 0;
      for (int j = 0; j < n; j++) row += fabs(M[(size_t)i * n + j]);
      R[i] = row > 0 ? 1 / row : 1;
      for (int j = 0; j < n; j++) M[(size_t)i * n + j] *= R[i];
      if (!(fabs(r[i]) * R[i] <= 1e-9) && r[i] != 0) done = false;
    }
    if (done) break;
    st = nrt_left_null(n, M, 1e-9, W, &k, err);
    memcpy(aug, M, sizeof *M * nn);
    for (int q = 0; q < k && !st; q++) {   /* c = R w over the states, in z: c_j sc_j */
      double *row = aug + nn + (size_t)q * n, norm = 0;
      for (int j = 0; j < n; j++) norm = hypot(norm, row[j] = W[(size_t)q * n + j] * R[j] * sc[j]);
      for (int j = 0; j < n; j++) row[j] = norm > 0 ? row[j] / norm : 0;
    }
    for (int i = 0; i < n; i++) b[i] = -r[i] * R[i];
    for (int q = 0; q < k; q++) b[n + q] = 0;
    if (!st) st = nrt_lstsq(n + k, n, aug, b, 1e-9, NULL, err);
    for (int j = 0; j < n && !st; j++) x[j] += sc[j] * b[j];
  }
  *rank = n - k;
  free(M); free(r);
  return st ? st : done ? NRT_OK : NRT_ENOCONV;
}

static int solve_point(Eval *e, const nrt_model *m, nrt_err *err) {
  double *x = malloc(sizeof *x * (size_t)(e->n + 1));
  if (!x) return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory");
  for (int i = 0; i < e->n; i++) x[i] = e->y[e->state[i]];
  nrt_solver_opts o = {.maxit = 100, .rtol = 1e-13, .atol = 1e-300, .name = op_name, .name_ctx = e};
  nrt_solver_stats s = {0};
  int st;
  nrt_sparsity band = {0};
  const nrt_sparsity *S = e->n == m->nstates ? (m->jac ? m->jac : band_structure(m, &band)) : NULL;
  if (S) {
    nrt_sparse *ws = NULL;
    st = nrt_sparse_newton(op_residual, e, e->n, x, S, &ws, &o, &s, err);
    nrt_sparse_free(ws);
  } else {
    double *x0 = malloc(sizeof *x0 * (size_t)(e->n + 1));
    if (x0) memcpy(x0, x, sizeof *x * (size_t)e->n);
    st = nrt_newton(op_residual, e, e->n, x, &o, &s, err);
    int rank = e->n;
    if (st == NRT_ESINGULAR && x0) {
      memcpy(x, x0, sizeof *x * (size_t)e->n);
      nrt_err why = *err;
      *err = (nrt_err){.t = NAN};
      st = nearest_point(e, x, &rank, err);
      if (st) { *err = why; e->drifts = 1; }   /* Newton's word on it */
      else
        fprintf(stderr, "%s: note: the operating point is not unique (the Jacobian of the derivatives has rank %d of "
                "%d): the one the model settles at from its start values is taken (what it conserves kept), and each free "
                "direction is a pole at the origin\n",
                m->task, rank, e->n);
    }
    free(x0);
  }
  /* s.fevals: op_residual counted each already (eval_model) */
  if (!st) st = op_residual(e, x, e->ydot);   /* v consistent with the point */
  free(x);
  free((void *)band.colptr); free((void *)band.rowind);
  return st;
}

/* A band model of more than NRT_LIN_DENSE states keeps A by its band
 * (8 (kl + ku + 1) n bytes instead of 8 n^2: 10^4 states in 240 KB). */
static int alloc_lin(nrt_lin *L, int nall, const nrt_model *m) {
  int n = L->n, nu = L->nu, ny = L->ny;
  int band = m->band && n > NRT_LIN_DENSE;
  L->x0 = calloc((size_t)nall + 1, sizeof *L->x0);
  L->u0 = calloc((size_t)nu + 1, sizeof *L->u0);
  L->y0 = calloc((size_t)ny + 1, sizeof *L->y0);
  L->state = calloc((size_t)nall + 1, sizeof *L->state);
  if (band) {
    L->kl = m->band_ml; L->ku = m->band_mu;
    L->Ab = calloc((size_t)n * (size_t)(L->kl + L->ku + 1) + 1, sizeof *L->Ab);
  } else {
    L->A = calloc((size_t)n * n + 1, sizeof *L->A);
  }
  L->B = calloc((size_t)n * nu + 1, sizeof *L->B);
  L->C = calloc((size_t)ny * n + 1, sizeof *L->C);
  L->D = calloc((size_t)ny * nu + 1, sizeof *L->D);
  size_t nd = (size_t)(L->nord - 1) * nu;
  if (nd) { L->Bd = calloc((size_t)n * nd + 1, sizeof *L->Bd); L->Dd = calloc((size_t)ny * nd + 1, sizeof *L->Dd); }
  if (nd && (!L->Bd || !L->Dd)) return NRT_ENOMEM;
  return L->x0 && L->u0 && L->y0 && L->state && (L->A || L->Ab) && L->B && L->C && L->D ? 0 : NRT_ENOMEM;
}

static void set_a(nrt_lin *L, int i, int j, double v) {
  if (L->A) { L->A[(size_t)i * L->n + j] = v; return; }
  if (j - i >= -L->kl && j - i <= L->ku) L->Ab[(size_t)i * (L->kl + L->ku + 1) + (j - i + L->kl)] = v;
}

static void set_column(nrt_lin *L, int col, const double *d) {
  int n = L->n, ny = L->ny, nu = L->nu;
  for (int i = 0; i < n; i++) {
    if (col < n) set_a(L, i, col, d[i]);
    else L->B[(size_t)i * nu + col - n] = d[i];
  }
  for (int i = 0; i < ny; i++) {
    if (col < n) L->C[(size_t)i * n + col] = d[n + i];
    else L->D[(size_t)i * nu + col - n] = d[n + i];
  }
}

/* The exact column col of [A B; C D] into d (the active states' rows, then
 * the outputs'); 1 when some entry is not a number (the compiler could not
 * tell it: a C method, a signal), 0 done, or a status. */
typedef struct Exact {
  const nrt_tangent *tan;
  nrt_tangent_ws w;
  double *dy, *du, *dydot, *dout;
} Exact;

static int exact_column(Exact *X, Eval *e, nrt_lin *L, int col, double *d) {
  int nall = L->nall, n = L->n, nu = L->nu, ny = L->ny;
  memset(X->dy, 0, sizeof *X->dy * (size_t)nall);
  memset(X->du, 0, sizeof *X->du * (size_t)nu * (size_t)L->nord);
  if (col < n) X->dy[e->state[col]] = 1; else X->du[col - n] = 1;   /* col - n >= nu: a derivative's seed */
  e->fevals++;
  int st = X->tan->fn(e->in, &X->w, e->y, e->ydot, X->dy, X->du, X->dydot, X->dout);
  if (st) return -st;
  int bad = 0;
  for (int i = 0; i < n; i++) bad |= !isfinite(d[i] = X->dydot[e->state[i]]);
  for (int i = 0; i < ny; i++) bad |= !isfinite(d[n + i] = X->dout[i]);
  return bad;
}

static int exact_open(Exact *X, const nrt_model *m, const nrt_lin *L) {
  const nrt_tangent *t = m->linear->tangent;
  X->tan = t;
  X->w = (nrt_tangent_ws){calloc((size_t)t->nt + 1, sizeof(double)), calloc((size_t)t->nlu + 1, sizeof(double)),
                          calloc((size_t)t->npiv + 1, sizeof(int)), 0};
  X->dy = calloc((size_t)L->nall + 1, sizeof(double));
  X->du = calloc((size_t)L->nu * (size_t)L->nord + 1, sizeof(double));
  X->dydot = calloc((size_t)L->nall + 1, sizeof(double)); X->dout = calloc((size_t)L->ny + 1, sizeof(double));
  return X->w.T && X->w.lu && X->w.piv && X->dy && X->du && X->dydot && X->dout ? 0 : NRT_ENOMEM;
}

static void exact_close(Exact *X) {
  free(X->w.T); free(X->w.lu); free(X->w.piv); free(X->dy); free(X->du); free(X->dydot); free(X->dout);
}

/* ---- the structure of [A; C] and its column groups ------------------------------
 * Which rows of [A; C] (0 .. n the states', n .. n + ny the outputs') a
 * state's column can move: A's by the model's structure (m->jac, or the
 * band), C's by the outputs' states (the tangent's odep tables).  Columns
 * that share no row are moved together, one evaluation for the group
 * (colgroups.c, Curtis–Powell–Reid), and each entry of the result belongs
 * to the one column of the group that holds its row. */
typedef struct Groups {
  nrt_sparsity S;              /* column q: the rows of cols[q] (S.colptr NULL: not known) */
  nrt_colgroups g;             /* in positions q of cols */
} Groups;

static void groups_free(Groups *G) {
  free((void *)G->S.colptr); free((void *)G->S.rowind);
  nrt_colgroups_free(&G->g);
  memset(G, 0, sizeof *G);
}

/* The rows of state y[s] in A, as active rows, appended at rows + k (or
 * counted when rows is NULL); returns the new k. */
static int a_rows(const nrt_model *m, const int *act, int nall, int s, int *rows, int k) {
  if (m->jac) {
    for (int q = m->jac->colptr[s]; q < m->jac->colptr[s + 1]; q++) {
      int i = act[m->jac->rowind[q]];
      if (i >= 0) { if (rows) rows[k] = i; k++; }
    }
    return k;
  }
  for (int r = s - m->band_mu; r <= s + m->band_ml; r++) {
    int i = r >= 0 && r < nall ? act[r] : -1;
    if (i >= 0) { if (rows) rows[k] = i; k++; }
  }
  return k;
}

/* G->S for the columns cols[0 .. nc) (active states) and their groups;
 * G->S.colptr stays NULL when the structure is not known (no band, no
 * m->jac, or outputs whose states are not known). */
static int make_groups(const nrt_lin *L, const nrt_model *m, const int *cols, int nc, Groups *G) {
  const nrt_tangent *t = m->linear->tangent;
  int n = L->n, ny = L->ny, nall = L->nall, st = NRT_ENOMEM;
  memset(G, 0, sizeof *G);
  if (!(m->jac || m->band) || (ny && !(t && t->odep_start)) || nc == 0) return NRT_OK;
  int *act = malloc(sizeof *act * ((size_t)nall + 1)), *nout = calloc((size_t)nall + 1, sizeof *nout);
  int *first = calloc((size_t)nall + 2, sizeof *first);
  int *outs_of = malloc(sizeof *outs_of * ((size_t)(ny ? t->odep_start[ny] : 0) + 1));
  int *colptr = malloc(sizeof *colptr * ((size_t)nc + 1)), *rowind = NULL;
  if (!act || !nout || !first || !outs_of || !colptr) goto out;
  for (int s = 0; s < nall; s++) act[s] = -1;
  for (int i = 0; i < n; i++) act[L->state[i]] = i;
  for (int o = 0; o < ny; o++)   /* per state: the outputs that read it, by a counting sort */
    for (int k = t->odep_start[o]; k < t->odep_start[o + 1]; k++) nout[t->odep[k]]++;
  for (int s = 0; s < nall; s++) first[s + 1] = first[s] + nout[s], nout[s] = 0;
  for (int o = 0; o < ny; o++)
    for (int k = t->odep_start[o]; k < t->odep_start[o + 1]; k++) { int s = t->odep[k]; outs_of[first[s] + nout[s]++] = o; }
  long nnz = 0;
  for (int q = 0; q < nc; q++) {
    int s = L->state[cols[q]];
    nnz += a_rows(m, act, nall, s, NULL, 0) + nout[s];
  }
  if (!(rowind = malloc(sizeof *rowind * ((size_t)nnz + 1)))) goto out;
  int k = 0;
  for (int q = 0; q < nc; q++) {
    int s = L->state[cols[q]];
    colptr[q] = k;
    k = a_rows(m, act, nall, s, rowind, k);
    for (int r = 0; r < nout[s]; r++) rowind[k++] = n + outs_of[first[s] + r];
  }
  colptr[nc] = k;
  G->S = (nrt_sparsity){nc, k, colptr, rowind};
  colptr = rowind = NULL;
  st = nrt_colgroups_rows(&G->S, n + ny, &G->g);
out:
  free(act); free(nout); free(first); free(outs_of); free(colptr); free(rowind);
  if (st) groups_free(G);
  return st;
}

/* Entry (i, col) of [A B; C D], i < n a state's row, else output i - n's. */
static void set_entry(nrt_lin *L, int i, int col, double v) {
  int n = L->n, nu = L->nu;
  if (i < n) { if (col < n) set_a(L, i, col, v); else L->B[(size_t)i * nu + col - n] = v; }
  else if (col < n) L->C[(size_t)(i - n) * n + col] = v;
  else L->D[(size_t)(i - n) * nu + col - n] = v;
}

/* The exact state columns in groups (from NRT_LIN_GROUPS states, the
 * structure known): one pass of the tangent for a group, seeded by all its
 * columns; a group with a NaN is left to the columns one by one.  Fills
 * done[j] for the columns it formed; returns the passes (0: none). */
static int grouped_columns(nrt_lin *L, Eval *e, Exact *X, char *done, int *st) {
  const nrt_tangent *t = X->tan;
  int n = L->n, ny = L->ny, passes = 0;
  if (n < NRT_LIN_GROUPS) return 0;
  int *cols = malloc(sizeof *cols * ((size_t)n + 1));
  Groups G = {0};
  if (!cols) { *st = NRT_ENOMEM; return 0; }
  for (int j = 0; j < n; j++) cols[j] = j;
  if ((*st = make_groups(L, e->m, cols, n, &G)) || !G.S.colptr || G.g.ngroups * 4 > n) goto out;   /* else hardly fewer passes */
  for (int c = 0; c < G.g.ngroups && !*st; c++) {
    memset(X->dy, 0, sizeof *X->dy * (size_t)L->nall);
    memset(X->du, 0, sizeof *X->du * (size_t)L->nu * (size_t)L->nord);
    for (int q = G.g.start[c]; q < G.g.start[c + 1]; q++) X->dy[e->state[G.g.cols[q]]] = 1;
    e->fevals++;
    passes++;
    int s = t->fn(e->in, &X->w, e->y, e->ydot, X->dy, X->du, X->dydot, X->dout);
    if (s) { *st = s; break; }
    bool bad = false;
    for (int i = 0; i < n && !bad; i++) bad = !isfinite(X->dydot[e->state[i]]);
    for (int i = 0; i < ny && !bad; i++) bad = !isfinite(X->dout[i]);
    if (bad) continue;
    for (int q = G.g.start[c]; q < G.g.start[c + 1]; q++) {
      int j = G.g.cols[q];
      for (int k = G.S.colptr[j]; k < G.S.colptr[j + 1]; k++) {
        int i = G.S.rowind[k];
        set_entry(L, i, j, i < n ? X->dydot[e->state[i]] : X->dout[i - n]);
      }
      done[j] = 1;
      L->nexact++;
    }
  }
out:
  groups_free(&G);
  free(cols);
  return passes;
}

/* ---- the differences ----------------------------------------------------------
 * F(v) = (ydot of the active states, outputs); a group's columns (a
 * state's col < n, an input's col >= n) are moved together, each by its
 * own step, and each row of F belongs to the one column of the group that
 * can move it (owner; every row when the structure is not known: a group
 * of one). */
typedef struct Diff {
  Eval *e;
  double *u;                   /* the inputs' values */
  int ny;
  double *fp, *fm, *d1, *d2, *out, *r, *prev, *best_d;   /* per row */
  int *owner;                  /* per row: its column's position in the group, or -1 */
  double *x, *h, *best, *rel, *colmax;                   /* per column of the group */
  char *better;
  int bad_col, bad_row;        /* NRT_ENAN: the column (and row, or -1) that is not a number */
} Diff;

/* F at the group's coordinates x + s h */
static int eval_group(Diff *D, const int *cols, int gn, double s, double *F) {
  Eval *e = D->e;
  int n = e->n, inputs = 0, st = 0;
  for (int q = 0; q < gn; q++) {
    double v = D->x[q] + s * D->h[q];
    if (cols[q] < n) e->y[e->state[cols[q]]] = v;
    else { D->u[cols[q] - n] = v; inputs = 1; }
  }
  if (inputs) st = set_inputs(e, D->u);
  if (!st) st = eval_model(e, D->out);
  for (int q = 0; q < gn; q++) {
    if (cols[q] < n) e->y[e->state[cols[q]]] = D->x[q];
    else D->u[cols[q] - n] = D->x[q];
  }
  if (inputs) { int s2 = set_inputs(e, D->u); if (!st) st = s2; }
  if (st) return st;
  for (int i = 0; i < n; i++) F[i] = e->ydot[e->state[i]];
  memcpy(F + n, D->out, sizeof *F * (size_t)D->ny);
  return 0;
}

/* d = (F(x + s h) - F(x - s h)) / (2 s h), each row by its column's step */
static int central(Diff *D, const int *cols, int gn, double s, double *d) {
  int m = D->e->n + D->ny, st = eval_group(D, cols, gn, s, D->fp);
  if (!st) st = eval_group(D, cols, gn, -s, D->fm);
  for (int i = 0; i < m && !st; i++)
    if (D->owner[i] >= 0) d[i] = (D->fp[i] - D->fm[i]) / (2 * s * D->h[D->owner[i]]);
  return st;
}

/* Richardson: R(h) = (4 D(h/2) - D(h)) / 3, error O(h^4).  Step control
 * (after Ridders), every column of the group on its own: R for steps
 * h = 1e-2, 1e-2/4, ... 1e-2/4^5 times the coordinate's magnitude
 * (absolute for a coordinate at zero); the error of the column's R(h) is
 * estimated by its distance from the previous, larger step's, entry by
 * entry of its rows relative to the entry (entries below 1e-10 of the
 * column's largest count as zero), and the step whose estimate is smallest
 * is the column's.  Too small a step drowns in rounding (the terms of a
 * derivative at rest cancel: the noise is eps times the terms over h), too
 * large a one in curvature; the estimates fall, then rise again, where the
 * two meet.  The group stops when every column's estimate is below 1e-14.
 * Writes the columns into L; the largest estimate into *relerr. */
static int group_diff(Diff *D, nrt_lin *L, const int *cols, int gn, double *relerr) {
  Eval *e = D->e;
  int n = e->n, m = n + D->ny, st = 0;
  for (int q = 0; q < gn; q++) {
    D->x[q] = cols[q] < n ? e->y[e->state[cols[q]]] : D->u[cols[q] - n];
    D->h[q] = 1e-2 * (D->x[q] != 0 ? fabs(D->x[q]) : 1);
    D->best[q] = INFINITY;
  }
  for (int k = 0; k < 6 && !st; k++) {
    st = central(D, cols, gn, 1, D->d1);
    if (!st) st = central(D, cols, gn, 0.5, D->d2);
    if (st) break;
    for (int q = 0; q < gn; q++) D->colmax[q] = D->rel[q] = 0;
    for (int i = 0; i < m; i++) {
      int q = D->owner[i];
      if (q < 0) continue;
      D->r[i] = (4 * D->d2[i] - D->d1[i]) / 3;
      D->colmax[q] = fmax(D->colmax[q], fabs(D->r[i]));
    }
    bool settled = k > 0;
    for (int i = 0; i < m && k > 0; i++) {
      int q = D->owner[i];
      if (q >= 0 && !isfinite(D->r[i])) D->rel[q] = INFINITY;   /* a step with a NaN is no column's */
      else if (q >= 0 && fabs(D->r[i]) > 1e-10 * D->colmax[q])
        D->rel[q] = fmax(D->rel[q], fabs(D->r[i] - D->prev[i]) / fabs(D->r[i]));
    }
    for (int q = 0; q < gn; q++) {
      D->better[q] = k == 0 || (isfinite(D->rel[q]) && D->rel[q] < D->best[q]);
      if (k > 0 && D->better[q]) D->best[q] = D->rel[q];
      settled = settled && D->best[q] <= 1e-14;
    }
    for (int i = 0; i < m; i++) {
      int q = D->owner[i];
      if (q < 0) continue;
      if (D->better[q]) D->best_d[i] = D->r[i];
      D->prev[i] = D->r[i];
    }
    if (settled) break;
    for (int q = 0; q < gn; q++) D->h[q] /= 4;
  }
  for (int i = 0; i < m && !st; i++)   /* an entry not a number at every step: no derivative there */
    if (D->owner[i] >= 0 && !isfinite(D->best_d[i])) { st = NRT_ENAN; D->bad_col = cols[D->owner[i]]; D->bad_row = i; }
  for (int q = 0; q < gn && !st; q++)
    if (!isfinite(D->best[q])) { st = NRT_ENAN; D->bad_col = cols[q]; D->bad_row = -1; }
  for (int i = 0; i < m && !st; i++)
    if (D->owner[i] >= 0) set_entry(L, i, cols[D->owner[i]], D->best_d[i]);
  for (int q = 0; q < gn && !st; q++) *relerr = fmax(*relerr, D->best[q]);
  return st;
}

/* The owner of every row that a group's columns move (Gr: the structure of
 * need[]; a column without it, or an input's, moves every row), or -1. */
static void own_rows(Diff *D, const Groups *Gr, const int *pos, int gn, int m, int clear) {
  for (int q = 0; q < gn; q++) {
    if (Gr->S.colptr && pos[q] >= 0) {
      for (int k = Gr->S.colptr[pos[q]]; k < Gr->S.colptr[pos[q] + 1]; k++) D->owner[Gr->S.rowind[k]] = clear ? -1 : q;
    } else {
      for (int i = 0; i < m; i++) D->owner[i] = clear ? -1 : q;
    }
  }
}

/* The differences of a column gave no number at any step (a square root
 * at 0, a power at the edge of its domain): the model has no derivative
 * there, and a NaN in A would be a silent wrong answer. */
static void not_a_number(const nrt_lin *L, const Eval *e, const Diff *D, int exact, nrt_err *err) {
  const nrt_linear *lin = e->lin;
  int n = L->n, c = D->bad_col, i = D->bad_row;
  const char *col = c < n ? lin->state_names[L->state[c]] : lin->input_names[c - n];
  double at = c < n ? e->y[L->state[c]] : L->u0[c - n];
  char row[300] = "";
  if (i >= 0 && i < n) snprintf(row, sizeof row, "der(%.200s)", lin->state_names[L->state[i]]);
  else if (i >= n) snprintf(row, sizeof row, "%.200s", e->m->out_names[i - n]);
  nrt_fail(err, NRT_ENAN, NAN, "the linear model has no derivative %s%s%sby %s at the operating point (%s = %.6g): its "
           "differences are not a number at any step (from 1e-2 of its magnitude down)%s; a square root or a power at "
           "the edge of its domain? move the operating point (the given or the start values)",
           i >= 0 ? "of " : "", row, i >= 0 ? " " : "", col, col, at, exact ? ", nor is the compiler's derivative" : "");
}

/* Every column of [A B; C D]: exactly where the compiler formed the
 * derivatives (exact), else by differences, the states' columns that share
 * no row in groups, an input's column alone. */
static int differences(nrt_lin *L, Eval *e, int exact, nrt_err *err) {
  int n = L->n, ny = L->ny, nu = L->nu, m = n + ny;
  Diff D = {.e = e, .u = L->u0, .ny = ny};
  Exact X = {0};
  Groups G = {0};
  size_t rows = (size_t)m + 1, cols = (size_t)(n + nu) + 1;
  double **rowv[] = {&D.fp, &D.fm, &D.d1, &D.d2, &D.out, &D.r, &D.prev, &D.best_d};
  double **colv[] = {&D.x, &D.h, &D.best, &D.rel, &D.colmax};
  int st = 0;
  for (size_t k = 0; k < sizeof rowv / sizeof *rowv; k++) if (!(*rowv[k] = malloc(sizeof(double) * rows))) st = NRT_ENOMEM;
  for (size_t k = 0; k < sizeof colv / sizeof *colv; k++) if (!(*colv[k] = malloc(sizeof(double) * cols))) st = NRT_ENOMEM;
  double *d = malloc(sizeof(double) * rows);
  int *need = malloc(sizeof(int) * cols), *gcols = malloc(sizeof(int) * cols), *pos = malloc(sizeof(int) * cols);
  D.owner = malloc(sizeof(int) * rows);
  D.better = malloc(cols);
  char *done = calloc(cols, 1);
  if (!d || !need || !gcols || !pos || !D.owner || !D.better || !done) st = NRT_ENOMEM;
  if (!st && exact) st = exact_open(&X, e->m, L);
  if (!st && exact) L->groups = grouped_columns(L, e, &X, done, &st);
  int nneed = 0, nstate = 0;   /* the columns by differences: nstate states, then the inputs */
  for (int col = 0; col < n + nu && !st; col++) {
    if (done[col]) continue;
    if (exact) {
      int r = exact_column(&X, e, L, col, d);
      if (r < 0) { st = -r; break; }
      if (r == 0) { L->nexact++; set_column(L, col, d); continue; }
    }
    need[nneed++] = col;
    nstate += col < n;
  }
  if (!st) st = make_groups(L, e->m, need, nstate, &G);
  int ngr = G.S.colptr ? G.g.ngroups : nstate;
  for (int i = 0; i < m && !st; i++) D.owner[i] = -1;
  for (int c = 0; c < ngr + nneed - nstate && !st; c++) {
    int gn = 0;
    if (c < ngr && G.S.colptr) {
      for (int q = G.g.start[c]; q < G.g.start[c + 1]; q++, gn++) gcols[gn] = need[pos[gn] = G.g.cols[q]];
    } else {
      gcols[gn++] = need[c < ngr ? c : nstate + c - ngr];
      pos[0] = -1;
    }
    own_rows(&D, &G, pos, gn, m, 0);
    st = group_diff(&D, L, gcols, gn, &L->fd_err);
    if (st == NRT_ENAN && !err->msg[0] && !e->in->err.msg[0]) not_a_number(L, e, &D, exact, err);
    own_rows(&D, &G, pos, gn, m, 1);
    L->fd_groups++;
  }
  /* the inputs' time derivatives: exactly, or not at all (differences of
   * the input's parameter cannot move them: the plan made them 0) */
  int nd = (L->nord - 1) * nu;
  for (int c = 0; c < nd && !st; c++) {
    int r = exact_column(&X, e, L, n + nu + c, d);
    if (r < 0) { st = -r; break; }
    if (r > 0) {
      st = nrt_fail(err, NRT_EARG, NAN, "the time derivatives of the input %s enter the model (%.300s), and the "
                    "compiler could not differentiate what they move (%.300s): its response cannot be formed",
                    e->lin->input_names[c % nu], e->lin->tangent->orders, e->lin->tangent->note ? e->lin->tangent->note : "");
      break;
    }
    for (int i = 0; i < n; i++) L->Bd[(size_t)i * nd + c] = d[i];
    for (int i = 0; i < ny; i++) L->Dd[(size_t)i * nd + c] = d[n + i];
  }
  if (st == NRT_ENOMEM) nrt_fail(err, st, NAN, "out of memory (the linear model's columns)");
  if (exact) exact_close(&X);
  groups_free(&G);
  for (size_t k = 0; k < sizeof rowv / sizeof *rowv; k++) free(*rowv[k]);
  for (size_t k = 0; k < sizeof colv / sizeof *colv; k++) free(*colv[k]);
  free(d); free(need); free(gcols); free(pos); free(D.owner); free(D.better); free(done);
  return st;
}

/* Newton names the state it failed at (op_name): the one to start nearer. */
static void name_state(nrt_err *err, nrt_inst *in, const nrt_linear *lin, int named, int drifts) {
  char why[sizeof err->msg];
  snprintf(why, sizeof why, "%s", err->msg[0] ? err->msg : in->err.msg);
  if (named >= 0 && lin->state_names && drifts)   /* a start value cannot help: say what would */
    snprintf(err->msg, sizeof err->msg, "no operating point (every derivative zero) from the start values: "
             "%.500s; and least squares with %s free found no point either: %s moves at rest, nothing holds it "
             "(as a cylinder whose closed valve leaks creeps); linearise where something holds it (a position "
             "loop, an end stop)", why, lin->state_names[named], lin->state_names[named]);
  else if (named >= 0 && lin->state_names)
    snprintf(err->msg, sizeof err->msg, "no operating point (every derivative zero) from the start values: "
             "%.600s; give %s a start value near the answer", why, lin->state_names[named]);
  else
    snprintf(err->msg, sizeof err->msg, "no operating point (every derivative zero) from the start values: %.700s", why);
}

int nrt_lin_form(const nrt_model *m, nrt_inst *in, nrt_lin *L, nrt_err *err) {
  return nrt_lin_form_by(m, in, L, 1, err);
}

int nrt_lin_form_by(const nrt_model *m, nrt_inst *in, nrt_lin *L, int exact, nrt_err *err) {
  const nrt_linear *lin = m->linear;
  int nall = m->nstates;
  memset(L, 0, sizeof *L);
  L->nu = lin->ninputs; L->ny = m->nout; L->nall = nall;
  L->n = nall;   /* sized for all; fewer when some are held */
  L->nord = lin->tangent ? lin->tangent->nord : 1;
  if (L->nord > 1 && !exact)
    return nrt_fail(err, NRT_EARG, NAN, "the inputs' time derivatives enter the model (%.300s): differences of the "
                    "inputs cannot move them (the plan holds a given number's derivatives at 0); run without "
                    "--differences", lin->tangent->orders);
  double *ydot = calloc((size_t)nall + 1, sizeof *ydot);
  int *held = calloc((size_t)nall + 1, sizeof *held);
  if (alloc_lin(L, nall, m) || !ydot || !held) {
    free(ydot); free(held); nrt_lin_free(L);
    return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (a linear model of %d states)", nall);
  }
  Eval e = {.m = m, .in = in, .lin = lin, .t0 = m->t0, .y = L->x0, .ydot = ydot, .state = L->state, .named = -1};
  int st = m->start ? m->start(in, L->x0) : 0;
  for (int k = 0; k < L->nu; k++) L->u0[k] = in->p[lin->input_param[k]];
  /* loops re-solved at each perturbed point: far below the differences' error */
  nrt_solver_opts keep = in->solver;
  in->solver.rtol = 1e-15;
  in->solver.atol = 1e-300;
  in->solver.maxit = 100;
  if (!st && lin->at == NRT_STEADY) {
    e.n = 0;
    st = find_held(&e, nall, held);
  }
  L->n = 0;
  for (int i = 0; i < nall; i++)
    if (!held[i]) L->state[L->n++] = i;
  if (!st && L->Ab && L->n != nall)   /* held states would shift the band */
    st = nrt_fail(err, NRT_EARG, NAN, "at = steady holds %d of the %d states, and a band model of more than %d "
                  "states is linearised whole: use at = static", nall - L->n, nall, NRT_LIN_DENSE);
  e.n = L->n;
  if (!st) {
    st = solve_point(&e, m, err);
    if (st) name_state(err, in, lin, e.named, e.drifts);
  }
  if (st && !err->msg[0]) snprintf(err->msg, sizeof err->msg, "%s", in->err.msg);
  if (!st) {
    m->output(in, L->y0);
    st = differences(L, &e, exact && lin->tangent, err);
    if (st && !err->msg[0]) snprintf(err->msg, sizeof err->msg, "%s", in->err.msg);
  }
  if (!st) st = set_inputs(&e, L->u0);
  if (!st) st = eval_model(&e, NULL);   /* v at the operating point again */
  in->solver = keep;
  L->fevals = e.fevals;
  free(ydot); free(held);
  if (st) { if (!err->status) err->status = st; nrt_lin_free(L); }
  return st;
}

/* A balanced and reduced: D^-1 A D = Q H Q^T, so (jwI - A)^-1 B =
 * D Q (jwI - H)^-1 Q^T D^-1 B: Bh = Q^T D^-1 B, Ch = C D Q, and Qh keeps
 * D Q for the states' response. */
int nrt_lin_hessenberg(nrt_lin *L, nrt_err *err) {
  size_t n = (size_t)L->n, nu = (size_t)L->nu, ny = (size_t)L->ny, nd = L->nord > 1 ? (size_t)(L->nord - 1) * nu : 0;
  if (!L->A || L->Hh) return NRT_OK;
  L->Hh = malloc(sizeof *L->Hh * (n * n + 1)); L->Qh = malloc(sizeof *L->Qh * (n * n + 1));
  L->Bh = calloc(n * nu + 1, sizeof *L->Bh); L->Ch = calloc(ny * n + 1, sizeof *L->Ch);
  L->Bdh = nd ? calloc(n * nd + 1, sizeof *L->Bdh) : NULL;
  double *d = malloc(sizeof *d * (n + 1));
  int st = L->Hh && L->Qh && L->Bh && L->Ch && d && (!nd || L->Bdh)
               ? nrt_hessenberg(L->n, L->A, L->Hh, L->Qh, d, err)
               : nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (Hessenberg form)");
  for (size_t i = 0; i < n && !st; i++)   /* Bh = Q^T D^-1 B, Bdh = Q^T D^-1 Bd */
    for (size_t k = 0; k < n; k++) {
      double q = L->Qh[k * n + i] / d[k];
      for (size_t c = 0; c < nu; c++) L->Bh[i * nu + c] += q * L->B[k * nu + c];
      for (size_t c = 0; c < nd; c++) L->Bdh[i * nd + c] += q * L->Bd[k * nd + c];
    }
  for (size_t k = 0; k < n && !st; k++)   /* Qh = D Q */
    for (size_t j = 0; j < n; j++) L->Qh[k * n + j] *= d[k];
  for (size_t i = 0; i < ny && !st; i++)  /* Ch = C D Q */
    for (size_t k = 0; k < n; k++)
      for (size_t j = 0; j < n; j++) L->Ch[i * n + j] += L->C[i * n + k] * L->Qh[k * n + j];
  free(d);
  if (st) {
    free(L->Hh); free(L->Qh); free(L->Bh); free(L->Ch); free(L->Bdh);
    L->Hh = L->Qh = L->Bh = L->Ch = L->Bdh = NULL;
  }
  return st;
}

/* ---- poles ---------------------------------------------------------------------------- */
typedef struct Pole { double re, im, fn, zeta; int k; } Pole;

static int pole_order(const void *a, const void *b) {
  const Pole *p = a, *q = b;
  double mp = hypot(p->re, p->im), mq = hypot(q->re, q->im);
  if (mp != mq) return mp < mq ? -1 : 1;
  if (p->re != q->re) return p->re < q->re ? -1 : 1;
  return p->im > q->im ? -1 : p->im < q->im ? 1 : 0;   /* positive imaginary part first */
}

static Pole make_pole(double re, double im, int k) {
  double mag = hypot(re, im);
  return (Pole){re, im, mag / (2 * M_PI), mag > 0 ? -re / mag : NAN, k};
}

/* "valve.x" → "valve"; a state of the root class → "(root)". */
static void subsystem(const char *name, char *buf, size_t size) {
  size_t n = strcspn(name, ".[");
  if (name[n] == '\0') n = 0;
  snprintf(buf, size, "%.*s", n ? (int)n : 6, n ? name : "(root)");
}

/* Participation of state i in eigenvalue k: |w_i v_i|, normalised to sum 1;
 * summed per subsystem, the ones above 10 % named, largest first. */
static void participation(const nrt_lin *L, const nrt_linear *lin, const double *re, const double *im,
                          const double *vl, const double *vr, int k, char *buf, size_t size) {
  /* dgeev: a pair's positive imaginary part first, its vectors in columns
   * k (real part) and k + 1 (imaginary); |w_i v_i| is the same for both */
  int n = L->n, kk = im[k] < 0 && k > 0 ? k - 1 : k;
  int pair = im[kk] != 0 && kk + 1 < n;
  (void)re;
  double *p = calloc((size_t)n + 1, sizeof *p), sum = 0;
  if (!p) { snprintf(buf, size, "?"); return; }
  for (int i = 0; i < n; i++) {
    double vr_ = vr[(size_t)kk * n + i], vi = pair ? vr[(size_t)(kk + 1) * n + i] : 0;
    double wr = vl[(size_t)kk * n + i], wi = pair ? vl[(size_t)(kk + 1) * n + i] : 0;
    p[i] = hypot(wr * vr_ + wi * vi, wr * vi - wi * vr_);   /* |conj(w) v| */
    sum += p[i];
  }
  buf[0] = '\0';
  size_t used = 0;
  char names[8][64]; double share[8]; int ns = 0;
  for (int i = 0; i < n && sum > 0; i++) {
    char s[64];
    subsystem(lin->state_names[L->state[i]], s, sizeof s);
    int g = 0;
    while (g < ns && strcmp(names[g], s) != 0) g++;
    if (g == ns && ns < 8) { snprintf(names[ns], sizeof names[ns], "%s", s); share[ns++] = 0; }
    if (g < ns) share[g] += p[i] / sum;
  }
  int top = 0;   /* and the one state that takes the largest part */
  for (int i = 1; i < n; i++) if (p[i] > p[top]) top = i;
  for (int pass = 0; pass < ns; pass++) {
    int best = -1;
    for (int g = 0; g < ns; g++)
      if (share[g] >= 0.1 && (best < 0 || share[g] > share[best])) best = g;
    if (best < 0) break;
    used += (size_t)snprintf(buf + used, used < size ? size - used : 0, "%s%s %.2f", used ? ", " : "", names[best],
                             share[best]);
    share[best] = -1;
    if (used >= size) break;
  }
  if (sum > 0 && used < size)
    snprintf(buf + used, size - used, "; most: %s %.2f", lin->state_names[L->state[top]], p[top] / sum);
  free(p);
}

/* How [A B; C D] was formed, in words. */
static void formed_by(const nrt_model *m, const nrt_lin *L, char *buf, size_t size) {
  int cols = L->n + L->nu, nfd = cols - L->nexact;
  const nrt_tangent *t = m->linear->tangent;
  char groups[64] = "";
  if (L->fd_groups < nfd) snprintf(groups, sizeof groups, "in %d groups, ", L->fd_groups);
  if (L->nexact == cols && L->groups)
    snprintf(buf, size, "exact: the compiler's derivatives, the states' %d columns in %d groups", L->n, L->groups);
  else if (L->nexact == cols) snprintf(buf, size, "exact: the compiler's derivatives");
  else if (L->nexact == 0 && groups[0])
    snprintf(buf, size, "by central differences, the %d columns in %d groups (no two columns of a group share a "
             "row), estimated relative error %.1e", cols, L->fd_groups, L->fd_err);
  else if (L->nexact == 0) snprintf(buf, size, "by central differences, estimated relative error %.1e", L->fd_err);
  else
    snprintf(buf, size, "%d of %d columns exact, the others by central differences (%sestimated relative error %.1e): %.300s",
             L->nexact, cols, groups, L->fd_err, t && t->note ? t->note : "");
}

/* The poles in a study's row (study.c): the rightmost pole's real part
 * and natural frequency, the smallest damping ratio and its pole's
 * frequency, how many poles are in the right half-plane and how many at
 * the origin (within LAPACK's error bound, as the poles' table says; they
 * count in neither of the first four). */
int nrt_lin_pole_row(const nrt_lin *L, double *row, nrt_err *err) {
  int n = L->n;
  if (!L->A)
    return nrt_fail(err, NRT_EARG, NAN, "the poles of %d states need the dense matrix: a study's point takes at most %d",
                    n, NRT_LIN_DENSE);
  double *re = calloc((size_t)n + 1, sizeof *re), *im = calloc((size_t)n + 1, sizeof *im);
  double *bound = calloc((size_t)n + 1, sizeof *bound);
  double *vl = calloc((size_t)n * n + 1, sizeof *vl), *vr = calloc((size_t)n * n + 1, sizeof *vr);
  int st = re && im && bound && vl && vr ? nrt_eigen_bounds(n, L->A, re, im, vl, vr, bound, err)
                                         : nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (poles of %d states)", n);
  double re_max = -INFINITY, fn_re = 0, zeta_min = INFINITY, fn_zeta = 0;
  int unstable = 0, origin = 0;
  for (int k = 0; k < n && !st; k++) {
    Pole p = make_pole(re[k], im[k], k);
    if (hypot(re[k], im[k]) <= bound[k]) { origin++; continue; }
    if (p.re > re_max) { re_max = p.re; fn_re = p.fn; }
    if (p.zeta < zeta_min) { zeta_min = p.zeta; fn_zeta = p.fn; }
    unstable += p.re > 0;
  }
  if (!st && re_max == -INFINITY) { re_max = 0; zeta_min = 0; }   /* every pole at the origin */
  double out[NRT_POLE_COLS] = {re_max, fn_re, zeta_min, fn_zeta, unstable, origin};
  if (!st) memcpy(row, out, sizeof out);
  free(re); free(im); free(bound); free(vl); free(vr);
  return st;
}

static int write_poles(const nrt_model *m, const nrt_lin *L, const nrt_linear_args *args, nrt_err *err) {
  int n = L->n;
  if (!L->A)
    return nrt_fail(err, NRT_EARG, NAN, "the poles of %d states need the dense matrix (LAPACK dgeev, %d^2 doubles): "
                    "a linear task takes at most %d states; a frequency task takes a band model of any size", n, n,
                    NRT_LIN_DENSE);
  double *re = calloc((size_t)n + 1, sizeof *re), *im = calloc((size_t)n + 1, sizeof *im);
  int with_vectors = n <= 2000;   /* participation: both eigenvector sets, O(n^2) memory */
  double *vl = with_vectors ? calloc((size_t)n * n + 1, sizeof *vl) : NULL;
  double *vr = with_vectors ? calloc((size_t)n * n + 1, sizeof *vr) : NULL;
  Pole *poles = calloc((size_t)n + 1, sizeof *poles);
  double *bound = calloc((size_t)n + 1, sizeof *bound);
  if (!re || !im || !poles || !bound || (with_vectors && (!vl || !vr))) {
    free(re); free(im); free(vl); free(vr); free(poles); free(bound);
    return nrt_fail(err, NRT_ENOMEM, NAN, "out of memory (poles of %d states)", n);
  }
  int st = with_vectors ? nrt_eigen_bounds(n, L->A, re, im, vl, vr, bound, err) : nrt_eigen(n, L->A, re, im, vl, vr, err);
  for (int k = 0; k < n && !st; k++) poles[k] = make_pole(re[k], im[k], k);
  if (!st) qsort(poles, (size_t)n, sizeof *poles, pole_order);
  static const char *const names[] = {"re", "im", "fn", "zeta"};
  nrt_csv *csv = st ? NULL : nrt_csv_open(args->out_path, 4, names, err);
  if (!st && !csv) st = err->status ? err->status : NRT_EIO;
  for (int k = 0; k < n && !st; k++) {
    double row[4] = {poles[k].re, poles[k].im, poles[k].fn, poles[k].zeta};
    if (nrt_csv_row(csv, row)) st = nrt_fail(err, NRT_EIO, NAN, "cannot write the poles");
  }
  nrt_csv_close(csv);
  /* the table in words, on standard error */
  if (!st) {
    FILE *f = stderr;
    char how[512];
    formed_by(m, L, how, sizeof how);
    fprintf(f, "%s: %d pole%s at the operating point (A, B, C, D %s)\n", m->task, n, n == 1 ? "" : "s", how);
    fprintf(f, "  %-13s %-13s %-12s %-9s %s\n", "re [1/s]", "im [rad/s]", "fn [Hz]", "zeta", "participation");
    double slow = INFINITY, fastre = 0, fast = 0;
    int unstable = 0, origin = 0;
    for (int k = 0; k < n; k++) {
      char part[256] = "";
      if (with_vectors) participation(L, m->linear, re, im, vl, vr, poles[k].k, part, sizeof part);
      fprintf(f, "  %-13.6g %-13.6g %-12.6g %-9.4g %s\n", poles[k].re, poles[k].im, poles[k].fn, poles[k].zeta, part);
      double a = fabs(poles[k].re), mag = hypot(poles[k].re, poles[k].im);
      /* a pole no farther from the origin than its error bound is zero as far as
         the arithmetic can tell: an integrator, or a line of operating points */
      if (with_vectors && mag <= bound[poles[k].k]) { origin++; continue; }
      if (poles[k].re < 0) { slow = fmin(slow, a); fastre = fmax(fastre, a); }
      if (poles[k].re > 0) unstable++;
      fast = fmax(fast, mag);
    }
    if (origin)
      fprintf(f, "  %d pole%s at the origin (zero within LAPACK's error bound): the model integrates there, or its "
              "operating point is not unique (a line of them along the states named)\n", origin, origin > 1 ? "s" : "");
    if (unstable) fprintf(f, "  UNSTABLE: %d pole%s in the right half-plane\n", unstable, unstable > 1 ? "s" : "");
    if (isfinite(slow) && slow > 0)
      fprintf(f, "  stiffness ratio %.4g (|re| from %.4g to %.4g 1/s)\n", fastre / slow, slow, fastre);
    if (fast > 0)
      fprintf(f, "  fastest mode |lambda| = %.6g 1/s (%.6g Hz); RK4 step for 100 points per period: %.4g s\n", fast,
              fast / (2 * M_PI), 2 * M_PI / fast / 100);
  }
  free(re); free(im); free(vl); free(vr); free(poles); free(bound);
  return st;
}

/* ---- the matrices, in Matrix Market ---------------------------------------------------
 * One dense array, [A B; C D] ((n + ny) x (n + nu)), column by column, with
 * comments naming the blocks, states, inputs and outputs (scipy.io.mmread
 * reads it; slice it at n). */
static int write_matrices(const nrt_model *m, const nrt_lin *L, const char *path, nrt_err *err) {
  if (!L->A)
    return nrt_fail(err, NRT_EARG, NAN, "--matrices writes dense arrays: at most %d states (this model has %d)",
                    NRT_LIN_DENSE, L->n);
  FILE *f = fopen(path, "w");
  if (!f) return nrt_fail(err, NRT_EIO, NAN, "cannot write '%s'", path);
  int n = L->n, nu = L->nu, ny = L->ny, nd = (L->nord - 1) * nu;
  fprintf(f, "%%%%MatrixMarket matrix array real general\n");
  fprintf(f, "%% nutc %s: the linear model dx = A x + B u, y = C x + D u at the operating point,\n", m->task);
  fprintf(f, "%% as one matrix [A B; C D]: rows %d states then %d outputs, columns %d states then %d inputs\n", n, ny, n, nu);
  if (nd)
    fprintf(f, "%% then %d columns [B_r; D_r] of the inputs' time derivatives (r = 1 .. %d): dx = A x + B u + sum B_r "
               "d^r u/dt^r, the same for y\n", nd, L->nord - 1);
  fprintf(f, "%% states:");
  for (int i = 0; i < n; i++) fprintf(f, " %s", m->linear->state_names[L->state[i]]);
  fprintf(f, "\n%% inputs:");
  for (int k = 0; k < nu; k++) fprintf(f, " %s", m->linear->input_names[k]);
  for (int c = 0; c < nd; c++) fprintf(f, " d^%d(%s)/dt^%d", c / nu + 1, m->linear->input_names[c % nu], c / nu + 1);
  fprintf(f, "\n%% outputs:");
  for (int i = 0; i < ny; i++) fprintf(f, " %s", m->out_names[i]);
  fprintf(f, "\n%% operating point x0:");
  char num[NRT_FMT_MAX];
  for (int i = 0; i < n; i++) { nrt_fmt_g17(L->x0[L->state[i]], num); fprintf(f, " %s", num); }
  fprintf(f, "\n%d %d\n", n + ny, n + nu + nd);
  for (int j = 0; j < n + nu + nd; j++)
    for (int i = 0; i < n + ny; i++) {
      double v = j >= n + nu ? (i < n ? L->Bd[(size_t)i * nd + j - n - nu] : L->Dd[(size_t)(i - n) * nd + j - n - nu])
                 : i < n ? (j < n ? L->A[(size_t)i * n + j] : L->B[(size_t)i * nu + j - n])
                         : (j < n ? L->C[(size_t)(i - n) * n + j] : L->D[(size_t)(i - n) * nu + j - n]);
      nrt_fmt_g17(v, num);
      fprintf(f, "%s\n", num);
    }
  int bad = ferror(f) | (fclose(f) != 0);
  return bad ? nrt_fail(err, NRT_EIO, NAN, "cannot write '%s'", path) : 0;
}

/* ---- the task ---------------------------------------------------------------------------- */
int nrt_linear_run(const nrt_model *m, nrt_inst *in, const nrt_linear_args *args) {
  nrt_lin L;
  nrt_err err = {.t = NAN};
  int st = nrt_lin_form_by(m, in, &L, !args->differences, &err);
  if (!st && args->matrices) st = write_matrices(m, &L, args->matrices, &err);
  if (!st && m->linear->kind == NRT_AN_LINEAR) st = write_poles(m, &L, args, &err);
  /* many frequencies of a dense model: H once, then O(n^2) each (docs/performance.md) */
  if (!st && m->linear->kind == NRT_AN_FREQUENCY && L.A && L.n >= NRT_LIN_HESS && m->linear->n > 2)
    st = nrt_lin_hessenberg(&L, &err);
  if (!st && m->linear->kind == NRT_AN_FREQUENCY) st = nrt_frequency_run(m, in, &L, args, &err);
  if (!st && args->stats) {
    char how[512];
    formed_by(m, &L, how, sizeof how);
    fprintf(stderr, "%s: statistics\n  states             %d (of %d)\n  inputs, outputs    %d, %d\n"
            "  rhs evaluations    %ld (operating point, differences and exact columns)\n"
            "  A, B, C, D         %s\n  difference error   %.2g (relative, estimated)\n",
            m->task, L.n, L.nall, L.nu, L.ny, L.fevals, how, L.fd_err);
  }
  if (st) fprintf(stderr, "%s: error: %s\n", m->task, err.msg[0] ? err.msg : nrt_status_name(st));
  if (L.A || L.Ab) nrt_lin_free(&L);
  return st ? 1 : 0;
}
