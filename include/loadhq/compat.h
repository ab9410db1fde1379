/* loadhq — compatibility profiles.
 *
 * loadhq computes the physically correct model by default.  A profile
 * reproduces what a published program really computed so that its tables
 * can be checked, side by side with the correct numbers.
 *
 * riemer1984 (the seed, AFIT/GAE/AA/84J-2), see docs/compat.md:
 *   1. N'_da built with L_r in place of L_da (program line 4150);
 *   2. A and B rounded to 5 decimals, round half up, before any analysis
 *      (the eigenvalues of Table 3-1 were taken from the printed matrices);
 *   3. steady-turn kinematics with theta_e = alpha_e (Appendix D, eqs D34-D53
 *      and the gravity/kinematic terms of program lines 2760-3000, 4180-4230),
 *      which holds only wings level and leaves out beta (the default iterates
 *      the attitude with the beta of D55 so that the turn is level);
 *   4. an accelerometer off the cg senses only the lever arm of the angular
 *      acceleration (eq C38: a_y + 7 rdot), without the terms of the turn's
 *      own rates in omega x (omega x r);
 *   5. the dimensional derivatives and inertial terms of eqs B78-B86 as
 *      printed: no speed dependence of the rate terms (q c/2V, p b/2V at
 *      the trim rates) or of the trim side force and moments, the drag of
 *      the data package's CD without its alpha increment, and the sign of
 *      the beta-dot term of B78 (+m V cos a sin b, where d(V cos a cos b)/dt
 *      gives -).  The default is the exact Jacobian of the non-linear model
 *      of docs/nonlinear-model.md.
 */
#ifndef LOADHQ_COMPAT_H
#define LOADHQ_COMPAT_H

#include "loadhq/error.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

/* A profile is a set of named deviations; riemer1984 is all five.  The
 * elements can be asked for one at a time to see what each one moves. */
typedef unsigned lhq_compat;
#define LHQ_COMPAT_NONE 0u
#define LHQ_COMPAT_LR_IN_NDA 1u    /* "riemer1984:lr"         item 1 */
#define LHQ_COMPAT_ROUND5 2u       /* "riemer1984:round"      item 2 */
#define LHQ_COMPAT_THETA_ALPHA 4u  /* "riemer1984:kinematics" item 3 */
#define LHQ_COMPAT_SENSOR 8u       /* "riemer1984:sensor"     item 4 */
#define LHQ_COMPAT_PARTIALS 16u    /* "riemer1984:partials"   item 5 */
#define LHQ_COMPAT_RIEMER1984 31u  /* "riemer1984" */

/* A comma-separated list of "none", "riemer1984" and the element names;
 * LHQ_EVALUE naming the bad word otherwise. */
lhq_status lhq_compat_parse(const char *name, lhq_compat *out, lhq_error *err);

/* "none", "riemer1984", or the element names joined by commas.  Points to
 * static storage that holds every combination (no buffer needed). */
const char *lhq_compat_name(lhq_compat c);

LHQ_END_DECLS
#endif
