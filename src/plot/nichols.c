/* loadhq — the Nichols chart (include/loadhq/plot.h, lhq_plot_nichols):
 * gain (dB) against phase (deg), the curves of a Bode plot marked with
 * their frequency (`loadhq bode --nichols`). */
#include "loadhq/plot.h"
#include "plot/fig_internal.h"
#include "plot/fig_layout.h"

#include <math.h>
#include <plplot/plplot.h>
#include <stdio.h>
#include <string.h>

enum { MARKS_PER_CURVE = 16, MAX_MARKS = LHQ_PLOT_MAX_SERIES * MARKS_PER_CURVE };

/* The frequencies marked: the decades inside [w0, w1], and 2 and 5 times
 * them when there are fewer than three; at most MARKS_PER_CURVE, every
 * k-th decade when there are more.  Returns the count. */
static int mark_freqs(double w0, double w1, double *f)
{
    const int d0 = (int)ceil(log10(w0) - 1e-9), d1 = (int)floor(log10(w1) + 1e-9);
    const int nd = d1 - d0 + 1;
    int n = 0;
    if (nd >= 3) {
        const int every = (nd + MARKS_PER_CURVE - 1) / MARKS_PER_CURVE;
        for (int d = d0; d <= d1 && n < MARKS_PER_CURVE; d += every)
            f[n++] = pow(10.0, d);
        return n;
    }
    static const double mult[3] = {1, 2, 5};
    for (int d = d0 - 1; d <= d1 && n < MARKS_PER_CURVE; d++)
        for (int m = 0; m < 3 && n < MARKS_PER_CURVE; m++) {
            const double v = mult[m] * pow(10.0, d);
            if (v >= w0 * (1 - 1e-12) && v <= w1 * (1 + 1e-12))
                f[n++] = v;
        }
    return n;
}

/* The curve's (phase, gain) at omega = f by linear interpolation in log
 * omega between the samples around it; 0 when either is a gap or the
 * phase steps by more than 90 deg between them (a root on the axis). */
static int curve_at(int npts, const double *om, const double *mag, const double *ph, double f,
                    double *px, double *py)
{
    for (int i = 0; i + 1 < npts; i++) {
        if (!(om[i] <= f && f <= om[i + 1]))
            continue;
        if (!isfinite(mag[i]) || !isfinite(mag[i + 1]) || !isfinite(ph[i]) ||
            !isfinite(ph[i + 1]) || fabs(ph[i + 1] - ph[i]) > 90.0)
            return 0;
        const double t = (log10(f) - log10(om[i])) / (log10(om[i + 1]) - log10(om[i]));
        *px = ph[i] + t * (ph[i + 1] - ph[i]);
        *py = mag[i] + t * (mag[i + 1] - mag[i]);
        return 1;
    }
    return 0;
}

/* The curve as polylines between its gaps. */
static void draw_curve(int npts, const double *mag, const double *ph)
{
    PLFLT x[512], y[512];
    int k = 0;
    for (int i = 0; i <= npts; i++) {
        const int ok = i < npts && isfinite(mag[i]) && isfinite(ph[i]);
        if (ok) {
            x[k] = ph[i];
            y[k] = mag[i];
            k++;
        }
        if ((!ok || k == 512) && k > 0) {
            if (k > 1)
                plline(k, x, y);
            /* a full buffer goes on from its last point */
            const int more = ok && i + 1 < npts;
            if (more) {
                x[0] = x[k - 1];
                y[0] = y[k - 1];
            }
            k = more ? 1 : 0;
        }
    }
}

/* The frequency marks of every curve, and their labels where they fit
 * without covering another label or a mark (lhq_fig_point_labels). */
static void frequency_marks(int ns, int npts, const double *om, const double *const *mag,
                            const double *const *ph)
{
    double f[MARKS_PER_CURVE];
    const int nf = mark_freqs(om[0], om[npts - 1], f);
    double wx[MAX_MARKS], wy[MAX_MARKS];
    char lab[MAX_MARKS][24];
    const char *text[MAX_MARKS];
    int col[MAX_MARKS], n = 0;
    for (int s = 0; s < ns; s++)
        for (int k = 0; k < nf; k++) {
            if (!curve_at(npts, om, mag[s], ph[s], f[k], &wx[n], &wy[n]))
                continue;
            snprintf(lab[n], sizeof lab[n], "%g", f[k]);
            text[n] = lab[n];
            col[n] = 2 + s % 9;
            PLFLT px = wx[n], py = wy[n];
            plcol0(col[n]);
            plssym(0, 0.7);
            plpoin(1, &px, &py, 17); /* a filled dot */
            n++;
        }
    plssym(0, 1.0);
    PLFLT def, ht;
    plgchr(&def, &ht);
    lhq_fig_point_labels(n, wx, wy, text, col, 0.6, 0.35 * def * 0.7, 0, NULL);
}

