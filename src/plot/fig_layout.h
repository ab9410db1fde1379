/* loadhq — layout helpers of the plot layer (issue 14 item 4): margins from
 * the character height, tick steps on which grid and labels coincide, and
 * the greedy placement of point labels that do not overlap.  The placement
 * and the steps are plain geometry (no PLplot), so they are tested alone
 * (tests/test_figures.c).  Internal to the plot layer. */
#ifndef LOADHQ_FIG_LAYOUT_H
#define LOADHQ_FIG_LAYOUT_H

/* A box, x0 <= x1, y0 <= y1, in any one coordinate system. */
typedef struct {
    double x0, y0, x1, y1;
} lhq_fig_box;

/* Whether two boxes overlap (touching edges do not). */
int lhq_fig_boxes_overlap(const lhq_fig_box *a, const lhq_fig_box *b);

/* Greedy label placement: label i, w[i] x h[i], beside the point (x[i], y[i])
 * whose marker is a box of half-size r.  Candidate positions, in order: right,
 * above right, above, above left, left, below left, below, below right of the
 * marker, at a gap `gap`, then the same eight 2, 4, 6, 8 and 12 times as far.
 * Each label takes the first candidate that lies inside `frame`, overlaps no
 * label placed before it, no marker (every point's, the label's own
 * included) and none of the navoid boxes `avoid` (a legend; may be NULL),
 * else it is left out.  box[i] the box taken, ring[i] 1 to 6
 * (the distance; a caller may draw a leader line beyond the first), 0 when
 * left out.  Returns the number placed.  Labels go in the order given, so
 * the first ones are never left out for later ones. */
int lhq_fig_place_labels(int n, const double *x, const double *y, const double *w,
                         const double *h, double r, double gap, const lhq_fig_box *frame,
                         int navoid, const lhq_fig_box *avoid, lhq_fig_box *box, int *ring);

/* The tick step of a linear axis over [lo, hi] from steps[0 .. nsteps-1]
 * (increasing): the smallest that gives at most max_ticks intervals (the
 * largest if none does); the axis limits are then floor(lo / step) * step
 * and ceil(hi / step) * step, so that grid lines, ticks and labels coincide. */
double lhq_fig_tick_step(double lo, double hi, const double *steps, int nsteps, int max_ticks);

/* The phase axis (deg): steps 30, 45, 90, 180 or 360, at most 8 intervals;
 * *lo and *hi widened to multiples of the step (an empty range by one step
 * each side). */
double lhq_fig_phase_axis(double *lo, double *hi);

/* The decibel axis: steps 5, 10, 20, 40, 50, 100, 200, at most 8 intervals,
 * the limits widened as lhq_fig_phase_axis's. */
double lhq_fig_db_axis(double *lo, double *hi);
/* The range of the finite gains (r[0], r[1]) and phases (r[2], r[3]) of ns
 * curves of npts points (Bode, Nichols); `jointly`: only points whose gain
 * and phase are both finite (a Nichols point needs both).  0 when a range is
 * empty (nothing finite to draw). */
int lhq_fig_gain_phase_range(int ns, int npts, const double *const *mag,
                             const double *const *phase, int jointly, double r[4]);

/* Characters of a UTF-8 string as drawn (a PLplot escape "##" one glyph). */
int lhq_fig_text_chars(const char *s);

/* What follows needs PLplot and an open figure (after pladv). */

/* One line of text at the current character height, as a fraction of the
 * page's width (*lx) and height (*ly): margins in lines fit the labels
 * whatever the page size.  *ht_mm the character height in mm. */
void lhq_fig_line_size(double *lx, double *ly, double *ht_mm);

/* The width of `nchars` characters in lines (DejaVu Sans, cairo's default
 * face: digits 0.82 of PLplot's character height, measured from the SVG;
 * capitals up to 1.2, so long capitalised text is under-estimated). */
double lhq_fig_text_lines(int nchars);

/* The character scale (plschr) that fits `nchars` characters across a
 * fraction `avail` of the page: 1 if they fit, else smaller, never below
 * 0.5. */
double lhq_fig_fit_scale(int nchars, double avail);

/* The current viewport and window as a map between world coordinates and
 * mm on the page (plgvpd, plgvpw, plgspa). */
typedef struct {
    double vx0, vx1, vy0, vy1; /* viewport, normalized */
    double wx0, wx1, wy0, wy1; /* window, world */
    double pw, ph;             /* page, mm */
} lhq_fig_map;

void lhq_fig_map_get(lhq_fig_map *m);
double lhq_fig_xmm(const lhq_fig_map *m, double wx);
double lhq_fig_ymm(const lhq_fig_map *m, double wy);
double lhq_fig_xw(const lhq_fig_map *m, double xmm);
double lhq_fig_yw(const lhq_fig_map *m, double ymm);
/* The box of the viewport's normalized coordinates [x0, x1] x [y0, y1] in mm. */
lhq_fig_box lhq_fig_vp_box(const lhq_fig_map *m, double x0, double y0, double x1, double y1);

/* Labels text[i] beside the points (wx[i], wy[i]) of the current window,
 * whose markers are r_mm in half size, drawn at character scale `scale` in
 * colour col[i] (cmap0) where lhq_fig_place_labels finds them room inside the
 * viewport, clear of the navoid boxes `avoid` (mm); a label placed beyond the
 * first ring gets a thin leader line to its point.  Plain text (as
 * lhq_fig_ptex).  Returns the number placed; at most LHQ_FIG_LABELS_MAX
 * labels (the rest are left out). */
#define LHQ_FIG_LABELS_MAX 512
int lhq_fig_point_labels(int n, const double *wx, const double *wy, const char *const *text,
                         const int *col, double scale, double r_mm, int navoid,
                         const lhq_fig_box *avoid);

#endif
