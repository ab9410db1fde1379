/* loadhq — one-dimensional tables against angle of attack.
 *
 * A stability derivative is either a constant or a piecewise-linear table
 * against angle of attack (breakpoints stored in rad).  Storage is fixed
 * size so that evaluation never allocates.
 */
#ifndef LOADHQ_TABLE_H
#define LOADHQ_TABLE_H

#include "loadhq/error.h"

#include "loadhq/limits.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

typedef struct {
    int n;                    /* 1 = constant, else number of breakpoints */
    double x[LHQ_TABLE_MAX];  /* breakpoints, rad, strictly increasing */
    double y[LHQ_TABLE_MAX];
} lhq_table;

/* Make a constant table. */
void lhq_table_const(lhq_table *t, double value);

/* Evaluate at x.  Outside the breakpoints: linear extrapolation from the
 * end segment when allow_extrapolation is non-zero, else LHQ_ERANGE (the
 * caller names the field). */
lhq_status lhq_table_eval(const lhq_table *t, double x, int allow_extrapolation,
                          double *y);

/* Mean value over the interval between a and b (the chord slope when the
 * table is a slope): exact for a piecewise-linear table.  Range rules as
 * lhq_table_eval for both ends. */
lhq_status lhq_table_mean(const lhq_table *t, double a, double b, int allow_extrapolation,
                          double *y);

/* 1 when x is inside [x0, xn] (always 1 for a constant). */
int lhq_table_contains(const lhq_table *t, double x);

LHQ_END_DECLS
#endif
