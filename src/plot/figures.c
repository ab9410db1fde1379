/* loadhq — figures with PLplot's cairo driver (see include/loadhq/plot.h). */
#define _GNU_SOURCE /* fopencookie */
#include "loadhq/plot.h"
#include "loadhq/text.h"
#include "loadhq/units.h"
#include "io/file_io.h"
#include "plot/fig_internal.h"
#include "plot/fig_layout.h"

#include <assert.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <plplot/plplot.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <stdint.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

lhq_status lhq_fig_format_of(const char *path, lhq_fig_format *f, lhq_error *err)
{
    const char *dot = strrchr(path, '.');
    if (dot && strcmp(dot, ".svg") == 0)
        *f = LHQ_FIG_SVG;
    else if (dot && strcmp(dot, ".png") == 0)
        *f = LHQ_FIG_PNG;
    else if (dot && strcmp(dot, ".pdf") == 0)
        *f = LHQ_FIG_PDF;
    else
        return lhq_error_set(err, LHQ_EVALUE, "plot: '%s': the file name must end in .svg, "
                             ".png or .pdf", path);
    return LHQ_OK;
}

/* A figure is rendered into a temporary file beside the target (mkstemp, so
 * never through a symlink or over another file) through a stdio stream of our
 * own (fopencookie) whose every write, the fsync and the close are checked:
 * PLplot ignores write errors.  finish() then checks that the file ends with
 * its format's trailer and renames it over the target, so the target is either
 * the previous file or the complete new figure, and a symlink at the target is
 * replaced, not followed. */
typedef struct {
    int fd;
    int err;    /* first errno of a write, fsync or close; 0 if none */
    int closed; /* PLplot's plend closes the stream it was given */
    int svg;    /* SVG: held in buf and written compacted at the close (svg_compact.c) */
    char *buf;
    size_t len, cap;
} fig_sink;

typedef struct {
    const char *path;
    char *tmp;
    lhq_fig_format f;
    fig_sink sink;
    FILE *fp;
} fig_out;

static int write_all(fig_sink *k, const char *buf, size_t n)
{
    size_t done = 0;
    while (done < n) {
        ssize_t w = write(k->fd, buf + done, n - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            if (!k->err)
                k->err = w < 0 ? errno : EIO;
            return -1;
        }
        done += (size_t)w;
    }
    return 0;
}

static ssize_t sink_write(void *c, const char *buf, size_t n)
{
    fig_sink *k = c;
    if (!k->svg)
        return write_all(k, buf, n) ? -1 : (ssize_t)n;
    if (k->err)
        return -1;
    if (n > k->cap - k->len) {
        size_t cap = k->cap ? k->cap : 1 << 16;
        while (n > cap - k->len)
            cap *= 2;
        char *b = realloc(k->buf, cap);
        if (!b) {
            k->err = ENOMEM;
            return -1;
        }
        k->buf = b;
        k->cap = cap;
    }
    memcpy(k->buf + k->len, buf, n);
    k->len += n;
    return (ssize_t)n;
}

/* The SVG held, rounded, merged and its paths rewritten (svg_compact.c),
 * written out. */
static void sink_flush_svg(fig_sink *k)
{
    if (k->err || !k->len)
        return;
    size_t n = lhq_svg_round(k->buf, k->len);
    char *out = malloc(2 * n + 64), *b = out ? realloc(k->buf, 2 * n + 64) : NULL;
    if (!b) {
        free(out);
        k->err = ENOMEM;
        return;
    }
    k->buf = b;
    size_t m = lhq_svg_merge(b, n, out);
    write_all(k, b, lhq_svg_glyphs(b, lhq_svg_paths(out, m, b)));
    free(out);
}

static int sink_close(void *c)
{
    fig_sink *k = c;
    k->closed = 1;
    if (k->svg)
        sink_flush_svg(k);
    free(k->buf);
    k->buf = NULL;
    if (fsync(k->fd) != 0 && !k->err)
        k->err = errno;
    if (close(k->fd) != 0 && !k->err)
        k->err = errno;
    return k->err ? -1 : 0;
}

static void quiet_abort(PLCHAR_VECTOR msg)
{
    (void)msg; /* PLplot's own warnings are not the user's business */
}

static lhq_status fig_fail(fig_out *fo, int errnum, lhq_error *err)
{
    if (fo->tmp) {
        unlink(fo->tmp);
        free(fo->tmp);
        fo->tmp = NULL;
    }
    char eb[LHQ_STRERROR_BUF];
    return lhq_error_set(err, LHQ_EIO, "plot: cannot write '%s': %s", fo->path,
                         lhq_strerror(errnum, eb, sizeof eb));
}

/* Create the temporary "DIR/.NAME.XXXXXX" for the target "DIR/NAME" with
 * O_EXCL|O_NOFOLLOW (never an existing file or a planted link) and mode 0666,
 * so the umask applies as to a plain create.  mkstemp would give 0600, and
 * reading the umask means setting it, which is process-wide state. */
