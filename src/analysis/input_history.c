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

/* The next line into buf, its newline dropped: *got 1, or 0 at the end of the
 * file.  A line longer than the buffer, a NUL byte (which fgets cannot tell
 * from the end of the text) and a read error are errors naming the line. */
static lhq_status read_line(FILE *fp, char *buf, const char *path, int *lineno, int *got,
                            lhq_error *err)
{
    size_t n = 0;
    int c;
    *got = 0;
    ++*lineno;
    while ((c = getc(fp)) != EOF && c != '\n') {
        if (c == '\0')
            return lhq_error_set(err, LHQ_EPARSE, "%s:%d: a NUL byte at column %zu: not a text "
                                 "file", path, *lineno, n + 1);
        if (n == CSV_LINE - 2)
            return lhq_error_set(err, LHQ_EPARSE, "%s:%d: line longer than %d characters", path,
                                 *lineno, CSV_LINE - 2);
        buf[n++] = (char)c;
    }
    if (c == EOF && ferror(fp)) {
        char eb[LHQ_STRERROR_BUF];
        return lhq_error_set(err, LHQ_EIO, "%s:%d: read error: %s", path, *lineno,
                             lhq_strerror(errno, eb, sizeof eb));
    }
    buf[n] = '\0';
    *got = c != EOF || n > 0;
    return LHQ_OK;
}

/* The rows read so far: times, and ncol values per row (file columns). */
typedef struct {
    const char *path;
    const lhq_ss *ss;
    FILE *fp;
    int lineno, ncol, nrows, cap;
    int col[LHQ_MAX_U + 1]; /* the model input of each data column */
    double *t, *v;
    char line[CSV_LINE];
} csv_in;

/* The header line t_s,<input>,...: each name an input of the model, once. */
static lhq_status read_header(csv_in *c, lhq_error *err)
{
    char *f[LHQ_MAX_U + 2];
    int got;
    lhq_status st;
    do {
        if ((st = read_line(c->fp, c->line, c->path, &c->lineno, &got, err)))
            return st;
        if (!got)
            return lhq_error_set(err, LHQ_EPARSE, "%s: no header (expected t_s,<input>,...)",
                                 c->path);
    } while (c->line[0] == '#' || strspn(c->line, " \t\r") == strlen(c->line));
    int nf = split(c->line, f, LHQ_MAX_U + 2);
    if (nf < 0)
        return lhq_error_set(err, LHQ_EPARSE, "%s:%d: more than %d columns: a model has at most "
                             "%d inputs (LHQ_MAX_U; this one has %d) after t_s", c->path,
                             c->lineno, LHQ_MAX_U + 2, LHQ_MAX_U, c->ss->nu);
    if (nf < 2 || strcmp(f[0], "t_s") != 0)
        return lhq_error_set(err, LHQ_EPARSE,
                             "%s:%d: the header must be t_s then input names (got '%.*s')",
                             c->path, c->lineno, SHOW(f[0]));
    c->ncol = nf - 1;
    for (int k = 0; k < c->ncol; k++) {
        c->col[k] = lhq_input_index(c->ss, f[k + 1]);
        if (c->col[k] < 0)
            return lhq_error_set(err, LHQ_EPARSE, "%s:%d: column %d: '%.*s' is not an input of "
                                 "the model", c->path, c->lineno, k + 2, SHOW(f[k + 1]));
        for (int d = 0; d < k; d++)
            if (c->col[d] == c->col[k])
                return lhq_error_set(err, LHQ_EPARSE, "%s:%d: column %d: '%.*s' given twice",
                                     c->path, c->lineno, k + 2, SHOW(f[k + 1]));
    }
    return LHQ_OK;
}

/* Room for one more row (doubling, up to LHQ_CSV_ROWS_MAX). */
static lhq_status grow(csv_in *c, lhq_error *err)
{
    if (c->nrows == LHQ_CSV_ROWS_MAX)
        return lhq_error_set(err, LHQ_ERANGE, "%s:%d: more than %d rows exceed the limit "
                             "(LHQ_CSV_ROWS_MAX)", c->path, c->lineno, LHQ_CSV_ROWS_MAX);
    if (c->nrows < c->cap)
        return LHQ_OK;
    int cap = c->cap ? 2 * c->cap : 256;
    if (cap > LHQ_CSV_ROWS_MAX)
        cap = LHQ_CSV_ROWS_MAX;
    double *nt = realloc(c->t, sizeof(double) * (size_t)cap);
    if (nt)
        c->t = nt;
    double *nv = nt ? realloc(c->v, sizeof(double) * (size_t)cap * (size_t)c->ncol) : NULL;
    if (!nt || !nv)
        return lhq_error_set(err, LHQ_ENOMEM, "%s: out of memory", c->path);
    c->v = nv;
    c->cap = cap;
    return LHQ_OK;
}

