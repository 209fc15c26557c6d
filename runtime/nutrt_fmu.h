/*
 * nutrt_fmu.h — what the model file of an FMU (written by `nutc fmu`)
 * tells the FMI functions of the runtime (fmi2.c): the nrt_model, and where
 * each Real value reference of modelDescription.xml keeps its value.
 */
#ifndef NUTRT_FMU_H
#define NUTRT_FMU_H

#include "nutrt.h"

/* Where a Real value reference's value is. */
enum {
  NRT_FMU_VAR = 0,    /* in->v[index]: a variable the steps compute (an output) */
  NRT_FMU_STATE = 1,  /* the state y[index] */
  NRT_FMU_DER = 2,    /* its derivative ydot[index] */
  NRT_FMU_PARAM = 3,  /* in->p[index]: a parameter, or a given number (tunable) */
  NRT_FMU_INPUT = 4,  /* input number index: a given signal, followed until the importer sets it */
  NRT_FMU_SETTING = 5,/* the Co-Simulation's step, rtol, atol: index NRT_FMU_DT, _RTOL, _ATOL */
  NRT_FMU_CALCULATED = 6 /* in->p[index]: a parameter derived from others (read only) */
};
enum { NRT_FMU_DT = 0, NRT_FMU_RTOL = 1, NRT_FMU_ATOL = 2 };

typedef struct nrt_fmu {
  const nrt_model *model;
  const char *guid;                /* modelDescription.xml's guid */
  int nreal;                       /* Real value references 0 .. nreal-1 */
  const unsigned char *real_kind;  /* per value reference: NRT_FMU_* */
  const int *real_index;           /* per value reference: its index (above) */
  int ninputs;                     /* the given signals: the variable each gives (into v), */
  const int *input_var, *input_value, *input_set;  /* the parameter holding the importer's
                                      value, and the one that is 1 once the importer set it */
  const nrt_tangent *tangent;      /* the exact derivatives (compiler/lindiff.c) over the knowns: dy the
                                      states, du[k] input k's value input_value[k]; w->T[tangent_nv + v]
                                      is then d in->v[v] (NaN where only differences can tell), or NULL */
  int tangent_nv;
} nrt_fmu;

/* Defined by the FMU's model file: its description. */
const nrt_fmu *nrt_fmu_describe(void);

#endif