static int create_tmp(char *tmp, size_t suffix_at)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    unsigned long x = (unsigned long)ts.tv_nsec ^ ((unsigned long)getpid() << 16) ^
                      (unsigned long)(uintptr_t)tmp;
    for (int attempt = 0; attempt < 100; attempt++) {
        static const char al[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
        for (int i = 0; i < 6; i++) {
            x = x * 6364136223846793005UL + 1442695040888963407UL;
            tmp[suffix_at + (size_t)i] = al[(x >> 33) % (sizeof al - 1)];
        }
        int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    errno = EEXIST;
    return -1;
}

static lhq_status open_tmp(fig_out *fo, lhq_error *err)
{
    const char *slash = strrchr(fo->path, '/');
    size_t dl = slash ? (size_t)(slash - fo->path) + 1 : 0;
    fo->tmp = malloc(strlen(fo->path) + 10);
    if (!fo->tmp)
        return lhq_error_set(err, LHQ_ENOMEM, "plot: '%s': out of memory", fo->path);
    memcpy(fo->tmp, fo->path, dl);
    sprintf(fo->tmp + dl, ".%s.XXXXXX", fo->path + dl);
    fo->sink.fd = create_tmp(fo->tmp, strlen(fo->tmp) - 6);
    if (fo->sink.fd < 0) {
        int e = errno;
        free(fo->tmp);
        fo->tmp = NULL;
        return fig_fail(fo, e, err);
    }
    fo->sink.svg = fo->f == LHQ_FIG_SVG;
    cookie_io_functions_t io = {.write = sink_write, .close = sink_close};
    fo->fp = fopencookie(&fo->sink, "w", io);
    if (!fo->fp) {
        int e = errno;
        close(fo->sink.fd);
        return fig_fail(fo, e, err);
    }
    return LHQ_OK;
}

/* PLplot keeps its state in process-wide variables: the current stream
 * (plsstrm/plmkstrm only choose which of its streams that is, again
 * process-wide), the device, the abort handler.  So figures are drawn one at
 * a time: begin() takes this lock once the temporary file is open, finish()
 * gives it back after plend(); every figure function runs begin ... finish
 * with no return in between.  The only mutable static state of the library
 * (docs/threads.md). */
static pthread_mutex_t plplot_lock = PTHREAD_MUTEX_INITIALIZER;

/* Start a figure into a temporary file beside `path` (see fig_sink). */
static lhq_status begin(fig_out *fo, const char *path, int w, int h, lhq_error *err)
{
    memset(fo, 0, sizeof *fo);
    fo->path = path;
    fo->sink.fd = -1;
    lhq_status st = lhq_fig_format_of(path, &fo->f, err);
    if (st || (st = open_tmp(fo, err)))
        return st;
    static const char *const dev[3] = {"svgcairo", "pngcairo", "pdfcairo"};
    pthread_mutex_lock(&plplot_lock);
    plsabort(quiet_abort);
    plsdev(dev[fo->f]);
    plsfile(fo->fp);
    plspage(0.0, 0.0, w, h, 0, 0);
    plscolbg(255, 255, 255);
    plscol0(0, 255, 255, 255);  /* background */
    plscol0(1, 0, 0, 0);        /* axes and text */
    plscol0(2, 31, 119, 180);   /* series colours */
    plscol0(3, 214, 39, 40);
    plscol0(4, 44, 160, 44);
    plscol0(5, 148, 103, 189);
    plscol0(6, 255, 127, 14);
    plscol0(7, 140, 86, 75);
    plscol0(8, 227, 119, 194);
    plscol0(9, 127, 127, 127);
    plscol0(10, 188, 189, 34);
    plinit();
    plfontld(1);
    return LHQ_OK;
}

/* Whether the file ends as its format must: SVG with </svg>, PNG with the
 * IEND chunk (PNG spec 11.2.5: length 0, "IEND", CRC AE 42 60 82), PDF
 * with %%EOF (ISO 32000-1 7.5.5); trailing white space allowed for the text
 * formats. */
static int complete(int fd, lhq_fig_format f)
{
    struct stat sb;
    unsigned char tail[64];
    if (fstat(fd, &sb) != 0 || sb.st_size <= 0)
        return 0;
    off_t off = sb.st_size > (off_t)sizeof tail ? sb.st_size - (off_t)sizeof tail : 0;
    ssize_t n = pread(fd, tail, (size_t)(sb.st_size - off), off);
    if (n <= 0 || n != sb.st_size - off)
        return 0;
    if (f == LHQ_FIG_PNG) {
        static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D',
                                               0xAE, 0x42, 0x60, 0x82};
        return n >= 12 && memcmp(tail + n - 12, iend, 12) == 0;
    }
    while (n > 0 && (tail[n - 1] == '\n' || tail[n - 1] == '\r' || tail[n - 1] == ' '))
        n--;
    const char *end = f == LHQ_FIG_SVG ? "</svg>" : "%%EOF";
    size_t el = strlen(end);
    return (size_t)n >= el && memcmp(tail + n - el, end, el) == 0;
}

/* End the figure: every write, the fsync and the close succeeded and the file
 * is complete, then rename it into place; otherwise remove it. */
static lhq_status finish(fig_out *fo, lhq_error *err)
{
    plend();
    if (!fo->sink.closed)
        fclose(fo->fp); /* plend closes it; this only guards against a PLplot that does not */
    pthread_mutex_unlock(&plplot_lock);
    if (fo->sink.err)
        return fig_fail(fo, fo->sink.err, err);
    int fd = open(fo->tmp, O_RDONLY);
    if (fd < 0)
        return fig_fail(fo, errno, err);
    int ok = complete(fd, fo->f);
    close(fd);
    if (!ok) {
        unlink(fo->tmp);
        free(fo->tmp);
        fo->tmp = NULL;
        return lhq_error_set(err, LHQ_EIO, "plot: cannot write '%s': the figure was not "
                             "finished (the file has no end)", fo->path);
    }
    if (rename(fo->tmp, fo->path) != 0)
        return fig_fail(fo, errno, err);
    free(fo->tmp);
    fo->tmp = NULL;
    return LHQ_OK;
}

/* Text from the caller is plain text: PLplot reads '#' as the start of an
 * escape sequence (#u, #d, #g, #( ), PLplot manual, "Escape sequences in
 * text"), so it is doubled ("##" draws '#'); a control character, which has no
 * glyph, is drawn as a visible \n, \r, \t or \xHH.  A new string (NULL if out
 * of memory). */
static char *plain(const char *s)
{
    char *out = malloc(4 * strlen(s) + 1), *o = out;
    if (!out)
        return NULL;
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '#') {
            *o++ = '#';
            *o++ = '#';
        } else if (c == '\n' || c == '\r' || c == '\t') {
            *o++ = '\\';
            *o++ = c == '\n' ? 'n' : c == '\r' ? 'r' : 't';
        } else if (c < 0x20 || c == 0x7f) {
            o += sprintf(o, "\\x%02X", c);
        } else {
            *o++ = (char)c;
        }
    }
    *o = '\0';
    return out;
}

