/* loadhq — an input time history from CSV for `sim` (see include/loadhq/sim.h). */
#include "loadhq/sim.h"
#include "loadhq/units.h"
#include "loadhq/limits.h"
#include "loadhq/text.h"
#include "io/file_io.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CSV_LINE LHQ_CSV_LINE_MAX
/* "%.*s" arguments: at most 40 bytes of s, never cut inside a character */
#define SHOW(s) (int)lhq_utf8_prefix((s), strlen(s), 40), (s)

/* Split `line` in place at commas, trimming blanks; returns the field count
 * or -1 when there are more than `max`. */
static int split(char *line, char **f, int max)
{
    int nf = 0;
    char *s = line;
    for (;;) {
        if (nf == max)
            return -1;
        while (*s == ' ' || *s == '\t')
            s++;
        f[nf++] = s;
        char *c = strchr(s, ',');
        char *end = c ? c : s + strlen(s);
        char *t = end;
        while (t > s && (t[-1] == ' ' || t[-1] == '\t' || t[-1] == '\r' || t[-1] == '\n'))
            t--;
        if (!c) {
            *t = '\0';
            return nf;
        }
        *t = '\0';
        s = c + 1;
    }
}

lhq_status lhq_input_csv(const char *path, const lhq_ss *ss, double dt, int nsteps,
                         double *table, lhq_error *err)
{
    const int m = ss->nu;
    if (!(dt > 0) || nsteps < 0)
        return lhq_error_set(err, LHQ_EINVAL, "%s: bad sampling (dt %g, %d steps)", path, dt,
                             nsteps);
    FILE *fp;
    lhq_status ost = lhq_open_regular(path, &fp, err);
    if (ost)
        return ost;
    char line[CSV_LINE];
    char *f[LHQ_MAX_U + 2];
    int col[LHQ_MAX_U + 1]; /* model input of each data column */
    int ncol = 0, lineno = 0, nrows = 0;
    double *t = NULL, *v = NULL; /* the file's rows */
    int cap = 0;
    lhq_status st = LHQ_OK;
    /* header */
    for (;;) {
        if (!fgets(line, sizeof line, fp)) {
            st = lhq_error_set(err, LHQ_EPARSE, "%s: no header (expected t_s,<input>,...)", path);
            goto out;
        }
        lineno++;
        if (line[0] != '#' && strspn(line, " \t\r\n") != strlen(line))
            break;
    }
    if (!strchr(line, '\n') && !feof(fp)) {
        st = lhq_error_set(err, LHQ_EPARSE, "%s:%d: line longer than %d characters", path,
                           lineno, CSV_LINE - 2);
        goto out;
    }
    int nf = split(line, f, LHQ_MAX_U + 2);
    if (nf < 0) {
        st = lhq_error_set(err, LHQ_EPARSE, "%s:%d: more than %d columns: a model has at most "
                           "%d inputs (LHQ_MAX_U; this one has %d) after t_s", path, lineno,
                           LHQ_MAX_U + 2, LHQ_MAX_U, m);
        goto out;
    }
    if (nf < 2 || strcmp(f[0], "t_s") != 0) {
        st = lhq_error_set(err, LHQ_EPARSE,
                           "%s:%d: the header must be t_s then input names (got '%.*s')", path,
                           lineno, SHOW(f[0]));
        goto out;
    }
    ncol = nf - 1;
    for (int c = 0; c < ncol; c++) {
        col[c] = lhq_input_index(ss, f[c + 1]);
        if (col[c] < 0) {
            st = lhq_error_set(err, LHQ_EPARSE, "%s:%d: column %d: '%.*s' is not an input of "
                               "the model", path, lineno, c + 2, SHOW(f[c + 1]));
            goto out;
        }
        for (int d = 0; d < c; d++)
            if (col[d] == col[c]) {
                st = lhq_error_set(err, LHQ_EPARSE, "%s:%d: column %d: '%.*s' given twice",
                                   path, lineno, c + 2, SHOW(f[c + 1]));
                goto out;
            }
    }
    /* rows */
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        if (!strchr(line, '\n') && !feof(fp)) {
            st = lhq_error_set(err, LHQ_EPARSE, "%s:%d: line longer than %d characters", path,
                               lineno, CSV_LINE - 2);
            goto out;
        }
        if (line[0] == '#' || strspn(line, " \t\r\n") == strlen(line))
            continue;
        nf = split(line, f, LHQ_MAX_U + 2);
        if (nf != ncol + 1) {
            st = lhq_error_set(err, LHQ_EPARSE, "%s:%d: %d values, the header has %d", path,
                               lineno, nf < 0 ? LHQ_MAX_U + 2 : nf, ncol + 1);
            goto out;
        }
        if (nrows == LHQ_CSV_ROWS_MAX) {
            st = lhq_error_set(err, LHQ_ERANGE, "%s:%d: more than %d rows exceed the limit "
                               "(LHQ_CSV_ROWS_MAX)", path, lineno, LHQ_CSV_ROWS_MAX);
            goto out;
        }
        if (nrows == cap) {
            cap = cap ? 2 * cap : 256;
            if (cap > LHQ_CSV_ROWS_MAX)
                cap = LHQ_CSV_ROWS_MAX;
            double *nt = realloc(t, sizeof(double) * (size_t)cap);
            if (nt)
                t = nt;
            double *nv = nt ? realloc(v, sizeof(double) * (size_t)cap * (size_t)ncol) : NULL;
            if (!nt || !nv) {
                st = lhq_error_set(err, LHQ_ENOMEM, "%s: out of memory", path);
                goto out;
            }
            v = nv;
        }
        for (int c = 0; c <= ncol; c++) {
            char *end;
            errno = 0;
            double x = strtod(f[c], &end);
            if (end == f[c] || *end != '\0' || !isfinite(x)) {
                st = lhq_error_set(err, LHQ_EVALUE, "%s:%d: column %d: '%.*s' is not a finite "
                                   "number", path, lineno, c + 1, SHOW(f[c]));
                goto out;
            }
            if (c == 0)
                t[nrows] = x;
            else
                v[(size_t)nrows * ncol + (c - 1)] = x;
        }
        if (nrows > 0 && !(t[nrows] > t[nrows - 1])) {
            st = lhq_error_set(err, LHQ_EVALUE, "%s:%d: t_s %g does not increase (previous %g)",
                               path, lineno, t[nrows], t[nrows - 1]);
            goto out;
        }
        nrows++;
    }
    if (ferror(fp)) {
        char eb[LHQ_STRERROR_BUF];
        st = lhq_error_set(err, LHQ_EIO, "%s: read error: %s", path,
                           lhq_strerror(errno, eb, sizeof eb));
        goto out;
    }
    if (nrows == 0) {
        st = lhq_error_set(err, LHQ_EPARSE, "%s: no data rows after the header", path);
        goto out;
    }
    /* sample at kT: linear between rows, zero before the first, last value after */
    memset(table, 0, sizeof(double) * (size_t)(nsteps + 1) * (size_t)m);
    int r = 0;
    for (int k = 0; k <= nsteps; k++) {
        const double tk = k * dt;
        while (r < nrows && t[r] <= tk)
            r++;
        /* t[r-1] <= tk < t[r] */
        for (int c = 0; c < ncol; c++) {
            double val;
            if (r == 0)
                val = 0.0;
            else if (r == nrows)
                val = v[(size_t)(nrows - 1) * ncol + c];
            else {
                double a = v[(size_t)(r - 1) * ncol + c], b = v[(size_t)r * ncol + c];
                /* the fraction from halves: exact scaling, and t[r] - t[r-1] of rows
                 * at -1e308 and 1e308 does not overflow to inf (which gave 0, the
                 * previous row's value, silently) */
                const double w = (0.5 * tk - 0.5 * t[r - 1]) / (0.5 * t[r] - 0.5 * t[r - 1]);
                val = a + (b - a) * w;
            }
            val *= lhq_input_user_scale(ss, col[c]);
            if (!isfinite(val)) { /* e.g. 1e308 next to -1e308 */
                st = lhq_error_set(err, LHQ_EVALUE, "%s: %s overflows at t = %g s", path,
                                   ss->u[col[c]].name, tk);
                goto out;
            }
            table[(size_t)k * m + col[c]] = val;
        }
    }
out:
    free(t);
    free(v);
    fclose(fp);
    return st;
}
