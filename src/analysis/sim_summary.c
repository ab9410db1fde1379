/* loadhq — the summary of one output of a time response (see
 * include/loadhq/simsummary.h). */
#include "loadhq/simsummary.h"

#include <math.h>
#include <string.h>

void lhq_sim_summary_init(lhq_sim_summary *s)
{
    memset(s, 0, sizeof *s);
    s->t_settle = NAN;
    s->overshoot_pct = NAN;
}

lhq_status lhq_sim_summary_add(lhq_sim_summary *s, double t, double y, lhq_error *err)
{
    if (!isfinite(y) || !isfinite(t))
        return lhq_error_set(err, LHQ_EVALUE, "sim summary: the sample at t = %g s is not "
                             "finite", t);
    if (s->n == 0) {
        s->t0 = s->t_peak = t;
        s->y0 = s->peak = s->ymax = s->ymin = y;
    }
    if (fabs(y - s->y0) > fabs(s->peak - s->y0)) {
        s->peak = y;
        s->t_peak = t;
    }
    s->ymax = fmax(s->ymax, y);
    s->ymin = fmin(s->ymin, y);
    s->t_final = t;
    s->final = y;
    s->n++;
    return LHQ_OK;
}

lhq_status lhq_sim_summary_band(lhq_sim_summary *s, int step, lhq_error *err)
{
    if (s->n == 0)
        return lhq_error_set(err, LHQ_EINVAL, "sim summary: no sample");
    /* a step: 2 % of the change y(T) - y(0) (Ogata 5-3); any other input, or a
     * step whose output ends where it began: 2 % of the peak excursion (a
     * pulse's change is only its last rounding).  One rule per kind of input,
     * so the band never jumps with the length of the run. */
    const double change = fabs(s->final - s->y0), excursion = fabs(s->peak - s->y0);
    s->band = LHQ_SIM_SETTLE_BAND * (step && change > 0.0 ? change : excursion);
    s->n2 = 0;
    s->t_settle = NAN;
    return LHQ_OK;
}

lhq_status lhq_sim_summary_settle(lhq_sim_summary *s, double t, double y, lhq_error *err)
{
    if (!isfinite(y))
        return lhq_error_set(err, LHQ_EVALUE, "sim summary: the sample at t = %g s is not "
                             "finite", t);
    if (fabs(y - s->final) > s->band)
        s->t_settle = NAN; /* out of the band: not settled yet */
    else if (isnan(s->t_settle))
        s->t_settle = t;
    s->n2++;
    return LHQ_OK;
}

lhq_status lhq_sim_summary_finish(lhq_sim_summary *s, int step, lhq_error *err)
{
    if (s->n == 0 || s->n2 != s->n)
        return lhq_error_set(err, LHQ_EINVAL, "sim summary: pass 2 saw %ld samples, pass 1 "
                             "%ld", s->n2, s->n);
    /* the last sample stands for the final value, so t_settle is always a
     * time; only a response that has stayed in the band for the second half
     * of the run has settled (an oscillation slower than the run, ending near
     * a peak, would otherwise seem to settle just before the end) */
    s->settled = s->t_settle <= s->t0 + 0.5 * (s->t_final - s->t0);
    const double d = s->final - s->y0;
    if (step && d != 0.0) {
        const double beyond = d > 0 ? s->ymax - s->final : s->final - s->ymin;
        s->overshoot_pct = 100.0 * fmax(beyond, 0.0) / fabs(d);
    } else {
        s->overshoot_pct = NAN;
    }
    return LHQ_OK;
}
