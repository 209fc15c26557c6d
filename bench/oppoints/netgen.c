/* netgen.c — random orifice/laminar networks as NUT class files, for the
 * success rate of operating points through the compiler (tearing, the
 * generated code, the runtime's loop solvers), and the check of the
 * results against the answer each network is built to have.
 *
 *   netgen model T SEED [SAMPLES]  writes network T's class file and its
 *                                  Monte Carlo task (SAMPLES points)
 *   netgen model T SEED 0 sweep    ... and a sweep of its supply instead: 20
 *                                  points from one drawn pressure to another
 *                                  (up or down), the rest drawn once
 *   netgen check T SEED FILE.csv   checks the task's rows: every failure
 *                                  named, the solved fraction, the worst error
 *
 * A network: a supply (ps) and a tank (pt) and N internal nodes (2..200)
 * in an order of falling pressure; a series chain, parallel branches of
 * chains, or a mesh (every node fed from an earlier node or the supply,
 * draining to a later one or the tank, with cross edges).  Each edge is an
 * orifice Q = K*sqrt(p1 - p2) or a laminar resistance p1 - p2 = R*Q,
 * written the plain way: inline relations, or instances of a class Orifice
 * or Laminar joined by equalities, as a user writes them.
 *
 * Every point of the task draws its own network: the supply and tank
 * pressures, the node pressures (gaps g_i), the edges' base conductances
 * over three decades (u_e) and the start values (f_i: a node's start is
 * f_i*ps, anywhere in [0, 2 ps], often on the wrong side of its
 * neighbours; other nodes have no start value, or the middle pressure).
 * The conductances leaving each node are its base ones scaled so that
 * they carry exactly its inflow at the drawn pressures — parameters of the
 * model computed from the drawn ones — so the answer is known: the drawn
 * pressures.  The check recomputes them from the row's drawn values and
 * also sums the flows at every node (conservation), independently of the
 * solver. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { SUPPLY = -1, TANK = -2 };
enum { ORIFICE, LAMINAR };
enum { INLINE, INSTANCE };
enum { START_NONE, START_RANDOM, START_MID };

typedef struct Edge { int from, to, law, form; } Edge;
typedef struct Net {
  int n, ne, kind;
  Edge *e;
  int *start;   /* per node: START_* */
  /* a sweep's fixed draws (netgen model ... sweep): gaps, base conductances,
   * start fractions, the tank, the swept supply's ends */
  double *g, *u, *f, pt, s0, s1;
} Net;