/* plptex, plmtex and pllab (title only) with plain text */
static void ptex_plain(PLFLT x, PLFLT y, PLFLT dx, PLFLT dy, PLFLT just, const char *text)
{
    char *p = plain(text);
    plptex(x, y, dx, dy, just, p ? p : "?");
    free(p);
}

static void mtex_plain(const char *side, PLFLT disp, PLFLT pos, PLFLT just, const char *text)
{
    char *p = plain(text);
    plmtex(side, disp, pos, just, p ? p : "?");
    free(p);
}

static void lab_title(const char *xlabel, const char *ylabel, const char *title)
{
    char *p = plain(title);
    pllab(xlabel, ylabel, p ? p : "?");
    free(p);
}

static void legend(int n, const char *const *labels, double x0, double y0, double dy)
{
    /* in the current window's normalized viewport coordinates */
    for (int i = 0; i < n; i++) {
        plcol0(2 + i % 9);
        PLFLT xs[2] = {x0, x0 + 0.05}, ys[2] = {y0 - i * dy, y0 - i * dy};
        plwind(0, 1, 0, 1);
        plwidth(2.0);
        plline(2, xs, ys);
        plwidth(1.0);
        plcol0(1);
        ptex_plain(x0 + 0.06, y0 - i * dy, 1, 0, 0, labels[i]);
    }
}

/* A legend on a white, slightly transparent box (the curves beneath show
 * through faintly, the names read), in the current viewport's normalized
 * coordinates: x0, y0 the first line's start, dy the spacing. */
static void legend_boxed(int n, const char *const *labels, double x0, double y0, double dy)
{
    int wmax = 0;
    for (int i = 0; i < n; i++)
        if (lhq_fig_text_chars(labels[i]) > wmax)
            wmax = lhq_fig_text_chars(labels[i]);
    PLFLT lx, ly, vx0, vx1, vy0, vy1;
    lhq_fig_line_size(&lx, &ly, NULL);
    plgvpd(&vx0, &vx1, &vy0, &vy1);
    /* the text's width in the viewport's normalized x, from lines of the page */
    const double tw = lhq_fig_text_lines(wmax) * lx / (vx1 - vx0);
    const double hy = 0.8 * ly / (vy1 - vy0);
    x0 = fmax(0.02, fmin(x0, 0.985 - 0.075 - tw)); /* a long name moves the box left */
    plwind(0, 1, 0, 1);
    PLFLT bx[4] = {x0 - 0.015, x0 + 0.075 + tw, x0 + 0.075 + tw, x0 - 0.015};
    PLFLT by[4] = {y0 + hy, y0 + hy, y0 - (n - 1) * dy - hy, y0 - (n - 1) * dy - hy};
    plscol0a(15, 255, 255, 255, 0.85);
    plcol0(15);
    plfill(4, bx, by);
    plcol0(9);
    PLFLT cx[5] = {bx[0], bx[1], bx[2], bx[3], bx[0]}, cy[5] = {by[0], by[1], by[2], by[3], by[0]};
    plline(5, cx, cy);
    legend(n, labels, x0, y0, dy);
}

/* Minor ticks between the labelled ones: 15 deg for 30, 45 and 90-degree
 * steps, quarters of 180 and 360; halves or fifths of a dB step. */
static int minor_ticks(double step, int phase)
{
    if (phase)
        return step <= 90 ? (int)(step / 15 + 0.5) : 4;
    return step == 10 || step == 40 ? 2 : step == 20 || step == 200 ? 4 : 5;
}

/* A panel's axes: x log10 frequency (decades) or linear, y linear, the grid
 * on the labelled ticks of both (xstep 0: decades). */
static void grid_box(double x0, double x1, double xstep, int xlog, int xnum, double y0,
                     double y1, double ystep, int ysub)
{
    plwind(x0, x1, y0, y1);
    plcol0(9);
    plbox(xlog ? "gl" : "g", xstep, 0, "g", ystep, 0);
    plcol0(1);
    plbox(xlog ? (xnum ? "bclnst" : "bclst") : (xnum ? "bcnst" : "bcst"), xstep, 0, "bcnstv",
          ystep, ysub);
}

lhq_status lhq_plot_bode(const char *path, const char *title, int ns, const char *const *labels,
                         int npts, const double *omega, const double *const *mag,
                         const double *const *phase, lhq_error *err)
{
    if (ns < 1 || ns > LHQ_PLOT_MAX_SERIES || npts < 2)
        return lhq_error_set(err, LHQ_EINVAL, "plot: 1 to %d series of 2 or more points",
                             LHQ_PLOT_MAX_SERIES);
    double lo = log10(omega[0]), hi = log10(omega[npts - 1]);
    double r[4];
    if (!lhq_fig_gain_phase_range(ns, npts, mag, phase, 0, r))
        return lhq_error_set(err, LHQ_EVALUE, "plot: no finite points to draw");
    double mmin = r[0], mmax = r[1], pmin = r[2], pmax = r[3];
    /* the limits multiples of the tick step, so grid lines sit on the ticks */
    const double mstep = lhq_fig_db_axis(&mmin, &mmax);
    const double pstep = lhq_fig_phase_axis(&pmin, &pmax);
    fig_out fo;
    lhq_status st = begin(&fo, path, 900, 800, err);
    if (st)
        return st;
    PLFLT x[4096], y[4096];
    int n = npts > 4096 ? 4096 : npts;
    pladv(0);
    /* margins in lines of text (pllab: title 2 lines above the box, x label
     * 3.2 below, y label 5 left; each glyph about 1.3 lines tall), so the
     * labels fit whatever the page */
    double lx, ly;
    lhq_fig_line_size(&lx, &ly, NULL);
    const double left = 7.0 * lx, right = 1.0 - 2.5 * lx, top = 1.0 - 4.0 * ly,
                 bottom = 5.2 * ly, gap = 3.6 * ly, ph = 0.5 * (top - bottom - gap);
    const double tscale = lhq_fig_fit_scale(lhq_fig_text_chars(title), 0.96);
    for (int panel = 0; panel < 2; panel++) {
        if (panel)
            plvpor(left, right, bottom, bottom + ph);
        else
            plvpor(left, right, top - ph, top);
        grid_box(lo, hi, 0, 1, 1, panel ? pmin : mmin, panel ? pmax : mmax,
                 panel ? pstep : mstep, minor_ticks(panel ? pstep : mstep, panel));
        if (panel) {
            lab_title("frequency #gw (rad/s)", "phase (deg)", "");
        } else {
            lab_title("", "magnitude (dB)", "");
            plschr(0, tscale);
            mtex_plain("t", 1.5 / tscale, 0.5, 0.5, title);
            plschr(0, 1.0);
        }
        for (int s = 0; s < ns; s++) {
            for (int i = 0; i < n; i++) {
                x[i] = log10(omega[i]);
                y[i] = panel ? phase[s][i] : mag[s][i];
            }
            plcol0(2 + s % 9);
            plwidth(2.0);
            plline(n, x, y);
            plwidth(1.0);
        }
        if (panel == 0)
            legend_boxed(ns, labels, 0.72, 0.92, 0.07);
    }
    return finish(&fo, err);
}

