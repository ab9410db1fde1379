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
 *      which holds only wings level.
 */
#ifndef LOADHQ_COMPAT_H
#define LOADHQ_COMPAT_H

#include "loadhq/error.h"

typedef enum {
    LHQ_COMPAT_NONE = 0,
    LHQ_COMPAT_RIEMER1984 = 1
} lhq_compat;

/* "none" or "riemer1984"; LHQ_EVALUE otherwise. */
lhq_status lhq_compat_parse(const char *name, lhq_compat *out, lhq_error *err);
const char *lhq_compat_name(lhq_compat c);

#endif
