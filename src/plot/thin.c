/* loadhq — a dense curve thinned for drawing, its extrema kept (fig_internal.h).
 * M4 (Jugel et al., "M4: A Visualization-Oriented Time Series Data
 * Aggregation", PVLDB 7(10), 2014): with the x range cut into one bucket per
 * pixel column, a polyline through each bucket's first, lowest, highest and
 * last points (in x order) draws the same pixels as the whole series, and
 * every peak is one of the points kept. */
#include "plot/fig_internal.h"

#include <math.h>

/* Whether M4's premise holds: x finite and non-decreasing over a span, y
 * finite.  A gap (NaN) inside a bucket would be bridged by the polyline
 * through the bucket's points, an infinite y has no pixel, and x out of order
 * has no columns: such a series is drawn whole (review of issue 14). */
static int m4_applies(const double *x, const double *y, int n)
{
    if (!(isfinite(x[0]) && isfinite(x[n - 1]) && x[n - 1] > x[0]))
        return 0;
    for (int i = 0; i < n; i++)
        if (!isfinite(y[i]) || !isfinite(x[i]) || (i > 0 && x[i] < x[i - 1]))
            return 0;
    return 1;
}

int lhq_thin_m4(const double *x, const double *y, int n, int buckets, int *idx)
{
    if (buckets < 1 || n <= 4 * buckets || !m4_applies(x, y, n)) {
        for (int i = 0; i < n; i++)
            idx[i] = i;
        return n;
    }
    const double x0 = x[0], span = x[n - 1] - x[0];
    int m = 0;
    for (int i = 0; i < n;) {
        /* the bucket of x[i]: the pixel column it falls in */
        int b = span > 0 ? (int)floor((x[i] - x0) / span * buckets) : 0;
        b = b < 0 ? 0 : b >= buckets ? buckets - 1 : b;
        int first = i, last = i, lo = -1, hi = -1;
        for (; i < n; i++) {
            int bi = span > 0 ? (int)floor((x[i] - x0) / span * buckets) : 0;
            bi = bi < 0 ? 0 : bi >= buckets ? buckets - 1 : bi;
            if (bi != b)
                break;
            last = i;
            if (isfinite(y[i])) { /* a gap (NaN) is not an extremum */
                if (lo < 0 || y[i] < y[lo])
                    lo = i;
                if (hi < 0 || y[i] > y[hi])
                    hi = i;
            }
        }
        int k[4] = {first, lo < hi ? lo : hi, lo < hi ? hi : lo, last};
        for (int j = 0; j < 4; j++)
            if (k[j] >= 0 && (m == 0 || k[j] > idx[m - 1]))
                idx[m++] = k[j];
    }
    return m;
}