lhq_status lhq_plot_polemap(const char *path, const char *title, const lhq_polemap *pm,
                            double re_min, lhq_error *err)
{
    double xmin = 0, xmax = 0, ymax = 0;
    for (int s = 0; s < pm->nseries; s++)
        for (int c = 0; c < pm->ncases; c++)
            for (int r = 0; r < pm->nroots[s][c]; r++) {
                if (pm->re[s][c][r] < re_min)
                    continue;
                xmin = fmin(xmin, pm->re[s][c][r]);
                xmax = fmax(xmax, pm->re[s][c][r]);
                ymax = fmax(ymax, fabs(pm->im[s][c][r]));
            }
    double pad = 0.08 * fmax(xmax - xmin, ymax) + 0.05;
    fig_out fo;
    lhq_status st = begin(&fo, path, 900, 750, err);
    if (st)
        return st;
    pladv(0);
    plvpor(0.1, 0.95, 0.1, 0.9);
    plwind(xmin - pad, xmax + pad, -ymax - pad, ymax + pad);
    plcol0(9);
    plbox("g", 0, 0, "g", 0, 0);
    plcol0(1);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    lab_title("real part (1/s)", "imaginary part (rad/s)", title);
    static const PLINT sym[8] = {2, 5, 4, 6, 7, 11, 13, 3};
    for (int s = 0; s < pm->nseries; s++) {
        plcol0(2 + s % 9);
        for (int c = 0; c < pm->ncases; c++)
            for (int r = 0; r < pm->nroots[s][c]; r++) {
                if (pm->re[s][c][r] < re_min)
                    continue;
                PLFLT x = pm->re[s][c][r], y = pm->im[s][c][r];
                plssym(0, 0.6 + 1.0 * c / (pm->ncases > 1 ? pm->ncases - 1 : 1));
                plpoin(1, &x, &y, sym[s % 8]);
            }
        /* migration: join each case's roots to the nearest of the next case */
        for (int c = 0; c + 1 < pm->ncases; c++)
            for (int r = 0; r < pm->nroots[s][c]; r++) {
                int best = -1;
                double bd = 1e300;
                for (int q = 0; q < pm->nroots[s][c + 1]; q++) {
                    double d = hypot(pm->re[s][c][r] - pm->re[s][c + 1][q],
                                     pm->im[s][c][r] - pm->im[s][c + 1][q]);
                    if (d < bd) {
                        bd = d;
                        best = q;
                    }
                }
                if (best < 0 || pm->re[s][c][r] < re_min)
                    continue;
                PLFLT xs[2] = {pm->re[s][c][r], pm->re[s][c + 1][best]};
                PLFLT ys[2] = {pm->im[s][c][r], pm->im[s][c + 1][best]};
                plline(2, xs, ys);
            }
    }
    plssym(0, 1.0);
    char note[64];
    snprintf(note, sizeof note, "markers grow with n (%g to %g g)", pm->n[0],
             pm->n[pm->ncases - 1]);
    plcol0(1);
    plmtex("t", -1.5, 0.97, 1.0, note);
    legend(pm->nseries, pm->labels, 0.05, 0.95, 0.05);
    return finish(&fo, err);
}

/* The shortest arrow drawn on an Argand panel (a twentieth of its width) */
#define ARROW_MIN 0.15