/* One data row: as many finite numbers as the header has names, t_s increasing. */
static lhq_status read_row(csv_in *c, char **f, int nf, lhq_error *err)
{
    if (nf != c->ncol + 1)
        return lhq_error_set(err, LHQ_EPARSE, "%s:%d: %d values, the header has %d", c->path,
                             c->lineno, nf < 0 ? LHQ_MAX_U + 2 : nf, c->ncol + 1);
    lhq_status st = grow(c, err);
    if (st)
        return st;
    const int r = c->nrows;
    for (int k = 0; k <= c->ncol; k++) {
        char *end;
        double x = strtod(f[k], &end);
        if (end == f[k] || *end != '\0' || !isfinite(x))
            return lhq_error_set(err, LHQ_EVALUE, "%s:%d: column %d: '%.*s' is not a finite "
                                 "number", c->path, c->lineno, k + 1, SHOW(f[k]));
        if (k == 0)
            c->t[r] = x;
        else
            c->v[(size_t)r * c->ncol + (k - 1)] = x;
    }
    if (r > 0 && !(c->t[r] > c->t[r - 1]))
        return lhq_error_set(err, LHQ_EVALUE, "%s:%d: t_s %g does not increase (previous %g)",
                             c->path, c->lineno, c->t[r], c->t[r - 1]);
    c->nrows++;
    return LHQ_OK;
}

static lhq_status read_rows(csv_in *c, lhq_error *err)
{
    char *f[LHQ_MAX_U + 2];
    int got;
    lhq_status st;
    for (;;) {
        if ((st = read_line(c->fp, c->line, c->path, &c->lineno, &got, err)))
            return st;
        if (!got)
            break;
        if (c->line[0] == '#' || strspn(c->line, " \t\r") == strlen(c->line))
            continue;
        if ((st = read_row(c, f, split(c->line, f, LHQ_MAX_U + 2), err)))
            return st;
    }
    if (c->nrows == 0)
        return lhq_error_set(err, LHQ_EPARSE, "%s: no data rows after the header", c->path);
    return LHQ_OK;
}

/* Sample the rows at kT: linear between rows, zero before the first, the
 * last value after; in the model's units. */
static lhq_status resample(const csv_in *c, double dt, int nsteps, double *table,
                           lhq_error *err)
{
    const int m = c->ss->nu, ncol = c->ncol, nrows = c->nrows;
    const double *t = c->t, *v = c->v;
    memset(table, 0, sizeof(double) * (size_t)(nsteps + 1) * (size_t)m);
    int r = 0;
    for (int k = 0; k <= nsteps; k++) {
        const double tk = k * dt;
        while (r < nrows && t[r] <= tk)
            r++;
        /* t[r-1] <= tk < t[r] */
        for (int j = 0; j < ncol; j++) {
            double val;
            if (r == 0)
                val = 0.0;
            else if (r == nrows)
                val = v[(size_t)(nrows - 1) * ncol + j];
            else {
                double a = v[(size_t)(r - 1) * ncol + j], b = v[(size_t)r * ncol + j];
                /* the fraction from halves: exact scaling, and t[r] - t[r-1] of rows
                 * at -1e308 and 1e308 does not overflow to inf (which gave 0, the
                 * previous row's value, silently) */
                const double w = (0.5 * tk - 0.5 * t[r - 1]) / (0.5 * t[r] - 0.5 * t[r - 1]);
                val = a + (b - a) * w;
            }
            val *= lhq_input_user_scale(c->ss, c->col[j]);
            if (!isfinite(val)) /* e.g. 1e308 next to -1e308 */
                return lhq_error_set(err, LHQ_EVALUE, "%s: %s overflows at t = %g s", c->path,
                                     c->ss->u[c->col[j]].name, tk);
            table[(size_t)k * m + c->col[j]] = val;
        }
    }
    return LHQ_OK;
}

lhq_status lhq_input_csv(const char *path, const lhq_ss *ss, double dt, int nsteps,
                         double *table, lhq_error *err)
{
    if (!(dt > 0) || nsteps < 0)
        return lhq_error_set(err, LHQ_EINVAL, "%s: bad sampling (dt %g, %d steps)", path, dt,
                             nsteps);
    csv_in *c = calloc(1, sizeof *c); /* the line buffer is 4 KiB: off the stack */
    if (!c)
        return lhq_error_set(err, LHQ_ENOMEM, "%s: out of memory", path);
    c->path = path;
    c->ss = ss;
    lhq_status st = lhq_open_regular(path, &c->fp, err);
    if (!st) {
        if (!(st = read_header(c, err)) && !(st = read_rows(c, err)))
            st = resample(c, dt, nsteps, table, err);
        fclose(c->fp);
    }
    free(c->t);
    free(c->v);
    free(c);
    return st;
}
