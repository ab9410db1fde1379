/* loadhq — piecewise-linear tables (see include/loadhq/table.h). */
#include "loadhq/table.h"

void lhq_table_const(lhq_table *t, double value)
{
    t->n = 1;
    t->x[0] = 0.0;
    t->y[0] = value;
}

int lhq_table_contains(const lhq_table *t, double x)
{
    if (t->n <= 1)
        return 1;
    return x >= t->x[0] && x <= t->x[t->n - 1];
}

lhq_status lhq_table_eval(const lhq_table *t, double x, int allow_extrapolation,
                          double *y)
{
    if (t->n <= 1) {
        *y = t->y[0];
        return LHQ_OK;
    }
    if (!lhq_table_contains(t, x) && !allow_extrapolation)
        return LHQ_ERANGE;
    /* segment k spans x[k]..x[k+1]; end segments extend outward */
    int k = 0;
    while (k < t->n - 2 && x > t->x[k + 1])
        k++;
    double f = (x - t->x[k]) / (t->x[k + 1] - t->x[k]);
    *y = t->y[k] + f * (t->y[k + 1] - t->y[k]);
    return LHQ_OK;
}

/* Integral of the piecewise-linear function over [a, b] (a < b), with the
 * end segments extended linearly. */
static double table_integral(const lhq_table *t, double a, double b)
{
    double sum = 0.0, x = a, ya;
    lhq_table_eval(t, a, 1, &ya);
    for (int k = 0; k < t->n; k++) {
        if (t->x[k] <= x)
            continue;
        if (t->x[k] >= b)
            break;
        sum += 0.5 * (ya + t->y[k]) * (t->x[k] - x);
        x = t->x[k];
        ya = t->y[k];
    }
    double yb;
    lhq_table_eval(t, b, 1, &yb);
    return sum + 0.5 * (ya + yb) * (b - x);
}

lhq_status lhq_table_mean(const lhq_table *t, double a, double b, int allow_extrapolation,
                          double *y)
{
    if (t->n <= 1) {
        *y = t->y[0];
        return LHQ_OK;
    }
    if (!allow_extrapolation && (!lhq_table_contains(t, a) || !lhq_table_contains(t, b)))
        return LHQ_ERANGE;
    if (a == b)
        return lhq_table_eval(t, a, 1, y);
    double lo = a < b ? a : b, hi = a < b ? b : a;
    *y = table_integral(t, lo, hi) / (hi - lo);
    return LHQ_OK;
}