lhq_status lhq_plot_argand(const char *path, const char *title, const lhq_argand *ag,
                           lhq_error *err)
{
    if (ag->rows < 1 || ag->cols < 1 || ag->rows * ag->cols > LHQ_PLOT_MAX_PANELS)
        return lhq_error_set(err, LHQ_EINVAL, "plot: 1 to %d Argand panels", LHQ_PLOT_MAX_PANELS);
    fig_out fo;
    lhq_status st = begin(&fo, path, 320 * ag->cols + 40, 320 * ag->rows + 90, err);
    if (st)
        return st;
    pladv(0);
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plcol0(1);
    plschr(0, 0.6);
    ptex_plain(0.5, 1.0 - 0.035 * 4.0 / (ag->rows + 3), 1, 0, 0.5, title);
    plschr(0, 0.62);
    const double top = 1.0 - 0.09 * 4.0 / (ag->rows + 3);
    for (int k = 0; k < ag->rows * ag->cols; k++) {
        int row = k / ag->cols, col = k % ag->cols;
        double x0 = 0.02 + col * 0.96 / ag->cols, x1 = x0 + 0.96 / ag->cols - 0.03;
        double y1 = top - row * (top - 0.02) / ag->rows, y0 = y1 - (top - 0.02) / ag->rows + 0.05;
        plvpor(x0, x1, y0, y1);
        plwind(-1.45, 1.45, -1.45, 1.45);
        plcol0(9);
        plbox("bcg", 0.5, 0, "bcg", 0.5, 0);
        plcol0(1);
        mtex_plain("t", 0.6, 0.5, 0.5, ag->title[k]);
        /* the reference's magnitude: the unit circle */
        PLFLT cx[73], cy[73];
        for (int i = 0; i < 73; i++) {
            cx[i] = cos(i * 5.0 * LHQ_DEG);
            cy[i] = sin(i * 5.0 * LHQ_DEG);
        }
        plcol0(9);
        plline(73, cx, cy);
        /* the components as a key in the panel's corner: colour, state,
         * magnitude and phase (small arrows crowd the origin), on a white box
         * drawn first so that the arrows pass over it */
        int nkey = 0, wkey = 0;
        for (int c = 0; c < ag->ncomp[k]; c++)
            if (ag->mag[k][c] >= 0.005) {
                char lab[48];
                snprintf(lab, sizeof lab, "%s %.3g, %03.0f deg", ag->names[k][c],
                         ag->mag[k][c], ag->phase_deg[k][c]);
                wkey = lhq_fig_text_chars(lab) > wkey ? lhq_fig_text_chars(lab) : wkey;
                nkey++;
            }
        if (nkey) {
            /* the longest line's width in the panel's world units (2.9 across) */
            double lx, ly;
            lhq_fig_line_size(&lx, &ly, NULL);
            const double kx = fmin(1.42, -1.38 + lhq_fig_text_lines(wkey) * lx / (x1 - x0) * 2.9
                                             + 0.04);
            PLFLT bx[4] = {-1.42, kx, kx, -1.42};
            PLFLT by[4] = {1.42, 1.42, 1.3 - 0.2 * (nkey - 1) - 0.11,
                           1.3 - 0.2 * (nkey - 1) - 0.11};
            plscol0a(15, 255, 255, 255, 0.9);
            plcol0(15);
            plfill(4, bx, by);
        }
        int line = 0;
        for (int c = 0; c < ag->ncomp[k]; c++) {
            double m = ag->mag[k][c];
            if (!(m >= 0.005))
                continue;
            char lab[48];
            snprintf(lab, sizeof lab, "%s %.3g, %03.0f deg", ag->names[k][c], m,
                     ag->phase_deg[k][c]);
            plcol0(2 + c % 9);
            ptex_plain(-1.38, 1.3 - 0.2 * line++, 1, 0, 0.0, lab);
        }
        /* the arrows over the key, their heads last so that no shaft hides
         * one; an arrow shorter than ARROW_MIN is drawn at that length,
         * dashed, so that its direction shows (its magnitude is in the key) */
        for (int pass = 0; pass < 2; pass++)
            for (int c = 0; c < ag->ncomp[k]; c++) {
                double m = ag->mag[k][c];
                if (!(m >= 0.005))
                    continue; /* too small to draw, as the seed's diagrams */
                double ph = ag->phase_deg[k][c] * LHQ_DEG;
                double len = fmax(fmin(m, 1.0), ARROW_MIN);
                double ux = cos(ph), uy = sin(ph);
                plcol0(2 + c % 9);
                if (pass == 0) {
                    PLFLT xs[2] = {0, (len - 0.06) * ux}, ys[2] = {0, (len - 0.06) * uy};
                    PLINT mark = 300, space = 300;
                    if (m < ARROW_MIN)
                        plstyl(1, &mark, &space);
                    plwidth(2.0);
                    plline(2, xs, ys);
                    plwidth(1.0);
                    plstyl(0, NULL, NULL);
                } else { /* a filled head 0.12 long, 0.09 wide */
                    PLFLT hx[3] = {len * ux, (len - 0.12) * ux - 0.045 * uy,
                                   (len - 0.12) * ux + 0.045 * uy};
                    PLFLT hy[3] = {len * uy, (len - 0.12) * uy + 0.045 * ux,
                                   (len - 0.12) * uy - 0.045 * ux};
                    plfill(3, hx, hy);
                }
            }
    }
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plcol0(1);
    plschr(0, 0.55);
    plptex(0.02, 0.035, 1, 0, 0.0, "grey circle: magnitude 1 (the reference); an arrow "
           "shorter than 0.15 is drawn at 0.15, dashed");
    return finish(&fo, err);
}

lhq_status lhq_plot_strip(const char *path, const char *title, int np,
                          const char *const *names, const char *const *units, int npts,
                          const double *t, const double *const *y, lhq_error *err)
{
    return lhq_plot_strip_overlay(path, title, np, names, units, npts, t, y, NULL, NULL, NULL,
                                  err);
}

/* The power of ten, a multiple of 3, in whose units a strip's axis over
 * [lo, hi] reads with at most four digits: 0 when its largest magnitude lies
 * in [0.1, 10000), or is 0. */
static int strip_exponent(double lo, double hi)
{
    const double a = fmax(fabs(lo), fabs(hi));
    if (!(a > 0) || !isfinite(a) || (a >= 0.1 && a < 1e4))
        return 0;
    return 3 * (int)floor(log10(a) / 3.0);
}

/* "name (unit)", or "name" over "(10^e unit)" with the exponent raised,
 * left of the strip; name and unit plain text. */
static void strip_label(const char *name, const char *unit, int ex)
{
    char *pn = plain(name), *pu = plain(unit);
    char lab[160];
    if (ex) { /* two lines, the name outside, so that the longer title fits the strip */
        plmtex("l", 7.0, 0.5, 0.5, pn ? pn : "?");
        snprintf(lab, sizeof lab, "(10#u%d#d %s)", ex, pu ? pu : "?");
    } else {
        snprintf(lab, sizeof lab, "%s (%s)", pn ? pn : "?", pu ? pu : "?");
    }
    lhq_utf8_clip(lab);
    plmtex("l", ex ? 4.9 : 5.0, 0.5, 0.5, lab);
    free(pn);
    free(pu);
}

