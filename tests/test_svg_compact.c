/* The figures' size (src/plot/thin.c, src/plot/svg_compact.c), against
 * references worked by hand or computed here independently:
 *   - M4 thinning: a signal of isolated one-sample spikes keeps every spike;
 *     in every pixel column the thinned points' lowest and highest equal the
 *     whole signal's (the columns recomputed here from x); the first and last
 *     points kept, in x order; a short signal (n <= 4 columns) unchanged;
 *   - the SVG passes on small documents whose results are written out by hand
 *     (rounding half away from zero on the decimal digits, names and text
 *     untouched, paths joined, relative data, tenths under a 0.1 scale);
 *   - a strip chart of 20000 samples drawn through the library: well-formed
 *     XML (/usr/bin/python3's xml.etree, an independent parser), and every
 *     number in a geometry attribute with at most 2 decimals. */
#define _GNU_SOURCE /* mkstemps */
#include "ref.h"
#include "plot/fig_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { N = 20000, COLS = 738 };

static int column(const double *x, int n, int i)
{
    int b = (int)floor((x[i] - x[0]) / (x[n - 1] - x[0]) * COLS);
    return b >= COLS ? COLS - 1 : b;
}

static void test_m4_spikes(void **state)
{
    (void)state;
    double *x = malloc(sizeof *x * N), *y = malloc(sizeof *y * N);
    int *idx = malloc(sizeof *idx * N);
    assert_non_null(x);
    assert_non_null(y);
    assert_non_null(idx);
    /* a slow sine with one-sample spikes every 997 samples, up and down in turn */
    for (int i = 0; i < N; i++) {
        x[i] = 0.01 * i;
        y[i] = sin(0.001 * i);
        if (i % 997 == 500)
            y[i] += (i / 997) % 2 ? -40.0 - i % 7 : 40.0 + i % 7;
    }
    int m = lhq_thin_m4(x, y, N, COLS, idx);
    assert_true(m > 0 && m <= 4 * COLS);
    assert_int_equal(idx[0], 0);
    assert_int_equal(idx[m - 1], N - 1);
    for (int k = 1; k < m; k++)
        assert_true(idx[k] > idx[k - 1]);
    /* every spike's sample is drawn */
    for (int i = 500; i < N; i += 997) {
        int found = 0;
        for (int k = 0; k < m && !found; k++)
            found = idx[k] == i;
        if (!found)
            fail_msg("the spike at sample %d (y = %g) was dropped", i, y[i]);
    }
    /* per column, the extremes of the kept points are the signal's */
    double lo[COLS], hi[COLS], tlo[COLS], thi[COLS];
    for (int b = 0; b < COLS; b++)
        lo[b] = tlo[b] = INFINITY, hi[b] = thi[b] = -INFINITY;
    for (int i = 0; i < N; i++) {
        int b = column(x, N, i);
        lo[b] = fmin(lo[b], y[i]);
        hi[b] = fmax(hi[b], y[i]);
    }
    for (int k = 0; k < m; k++) {
        int b = column(x, N, idx[k]);
        tlo[b] = fmin(tlo[b], y[idx[k]]);
        thi[b] = fmax(thi[b], y[idx[k]]);
    }
    for (int b = 0; b < COLS; b++) {
        assert_true(lo[b] == tlo[b]); /* the same samples: exactly equal */
        assert_true(hi[b] == thi[b]);
    }
    /* a short signal: every point, in order */
    int ns = 4 * COLS;
    assert_int_equal(lhq_thin_m4(x, y, ns, COLS, idx), ns);
    for (int i = 0; i < ns; i++)
        assert_int_equal(idx[i], i);
    /* where M4's premise fails the series is drawn whole: a gap (NaN) inside a
     * column would be bridged, an infinite sample dropped, x out of order or
     * without a span has no columns */
    double keep_y = y[1234], keep_x = x[N - 1];
    y[1234] = NAN;
    assert_int_equal(lhq_thin_m4(x, y, N, COLS, idx), N);
    y[1234] = INFINITY;
    assert_int_equal(lhq_thin_m4(x, y, N, COLS, idx), N);
    y[1234] = keep_y;
    x[N - 1] = x[0];
    assert_int_equal(lhq_thin_m4(x, y, N, COLS, idx), N);
    x[N - 1] = NAN;
    assert_int_equal(lhq_thin_m4(x, y, N, COLS, idx), N);
    x[N - 1] = keep_x;
    double t = x[7];
    x[7] = x[8], x[8] = t; /* two samples out of order */
    assert_int_equal(lhq_thin_m4(x, y, N, COLS, idx), N);
    for (int i = 0; i < N; i++)
        assert_int_equal(idx[i], i);
    free(x);
    free(y);
    free(idx);
}

