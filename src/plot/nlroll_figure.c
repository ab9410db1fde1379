/* loadhq — the strip chart of a non-linear step roll beside the linear
 * prediction (include/loadhq/plot.h), as `loadhq nlsim --plot` and the
 * report draw it. */
#include "loadhq/plot.h"
#include "loadhq/text.h"
#include "loadhq/units.h"

#include <stdio.h>

lhq_status lhq_plot_nlroll(const char *path, const lhq_nlroll_run *r,
                           const lhq_nlroll_curves *cv, double n, const char *fname,
                           const char *label, int overlay, lhq_error *err)
{
    static const char *const names[7] = {"phi", "p", "r", "beta", "alpha", "surface",
                                         "delta_r"};
    static const char *const units[7] = {"deg", "deg/s", "deg/s", "deg", "deg", "deg", "deg"};
    static const char *const snames[3] = {"delta_e", "delta_r", "delta_a"};
    const int npan = r->sj == LHQ_U_DR ? 6 : 7;
    const char *pn[7];
    for (int pnl = 0; pnl < 7; pnl++)
        pn[pnl] = pnl == 5 ? snames[r->sj] : names[pnl];
    char title[320];
    snprintf(title, sizeof title, "non-linear response, n = %g g, fcs %s, %s on %s", n, fname,
             label, r->pt->model.u[r->ex.input].name);
    lhq_utf8_clip(title);
    return lhq_plot_strip_overlay(path, title, npan, pn, units, cv->npts, cv->t,
                                  (const double *const *)cv->y,
                                  overlay ? (const double *const *)cv->y2 : NULL, "non-linear",
                                  "linear model", err);
}