lhq_status lhq_plot_strip_overlay(const char *path, const char *title, int np,
                                  const char *const *names, const char *const *units, int npts,
                                  const double *t, const double *const *y,
                                  const double *const *y2, const char *label1,
                                  const char *label2, lhq_error *err)
{
    if (np < 1 || np > LHQ_PLOT_MAX_STRIPS || npts < 2)
        return lhq_error_set(err, LHQ_EINVAL, "plot: 1 to %d strips of 2 or more points",
                             LHQ_PLOT_MAX_STRIPS);
    fig_out fo;
    lhq_status st = begin(&fo, path, 900, 150 * np + 110, err);
    if (st)
        return st;
    pladv(0);
    const double top = 0.93, bottom = 0.07, h = (top - bottom) / np;
    static_assert(LHQ_PLOT_STRIP_POINTS >= 2, "a strip needs two points");
    PLFLT xs[LHQ_PLOT_STRIP_POINTS], ys[LHQ_PLOT_STRIP_POINTS];
    int idx[LHQ_PLOT_STRIP_POINTS];
    /* one bucket per point of the plot's width (the viewport below, 0.82 of 900): a
     * run of more than 4 points a column is drawn through each column's first,
     * lowest, highest and last point (thin.c), the same picture with every peak */
    enum { cols = 738 };
    static_assert(4 * cols <= LHQ_PLOT_STRIP_POINTS, "a thinned curve fits the arrays");
    for (int k = 0; k < np; k++) {
        double lo = 1e300, hi = -1e300;
        for (int i = 0; i < npts; i++) { /* the axes hold every sample, drawn or not */
            if (isfinite(y[k][i])) {
                lo = fmin(lo, y[k][i]);
                hi = fmax(hi, y[k][i]);
            }
            if (y2 && isfinite(y2[k][i])) {
                lo = fmin(lo, y2[k][i]);
                hi = fmax(hi, y2[k][i]);
            }
        }
        if (!(hi >= lo))
            lo = hi = 0.0;
        double pad = 0.08 * (hi - lo) + 1e-12 * (fabs(hi) + 1e-300);
        if (hi - lo < 1e-300)
            pad = fabs(hi) * 0.1 + 1e-9;
        plvpor(0.14, 0.96, top - (k + 1) * h + 0.012, top - k * h - 0.012);
        /* the axis in units of 10^e (e a multiple of 3) when its values are
         * small or large, the factor in the axis title: PLplot's own
         * "(x10^e)" at the axis end would fall on the title */
        const int ex = strip_exponent(lo - pad, hi + pad);
        const double sc = pow(10.0, ex);
        plwind(t[0], t[npts - 1], (lo - pad) / sc, (hi + pad) / sc);
        plcol0(9);
        plbox("g", 0, 0, "g", 0, 0);
        plcol0(1);
        plschr(0, 0.7);
        plbox(k == np - 1 ? "bcnst" : "bcst", 0, 0, "bcfnstv", 0, 0);
        strip_label(names[k], units[k], ex);
        plwind(t[0], t[npts - 1], lo - pad, hi + pad); /* the curves in their own units */
        if (k == 0)
            mtex_plain("t", y2 ? 2.2 : 1.5, 0.5, 0.5, title);
        if (k == np - 1)
            plmtex("b", 3.0, 0.5, 0.5, "time (s)");
        int n = lhq_thin_m4(t, y[k], npts, cols, idx);
        for (int i = 0; i < n; i++) {
            xs[i] = t[idx[i]];
            ys[i] = y[k][idx[i]];
        }
        plcol0(y2 ? 1 : 2 + k % 9);
        plwidth(2.0);
        plline(n, xs, ys);
        if (y2) {
            /* the second set dashed in red */
            PLINT mark = 1500, space = 1000;
            n = lhq_thin_m4(t, y2[k], npts, cols, idx);
            for (int i = 0; i < n; i++) {
                xs[i] = t[idx[i]];
                ys[i] = y2[k][idx[i]];
            }
            plcol0(2);
            plstyl(1, &mark, &space);
            plline(n, xs, ys);
            plstyl(0, NULL, NULL);
        }
        plwidth(1.0);
        if (y2 && k == 0 && label1 && label2) {
            char leg[160];
            snprintf(leg, sizeof leg, "solid: %s; dashed: %s", label1, label2);
            lhq_utf8_clip(leg); /* a long label is cut, never inside a character */
            plschr(0, 0.6);
            mtex_plain("t", 0.4, 0.98, 1.0, leg);
        }
    }
    return finish(&fo, err);
}

/* A polyline y = sqrt(cap x) over [x0, x1] (log10 coordinates). */
static void cap_line(double cap, double x0, double x1)
{
    enum { K = 48 };
    PLFLT xs[K], ys[K];
    for (int i = 0; i < K; i++) {
        double lx = log10(x0) + (log10(x1) - log10(x0)) * i / (K - 1);
        xs[i] = lx;
        ys[i] = 0.5 * (log10(cap) + lx);
    }
    plline(K, xs, ys);
}

/* The chart's decades: Figures 1-3 span n/alpha 1-100 g/rad and omega
 * 0.1-100 rad/s; widen for the data.  l[] = log10 x0, x1, y0, y1. */
static void cap_range(const lhq_cap_chart *ch, double l[4])
{
    double xlo = 1.0, xhi = 100.0, ylo = 0.1, yhi = 100.0;
    for (int s = 0; s < ch->nseries; s++)
        for (int c = 0; c < ch->ncases; c++) {
            double x = ch->n_alpha[s][c], y = ch->omega[s][c];
            if (!(x > 0) || !(y > 0) || !isfinite(x) || !isfinite(y))
                continue;
            xlo = fmin(xlo, x / 1.5);
            xhi = fmax(xhi, x * 1.5);
            ylo = fmin(ylo, y / 1.5);
            yhi = fmax(yhi, y * 1.5);
        }
    l[0] = floor(log10(xlo));
    l[1] = ceil(log10(xhi));
    l[2] = floor(log10(ylo));
    l[3] = ceil(log10(yhi));
}

/* The level boundaries: Level 1 solid, Level 2 short dashes, Level 3 long
 * dashes (a Level 3 bound equal to Level 2's is not drawn twice). */
