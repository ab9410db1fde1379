/* loadhq — layout helpers of the plot layer (see fig_layout.h). */
#include "plot/fig_layout.h"
#include "plot/fig_internal.h"

#include <math.h>
#include <plplot/plplot.h>
#include <stdlib.h>

int lhq_fig_boxes_overlap(const lhq_fig_box *a, const lhq_fig_box *b)
{
    return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

static int inside(const lhq_fig_box *b, const lhq_fig_box *frame)
{
    return b->x0 >= frame->x0 && b->x1 <= frame->x1 && b->y0 >= frame->y0 &&
           b->y1 <= frame->y1;
}

int lhq_fig_place_labels(int n, const double *x, const double *y, const double *w,
                         const double *h, double r, double gap, const lhq_fig_box *frame,
                         int navoid, const lhq_fig_box *avoid, lhq_fig_box *box, int *ring)
{
    /* right first (where a reader looks for a point's name), then round the
     * point counter-clockwise */
    static const int dir[8][2] = {{1, 0},  {1, 1},   {0, 1},  {-1, 1},
                                  {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    /* rings further out (with a leader line) for a cluster: nine CAP points of
     * one aircraft lie within a few per cent of each other on log axes */
    static const double far[] = {1.0, 2.0, 4.0, 6.0, 8.0, 12.0};
    const int nfar = (int)(sizeof far / sizeof far[0]);
    int placed = 0;
    for (int i = 0; i < n; i++) {
        ring[i] = 0;
        for (int k = 0; k < nfar && !ring[i]; k++)
            for (int c = 0; c < 8 && !ring[i]; c++) {
                const double d = far[k] * (r + gap);
                const int dx = dir[c][0], dy = dir[c][1];
                lhq_fig_box b;
                b.x0 = dx > 0 ? x[i] + d : dx < 0 ? x[i] - d - w[i] : x[i] - 0.5 * w[i];
                b.y0 = dy > 0 ? y[i] + d : dy < 0 ? y[i] - d - h[i] : y[i] - 0.5 * h[i];
                b.x1 = b.x0 + w[i];
                b.y1 = b.y0 + h[i];
                int ok = inside(&b, frame);
                for (int j = 0; ok && j < i; j++)
                    ok = !(ring[j] && lhq_fig_boxes_overlap(&b, &box[j]));
                for (int j = 0; ok && j < navoid; j++)
                    ok = !lhq_fig_boxes_overlap(&b, &avoid[j]);
                for (int j = 0; ok && j < n; j++) {
                    const lhq_fig_box m = {x[j] - r, y[j] - r, x[j] + r, y[j] + r};
                    ok = !lhq_fig_boxes_overlap(&b, &m);
                }
                if (ok) {
                    box[i] = b;
                    ring[i] = k + 1;
                    placed++;
                }
            }
    }
    return placed;
}

double lhq_fig_tick_step(double lo, double hi, const double *steps, int nsteps, int max_ticks)
{
    for (int k = 0; k < nsteps; k++) {
        const double s = steps[k];
        if (ceil(hi / s) - floor(lo / s) <= max_ticks)
            return s;
    }
    return steps[nsteps - 1];
}

static double axis(double *lo, double *hi, const double *steps, int nsteps)
{
    const double s = lhq_fig_tick_step(*lo, *hi, steps, nsteps, 8);
    double a = floor(*lo / s) * s, b = ceil(*hi / s) * s;
    if (b - a < s) { /* a flat curve (a constant, or a single multiple of the step) */
        a -= s;
        b += s;
    }
    *lo = a;
    *hi = b;
    return s;
}

double lhq_fig_phase_axis(double *lo, double *hi)
{
    static const double steps[5] = {30, 45, 90, 180, 360};
    return axis(lo, hi, steps, 5);
}

double lhq_fig_db_axis(double *lo, double *hi)
{
    static const double steps[7] = {5, 10, 20, 40, 50, 100, 200};
    return axis(lo, hi, steps, 7);
}

int lhq_fig_text_chars(const char *s)
{
    int n = 0;
    for (; *s; s++) {
        if (((unsigned char)*s & 0xC0) == 0x80)
            continue; /* a continuation byte of a UTF-8 character */
        if (s[0] == '#' && s[1] == '#')
            s++;
        n++;
    }
    return n;
}

void lhq_fig_line_size(double *lx, double *ly, double *ht_mm)
{
    PLFLT def, ht, x0, x1, y0, y1;
    plgchr(&def, &ht);
    plgspa(&x0, &x1, &y0, &y1);
    *lx = ht / (x1 - x0);
    *ly = ht / (y1 - y0);
    if (ht_mm)
        *ht_mm = ht;
}

double lhq_fig_text_lines(int nchars)
{
    return 0.82 * nchars;
}

double lhq_fig_fit_scale(int nchars, double avail)
{
    double lx, ly;
    lhq_fig_line_size(&lx, &ly, NULL);
    const double need = lhq_fig_text_lines(nchars) * lx;
    if (need <= avail)
        return 1.0;
    return fmax(0.5, avail / need);
}

void lhq_fig_map_get(lhq_fig_map *m)
{
    PLFLT a, b, c, d;
    plgvpd(&a, &b, &c, &d);
    m->vx0 = a;
    m->vx1 = b;
    m->vy0 = c;
    m->vy1 = d;
    plgvpw(&a, &b, &c, &d);
    m->wx0 = a;
    m->wx1 = b;
    m->wy0 = c;
    m->wy1 = d;
    plgspa(&a, &b, &c, &d);
    m->pw = b - a;
    m->ph = d - c;
}

double lhq_fig_xmm(const lhq_fig_map *m, double wx)
{
    return (m->vx0 + (wx - m->wx0) / (m->wx1 - m->wx0) * (m->vx1 - m->vx0)) * m->pw;
}

double lhq_fig_ymm(const lhq_fig_map *m, double wy)
{
    return (m->vy0 + (wy - m->wy0) / (m->wy1 - m->wy0) * (m->vy1 - m->vy0)) * m->ph;
}

double lhq_fig_xw(const lhq_fig_map *m, double xmm)
{
    return m->wx0 + (xmm / m->pw - m->vx0) / (m->vx1 - m->vx0) * (m->wx1 - m->wx0);
}

double lhq_fig_yw(const lhq_fig_map *m, double ymm)
{
    return m->wy0 + (ymm / m->ph - m->vy0) / (m->vy1 - m->vy0) * (m->wy1 - m->wy0);
}

lhq_fig_box lhq_fig_vp_box(const lhq_fig_map *m, double x0, double y0, double x1, double y1)
{
    const double ax = m->vx1 - m->vx0, ay = m->vy1 - m->vy0;
    lhq_fig_box b = {(m->vx0 + x0 * ax) * m->pw, (m->vy0 + y0 * ay) * m->ph,
                     (m->vx0 + x1 * ax) * m->pw, (m->vy0 + y1 * ay) * m->ph};
    return b;
}

int lhq_fig_point_labels(int n, const double *wx, const double *wy, const char *const *text,
                         const int *col, double scale, double r_mm, int navoid,
                         const lhq_fig_box *avoid)
{
    if (n > LHQ_FIG_LABELS_MAX)
        n = LHQ_FIG_LABELS_MAX;
    if (n <= 0)
        return 0;
    double *buf = malloc(sizeof(double) * 4 * (size_t)n);
    lhq_fig_box *box = malloc(sizeof *box * (size_t)n);
    int *ring = malloc(sizeof *ring * (size_t)n);
    if (!buf || !box || !ring) { /* out of memory: the figure without its labels */
        free(buf);
        free(box);
        free(ring);
        return 0;
    }
    double *mx = buf, *my = buf + n, *w = buf + 2 * n, *h = buf + 3 * n;
    lhq_fig_map m;
    lhq_fig_map_get(&m);
    PLFLT def, ht;
    plgchr(&def, &ht);
    const double cht = def * scale; /* the labels' character height, mm */
    for (int i = 0; i < n; i++) {
        mx[i] = lhq_fig_xmm(&m, wx[i]);
        my[i] = lhq_fig_ymm(&m, wy[i]);
        w[i] = cht * (lhq_fig_text_lines(lhq_fig_text_chars(text[i])) + 0.4);
        h[i] = 1.5 * cht; /* ascenders and descenders, centred on the reference */
    }
    const lhq_fig_box frame = lhq_fig_vp_box(&m, 0, 0, 1, 1);
    const int placed =
        lhq_fig_place_labels(n, mx, my, w, h, r_mm, 0.4 * cht, &frame, navoid, avoid, box, ring);
    plschr(0, scale);
    for (int i = 0; i < n; i++) {
        if (!ring[i])
            continue;
        plcol0(col[i]);
        if (ring[i] > 1) { /* far from its point: a leader to the box's nearest edge */
            PLFLT lx[2] = {wx[i], lhq_fig_xw(&m, fmin(fmax(mx[i], box[i].x0), box[i].x1))};
            PLFLT ly[2] = {wy[i], lhq_fig_yw(&m, fmin(fmax(my[i], box[i].y0), box[i].y1))};
            plwidth(0.5);
            plline(2, lx, ly);
            plwidth(1.0);
        }
        /* plptex's reference point is the middle of the text's height */
        lhq_fig_ptex(lhq_fig_xw(&m, 0.5 * (box[i].x0 + box[i].x1)),
                     lhq_fig_yw(&m, 0.5 * (box[i].y0 + box[i].y1)), 1, 0, 0.5, text[i]);
    }
    plschr(0, ht / def); /* the scale as found */
    free(buf);
    free(box);
    free(ring);
    return placed;
}

int lhq_fig_gain_phase_range(int ns, int npts, const double *const *mag,
                             const double *const *phase, int jointly, double r[4])
{
    r[0] = r[2] = 1e300;
    r[1] = r[3] = -1e300;
    for (int s = 0; s < ns; s++)
        for (int i = 0; i < npts; i++) {
            const int fm = isfinite(mag[s][i]), fp = isfinite(phase[s][i]);
            if (fm && (fp || !jointly)) {
                r[0] = fmin(r[0], mag[s][i]);
                r[1] = fmax(r[1], mag[s][i]);
            }
            if (fp && (fm || !jointly)) {
                r[2] = fmin(r[2], phase[s][i]);
                r[3] = fmax(r[3], phase[s][i]);
            }
        }
    return r[1] >= r[0] && r[3] >= r[2];
}
