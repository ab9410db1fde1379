/* loadhq — sweep axes: lists "1,2,3" and ranges "lo:hi:count" (sweep.h). */
#include "loadhq/sweep.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* one number of an axis, the whole of [s, end) */
static int num(const char *s, const char *end, double *x)
{
    char buf[64];
    size_t n = (size_t)(end - s);
    if (n == 0 || n >= sizeof buf)
        return -1;
    memcpy(buf, s, n);
    buf[n] = 0;
    char *e;
    errno = 0;
    *x = strtod(buf, &e);
    return (e == buf || *e || errno == ERANGE || !isfinite(*x)) ? -1 : 0;
}

/* lo:hi:step=DX as the count of values lo + i DX up to hi (within 1e-9 DX),
 * hi moved onto the last of them */
static lhq_status step_range(const char *what, const char *text, const char *step, double lo,
                             double hi, double scale, lhq_sweep_axis *out, lhq_error *err)
{
    double dx;
    if (num(step, step + strlen(step), &dx) || !(dx > 0) || hi < lo)
        return lhq_error_set(err, LHQ_EVALUE, "%s: '%s': expected lo:hi:step=DX with a step "
                             "DX > 0 and hi >= lo", what, text);
    const double span = (hi - lo) / dx;
    if (!(span < (double)LHQ_SWEEP_AXIS_MAX))
        return lhq_error_set(err, LHQ_EVALUE, "%s: '%s': more than %ld values", what, text,
                             (long)LHQ_SWEEP_AXIS_MAX);
    long n = (long)floor(span + 1e-9) + 1;
    out->is_range = 1;
    out->count = n;
    out->lo = lo * scale;
    out->hi = (lo + (double)(n - 1) * dx) * scale;
    if (!isfinite(out->lo) || !isfinite(out->hi))
        return lhq_error_set(err, LHQ_EVALUE, "%s: '%s' is out of range", what, text);
    return LHQ_OK;
}

lhq_status lhq_sweep_axis_parse(const char *what, const char *text, double scale,
                                lhq_sweep_axis *out, lhq_error *err)
{
    memset(out, 0, sizeof *out);
    if (!text || !*text)
        return lhq_error_set(err, LHQ_EVALUE, "%s: empty (expected a list 1,2,3 or a range "
                             "lo:hi:count)", what);
    const char *c1 = strchr(text, ':');
    if (c1) {
        const char *c2 = strchr(c1 + 1, ':');
        char *e;
        double lo, hi;
        if (!c2 || strchr(c2 + 1, ':') || num(text, c1, &lo) || num(c1 + 1, c2, &hi))
            return lhq_error_set(err, LHQ_EVALUE, "%s: '%s': expected a range lo:hi:count of "
                                 "finite numbers", what, text);
        /* the third field: a count, bare as always or spelled count=N, or
         * step=DX, the values lo, lo + DX, ... up to hi (docs/cli.md, Ranges) */
        const char *third = c2 + 1;
        if (strncmp(third, "count=", 6) == 0)
            third += 6;
        else if (strncmp(third, "step=", 5) == 0)
            return step_range(what, text, third + 5, lo, hi, scale, out, err);
        errno = 0;
        long n = strtol(third, &e, 10);
        if (e == third || *e || errno == ERANGE || n < 1 || n > LHQ_SWEEP_AXIS_MAX)
            return lhq_error_set(err, LHQ_EVALUE, "%s: '%s': the count must be an integer "
                                 "from 1 to %ld", what, text, (long)LHQ_SWEEP_AXIS_MAX);
        if (n > 1 && hi == lo)
            return lhq_error_set(err, LHQ_EVALUE, "%s: '%s': %ld values from %g to %g (lo "
                                 "equals hi: give the count 1)", what, text, n, lo, hi);
        out->is_range = 1;
        out->count = n;
        out->lo = lo * scale;
        out->hi = hi * scale;
        if (!isfinite(out->lo) || !isfinite(out->hi))
            return lhq_error_set(err, LHQ_EVALUE, "%s: '%s' is out of range", what, text);
        return LHQ_OK;
    }
    const char *s = text;
    for (;;) {
        const char *e = strchr(s, ',');
        if (!e)
            e = s + strlen(s);
        double x;
        if (out->count >= LHQ_SWEEP_LIST_MAX)
            return lhq_error_set(err, LHQ_EVALUE, "%s: more than %d values in a list (give a "
                                 "range lo:hi:count)", what, LHQ_SWEEP_LIST_MAX);
        if (num(s, e, &x) || !isfinite(x * scale))
            return lhq_error_set(err, LHQ_EVALUE, "%s: '%.*s' is not a finite number (in "
                                 "'%s')", what, (int)(e - s), s, text);
        out->list[out->count++] = x * scale;
        if (!*e)
            break;
        s = e + 1;
    }
    return LHQ_OK;
}

/* value i of count: lo + i (hi - lo)/(count - 1), the last exactly hi */
double lhq_sweep_axis_value(const lhq_sweep_axis *a, long i)
{
    if (!a->is_range)
        return a->list[i];
    if (a->count <= 1 || i <= 0)
        return a->lo;
    if (i >= a->count - 1)
        return a->hi;
    return a->lo + (double)i * (a->hi - a->lo) / (double)(a->count - 1);
}
