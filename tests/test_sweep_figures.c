/* The figures of a sweep (plot.h: lhq_plot_level_map, lhq_plot_cloud) from
 * synthetic arrays: each is written, is well-formed SVG (parsed by
 * /usr/bin/python3's xml.etree, an independent parser), and holds one fill
 * of each level's colour per cell at that level plus the legend's swatch
 * (the colours are used for nothing else: sweep_figures.c), one purple
 * diamond per point beyond the data plus the legend's; bad inputs are
 * refused with one line. */
#define _GNU_SOURCE /* mkstemps */
#include "ref.h"
#include "loadhq/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char *slurp(const char *path)
{
    return ref_slurp(path, NULL);
}

/* cairo writes a colour as percentages of 255 (rgb(10.196078%,...)) */
static int count_fill(const char *svg, int r, int g, int b)
{
    char want[3][24];
    const int v[3] = {r, g, b};
    for (int k = 0; k < 3; k++)
        snprintf(want[k], sizeof want[k], "%.4f", 100.0 * v[k] / 255.0);
    int n = 0;
    for (const char *p = svg; (p = strstr(p, "fill")); p++) {
        const char *q = strstr(p, "rgb(");
        if (!q || q - p > 12)
            continue;
        q += 4;
        int ok = 1;
        for (int k = 0; k < 3 && ok; k++) {
            while (*q == ' ' || *q == ',')
                q++;
            ok = strncmp(q, want[k], strlen(want[k]) - 1) == 0; /* the last digit may round */
            q = strchr(q, '%');
            if (!q)
                return n;
            q++;
        }
        n += ok;
    }
    return n;
}


enum { NN = 5, NC = 3, NP = 2 };

static void test_level_map(void **state)
{
    (void)state;
    char path[] = "/tmp/lhq-map-XXXXXX.svg";
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0);
    close(fd);
    const double n[NN] = {1, 2, 3, 4, 5};
    const char *const cond[NC] = {"sea level", "M0.6 h15000", "cruise"};
    const char *const panel[NP] = {"overall", "short_period_damping"};
    double level[NP * NC * NN];
    int want[5] = {0};
    for (int j = 0; j < NP * NC * NN; j++) {
        level[j] = (j * 7 + j / 5) % 5; /* every level and failed points */
        want[(int)level[j]]++;
    }
    unsigned char beyond[NC * NN] = {0};
    beyond[4] = beyond[9] = beyond[14] = 1;
    const double n_max[NC] = {3.5, NAN, 9.0}; /* within, none, beyond the axis */
    lhq_level_map m = {.npanels = NP, .panel = panel, .nn = NN, .n = n, .ncond = NC,
                       .cond = cond, .level = level, .beyond = beyond, .n_max = n_max};
    lhq_error e;
    if (lhq_plot_level_map(path, "synthetic # map", &m, &e))
        fail_msg("%s", e.msg);
    ref_svg_valid(path);
    char *svg = slurp(path);
    /* the colours of sweep_figures.c; +1 each: the legend's swatch */
    assert_int_equal(count_fill(svg, 26, 152, 80), want[1] + 1);
    assert_int_equal(count_fill(svg, 166, 217, 106), want[2] + 1);
    assert_int_equal(count_fill(svg, 253, 174, 97), want[3] + 1);
    assert_int_equal(count_fill(svg, 215, 48, 39), want[4] + 1);
    assert_int_equal(count_fill(svg, 200, 200, 200), want[0] + 1);
    /* a diamond per point beyond the data, in each panel */
    assert_int_equal(count_fill(svg, 118, 42, 131), NP * 3 + 1);
    free(svg);
    unlink(path);
}

/* one line, naming what is wrong */
static void refused(const lhq_level_map *m, const char *want)
{
    lhq_error e;
    assert_int_not_equal(lhq_plot_level_map("/tmp/lhq-never.svg", "t", m, &e), LHQ_OK);
    if (!strstr(e.msg, want) || strchr(e.msg, '\n'))
        fail_msg("got '%s', want '%s'", e.msg, want);
    assert_int_equal(access("/tmp/lhq-never.svg", F_OK), -1);
}