static void cap_level_bounds(const lhq_cap_chart *ch, double xlo, double xhi)
{
    for (int L = 0; L < 3; L++) {
        lhq_sp_region r3 = ch->level[L];
        if (L == 2) {
            if (r3.cap_min == ch->level[1].cap_min)
                r3.cap_min = NAN;
            if (r3.cap_max == ch->level[1].cap_max)
                r3.cap_max = NAN;
            if (r3.omega_min == ch->level[1].omega_min)
                r3.omega_min = NAN;
        }
        const lhq_sp_region *r = &r3;
        pllsty(L + 1 == 1 ? 1 : L + 1 == 2 ? 2 : 3);
        plwidth(L == 0 ? 2.0 : 1.5);
        plcol0(1);
        const int floor_ = !isnan(r->omega_min) && r->omega_min > 0;
        const double w2 = floor_ ? r->omega_min * r->omega_min : 0.0;
        if (!isnan(r->cap_min) && r->cap_min > 0)
            cap_line(r->cap_min, floor_ ? fmax(xlo, w2 / r->cap_min) : xlo, xhi);
        if (!isnan(r->cap_max) && r->cap_max > 0)
            cap_line(r->cap_max, floor_ ? fmax(xlo, w2 / r->cap_max) : xlo, xhi);
        if (floor_) {
            double a = !isnan(r->cap_max) && r->cap_max > 0 ? fmax(xlo, w2 / r->cap_max) : xlo;
            double b = !isnan(r->cap_min) && r->cap_min > 0 ? fmin(xhi, w2 / r->cap_min) : xhi;
            if (b > a) {
                PLFLT xs[2] = {log10(a), log10(b)}, ys[2] = {log10(r->omega_min),
                                                           log10(r->omega_min)};
                plline(2, xs, ys);
            }
        }
    }
    pllsty(1);
    plwidth(1.0);
}

/* Region names, placed at 0.72 of the n/alpha range (and 0.6 for the upper
 * Level 3), along the CAP lines; their centres into cx, cy (at most 5;
 * *nc their count) so that point labels keep clear of them. */
static void cap_region_names(const lhq_cap_chart *ch, double lx0, double lx1, double *cx,
                             double *cy, int *nc)
{
    const lhq_sp_region *r1 = &ch->level[0], *r2 = &ch->level[1];
    const double lx = lx0 + 0.72 * (lx1 - lx0), lx3 = lx - 0.12 * (lx1 - lx0);
    *nc = 0;
#define REGION(x, y, name)                                                                     \
    do {                                                                                       \
        cx[*nc] = (x);                                                                         \
        cy[*nc] = (y);                                                                         \
        (*nc)++;                                                                               \
        plptex((x), (y), 1, 0.5, 0.5, name);                                                   \
    } while (0)
    plschr(0, 0.8);
    if (!isnan(r1->cap_min) && !isnan(r1->cap_max))
        REGION(lx, 0.5 * (0.5 * (log10(r1->cap_min) + log10(r1->cap_max)) + lx), "Level 1");
    if (!isnan(r1->cap_max) && !isnan(r2->cap_max))
        REGION(lx, 0.5 * (0.5 * (log10(r1->cap_max) + log10(r2->cap_max)) + lx), "Level 2");
    if (!isnan(r1->cap_min) && !isnan(r2->cap_min))
        REGION(lx, 0.5 * (0.5 * (log10(r1->cap_min) + log10(r2->cap_min)) + lx), "Level 2");
    if (!isnan(r2->cap_min))
        REGION(lx, 0.5 * (log10(r2->cap_min) - 0.5 + lx), "Level 3");
    if (!isnan(r2->cap_max))
        REGION(lx3, 0.5 * (log10(r2->cap_max) + 0.5 + lx3), "Level 3");
#undef REGION
    plschr(0, 1.0);
}

/* The computed points, joined in order of load factor, each labelled
 * "n g, configuration" in its series' colour, small, beside its marker
 * where the label covers no other label, marker or the legend (greedy,
 * lhq_fig_point_labels; a crowded point's label further out on a leader
 * line, or left out when nothing is free). */
