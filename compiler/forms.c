/*
 * forms.c — the multi-port form every element took in a plan (elem_form,
 * forms.h), read from the oriented plan (orient.c); shown by `nutc plan`
 * (explain.c) and on the Graphviz clusters (dot.c).
 *
 * Multi-port forms.  A port is an alias of two variables, (A, B): the
 * potential and the flow.  Ports are left or right: a port name ending in
 * a digit is left when the number is odd and right when it is even (the
 * paper's numbering); a name starting with "left" or "right" says so;
 * other ports alternate left, right, left, ... in declaration order.  The
 * first left and the first right port make the four-port; the others are
 * extra ports.
 *
 * At each port one variable comes in and one goes out.  A variable is
 * "out" of an element when one of the element's relations (or of its
 * components) computes it — a state counts as computed by the relation
 * that computes its derivative — and "in" when it is known otherwise.  A
 * variable shared by several ports of the element (the flow through an
 * orifice, the pressure of a tee) is out at every port when the element
 * computes it; when it comes in, it enters at one port and passes on at the
 * others, and each port's other variable decides.  So a port is of kind
 *   a: the potential comes in, the flow goes out, or
 *   b: the flow comes in, the potential goes out.
 * The four-port letter: Y = (a, a), Z = (b, b), G = (a, b), H = (b, a).
 * An extra port is C when its potential travels left to right (in on a
 * left port, out on a right port) and D when its flow does (the potential
 * then travels right to left); a G four-port is C at both its ports, H is D
 * at both.  Left extra ports are written before '/', right ones after it:
 * G/C, GD/, Y/DC, HCD/.  This reproduces the paper's Tables 4-6.  A port
 * whose variables both come in is I, both go out O; '-' is a port the plan
 */
#include "forms.h"

#include <string.h>

static bool path_inside(const char *owner, const char *path) {
  size_t n = strlen(path);
  if (n == 0) return true;
  return strncmp(owner, path, n) == 0 && (owner[n] == 0 || owner[n] == '.');
}

static int direction(Orient *o, Elem *el, int v) {
  Plan *p = o->p;
  Model *m = p->m;
  v = var_rep(m, v);
  int r = o->by[v];
  if (o->state[v])
    r = o->by[var_rep(m, m->vars.data[v].der)];   /* integrated from the derivative */
  if (r >= 0 && path_inside(m->rels.data[r].owner, el->path)) return D_OUT;
  if (r >= 0 || o->input[v]) return D_IN;
  return D_NONE;
}

static int port_side(const char *name, int *implicit) {
  size_t n = strlen(name);
  if (n && name[n - 1] >= '0' && name[n - 1] <= '9') return ((name[n - 1] - '0') % 2) ? 0 : 1;
  if (strncmp(name, "left", 4) == 0) return 0;
  if (strncmp(name, "right", 5) == 0) return 1;
  return (*implicit)++ % 2;
}

/* kind: 'a' potential in, 'b' flow in, 'I' both in, 'O' both out, '-' not reached */
void elem_port_kinds(Orient *o, Elem *el, PortInfo *pi) {
  Model *m = o->p->m;
  int implicit = 0;
  for (int k = 0; k < el->nports; k++) {
    int a = var_rep(m, el->ports[k].vars[0]), b = var_rep(m, el->ports[k].vars[1]);
    bool sa = false, sb = false;
    for (int j = 0; j < el->nports; j++) {
      if (j == k) continue;
      for (int t = 0; t < 2; t++) {
        int w = var_rep(m, el->ports[j].vars[t]);
        sa |= w == a; sb |= w == b;
      }
    }
    int da = direction(o, el, a), db = direction(o, el, b);
    pi[k].side = port_side(el->ports[k].name, &implicit);
    pi[k].dirA = da; pi[k].dirB = db;
    int kind = '-';
    if (da == D_NONE || db == D_NONE) kind = '-';
    else if (a == b) kind = da == D_OUT ? 'O' : 'I';
    else if (sb && !sa && db == D_IN) kind = da == D_IN ? 'a' : 'b';        /* B passes through */
    else if (sa && !sb && da == D_IN) kind = db == D_IN ? 'b' : 'a';        /* A passes through */
    else if (da == D_IN && db == D_OUT) kind = 'a';
    else if (da == D_OUT && db == D_IN) kind = 'b';
    else if (sa && sb && da == D_IN && db == D_IN) kind = '?';
    else kind = da == D_IN ? 'I' : 'O';
    pi[k].kind = kind;
  }
}

static char extra_letter(int kind, int side) {
  if (kind == 'a') return side == 0 ? 'C' : 'D';
  if (kind == 'b') return side == 0 ? 'D' : 'C';
  return (char)kind;
}

static bool *elem_used_flags(Orient *o) {
  if (o->elem_used) return o->elem_used;
  Model *m = o->p->m;
  HashMap idx = {0};
  for (int i = 0; i < m->elems.len; i++) hashmap_put(&idx, m->elems.data[i].path, (void *)(intptr_t)(i + 1));
  bool *used = xalloc((size_t)m->elems.len + 1);
  for (int r = 0; r < m->rels.len; r++) {
    if (!o->rel_used[r]) continue;
    char *path = xstrdup(m->rels.data[r].owner);
    for (;;) {   /* the owner and every instance above it */
      intptr_t k = (intptr_t)hashmap_get(&idx, path);
      if (k) used[k - 1] = true;
      if (!*path) break;
      char *dot = strrchr(path, '.');
      if (dot) *dot = 0; else path[0] = 0;
    }
  }
  o->elem_used = used;
  return used;
}

static const char *form_string(PortInfo *pi, int n) {
  if (n == 1) {
    char one[2] = {extra_letter(pi[0].kind, pi[0].side), 0};
    return xstrdup(one);
  }
  int left = -1, right = -1;
  for (int k = 0; k < n; k++) {
    if (pi[k].side == 0 && left < 0) left = k;
    if (pi[k].side == 1 && right < 0) right = k;
  }
  bool four = left >= 0 && right >= 0;
  char s[32];
  int len = 0;
  if (four) {
    int kl = pi[left].kind, kr = pi[right].kind;
    s[len++] = kl == 'a' && kr == 'a' ? 'Y' : kl == 'b' && kr == 'b' ? 'Z' :
               kl == 'a' && kr == 'b' ? 'G' : kl == 'b' && kr == 'a' ? 'H' : '?';
  } else {
    left = right = -1;   /* every port is an extra one */
  }
  bool extras = !four;
  for (int k = 0; k < n; k++)
    if (pi[k].side == 0 && k != left) { s[len++] = extra_letter(pi[k].kind, 0); extras = true; }
  for (int k = 0; k < n; k++) extras |= pi[k].side == 1 && k != right;
  if (extras) s[len++] = '/';
  for (int k = 0; k < n; k++)
    if (pi[k].side == 1 && k != right) s[len++] = extra_letter(pi[k].kind, 1);
  s[len] = 0;
  return xstrdup(s);
}

const char *elem_form(Orient *o, Elem *el) {
  Model *m = o->p->m;
  int idx = (int)(el - m->elems.data);
  if (idx < 0 || idx >= m->elems.len || !elem_used_flags(o)[idx]) return NULL;
  PortInfo pi[8];
  elem_port_kinds(o, el, pi);
  return form_string(pi, el->nports);
}