static void test_level_map_refusals(void **state)
{
    (void)state;
    static double n[LHQ_PLOT_MAP_MAX_COLS + 1], level[(LHQ_PLOT_MAP_MAX_ROWS + 1) * 4];
    static const char *cond[LHQ_PLOT_MAP_MAX_ROWS + 1];
    const char *const panel[1] = {"overall"};
    for (int i = 0; i <= LHQ_PLOT_MAP_MAX_COLS; i++)
        n[i] = 1 + i;
    for (int c = 0; c <= LHQ_PLOT_MAP_MAX_ROWS; c++)
        cond[c] = "c";
    for (size_t j = 0; j < sizeof level / sizeof level[0]; j++)
        level[j] = 1;
    lhq_level_map m = {.npanels = 1, .panel = panel, .nn = 4, .n = n, .ncond = 1, .cond = cond,
                       .level = level};
    m.nn = 0;
    refused(&m, "1 to 256 load factors (got 0, LHQ_PLOT_MAP_MAX_COLS)");
    m.nn = 4;
    m.ncond = LHQ_PLOT_MAP_MAX_ROWS + 1;
    refused(&m, "1 to 64 conditions (got 65, LHQ_PLOT_MAP_MAX_ROWS)");
    m.ncond = 0;
    refused(&m, "1 to 64 conditions (got 0");
    m.ncond = 1;
    m.npanels = 0;
    refused(&m, "1 to 16 panels (got 0");
    m.npanels = 1;
    level[2] = NAN;
    refused(&m, "panel 1, condition 1, n = 3: level nan is not 0 (failed) or 1-4");
    level[2] = 2.5;
    refused(&m, "level 2.5 is not");
    level[2] = 1;
    n[1] = NAN;
    refused(&m, "load factor 2 (nan) is not finite and increasing");
    n[1] = 0.5;
    refused(&m, "load factor 2 (0.5) is not finite and increasing");
    n[1] = 2;
    assert_int_equal(lhq_plot_level_map("/tmp/lhq-map.bmp", "t", &m, &(lhq_error){0}),
                     LHQ_EVALUE);
}

static void test_cloud(void **state)
{
    (void)state;
    char path[] = "/tmp/lhq-cloud-XXXXXX.svg";
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0);
    close(fd);
    enum { S = 60 };
    double n[S], na[S], om[S], cap[S];
    for (int i = 0; i < S; i++) { /* CAP = omega^2 / (n/alpha) by construction */
        n[i] = 1 + i % 3;
        na[i] = 10 + 0.1 * i;
        om[i] = 2.5 + 0.01 * i;
        cap[i] = om[i] * om[i] / na[i];
    }
    na[5] = NAN; /* skipped, not refused */
    const double nn[3] = {1, 2, 3}, nna[3] = {11, 12, 13}, nom[3] = {2.7, 2.8, 2.9};
    double ncap[3];
    for (int i = 0; i < 3; i++)
        ncap[i] = nom[i] * nom[i] / nna[i];
    lhq_cloud_chart c = {.nsamples = S, .n = n, .n_alpha = na, .omega = om, .cap = cap,
                         .nnominal = 3, .nom_n = nn, .nom_n_alpha = nna, .nom_omega = nom,
                         .nom_cap = ncap};
    lhq_error e;
    for (int L = 0; L < 3; L++)
        assert_int_equal(lhq_hq_sp_region(LHQ_CLASS_IV, LHQ_CAT_A, L + 1, &c.level[L], &e),
                         LHQ_OK);
    if (lhq_plot_cloud(path, "cloud", &c, &e))
        fail_msg("%s", e.msg);
    ref_svg_valid(path);
    unlink(path);
    c.nsamples = 0;
    c.nnominal = 0;
    assert_int_equal(lhq_plot_cloud(path, "cloud", &c, &e), LHQ_EINVAL);
    assert_non_null(strstr(e.msg, "not none"));
    c.nsamples = LHQ_PLOT_CLOUD_MAX + 1;
    assert_int_equal(lhq_plot_cloud(path, "cloud", &c, &e), LHQ_EINVAL);
    assert_non_null(strstr(e.msg, "LHQ_PLOT_CLOUD_MAX"));
    assert_int_equal(access(path, F_OK), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_level_map),
        cmocka_unit_test(test_level_map_refusals),
        cmocka_unit_test(test_cloud),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
