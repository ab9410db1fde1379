/* loadhq report — one non-linear step roll as `loadhq nlsim --preset
 * --release-at --overlay-linear` flies it (lhq_nlroll_summarize: both
 * models fed the same input history, the roll measurements of both) and its
 * strip chart with the linear prediction dashed (lhq_plot_nlroll). */
#include "report/report_nl.h"

#include "loadhq/plot.h"

#include <string.h>

lhq_status lhq_rep_nl_summarize(const lhq_rep_nlrun *r, const char *path, lhq_rep_nlsum *sm,
                                lhq_error *e)
{
    memset(sm, 0, sizeof *sm);
    sm->r = r;
    lhq_nlroll_curves *cv = lhq_nlroll_curves_alloc(r->run.nsteps);
    if (!cv)
        return lhq_error_set(e, LHQ_ENOMEM, "out of memory");
    lhq_status s = lhq_nlroll_summarize(&r->run, 1, cv, &sm->s, e);
    if (!s)
        s = lhq_plot_nlroll(path, &r->run, cv, r->n, r->fname, r->preset, 1, e);
    lhq_nlroll_curves_free(cv);
    return s;
}
