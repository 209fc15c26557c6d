/*
 * linear.c — the table of a linear or frequency task for the runtime
 * (nrt_linear, runtime/linear.c): which parameters are the inputs, the
 * states' names (for the poles' participation and the matrices), the
 * frequencies and the method.  The plan itself is a transient's; the
 * runtime finds the operating point and differentiates the right-hand side:
 * exactly by the functions lindiff.c wrote into m->lin_c (copied here), and
 * by differences where they cannot tell.
 */
#include "model.h"

#include <math.h>

static void name_table(Buf *b, const char *what, const char **names, int n) {
  buf_printf(b, "static const char *const %s[%d] = {", what, n > 0 ? n : 1);
  for (int i = 0; i < n; i++) {
    buf_puts(b, i ? (i % 4 ? ", " : ",\n  ") : "");
    buf_c_string(b, names[i]);
  }
  buf_puts(b, n > 0 ? "};\n" : "\"\"};\n");
}

void linear_emit(Plan *p, Buf *b) {
  Model *m = p->m;
  bool freq = m->analysis == AN_FREQUENCY;
  buf_printf(b, "/* %s task: linearised at its operating point (%s) by the runtime */\n",
             freq ? "frequency" : "linear", m->at_steady ? "steady" : "static");
  if (m->lin_c) buf_puts(b, m->lin_c);
  buf_printf(b, "static const int input_param[%d] = {", m->ninputs);
  for (int i = 0; i < m->ninputs; i++) buf_printf(b, "%s%d", i ? ", " : "", m->input_params[i]);
  buf_puts(b, "};\n");
  name_table(b, "input_names", m->input_names, m->ninputs);
  const char **states = xalloc(sizeof(char *) * (size_t)(p->nstates + 1));
  for (int i = 0; i < p->nstates; i++) states[i] = m->vars.data[p->states[i]].name;
  name_table(b, "state_names", states, p->nstates);
  buf_printf(b, "static const nrt_linear linear = {\n  .kind = %s, .at = %s,\n"
                "  .ninputs = %d, .input_param = input_param, .input_names = input_names,\n"
                "  .state_names = state_names,\n  .f1 = %.17g, .f2 = %.17g, .n = %d, .method = %s, .amplitude = %.17g,\n%s%s};\n\n",
             freq ? "NRT_AN_FREQUENCY" : "NRT_AN_LINEAR", m->at_steady ? "NRT_STEADY" : "NRT_STATIC", m->ninputs,
             m->f1, m->f2, m->nfreq, m->sine ? "NRT_FR_SINE" : "NRT_FR_LINEAR", m->amplitude,
             m->lin_c ? "  .tangent = &tangent,\n" : "", m->sine_der_params ? "  .der_param = tan_der_param,\n" : "");
}
