/* loadhq — the drawing primitives of figures.c for the other figure files
 * of the plot layer (sweep_figures.c): a figure begun and finished under
 * the PLplot lock, plain-text labels, the MIL-F-8785C short-period bounds.
 * Internal to the plot layer. */
#ifndef LOADHQ_FIG_INTERNAL_H
#define LOADHQ_FIG_INTERNAL_H

#include "loadhq/plot.h"

#include <stddef.h>

typedef struct lhq_fig lhq_fig;

/* begin(): the temporary file opened, the PLplot lock taken, the page set
 * up (w x h pixels, the colours of figures.c); NULL with err filled. */
lhq_fig *lhq_fig_open(const char *path, int w, int h, lhq_error *err);
/* finish(): plend, the lock given back, the file checked and renamed into
 * place (or removed); frees fig. */
lhq_status lhq_fig_close(lhq_fig *fig, lhq_error *err);

void lhq_fig_ptex(double x, double y, double dx, double dy, double just, const char *text);
void lhq_fig_mtex(const char *side, double disp, double pos, double just, const char *text);
void lhq_fig_title(const char *xlabel, const char *ylabel, const char *title);
/* The axes of lhq_plot_cap's chart (log10 ranges) in the current viewport. */
void lhq_fig_sp_axes(double lx0, double lx1, double ly0, double ly1, const char *title);
/* The level bounds of lhq_plot_cap (log10 axes) over n/alpha [xlo, xhi]. */
void lhq_fig_sp_bounds(const lhq_sp_region level[3], double xlo, double xhi);

/* SVG made smaller before it is put in place (svg_compact.c): numbers in
 * attribute values rounded to 0.01 (trailing zeros dropped), in place; the
 * new length. */
size_t lhq_svg_round(char *s, size_t n);
/* Consecutive stroke-only opaque <path>s of one style and transform joined
 * into one path of subpaths (the same picture), s[0..n) into out, which holds
 * 2 n + 64 bytes; the length written. */
size_t lhq_svg_merge(const char *s, size_t n, char *out);
/* Then s[0..n) into out (2 n + 64 bytes): each <path>'s data as the shorter of
 * absolute and relative per command, numbers at their shortest; one-segment
 * round-capped subpaths that meet joined (with round joins: the same cover);
 * glyph outlines in tenths, scaled by 0.1; white space between tags dropped.
 * The length written. */
size_t lhq_svg_paths(const char *s, size_t n, char *out);
/* Then each glyph's <symbol> as its <path> with the symbol's id (the same
 * picture), in place; the new length. */
size_t lhq_svg_glyphs(char *s, size_t n);

/* The indices of the points of (x, y), x non-decreasing, that draw the same
 * polyline into `buckets` pixel columns (thin.c, M4: per column the first, the
 * lowest, the highest and the last point, in x order); all n of them when
 * n <= 4 buckets, or when x is not finite and non-decreasing over a span or a
 * y is not finite (a gap would be bridged).  idx holds max(n, 4 buckets) ints;
 * the count. */
int lhq_thin_m4(const double *x, const double *y, int n, int buckets, int *idx);

#endif