static void check_round(const char *in, const char *want)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", in);
    size_t n = lhq_svg_round(buf, strlen(buf));
    buf[n] = '\0';
    assert_string_equal(buf, want);
}

static void test_round(void **state)
{
    (void)state;
    /* half away from zero on the digits: 9.995 -> 10, -12.345 -> -12.35, -0.001 -> 0 */
    check_round("<path d=\"M 125.976562 958.078125 L -0.001 9.995 L 99.999 -12.345\"/>",
                "<path d=\"M 125.98 958.08 L 0 10 L 100 -12.35\"/>");
    /* the declaration, names, colours and text are not numbers to round */
    check_round("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"
                "<svg viewBox=\"0 0 900.123456 800\" version=\"1.1\">"
                "<symbol id=\"glyph0-1\"/><use xlink:href=\"#glyph0-1\" x=\"1.005\" y=\"2\"/>"
                "<g style=\"fill:rgb(12.156863%,0%,0%);stroke-width:0.5;\">"
                "<text x=\"3.14159\">3.14159 and 2.71828</text></g></svg>",
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>"
                "<svg viewBox=\"0 0 900.12 800\" version=\"1.1\">"
                "<symbol id=\"g0-1\"/><use xlink:href=\"#g0-1\" x=\"1.01\" y=\"2\"/>"
                "<g style=\"fill:rgb(12.156863%,0%,0%);stroke-width:0.5;\">"
                "<text x=\"3.14\">3.14159 and 2.71828</text></g></svg>");
    /* path data without separators: a number after its command letter */
    check_round("<path d=\"M125.976562,958.078125L1.23456e-05-3.14159z\"/>",
                "<path d=\"M125.98,958.08L1.23456e-05-3.14z\"/>");
    /* a number with an exponent is left as it is; trailing zeros go */
    check_round("<rect width=\"1.5e-07\" height=\"2.500000\"/>",
                "<rect width=\"1.5e-07\" height=\"2.5\"/>");
    /* a transform's factor below 1 is not rounded (0.004 is not 0); its
     * translation is (review of issue 14) */
    check_round("<g transform=\"matrix(0.004,0,0,-0.004,12.3456,800.001)\"/>",
                "<g transform=\"matrix(0.004,0,0,-0.004,12.35,800)\"/>");
}

