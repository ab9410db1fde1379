/* loadhq — modal analysis.
 *
 * Eigenvalues and right/left eigenvectors with LAPACK dgeev, and naming of
 * the five aircraft modes from participation factors (|v_k w_k|, invariant
 * under the non-dimensional scaling of eqs 3.1-3.4), not from root order:
 * in loaded flight the short period and dutch roll can share a frequency.
 * For a model built at a trim (lhq_ss.has_trim) the participation is that
 * of the stability-axis states (p, r, theta, phi of the stability axes at
 * the trim alpha), so names do not depend on where the data package puts
 * its body axes in the airframe.
 */
#ifndef LOADHQ_MODES_H
#define LOADHQ_MODES_H

#include "loadhq/linmodel.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

typedef enum {
    LHQ_MODE_OTHER = 0,
    LHQ_MODE_PHUGOID,
    LHQ_MODE_SHORT_PERIOD,
    LHQ_MODE_DUTCH_ROLL,
    LHQ_MODE_SPIRAL,
    LHQ_MODE_ROLL,
    LHQ_MODE_SPIRAL_FCS,   /* a second real root with spiral content in an
                              augmented model (e.g. coupled with a yaw integrator) */
    LHQ_MODE_KIND_COUNT
} lhq_mode_kind;

/* "phugoid", "short_period", "dutch_roll", "spiral", "roll", "spiral_fcs",
 * "other". */
const char *lhq_mode_name(lhq_mode_kind k);

typedef struct {
    lhq_mode_kind kind;
    int index;               /* eigenvalue index (upper member of a pair) */
    double re, im;           /* eigenvalue, im >= 0 */
    int oscillatory;
    double omega_n;          /* rad/s */
    double zeta;
    double period;           /* 2 pi / omega_d, s; NaN for real roots */
    double time_constant;    /* -1/lambda, s; NaN for complex roots */
    double t_half;           /* ln 2 / -re when stable, else NaN */
    double t_double;         /* ln 2 / re when unstable, else NaN */
    double participation[LHQ_MAX_X]; /* normalized to sum 1 over all states;
                                        stability-axis states at a trim */
    double aircraft_participation;    /* share of the aircraft states */
    int dominant_state;               /* state with the largest participation */
} lhq_mode;

typedef struct {
    int n;
    double wr[LHQ_MAX_X], wi[LHQ_MAX_X];
    double vr[LHQ_MAX_X * LHQ_MAX_X];  /* right eigenvectors, column j, LAPACK packing */
    double vl[LHQ_MAX_X * LHQ_MAX_X];
    int nmodes;
    lhq_mode modes[LHQ_MAX_X];
} lhq_modal; /* results only (27.5 KB): dgeev's scratch is lhq_modes_work */

/* Scratch of one modal analysis (24 KB), caller-owned so that the analysis
 * never allocates and a sweep does not keep it per point: reuse one per
 * thread (docs/threads.md).  Nothing in it is read after the call returns. */
typedef struct {
    double a_work[LHQ_MAX_X * LHQ_MAX_X]; /* column-major copy of A, dgeev overwrites it */
    double work[64 * LHQ_MAX_X];          /* dgeev's work array: 64 n, above its optimal
                                             size at LAPACK's default block size */
} lhq_modes_work;

/* Analyse ss.  Modes are ordered: the named aircraft modes in the order
 * phugoid, short period, dutch roll, spiral, spiral_fcs, roll, then the
 * others by increasing |lambda|.  Of two real roots with spiral content
 * (speed and bank angle, which trade in a turn) the one with the larger
 * aircraft participation is the spiral. */
lhq_status lhq_modes_analyze_ws(const lhq_ss *ss, lhq_modes_work *ws, lhq_modal *out,
                                lhq_error *err);

/* lhq_modes_analyze_ws with the workspace on the stack (24 KB). */
lhq_status lhq_modes_analyze(const lhq_ss *ss, lhq_modal *out, lhq_error *err);

/* Mode of a given kind, or NULL. */
const lhq_mode *lhq_modes_find(const lhq_modal *m, lhq_mode_kind k);

LHQ_END_DECLS
#endif
