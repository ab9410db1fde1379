/* loadhq — the modes' trends with load factor (issue 14 item 2; plot.h):
 * the natural frequency (log axis) above the damping ratio of each
 * oscillatory mode against n, for the report's summary at the top. */
#include "plot/fig_internal.h"

#include <math.h>
#include <plplot/plplot.h>

/* Drawn at 440 x 460 pt (587 x 613 CSS px): a column of the report's
 * two-column grid, so that the page shows it at its own size and its
 * labels read at 100 % zoom (src/report/report_html.c, REP_COLUMN_PX). */
#define TREND_W 440
#define TREND_H 460

static const PLINT sym[8] = {2, 5, 4, 6, 7, 11, 13, 3};

/* one mode's points, joined in the order of the cases where consecutive
 * points are both there (a missing mode breaks the line) */
static void series(const lhq_trend_chart *tc, int s, const double *y, int logy)
{
    plcol0(2 + s % 9);
    for (int c = 0; c < tc->ncases; c++) {
        double v = y[c];
        if (!isfinite(v) || (logy && !(v > 0)))
            continue;
        PLFLT x = tc->n[c], yy = logy ? log10(v) : v;
        plpoin(1, &x, &yy, sym[s % 8]);
        if (c + 1 < tc->ncases) {
            double w = y[c + 1];
            if (isfinite(w) && (!logy || w > 0)) {
                PLFLT xs[2] = {tc->n[c], tc->n[c + 1]};
                PLFLT ys[2] = {yy, logy ? log10(w) : w};
                plwidth(2.0);
                plline(2, xs, ys);
                plwidth(1.0);
            }
        }
    }
}

lhq_status lhq_plot_trend(const char *path, const char *title, const lhq_trend_chart *tc,
                          lhq_error *err)
{
    if (tc->nmodes < 1 || tc->nmodes > LHQ_PLOT_MAX_SERIES || tc->ncases < 1 ||
        tc->ncases > LHQ_PLOT_MAX_CASES)
        return lhq_error_set(err, LHQ_EINVAL, "plot: a trend chart has 1 to %d modes and 1 to "
                             "%d load factors (got %d, %d)", LHQ_PLOT_MAX_SERIES,
                             LHQ_PLOT_MAX_CASES, tc->nmodes, tc->ncases);
    double nlo = INFINITY, nhi = -INFINITY, wlo = INFINITY, whi = -INFINITY;
    double zlo = 0, zhi = 1e-300; /* the damping axis always shows zeta = 0 */
    for (int c = 0; c < tc->ncases; c++) {
        if (!isfinite(tc->n[c]))
            return lhq_error_set(err, LHQ_EVALUE, "plot: trend chart: load factor %d (%g) is "
                                 "not finite", c + 1, tc->n[c]);
        nlo = fmin(nlo, tc->n[c]);
        nhi = fmax(nhi, tc->n[c]);
        for (int s = 0; s < tc->nmodes; s++) {
            double w = tc->omega[s][c], z = tc->zeta[s][c];
            if (isfinite(w) && w > 0) {
                wlo = fmin(wlo, w);
                whi = fmax(whi, w);
            }
            if (isfinite(z)) {
                zlo = fmin(zlo, z);
                zhi = fmax(zhi, z);
            }
        }
    }
    if (!(whi >= wlo))
        return lhq_error_set(err, LHQ_EVALUE, "plot: trend chart: no mode has a finite "
                             "positive natural frequency");
    double pad = nhi > nlo ? 0.08 * (nhi - nlo) : 0.5;
    double x0 = nlo - pad, x1 = nhi + pad;
    double ly0 = floor(log10(wlo) - 0.05), ly1 = ceil(log10(whi) + 0.05);
    double zp = 0.08 * (zhi - zlo) + 0.02;
    lhq_fig *fig = lhq_fig_open(path, TREND_W, TREND_H, err);
    if (!fig)
        return LHQ_EIO;
    pladv(0);
    plschr(0, 0.9);
    /* the title across the top, the legend under it, then the panels */
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plcol0(1);
    lhq_fig_ptex(0.5, 0.965, 1, 0, 0.5, title);
    for (int panel = 0; panel < 2; panel++) {
        plvpor(0.16, 0.96, panel ? 0.09 : 0.53, panel ? 0.43 : 0.86);
        if (panel)
            plwind(x0, x1, zlo - zp, zhi + zp);
        else
            plwind(x0, x1, ly0, ly1);
        plcol0(9);
        plbox("g", 0, 0, panel ? "g" : "g", 0, 0);
        plcol0(1);
        plbox(panel ? "bcnst" : "bcst", 0, 0, panel ? "bcnstv" : "bcnstvl", 0, 0);
        lhq_fig_title(panel ? "load factor n (g)" : "", panel ? "damping ratio #gz" :
                      "natural frequency #gw#dn#u (rad/s)", "");
        if (panel && zlo - zp < 0) { /* the stability boundary */
            plcol0(1);
            pllsty(2);
            PLFLT xs[2] = {x0, x1}, ys[2] = {0, 0};
            plline(2, xs, ys);
            pllsty(1);
        }
        for (int s = 0; s < tc->nmodes; s++)
            series(tc, s, panel ? tc->zeta[s] : tc->omega[s], !panel);
    }
    /* the legend: one row under the title, a marker and a line per mode */
    plvpor(0.10, 0.96, 0.88, 0.93);
    plwind(0, 1, 0, 1);
    double step = 1.0 / tc->nmodes;
    for (int s = 0; s < tc->nmodes; s++) {
        PLFLT xs[2] = {s * step, s * step + 0.06}, ys[2] = {0.5, 0.5};
        PLFLT xm = s * step + 0.03, ym = 0.5;
        plcol0(2 + s % 9);
        plwidth(2.0);
        plline(2, xs, ys);
        plwidth(1.0);
        plpoin(1, &xm, &ym, sym[s % 8]);
        plcol0(1);
        lhq_fig_ptex(s * step + 0.08, 0.5, 1, 0, 0, tc->labels[s] ? tc->labels[s] : "?");
    }
    return lhq_fig_close(fig, err);
}