static unsigned long long rng;
static double urand(void) {   /* xorshift64* */
  rng ^= rng >> 12; rng ^= rng << 25; rng ^= rng >> 27;
  return (double)((rng * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static void edge(Net *N, int from, int to) {
  Edge *e = &N->e[N->ne++];
  e->from = from, e->to = to;
  e->law = urand() < 0.8 ? ORIFICE : LAMINAR;
  e->form = urand() < 0.5 ? INLINE : INSTANCE;
}

/* series: supply -> 0 -> 1 -> ... -> tank */
static void series(Net *N) {
  for (int i = 0; i < N->n; i++) edge(N, i ? i - 1 : SUPPLY, i);
  edge(N, N->n - 1, TANK);
}

/* parallel branches: chains of consecutive nodes, each from the supply (or
 * the first node) to the tank (or the last node), the pressures falling
 * along each chain; with 2 or 3 edges in parallel here and there */
static void parallel(Net *N) {
  int n = N->n, i = 0;
  int common = n >= 4 && urand() < 0.5;   /* a shared inlet and outlet node */
  int first = common ? 1 : 0, last = common ? n - 2 : n - 1;
  if (common) edge(N, SUPPLY, 0);
  for (i = first; i <= last;) {
    int len = 1 + (int)(urand() * 5);
    if (i + len - 1 > last) len = last - i + 1;
    for (int k = 0; k < len; k++) {
      int from = k ? i + k - 1 : common ? 0 : SUPPLY;
      edge(N, from, i + k);
      if (urand() < 0.15) edge(N, from, i + k);   /* two in parallel */
    }
    edge(N, i + len - 1, common ? n - 1 : TANK);
    i += len;
  }
  if (common) edge(N, n - 1, TANK);
}

/* meshes: every node fed by an earlier one (or the supply) and draining to
 * a later one (or the tank), and cross edges between them */
static void mesh(Net *N) {
  int n = N->n;
  for (int i = 0; i < n; i++) {
    edge(N, urand() < 0.3 || i == 0 ? SUPPLY : (int)(urand() * i), i);
    if (i > 1 && urand() < 0.5) edge(N, (int)(urand() * i), i);
  }
  for (int i = 0; i < n; i++)
    edge(N, i, i == n - 1 || urand() < 0.3 ? TANK : i + 1 + (int)(urand() * (n - 1 - i)));
}

/* network T of the run SEED */
static void make(Net *N, int T, unsigned long long seed) {
  rng = 88172645463325252ULL ^ (seed * 0x9E3779B97F4A7C15ULL) ^ ((unsigned long long)(T + 1) * 0xBF58476D1CE4E5B9ULL);
  for (int k = 0; k < 10; k++) urand();
  N->kind = T % 3;
  N->n = 2 + (int)(urand() * urand() * 199);   /* 2..200, small ones more often */
  N->e = malloc(sizeof *N->e * (size_t)(8 * N->n + 8));
  N->ne = 0;
  if (N->kind == 0) series(N);
  else if (N->kind == 1) parallel(N);
  else mesh(N);
  /* what the nodes start from: per network all missing, all random, or mixed */
  int how = (T / 3) % 3;
  N->start = malloc(sizeof *N->start * (size_t)N->n);
  for (int i = 0; i < N->n; i++) {
    double u = urand();
    N->start[i] = how == 0 ? START_NONE : how == 1 ? START_RANDOM : u < 0.4 ? START_NONE : u < 0.8 ? START_RANDOM : START_MID;
  }
  /* a sweep's draws, after the network's (which they leave as they are) */
  N->g = malloc(sizeof *N->g * (size_t)(N->n + 1));
  N->u = malloc(sizeof *N->u * (size_t)N->ne);
  N->f = malloc(sizeof *N->f * (size_t)N->n);
  for (int i = 0; i <= N->n; i++) N->g[i] = 0.05 + urand();
  for (int k = 0; k < N->ne; k++) N->u[k] = 3 * urand();
  for (int i = 0; i < N->n; i++) N->f[i] = 2 * urand();
  N->pt = 1e5 + 5e5 * urand();
  N->s0 = N->pt + 1e5 + 2e7 * urand();   /* up or down, 20 points */
  N->s1 = N->pt + 1e5 + 2e7 * urand();
}

/* ---- the class file ---------------------------------------------------------------------- */

static const char *node_p(int node, char *buf) {
  if (node == SUPPLY) return "ps";
  if (node == TANK) return "pt";
  sprintf(buf, "p%d", node);
  return buf;
}

/* the answer's pressure as a parameter: the supply, the tank, or P_i */
static const char *node_P(int node, char *buf) {
  if (node == SUPPLY) return "ps";
  if (node == TANK) return "pt";
  sprintf(buf, "P%d", node);
  return buf;
}

static const char *flow(const Edge *e, int k, char *buf) {
  if (e->form == INSTANCE) sprintf(buf, "e%d.Q", k);
  else sprintf(buf, "q%d", k);
  return buf;
}

static void write_model(const Net *N, int T, int samples, int sweep) {
  int n = N->n;
  char a[32], b[32];
  printf("// Random network %d: %d nodes, %d edges, %s (bench/oppoints/netgen.c).\n", T, n, N->ne,
         N->kind == 0 ? "series" : N->kind == 1 ? "parallel branches" : "a mesh");
  printf("class Orifice {\n  param K = 3e-8;\n  var p1, p2, Q;\n  rel Q = K*sqrt(p1 - p2);\n}\n");
  printf("class Laminar {\n  param R = 1e11;\n  var p1, p2, Q;\n  rel p1 - p2 = R*Q;\n}\n");
  printf("class Net%d {\n", T);
  printf("  param ps = 1e7, pt = 2e5;\n");
  /* the answer: node pressures falling by the drawn gaps */
  for (int i = 0; i <= n; i++) printf("  param g%d = 0.5;\n", i);
  printf("  param G = ");
  for (int i = 0; i <= n; i++) printf("%sg%d", i ? " + " : "", i);
  printf(";\n");
  for (int i = 0; i < n; i++) printf("  param P%d = %s - (ps - pt)*g%d/G;\n", i, i ? node_P(i - 1, a) : "ps", i);
  /* base conductances over three decades */
  for (int k = 0; k < N->ne; k++) {
    printf("  param u%d = 1.5;\n", k);
    printf("  param a%d = %s*10^(u%d - 1.5);\n", k, N->e[k].law == ORIFICE ? "3e-8" : "1e-11", k);
  }
  /* each node's out edges scaled to carry its inflow: c_i, then k_e = c_from*a_e */
  for (int i = 0; i < n; i++) {
    printf("  param c%d = (", i);
    int first = 1;
    for (int k = 0; k < N->ne; k++)
      if (N->e[k].to == i) {
        const char *law = N->e[k].law == ORIFICE ? "sqrt" : "";
        printf("%sk%d*%s(%s - P%d)", first ? "" : " + ", k, law, node_P(N->e[k].from, a), i);
        first = 0;
      }
    printf(")/(");
    first = 1;
    for (int k = 0; k < N->ne; k++)
      if (N->e[k].from == i) {
        const char *law = N->e[k].law == ORIFICE ? "sqrt" : "";
        printf("%sa%d*%s(P%d - %s)", first ? "" : " + ", k, law, i, node_P(N->e[k].to, b));
        first = 0;
      }
    printf(");\n");
  }
  for (int k = 0; k < N->ne; k++) {
    const Edge *e = &N->e[k];
    if (e->from == SUPPLY) printf("  param k%d = a%d;\n", k, k);
    else printf("  param k%d = c%d*a%d;\n", k, e->from, k);
  }
  /* start values */
  for (int i = 0; i < n; i++)
    if (N->start[i] == START_RANDOM) printf("  param f%d = 1;\n", i);
  for (int i = 0; i < n; i++) {
    if (N->start[i] == START_NONE) printf("  var p%d;\n", i);
    else if (N->start[i] == START_RANDOM) printf("  var p%d = f%d*ps;\n", i, i);
    else printf("  var p%d = 0.5*(ps + pt);\n", i);
  }
  /* the edges, the plain way */
  for (int k = 0; k < N->ne; k++) {
    const Edge *e = &N->e[k];
    const char *p1 = node_p(e->from, a), *p2 = node_p(e->to, b);
    if (e->form == INSTANCE) {
      if (e->law == ORIFICE) printf("  var e%d: Orifice(K = k%d);\n", k, k);
      else printf("  var e%d: Laminar(R = 1/k%d);\n", k, k);
      printf("  rel e%d.p1 = %s;\n  rel e%d.p2 = %s;\n", k, p1, k, p2);
    } else if (e->law == ORIFICE) printf("  var q%d;\n  rel q%d = k%d*sqrt(%s - %s);\n", k, k, k, p1, p2);
    else printf("  var q%d;\n  rel %s - %s = q%d/k%d;\n", k, p1, p2, k, k);
  }
  /* a balance at every node: what flows in flows out */
  for (int i = 0; i < n; i++) {
    char q[32];
    printf("  rel ");
    int first = 1;
    for (int k = 0; k < N->ne; k++)
      if (N->e[k].to == i) { printf("%s%s", first ? "" : " + ", flow(&N->e[k], k, q)); first = 0; }
    printf(" = ");
    first = 1;
    for (int k = 0; k < N->ne; k++)
      if (N->e[k].from == i) { printf("%s%s", first ? "" : " + ", flow(&N->e[k], k, q)); first = 0; }
    printf(";\n");
  }
  printf("}\n");
  if (sweep) {   /* the supply swept over 20 points, the rest drawn once */
    printf("task op on Net%d {\n  given ps = sweep(%.17g, %.17g, 20), pt = %.17g", T, N->s0, N->s1, N->pt);
    for (int i = 0; i <= n; i++) printf(",\n    g%d = %.17g", i, N->g[i]);
    for (int k = 0; k < N->ne; k++) printf(",\n    u%d = %.17g", k, N->u[k]);
    for (int i = 0; i < n; i++)
      if (N->start[i] == START_RANDOM) printf(",\n    f%d = %.17g", i, N->f[i]);
  } else {
    printf("task op on Net%d {\n  given ps = uniform(1e6, 2.1e7), pt = uniform(1e5, 6e5)", T);
    for (int i = 0; i <= n; i++) printf(",\n    g%d = uniform(0.05, 1.05)", i);
    for (int k = 0; k < N->ne; k++) printf(",\n    u%d = uniform(0, 3)", k);
    for (int i = 0; i < n; i++)
      if (N->start[i] == START_RANDOM) printf(",\n    f%d = uniform(0, 2)", i);
  }
  printf(";\n  find ");
  for (int i = 0; i < n; i++) printf("%sp%d", i ? ", " : "", i);
  for (int k = 0; k < N->ne; k++) { char q[32]; printf(", %s", flow(&N->e[k], k, q)); }
  if (sweep) printf(";\n  static;\n}\n");
  else printf(";\n  static;\n  samples = %d;\n  seed = %d;\n}\n", samples, T + 1);
}

/* ---- the check ---------------------------------------------------------------------------- */

/* One CSV record into fields (quoted fields unquoted in place). */
static int fields(char *line, char **f, int max) {
  int n = 0;
  char *p = line;
  while (n < max) {
    if (*p == '"') {
      char *w = ++p;
      f[n++] = w;
      for (; *p; p++) {
        if (*p == '"' && p[1] == '"') { *w++ = '"'; p++; }
        else if (*p == '"') { p++; break; }
        else *w++ = *p;
      }
      *w = '\0';
      if (*p == ',') p++;
      else break;
    } else {
      f[n++] = p;
      char *c = strpbrk(p, ",\n\r");
      if (!c) break;
      int end = *c != ',';
      *c = '\0';
      if (end) break;
      p = c + 1;
    }
  }
  return n;
}

static int column(char **head, int nh, const char *name) {
  for (int j = 0; j < nh; j++)
    if (!strcmp(head[j], name)) return j;
  fprintf(stderr, "netgen: no column %s\n", name);
  exit(2);
}

/* a drawn value's column, or -1 when the task gave it (a sweep's) */
static int column_or(char **head, int nh, const char *name) {
  for (int j = 0; j < nh; j++)
    if (!strcmp(head[j], name)) return j;
  return -1;
}

static double value(char **v, int c, double given) { return c >= 0 ? atof(v[c]) : given; }

static double law(const Edge *e, double dp) { return e->law == ORIFICE ? sqrt(dp) : dp; }

static int check(const Net *N, int T, const char *file) {
  FILE *f = fopen(file, "r");
  if (!f) { perror(file); return 2; }
  int n = N->n, ne = N->ne, max = 4 * (n + ne) + 64;
  size_t cap = 1 << 20;
  char *line = malloc(cap), *hline = malloc(cap);
  char **head = malloc(sizeof *head * (size_t)max), **v = malloc(sizeof *v * (size_t)max);
  if (!fgets(hline, (int)cap, f)) { fprintf(stderr, "%s: empty\n", file); return 2; }
  int nh = fields(hline, head, max);
  char nm[32];
  int cps = column(head, nh, "ps"), cpt = column_or(head, nh, "pt"), cerr = column_or(head, nh, "error");
  int *cu = malloc(sizeof *cu * (size_t)ne);
  for (int k = 0; k < ne; k++) { sprintf(nm, "u%d", k); cu[k] = column_or(head, nh, nm); }
  int *cg = malloc(sizeof *cg * (size_t)(n + 1)), *cp = malloc(sizeof *cp * (size_t)n), *cq = malloc(sizeof *cq * (size_t)ne);
  for (int i = 0; i <= n; i++) { sprintf(nm, "g%d", i); cg[i] = column_or(head, nh, nm); }
  for (int i = 0; i < n; i++) { sprintf(nm, "p%d", i); cp[i] = column(head, nh, nm); }
  for (int k = 0; k < ne; k++) cq[k] = column(head, nh, flow(&N->e[k], k, nm));
  double *K = malloc(sizeof *K * (size_t)ne), *P = malloc(sizeof *P * (size_t)n), *p = malloc(sizeof *p * (size_t)n), *bal = malloc(sizeof *bal * (size_t)n), *big = malloc(sizeof *big * (size_t)n);
  long points = 0, solved = 0;
  double worst_p = 0, worst_q = 0;
  while (fgets(line, (int)cap, f)) {
    int nv = fields(line, v, max);
    if (nv < nh) continue;
    points++;
    char label[48];
    const char *point = cerr >= 0 ? v[0] : (snprintf(label, sizeof label, "%ld of the sweep", points), label);
    if (cerr >= 0 && v[cerr][0]) {
      printf("FAIL net %d (%d nodes, %d edges, %s) point %s: %s\n", T, n, ne,
             N->kind == 0 ? "series" : N->kind == 1 ? "parallel" : "mesh", point, v[cerr]);
      continue;
    }
    double ps = atof(v[cps]), pt = value(v, cpt, N->pt), G = 0;
    for (int i = 0; i <= n; i++) G += value(v, cg[i], N->g[i]);
    for (int i = 0; i < n; i++) P[i] = (i ? P[i - 1] : ps) - (ps - pt) * value(v, cg[i], N->g[i]) / G;
    /* the conductances as the model's parameters compute them */
    for (int k = 0; k < ne; k++) K[k] = (N->e[k].law == ORIFICE ? 3e-8 : 1e-11) * pow(10, value(v, cu[k], N->u[k]) - 1.5);
    for (int i = 0; i < n; i++) {
      double in = 0, out = 0;
      for (int k = 0; k < ne; k++) {
        const Edge *e = &N->e[k];
        if (e->to == i) in += K[k] * law(e, (e->from == SUPPLY ? ps : P[e->from]) - P[i]);
        if (e->from == i) out += K[k] * law(e, P[i] - (e->to == TANK ? pt : P[e->to]));
      }
      for (int k = 0; k < ne; k++)
        if (N->e[k].from == i) K[k] *= in / out;
    }
    int ok = 1;
    char why[200] = "";
    /* the solution's pressures, for the laws */
    for (int i = 0; i < n; i++) p[i] = atof(v[cp[i]]);
    for (int k = 0; k < ne; k++) {
      const Edge *e = &N->e[k];
      double q = atof(v[cq[k]]), dp = (e->from == SUPPLY ? ps : p[e->from]) - (e->to == TANK ? pt : p[e->to]);
      double d = fabs(q - K[k] * law(e, dp)) / fabs(q);
      if (!(d <= 1e-6) && ok) {
        ok = 0;
        snprintf(why, sizeof why, "edge %d's law does not hold: Q = %.10g, K*law(dp) = %.10g (dp = %.6g)", k, q, K[k] * law(e, dp), dp);
      }
    }
    for (int i = 0; i < n; i++) {
      double d = fabs(atof(v[cp[i]]) - P[i]) / (ps - pt);
      worst_p = fmax(worst_p, d);
      if (!(d <= 1e-8) && ok) {
        ok = 0;
        snprintf(why, sizeof why, "wrong root: p%d = %.10g, the answer %.10g", i, atof(v[cp[i]]), P[i]);
      }
    }
    for (int i = 0; i < n; i++) bal[i] = big[i] = 0;
    for (int k = 0; k < ne; k++) {
      double q = atof(v[cq[k]]);
      if (N->e[k].to >= 0) { bal[N->e[k].to] += q; big[N->e[k].to] = fmax(big[N->e[k].to], fabs(q)); }
      if (N->e[k].from >= 0) { bal[N->e[k].from] -= q; big[N->e[k].from] = fmax(big[N->e[k].from], fabs(q)); }
    }
    for (int i = 0; i < n; i++) {
      double d = big[i] > 0 ? fabs(bal[i]) / big[i] : 1;
      worst_q = fmax(worst_q, d);
      if (!(d <= 1e-8) && ok) { ok = 0; snprintf(why, sizeof why, "flow not conserved at node %d: %.3g of %.3g", i, bal[i], big[i]); }
    }
    if (ok) solved++;
    else printf("FAIL net %d (%d nodes, %d edges) point %s: %s\n", T, n, ne, point, why);
  }
  printf("net %d: %d nodes, %d edges, %s: %ld of %ld solved; worst |p - answer|/(ps - pt) %.2g, worst node imbalance %.2g\n",
         T, n, ne, N->kind == 0 ? "series" : N->kind == 1 ? "parallel" : "mesh", solved, points, worst_p, worst_q);
  fclose(f);
  return 0;
}

int main(int argc, char **argv) {
  if (argc < 4 || (strcmp(argv[1], "model") && strcmp(argv[1], "check"))) {
    fprintf(stderr, "usage: netgen model T SEED [SAMPLES [sweep]] | netgen check T SEED FILE.csv\n");
    return 2;
  }
  Net N;
  int T = atoi(argv[2]);
  make(&N, T, strtoull(argv[3], NULL, 10));
  if (!strcmp(argv[1], "model")) {
    write_model(&N, T, argc > 4 ? atoi(argv[4]) : 100, argc > 5 && !strcmp(argv[5], "sweep"));
    return 0;
  }
  if (argc < 5) return 2;
  return check(&N, T, argv[4]);
}
