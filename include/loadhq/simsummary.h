/* loadhq — a short summary of one output of a time response: the initial
 * and final values, the peak and its time, the settling time (2 % band) and
 * the overshoot of a step (docs/cli.md, "sim --format text").
 *
 * Two passes over the samples, nothing stored (a run of 1e6 steps costs no
 * memory): pass 1 finds the initial, final and extreme values; the band is
 * then fixed; pass 2 finds where the response enters the band for good.
 *
 *   peak      the sample farthest from the initial value y(0) (the first of
 *             equals), with its time
 *   final     the last sample, y(T): the run's end, not a limit
 *   band      for a step input, 2 % of |y(T) - y(0)|, the change; for any
 *             other input (a pulse, a doublet, a free response) or a step
 *             whose output ends where it began, 2 % of the peak excursion
 *             |peak - y(0)|; 0 for a constant output
 *   settling  the time of the first sample from which every later sample
 *             lies within the band of y(T); `settled` is 0 unless that is
 *             in the first half of the run (y(T) is the run's end, not a
 *             limit: a response must stay in the band for the second half)
 *   overshoot of a step: how far the response goes beyond y(T), as a
 *             percentage of the change y(T) - y(0) (0 when it never does);
 *             NaN when not a step or when the change is 0 */
#ifndef LOADHQ_SIMSUMMARY_H
#define LOADHQ_SIMSUMMARY_H

#include "loadhq/error.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

#define LHQ_SIM_SETTLE_BAND 0.02 /* the settling band: 2 % (MIL-F-9490D's and Ogata's) */

typedef struct {
    long n;                  /* samples of pass 1 */
    double t0, y0;           /* the first sample */
    double t_peak, peak;     /* the sample farthest from y0 */
    double ymax, ymin;
    double t_final, final;   /* the last sample */
    double band;             /* lhq_sim_summary_band */
    long n2;                 /* samples of pass 2 */
    double t_settle;         /* NaN while outside the band */
    int settled;
    double overshoot_pct;
} lhq_sim_summary;

void lhq_sim_summary_init(lhq_sim_summary *s);

/* Pass 1: sample (t, y), t increasing.  LHQ_EVALUE for a non-finite y. */
lhq_status lhq_sim_summary_add(lhq_sim_summary *s, double t, double y, lhq_error *err);

/* Between the passes: fix the band (`step` non-zero: the input is a step).
 * LHQ_EINVAL without a sample. */
lhq_status lhq_sim_summary_band(lhq_sim_summary *s, int step, lhq_error *err);

/* Pass 2: the same samples again. */
lhq_status lhq_sim_summary_settle(lhq_sim_summary *s, double t, double y, lhq_error *err);

/* After pass 2: settled, and the overshoot when the input is a step
 * (`step` non-zero).  LHQ_EINVAL when pass 2 did not see pass 1's samples. */
lhq_status lhq_sim_summary_finish(lhq_sim_summary *s, int step, lhq_error *err);

LHQ_END_DECLS
#endif