static void test_merge(void **state)
{
    (void)state;
    const char *s = "<path style=\"fill:none;stroke-opacity:1;\" d=\"M 1 2 L 3 4 \" "
                    "transform=\"matrix(1,0,0,-1,0,10)\"/>\n"
                    "<path style=\"fill:none;stroke-opacity:1;\" d=\"M 5 6 L 7 8 \" "
                    "transform=\"matrix(1,0,0,-1,0,10)\"/>\n"
                    "<path style=\"fill:rgb(0%,0%,0%);\" d=\"M 0 0 L 1 1 Z\"/>\n"
                    "<path style=\"fill:rgb(0%,0%,0%);\" d=\"M 2 2 L 3 3 Z\"/>\n"
                    "<g style=\"fill:red;\"><use x=\"1\"/></g>\n<g style=\"fill:red;\"><use x=\"2\"/></g>";
    const char *want = "<path style=\"fill:none;stroke-opacity:1;\" d=\"M 1 2 L 3 4 M 5 6 L 7 8 \" "
                       "transform=\"matrix(1,0,0,-1,0,10)\"/>\n"
                       "<path style=\"fill:rgb(0%,0%,0%);\" d=\"M 0 0 L 1 1 Z\"/>\n"
                       "<path style=\"fill:rgb(0%,0%,0%);\" d=\"M 2 2 L 3 3 Z\"/>\n"
                       "<g style=\"fill:red;\"><use x=\"1\"/><use x=\"2\"/></g>";
    char out[2048];
    size_t n = lhq_svg_merge(s, strlen(s), out);
    out[n] = '\0';
    assert_string_equal(out, want);
    /* a group that also clips (or moves) its content is never run on with the
     * next group of the same style: the glyph after it is not clipped */
    const char *c = "<g style=\"fill:red;\" clip-path=\"url(#c1)\"><use x=\"1\"/></g>"
                    "<g style=\"fill:red;\"><use x=\"50\"/></g>";
    n = lhq_svg_merge(c, strlen(c), out);
    out[n] = '\0';
    assert_string_equal(out, c);
}

static void check_paths(const char *in, const char *want)
{
    char out[2048];
    size_t n = lhq_svg_paths(in, strlen(in), out);
    out[n] = '\0';
    assert_string_equal(out, want);
}

static void test_paths(void **state)
{
    (void)state;
    /* a line in tenths under scale(.1), its width times 10; (2.5, 2.5) on the
     * segment from (1.25, 2.5) to (10, 2.5) dropped; 1.25 -> 13 tenths (half away
     * from zero); the last point relative: 100 - 13 = 87 */
    check_paths("<path style=\"fill:none;stroke-width:2;\" d=\"M 1.25 2.5 L 2.5 2.5 L 10 2.5 \"/>",
                "<path style=\"fill:none;stroke-width:20;\" d=\"M13 25l87 0\" "
                "transform=\"scale(.1)\"/>");
    /* the page's flip keeps its height; a point off the line by 0.5 pt stays (an
     * unstroked path is not simplified anyway); where relative is no shorter,
     * absolute, with the letter implied for the next point */
    check_paths("<path style=\"stroke-width:1;\" d=\"M 0 0 L 5 0.5 L 10 0 Z\" "
                "transform=\"matrix(1,0,0,-1,0,800)\"/>",
                "<path style=\"stroke-width:10;\" d=\"M0 0L50 5 100 0z\" "
                "transform=\"matrix(.1,0,0,-.1,0,800)\"/>");
    /* one-segment round-capped pieces that meet: one polyline with round joins */
    check_paths("<path style=\"fill:none;stroke-width:1;stroke-linecap:round;"
                "stroke-linejoin:bevel;\" d=\"M 0 0 L 1 1 M 1 1 L 2 0 \"/>",
                "<path style=\"fill:none;stroke-width:10;stroke-linecap:round;"
                "stroke-linejoin:round;\" d=\"M0 0L10 10 20 0\" transform=\"scale(.1)\"/>");
    /* a glyph in its symbol; white space between tags dropped; a path with an
     * arc (a command cairo does not write) left as it is */
    check_paths("<symbol id=\"g0-1\">\n  <path style=\"stroke:none;\" d=\"M 0.5 -1.25 L 0.5 0 Z\"/>"
                "\n</symbol>\n<path d=\"M 0 0 A 1 1 0 0 1 2 2\"/>",
                "<symbol id=\"g0-1\"><path style=\"stroke:none;\" d=\"M5-13L5 0z\" "
                "transform=\"scale(.1)\"/></symbol><path d=\"M 0 0 A 1 1 0 0 1 2 2\"/>");
}