lhq_status lhq_plot_nichols(const char *path, const char *title, int ns,
                            const char *const *labels, int npts, const double *omega,
                            const double *const *mag, const double *const *phase,
                            lhq_error *err)
{
    if (ns < 1 || ns > LHQ_PLOT_MAX_SERIES || npts < 2)
        return lhq_error_set(err, LHQ_EINVAL, "plot: 1 to %d series of 2 or more points",
                             LHQ_PLOT_MAX_SERIES);
    for (int i = 0; i < npts; i++)
        if (!(omega[i] > 0) || !isfinite(omega[i]) || (i > 0 && !(omega[i] > omega[i - 1])))
            return lhq_error_set(err, LHQ_EINVAL, "plot: Nichols: the frequencies must be "
                                 "positive and increasing (omega[%d] = %g)", i, omega[i]);
    double r[4];
    if (!lhq_fig_gain_phase_range(ns, npts, mag, phase, 1, r))
        return lhq_error_set(err, LHQ_EVALUE, "plot: no finite points to draw");
    double mmin = r[0], mmax = r[1], pmin = r[2], pmax = r[3];
    /* limits on multiples of the steps: the grid lines are the ticks */
    const double mstep = lhq_fig_db_axis(&mmin, &mmax);
    const double pstep = lhq_fig_phase_axis(&pmin, &pmax);
    if (mmax == 0.0)
        mmax += mstep; /* the critical points inside the frame, not on it */
    lhq_fig *fig = lhq_fig_open(path, 900, 800, err);
    if (!fig)
        return err->code;
    pladv(0);
    double lx, ly;
    lhq_fig_line_size(&lx, &ly, NULL);
    /* the legend in a column right of the axes, as wide as its longest name */
    int wmax = 0;
    for (int s = 0; s < ns; s++)
        if (lhq_fig_text_chars(labels[s]) > wmax)
            wmax = lhq_fig_text_chars(labels[s]);
    const double right = 1.0 - (lhq_fig_text_lines(wmax) + 5.5) * lx;
    plvpor(7.0 * lx, right, 6.4 * ly, 1.0 - 4.0 * ly);
    plwind(pmin, pmax, mmin, mmax);
    plcol0(9);
    plbox("g", pstep, 0, "g", mstep, 0);
    plcol0(1);
    plbox("bcnst", pstep, pstep <= 90 ? (int)(pstep / 15 + 0.5) : 4, "bcnstv", mstep, 0);
    lhq_fig_title("phase (deg)", "gain (dB)", "");
    const double tscale = lhq_fig_fit_scale(lhq_fig_text_chars(title), 0.96);
    plschr(0, tscale);
    lhq_fig_mtex("t", 1.5 / tscale, 0.5, 0.5, title);
    plschr(0, 1.0);
    /* the critical points of a loop closed around this response */
    for (double c = -180.0 + 360.0 * ceil((pmin + 180.0) / 360.0); c <= pmax; c += 360.0)
        if (mmin <= 0 && 0 <= mmax) {
            PLFLT cx = c, cy = 0;
            plcol0(1);
            plssym(0, 1.6);
            plpoin(1, &cx, &cy, 2); /* "+" */
            plssym(0, 1.0);
        }
    for (int s = 0; s < ns; s++) {
        plcol0(2 + s % 9);
        plwidth(2.0);
        draw_curve(npts, mag[s], phase[s]);
        plwidth(1.0);
    }
    frequency_marks(ns, npts, omega, mag, phase);
    /* the legend, right of the axes (page coordinates) */
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    for (int s = 0; s < ns; s++) {
        const double ys0 = 1.0 - 4.6 * ly - 1.6 * ly * s;
        PLFLT xs[2] = {right + 1.0 * lx, right + 3.0 * lx}, ys[2] = {ys0, ys0};
        plcol0(2 + s % 9);
        plwidth(2.0);
        plline(2, xs, ys);
        plwidth(1.0);
        plcol0(1);
        lhq_fig_ptex(right + 3.5 * lx, ys0, 1, 0, 0, labels[s]);
    }
    plvpor(7.0 * lx, right, 6.4 * ly, 1.0 - 4.0 * ly);
    plcol0(1);
    plschr(0, 0.7);
    plmtex("b", 6.6, 0.0, 0.0, "dots: frequency (rad/s) as labelled; +: the critical point "
           "(-180 deg + k 360 deg, 0 dB)");
    plschr(0, 1.0);
    return lhq_fig_close(fig, err);
}