static void cap_points(const lhq_cap_chart *ch, const double *rx, const double *ry, int nr)
{
    static const PLINT sym[8] = {2, 5, 4, 6, 7, 11, 13, 3};
    enum { NL = LHQ_PLOT_MAX_SERIES * LHQ_PLOT_MAX_CASES };
    double *wx = malloc(sizeof(double) * 2 * NL);
    char(*lab)[48] = malloc(sizeof *lab * NL);
    const char **text = malloc(sizeof *text * NL);
    int *col = malloc(sizeof *col * NL), nl = 0;
    for (int s = 0; s < ch->nseries; s++) {
        plcol0(2 + s % 9);
        PLFLT px = 0, py = 0;
        int have = 0;
        for (int c = 0; c < ch->ncases; c++) {
            double x = ch->n_alpha[s][c], y = ch->omega[s][c];
            if (!(x > 0) || !(y > 0) || !isfinite(x) || !isfinite(y))
                continue;
            PLFLT qx = log10(x), qy = log10(y);
            plssym(0, 0.8);
            plpoin(1, &qx, &qy, sym[s % 8]);
            if (have) {
                PLFLT xs[2] = {px, qx}, ys[2] = {py, qy};
                plwidth(1.5);
                plline(2, xs, ys);
                plwidth(1.0);
            }
            if (wx && lab && text && col) {
                wx[nl] = qx;
                wx[NL + nl] = qy;
                snprintf(lab[nl], sizeof lab[nl], "%g g, %s", ch->n[c],
                         ch->labels[s] ? ch->labels[s] : "");
                lhq_utf8_clip(lab[nl]); /* a long name is cut, never inside a character */
                text[nl] = lab[nl];
                col[nl] = 2 + s % 9;
                nl++;
            }
            px = qx;
            py = qy;
            have = 1;
        }
    }
    plssym(0, 1.0);
    if (nl) {
        /* the legend (legend(): from 0.05, 0.95 down by 0.05 per series in the
         * viewport) is kept clear */
        lhq_fig_map m;
        lhq_fig_map_get(&m);
        int wmax = 0;
        for (int s = 0; s < ch->nseries; s++)
            if (ch->labels[s] && lhq_fig_text_chars(ch->labels[s]) > wmax)
                wmax = lhq_fig_text_chars(ch->labels[s]);
        double lx, ly;
        lhq_fig_line_size(&lx, &ly, NULL);
        const double tw = lhq_fig_text_lines(wmax) * lx / (m.vx1 - m.vx0);
        lhq_fig_box avoid[6];
        avoid[0] = lhq_fig_vp_box(&m, 0.04, 0.95 - 0.05 * ch->nseries, 0.12 + tw, 0.98);
        PLFLT def, ht;
        plgchr(&def, &ht);
        /* the region names: 7 characters at scale 0.8 along a line of slope
         * 1/2 in decades, which is steeper or flatter in mm */
        const double dpx = (lhq_fig_xmm(&m, 1) - lhq_fig_xmm(&m, 0)),
                     dpy = (lhq_fig_ymm(&m, 1) - lhq_fig_ymm(&m, 0));
        const double ang = atan2(0.5 * dpy, dpx), len = 0.8 * def * lhq_fig_text_lines(7);
        const double hw = 0.5 * (len * cos(ang) + 1.2 * 0.8 * def * sin(ang)),
                     hh = 0.5 * (len * sin(ang) + 1.2 * 0.8 * def * cos(ang));
        for (int k = 0; k < nr; k++) {
            const double x = lhq_fig_xmm(&m, rx[k]), y = lhq_fig_ymm(&m, ry[k]);
            avoid[1 + k] = (lhq_fig_box){x - hw, y - hh, x + hw, y + hh};
        }
        lhq_fig_point_labels(nl, wx, wx + NL, text, col, 0.55, 0.45 * def * 0.8, 1 + nr, avoid);
    }
    free(wx);
    free(lab);
    free(text);
    free(col);
}

/* The axes of the short-period chart (omega_nsp against n/alpha, log10 ranges
 * [lx0, lx1] x [ly0, ly1]) in the current viewport: grid, frame, labels. */
static void sp_axes(double lx0, double lx1, double ly0, double ly1, const char *title)
{
    plwind(lx0, lx1, ly0, ly1);
    plcol0(9);
    plbox("g", 0, 0, "g", 0, 0);
    plcol0(1);
    plbox("bclnst", 0, 0, "bclnstv", 0, 0);
    lab_title("n/#ga (g/rad)", "#gw#dn#u#dsp#u (rad/s)", title);
}

lhq_status lhq_plot_cap(const char *path, const char *title, const lhq_cap_chart *ch,
                        lhq_error *err)
{
    if (ch->nseries < 0 || ch->nseries > LHQ_PLOT_MAX_SERIES || ch->ncases < 0 ||
        ch->ncases > LHQ_PLOT_MAX_CASES)
        return lhq_error_set(err, LHQ_EINVAL, "plot: %d series of %d cases", ch->nseries,
                             ch->ncases);
    double l[4];
    cap_range(ch, l);
    const double lx0 = l[0], lx1 = l[1], ly0 = l[2], ly1 = l[3];
    const double xlo = pow(10, lx0), xhi = pow(10, lx1);
    fig_out fo;
    lhq_status st = begin(&fo, path, 900, 800, err);
    if (st)
        return st;
    pladv(0);
    plvpor(0.11, 0.95, 0.14, 0.9);
    sp_axes(lx0, lx1, ly0, ly1, title);
    cap_level_bounds(ch, xlo, xhi);
    double rx[5], ry[5];
    int nr;
    cap_region_names(ch, lx0, lx1, rx, ry, &nr);
    cap_points(ch, rx, ry, nr);
    legend(ch->nseries, ch->labels, 0.05, 0.95, 0.05);
    plcol0(1);
    plschr(0, 0.7);
    plmtex("b", 7.0, 0.0, 0.0, "Level 1 bounds solid, Level 2 dashed, Level 3 long dashes; "
           "3.2.2.1.1, CAP = #gw#u2#d/(n/#ga)");
    plschr(0, 1.0);
    return finish(&fo, err);
}

/* The primitives for the plot layer's other figure files (fig_internal.h). */
struct lhq_fig {
    fig_out fo;
};

lhq_fig *lhq_fig_open(const char *path, int w, int h, lhq_error *err)
{
    lhq_fig *fig = malloc(sizeof *fig);
    if (!fig) {
        lhq_error_set(err, LHQ_ENOMEM, "plot: '%s': out of memory", path);
        return NULL;
    }
    if (begin(&fig->fo, path, w, h, err)) {
        free(fig);
        return NULL;
    }
    return fig;
}

lhq_status lhq_fig_close(lhq_fig *fig, lhq_error *err)
{
    lhq_status st = finish(&fig->fo, err);
    free(fig);
    return st;
}

void lhq_fig_ptex(double x, double y, double dx, double dy, double just, const char *text)
{
    ptex_plain(x, y, dx, dy, just, text);
}

void lhq_fig_mtex(const char *side, double disp, double pos, double just, const char *text)
{
    mtex_plain(side, disp, pos, just, text);
}

void lhq_fig_title(const char *xlabel, const char *ylabel, const char *title)
{
    lab_title(xlabel, ylabel, title);
}

void lhq_fig_sp_axes(double lx0, double lx1, double ly0, double ly1, const char *title)
{
    sp_axes(lx0, lx1, ly0, ly1, title);
}

void lhq_fig_sp_bounds(const lhq_sp_region level[3], double xlo, double xhi)
{
    lhq_cap_chart *ch = calloc(1, sizeof *ch);
    if (!ch)
        return; /* the bounds are left out; the figure is still whole */
    memcpy(ch->level, level, sizeof ch->level);
    cap_level_bounds(ch, xlo, xhi);
    free(ch);
}