/* a strip chart of a dense spiky signal, drawn, parsed, its numbers counted */
/* A glyph's symbol as its path with the symbol's id (hand-worked); what is
 * not exactly cairo's glyph symbol stays as it is. */
static void check_glyphs(const char *in, const char *want)
{
    char buf[512];
    size_t n = strlen(in);
    assert_true(n < sizeof buf);
    memcpy(buf, in, n + 1);
    size_t m = lhq_svg_glyphs(buf, n);
    buf[m] = '\0';
    assert_string_equal(buf, want);
}

static void test_glyphs(void **state)
{
    (void)state;
    check_glyphs("<defs><g><symbol overflow=\"visible\" id=\"g0-1\"><path style=\"stroke:none;\" "
                 "d=\"M1 2l3 4z\" transform=\"scale(.1)\"/></symbol></g></defs>",
                 "<defs><g><path id=\"g0-1\" style=\"stroke:none;\" d=\"M1 2l3 4z\" "
                 "transform=\"scale(.1)\"/></g></defs>");
    /* two in a row, and the text around them */
    check_glyphs("a<symbol overflow=\"visible\" id=\"g1-0\"><path d=\"M0 0\"/></symbol>"
                 "<symbol overflow=\"visible\" id=\"g1-1\"><path d=\"M1 1\"/></symbol>b",
                 "a<path id=\"g1-0\" d=\"M0 0\"/><path id=\"g1-1\" d=\"M1 1\"/>b");
    /* a symbol with a viewBox, two children, or cut short: unchanged */
    const char *keep[] = {
        "<symbol viewBox=\"0 0 1 1\" id=\"s\"><path d=\"M0 0\"/></symbol>",
        "<symbol overflow=\"visible\" id=\"s\"><path d=\"M0 0\"/><path d=\"M1 1\"/></symbol>",
        "<symbol overflow=\"visible\" id=\"s\"><path d=\"M0 0\"/>",
        "<symbol overflow=\"visible\" id=\"s",
    };
    for (size_t i = 0; i < sizeof keep / sizeof keep[0]; i++)
        check_glyphs(keep[i], keep[i]);
}

static void test_strip_svg(void **state)
{
    (void)state;
    char path[] = "/tmp/lhq-strip-XXXXXX.svg";
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0);
    close(fd);
    double *t = malloc(sizeof *t * N), *y = malloc(sizeof *y * N);
    assert_non_null(t);
    assert_non_null(y);
    for (int i = 0; i < N; i++) {
        t[i] = 0.001 * i;
        y[i] = cos(0.002 * i) + (i % 1999 == 1000 ? 25.0 : 0.0);
    }
    const char *names[1] = {"q"}, *units[1] = {"deg/s"};
    const double *ys[1] = {y};
    lhq_error e;
    if (lhq_plot_strip(path, "spikes", 1, names, units, N, t, ys, &e))
        fail_msg("%s", e.msg);
    char cmd[1024];
    snprintf(cmd, sizeof cmd,
             "/usr/bin/python3 -c \"import sys,re,xml.etree.ElementTree as E\n"
             "r=E.parse(sys.argv[1]).getroot()\n"
             "geo=('d','points','x','y','width','height','viewBox','transform')\n"
             "bad=[(a,v) for el in r.iter() for a,v in el.attrib.items() if a in geo "
             "and re.search(r'\\d\\.\\d{3}',v)]\n"
             "assert len(list(r.iter()))>20 and not bad, bad[:3]\" '%s'", path);
    assert_int_equal(system(cmd), 0);
    free(t);
    free(y);
    unlink(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_m4_spikes), cmocka_unit_test(test_round),
        cmocka_unit_test(test_merge),     cmocka_unit_test(test_paths),
        cmocka_unit_test(test_strip_svg), cmocka_unit_test(test_glyphs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
