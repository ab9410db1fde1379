/* The report as a library: lhq_report_target_parse splits a folder as a
 * rename needs it; the report: section of a data package and its generic
 * defaults; lhq_report_write builds a whole folder with no caller sections
 * and tells its progress only through the callback; a target that is not
 * a report is refused with what it is. */
#include "ref.h"
#include "loadhq/report.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static void test_target_parse(void **state)
{
    (void)state;
    lhq_report_target t;
    lhq_error e;
    assert_int_equal(lhq_report_target_parse("out/rep//", &t, &e), LHQ_OK);
    assert_string_equal(t.parent, "out");
    assert_string_equal(t.name, "rep");
    assert_string_equal(t.target, "out/rep");
    assert_int_equal(lhq_report_target_parse("rep", &t, &e), LHQ_OK);
    assert_string_equal(t.parent, ".");
    assert_int_equal(lhq_report_target_parse("/rep", &t, &e), LHQ_OK);
    assert_string_equal(t.parent, "/");
    static const char *const bad[] = {"/", ".", "..", "a/..", ""};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        assert_int_equal(lhq_report_target_parse(bad[i], &t, &e), LHQ_EINVAL);
    assert_non_null(strstr(e.msg, "names no folder"));
}

static void test_report_section(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    assert_non_null(ac);
    load_a7d(ac); /* data/a7d.yaml asks for the seed's analysis */
    assert_int_equal(ac->report.nconfigs, 2);
    assert_string_equal(ac->report.configs[0], "mechanical");
    assert_string_equal(ac->report.configs[1], "full");
    assert_int_equal(ac->report.ntrim_n, 5);
    assert_true(ac->report.trim_n[4] == 3.0);
    assert_string_equal(ac->hq_class, "IV"); /* handling_qualities, which the report rates by */
    /* issue 14: the A-7D asks for the thesis reproduction, and rates by its package's class */
    assert_int_equal(ac->report.thesis_reproduction, 1);
    assert_string_equal(ac->report.hq_class, "");
    assert_string_equal(ac->report.hq_category, "");
    /* the time histories and step rolls the file names (data/a7d.yaml report:) */
    assert_int_equal(ac->report.nhist, 4);
    assert_string_equal(ac->report.hist[0].preset, "pitch-doublet");
    assert_true(ac->report.hist[0].duration == 20.0 && ac->report.hist[0].nn == 3);
    assert_string_equal(ac->report.hist[3].preset, "bank-20");
    assert_true(ac->report.hist[3].duration == 60.0 && ac->report.hist[3].nn == 1 &&
                ac->report.hist[3].n[0] == 1.0);
    assert_string_equal(ac->report.roll_preset, "roll-full");
    /* the sweep the file asks for (data/a7d.yaml report.sweep: n "1:4:7") */
    assert_true(ac->report.sweep_given);
    assert_int_equal(ac->report.sweep_nn, 7);
    for (int i = 0; i < 7; i++)
        check_close("sweep n", ac->report.sweep_n[i], 1.0 + 0.5 * i, 1e-15);
    assert_int_equal(ac->report.sweep_nconfigs, 3);
    assert_string_equal(ac->report.sweep_configs[0], "basic");
    assert_string_equal(ac->report.sweep_configs[2], "full");
    assert_int_equal(ac->report.sweep_nconds, 0); /* every condition */
    assert_true(ac->report.sweep_samples == 20 && ac->report.sweep_seed == 7);
    assert_true(ac->report.roll_duration == 8.0 && ac->report.roll_release == 3.0);
    /* the flight test named beside the data file, from its folder */
    const char *slash = strrchr(LHQ_A7D, '/');
    assert_non_null(slash);
    assert_memory_equal(ac->report.flight_test, LHQ_A7D, (size_t)(slash - LHQ_A7D) + 1);
    assert_string_equal(ac->report.flight_test + (slash - LHQ_A7D) + 1, "a7d-flight-test.yaml");
    /* without the section: the generic defaults (docs/data-format.md) */
    FILE *f = fopen(LHQ_A7D, "rb");
    assert_non_null(f);
    static char buf[1 << 16];
    size_t len = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[len] = '\0';
    char *sec = strstr(buf, "\nreport:");
    assert_non_null(sec);
    size_t cut = (size_t)(sec - buf) + 1;
    lhq_error e;
    assert_int_equal(lhq_aircraft_load_buffer(buf, cut, "norep.yaml", ac, &e), LHQ_OK);
    assert_int_equal(ac->report.nconfigs, 0);
    assert_int_equal(ac->report.nn, 3);
    assert_true(ac->report.n[0] == 1.0 && ac->report.n[2] == 3.0);
    assert_int_equal(ac->report.nseed_configs, 0);
    assert_int_equal(ac->report.nroll_configs, 0);
    assert_string_equal(ac->report.flight_test, "");
    assert_string_equal(ac->report.roll_preset, "");
    assert_false(ac->report.sweep_given); /* no sweep unless asked for */
    assert_int_equal(ac->report.thesis_reproduction, 0); /* issue 14: only when asked for */
    assert_string_equal(ac->report.hq_class, ""); /* the package's handling_qualities */
    assert_string_equal(ac->report.hq_category, "");
    /* every sim preset of the package, 20 s, at the report's load factors */
    int nsim = 0;
    for (int i = 0; i < ac->presets.n; i++)
        nsim += ac->presets.p[i].verb == LHQ_PRESET_FOR_SIM;
    assert_int_equal(ac->report.nhist, nsim);
    assert_true(nsim > 0 && ac->report.hist[0].duration == 20.0 && ac->report.hist[0].nn == 3);
    /* a name the file does not define, a load factor of 0: refused, field named */
    static const char *const bad[][2] = {
        {"report:\n  configurations: [nosuch]\n", "report.configurations[0]"},
        {"report:\n  load_factors: [1, 0]\n", "report.load_factors[1]"},
        {"report:\n  colours: [red]\n", "colours"},
        {"report:\n  time_histories: [{preset: nosuch}]\n", "report.time_histories[0].preset"},
        {"report:\n  time_histories: [{preset: roll-full}]\n", "report.time_histories[0].preset"},
        {"report:\n  time_histories: [{preset: bank-20, duration_s: 0}]\n",
         "report.time_histories[0].duration_s"},
        {"report:\n  time_histories: [{preset: bank-20, load_factors: [0]}]\n",
         "report.time_histories[0].load_factors[0]"},
        {"report:\n  step_roll_preset: bank-20\n", "report.step_roll_preset"},
        /* issue 14: report.riemer1984, report.class, report.category */
        {"report:\n  riemer1984: perhaps\n", "report.riemer1984"},
        {"report:\n  riemer1984: [true]\n", "report.riemer1984"},
        {"report:\n  class: V\n", "report.class: expected I, II-C, II-L, III or IV"},
        {"report:\n  class: iv\n", "report.class: expected I, II-C, II-L, III or IV"},
        {"report:\n  class: [IV]\n", "report.class"},
        {"report:\n  category: D\n", "report.category: expected A, B or C"},
        {"report:\n  category: {a: 1}\n", "report.category"},
        /* report.sweep (docs/report.md, "Sweep") */
        {"report:\n  sweep: [1, 2]\n", "report.sweep: expected {n, conditions"},
        {"report:\n  sweep: {m: 2}\n", "report.sweep.m: unknown field"},
        {"report:\n  sweep: {n: \"1:x:3\"}\n", "report.sweep.n: expected lo:hi:count"},
        {"report:\n  sweep: {n: \"1:4:0\"}\n",
         "report.sweep.n: a count of 1 to 256 load factors is required (got 0"},
        {"report:\n  sweep: {n: \"1:4:257\"}\n", "(got 257, LHQ_PLOT_MAP_MAX_COLS)"},
        {"report:\n  sweep: {n: [1, 3, 2]}\n",
         "report.sweep.n: load factor 3 (2) must be > 0 g and above the one before"},
        {"report:\n  sweep: {n: [0, 1]}\n", "load factor 1 (0) must be > 0 g"},
        {"report:\n  sweep: {n: [1, .nan]}\n", "report.sweep.n[1]"},
        {"report:\n  sweep: {configurations: [nosuch]}\n",
         "report.sweep.configurations[0]"},
        {"report:\n  sweep: {conditions: reference}\n", "report.sweep.conditions: expected a "
                                                        "sequence"},
        {"report:\n  sweep: {samples: -1}\n", "report.sweep.samples: expected a whole number"},
        {"report:\n  sweep: {samples: 2.5}\n", "report.sweep.samples"},
        {"report:\n  sweep: {seed: -3}\n", "report.sweep.seed"},
        {"report:\n  sweep: {n: \"1:4:200\", samples: 101}\n",
         "report.sweep: 20200 work units (load factors x conditions x configurations x "
         "samples) exceed the limit of 20000 (LHQ_REPORT_SWEEP_MAX_UNITS)"}};
    /* report.class / category / riemer1984 given: read as given */
    {
        static char b2[1 << 16];
        static const char add[] = "report:\n  riemer1984: false\n  class: I\n  category: C\n";
        memcpy(b2, buf, cut);
        memcpy(b2 + cut, add, sizeof add - 1);
        if (lhq_aircraft_load_buffer(b2, cut + sizeof add - 1, "cls.yaml", ac, &e))
            fail_msg("%s", e.msg);
        assert_int_equal(ac->report.thesis_reproduction, 0);
        assert_string_equal(ac->report.hq_class, "I");
        assert_string_equal(ac->report.hq_category, "C");
        assert_string_equal(ac->hq_class, "IV"); /* handling_qualities itself unchanged */
    }
    for (int i = 0; i < (int)(sizeof bad / sizeof bad[0]); i++) {
        static char b2[1 << 16];
        memcpy(b2, buf, cut);
        size_t l2 = strlen(bad[i][0]);
        memcpy(b2 + cut, bad[i][0], l2);
        assert_int_not_equal(lhq_aircraft_load_buffer(b2, cut + l2, "bad.yaml", ac, &e), LHQ_OK);
        if (!strstr(e.msg, bad[i][1]) || strchr(e.msg, '\n'))
            fail_msg("%s: got '%s', want '%s'", bad[i][0], e.msg, bad[i][1]);
    }
    free(ac);
}

typedef struct {
    int n;
    char first[64], last[64];
} notes;

static void note(void *arg, const char *line)
{
    notes *s = arg;
    if (s->n++ == 0)
        snprintf(s->first, sizeof s->first, "%s", line);
    snprintf(s->last, sizeof s->last, "%s", line);
}

static char *slurp(const char *path)
{
    return ref_slurp(path, NULL);
}

static int count(const char *hay, const char *needle)
{
    int n = 0;
    for (const char *p = hay; (p = strstr(p, needle)); p += strlen(needle))
        n++;
    return n;
}

/* The report at `out` has the sweep section: a level map per configuration
 * of report.sweep (well-formed SVG: xml.etree) linked from the page, and the
 * Monte Carlo part (clouds and the probability table) when the package has
 * an uncertainty: section, else one line saying why it was not run; or,
 * without report.sweep, the one line saying so and no figure. */
static void sweep_section(const char *out, const lhq_aircraft *ac, int want)
{
    char path[256];
    snprintf(path, sizeof path, "%s/index.html", out);
    char *html = slurp(path);
    const char *sec = strstr(html, "<h2 id=\"sweep\">");
    assert_non_null(sec);
    assert_int_equal(count(html, "<h2 id=\"sweep\">"), 1);
    const char *end = strstr(sec, "<h2 id=\"diff\">"); /* the next section */
    assert_non_null(end);
    if (!want) {
        assert_int_equal(count(sec, "No sweep: the data package's <code>report:</code> asks "
                                    "for none"), 1);
        assert_null(strstr(sec, "sweep-map-"));
        assert_true(strstr(sec, "</h2>\n<p>No sweep") && strchr(strstr(sec, "<p>No"), '\n') ==
                                                            end - 1); /* one line, no block */
        free(html);
        return;
    }
    for (int k = 0; k < ac->report.sweep_nconfigs; k++) {
        char img[96];
        snprintf(img, sizeof img, "<img src=\"sweep-map-%s.svg\"", ac->report.sweep_configs[k]);
        assert_int_equal(count(sec, img), 1);
        assert_true(strstr(sec, img) < end);
        snprintf(path, sizeof path, "%s/sweep-map-%s.svg", out, ac->report.sweep_configs[k]);
        char cmd[512];
        snprintf(cmd, sizeof cmd, "/usr/bin/python3 -c \"import sys,xml.etree.ElementTree as E; "
                 "r=E.parse(sys.argv[1]).getroot(); assert r.tag.endswith('svg')\" '%s'", path);
        assert_int_equal(system(cmd), 0);
    }
    if (ac->uncertainty.present) {
        assert_non_null(strstr(sec, "<img src=\"sweep-cloud-basic.svg\""));
        assert_non_null(strstr(sec, "<th>P(LEVEL 1)</th>"));
    } else {
        assert_int_equal(count(sec, "<p>No Monte Carlo run (<code>report.sweep.samples</code> "
                                    "20): "), 1);
        assert_null(strstr(sec, "sweep-cloud-"));
    }
    free(html);
}

static void test_write(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    assert_non_null(ac);
    load_a7d(ac);
    char dir[] = "/tmp/lhq-test-report-XXXXXX", out[64], path[128];
    assert_non_null(mkdtemp(dir));
    snprintf(out, sizeof out, "%s/rep", dir);
    lhq_report_target t;
    lhq_error e;
    assert_int_equal(lhq_report_target_parse(out, &t, &e), LHQ_OK);
    const lhq_turn_spec cases[2] = {{LHQ_TURN_LOAD_FACTOR, 1}, {LHQ_TURN_LOAD_FACTOR, 2}};
    const int cfg[1] = {LHQ_FCS_BASIC};
    const char names[1][LHQ_FCS_NAME] = {"basic"};
    notes s = {0};
    lhq_report_opts o = {.file = "a7d.yaml", .n_text = "1,2", .fcs_text = "basic",
                         .ncases = 2, .cases = cases, .nf = 1, .cfg = cfg, .fnames = names,
                         .compat = LHQ_COMPAT_NONE, .note = note, .note_arg = &s};
    lhq_report_result res;
    if (lhq_report_write(ac, &o, &t, &res, &e) != LHQ_OK)
        fail_msg("%s", e.msg);
    snprintf(path, sizeof path, "%s/index.html", out);
    assert_string_equal(res.index, path);
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_true(st.st_size > 10000);
    assert_string_equal(s.first, "trim"); /* the progress, through the callback only */
    assert_string_equal(s.last, "differences from the thesis");
    sweep_section(out, ac, 1);
    /* a file where the report should go: refused, not touched */
    snprintf(path, sizeof path, "%s/afile", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fclose(f);
    assert_int_equal(lhq_report_target_parse(path, &t, &e), LHQ_OK);
    assert_int_not_equal(lhq_report_write(ac, &o, &t, &res, &e), LHQ_OK);
    assert_true(res.refused && res.target_error);
    assert_string_equal(res.why, "is not a folder");
    assert_int_equal(stat(path, &st), 0);
    assert_true(S_ISREG(st.st_mode) && st.st_size == 0);
    unlink(path);
    char cmd[160]; /* the test's own temporary folder */
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
    free(ac);
}

/* A package without report.sweep: the section is one line, no figure. */
static void test_write_no_sweep(void **state)
{
    (void)state;
    char *yaml = slurp(LHQ_A7D);
    char *sw = strstr(yaml, "\n  sweep:");
    assert_non_null(sw);
    char *after = sw + 1;
    while ((after = strchr(after, '\n')) && strncmp(after + 1, "    ", 4) == 0)
        after++;
    assert_non_null(after);
    memmove(sw, after, strlen(after) + 1);
    lhq_aircraft *ac = malloc(sizeof *ac);
    assert_non_null(ac);
    lhq_error e;
    if (lhq_aircraft_load_buffer(yaml, strlen(yaml), LHQ_A7D, ac, &e))
        fail_msg("%s", e.msg);
    assert_false(ac->report.sweep_given);
    char dir[] = "/tmp/lhq-test-report-XXXXXX", out[64];
    assert_non_null(mkdtemp(dir));
    snprintf(out, sizeof out, "%s/rep", dir);
    lhq_report_target t;
    assert_int_equal(lhq_report_target_parse(out, &t, &e), LHQ_OK);
    const lhq_turn_spec cases[1] = {{LHQ_TURN_LOAD_FACTOR, 1}};
    const int cfg[1] = {LHQ_FCS_BASIC};
    const char names[1][LHQ_FCS_NAME] = {"basic"};
    lhq_report_opts o = {.file = "a7d.yaml", .n_text = "1", .fcs_text = "basic", .ncases = 1,
                         .cases = cases, .nf = 1, .cfg = cfg, .fnames = names,
                         .compat = LHQ_COMPAT_NONE};
    lhq_report_result res;
    if (lhq_report_write(ac, &o, &t, &res, &e) != LHQ_OK)
        fail_msg("%s", e.msg);
    sweep_section(out, ac, 0);
    char cmd[160];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
    free(ac);
    free(yaml);
}

/* |y (j w I - A)^-1 B[:,in] + d| by Gaussian elimination with partial
 * pivoting on the complex matrix: the frequency response the direct way,
 * not the factored transfer function the library evaluates (tf.h).
 * NaN when singular (a pole on the j omega axis). */
static double direct_gain(const lhq_ss *ss, const lhq_output *y, int in, double w)
{
    enum { N = LHQ_MAX_X };
    const int n = ss->nx;
    double complex M[N][N + 1];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            M[i][j] = (i == j ? I * w : 0.0) - ss->A[i * n + j];
        M[i][n] = ss->B[i * ss->nu + in];
    }
    for (int c = 0; c < n; c++) {
        int piv = c;
        for (int r = c + 1; r < n; r++)
            if (cabs(M[r][c]) > cabs(M[piv][c]))
                piv = r;
        if (cabs(M[piv][c]) < 1e-300)
            return NAN;
        for (int j = 0; j <= n; j++) {
            double complex t = M[c][j];
            M[c][j] = M[piv][j];
            M[piv][j] = t;
        }
        for (int r = 0; r < n; r++)
            if (r != c) {
                const double complex f = M[r][c] / M[c][c];
                for (int j = c; j <= n; j++)
                    M[r][j] -= f * M[c][j];
            }
    }
    double complex g = y->d[in];
    for (int i = 0; i < n; i++)
        g += y->c[i] * M[i][n] / M[i][i];
    return cabs(g);
}

/* The page's table of peaks (bode-peaks-FCS) against the direct response:
 * each row's peak is the largest magnitude over the figure's grid (500
 * frequencies, 0.01 to 100 rad/s, log-spaced: docs/report.md) and the
 * magnitude at the printed frequency.  Tolerances: half the printed unit
 * (0.005 dB) for the peak; for the magnitude at the printed frequency also
 * what its 4 printed digits move it (well under 0.01 dB near a peak). */
static void check_peaks(const char *html, const lhq_aircraft *ac, const char *fcs, int cfg,
                        int want_rows)
{
    char id[64];
    snprintf(id, sizeof id, "<table id=\"bode-peaks-%s\">", fcs);
    const char *t = strstr(html, id);
    if (!t)
        fail_msg("no %s", id);
    const char *end = strstr(t, "</table>");
    lhq_point *p = malloc(sizeof *p);
    assert_non_null(p);
    int rows = 0;
    for (const char *r = strstr(t, "<tr><td>"); r && r < end; r = strstr(r + 1, "<tr><td>")) {
        char out[32], in[64];
        double n, db, om;
        if (sscanf(r, "<tr><td>%31[^/]/%63[^<]</td><td class=\"n\">%lf</td><td class=\"n\">%lf"
                      "</td><td class=\"n\">%lf</td>", out, in, &n, &db, &om) != 5)
            fail_msg("a row of %s does not read: %.80s", id, r);
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, n};
        lhq_output y;
        lhq_error e;
        if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, cfg, p, &e) ||
            lhq_output_row(ac, p, out, &y, &e))
            fail_msg("%s", e.msg);
        const int k = lhq_input_index(&p->model, in);
        assert_true(k >= 0);
        const char *lab;
        const double fy = lhq_unit_signal(LHQ_UNITS_ENGLISH, y.unit, &lab);
        double best = -INFINITY;
        for (int i = 0; i < 500; i++) {
            const double w = pow(10.0, -2.0 + 4.0 * i / 499);
            const double g = 20.0 * log10(direct_gain(&p->model, &y, k, w) * fy);
            if (g > best)
                best = g;
        }
        const double at = 20.0 * log10(direct_gain(&p->model, &y, k, om) * fy);
        if (fabs(db - best) > 0.005 + 1e-9 || fabs(db - at) > 0.015)
            fail_msg("%s %s/%s at %g g: the page's peak %.2f dB at %g rad/s; direct: %.4f dB, "
                     "%.4f dB there", fcs, out, in, n, db, om, best, at);
        rows++;
    }
    assert_int_equal(rows, want_rows);
    free(p);
}

/* issue 14: the A-7D's package with report.riemer1984 false: the page of any
 * aircraft.  No thesis section (the riemer1984 trim tables, F1-F46, the
 * differences), the classic pairs of each configuration instead, named by
 * the package's own inputs (flight_control.inputs: delta_ep, the elevator
 * stick force, drives the elevator with the control system), and the page
 * complete without the differences section that used to close it. */
static void test_write_not_thesis(void **state)
{
    (void)state;
    /* the package's own report: section replaced by one that says no more than
     * riemer1984 false and no time histories (a fast page: no sweep, step rolls,
     * flight test or strip charts) */
    char *yaml = slurp(LHQ_A7D);
    char *sec = strstr(yaml, "\nreport:");
    assert_non_null(sec);
    static const char mine[] = "\nreport:\n  riemer1984: false\n  time_histories: []\n";
    size_t cut = (size_t)(sec - yaml);
    char *y2 = realloc(yaml, cut + sizeof mine);
    assert_non_null(y2);
    yaml = y2;
    memcpy(yaml + cut, mine, sizeof mine);
    lhq_aircraft *ac = malloc(sizeof *ac);
    assert_non_null(ac);
    lhq_error e;
    if (lhq_aircraft_load_buffer(yaml, strlen(yaml), LHQ_A7D, ac, &e))
        fail_msg("%s", e.msg);
    assert_int_equal(ac->report.thesis_reproduction, 0);
    char dir[] = "/tmp/lhq-test-report-XXXXXX", out[64], path[128];
    assert_non_null(mkdtemp(dir));
    snprintf(out, sizeof out, "%s/rep", dir);
    lhq_report_target t;
    assert_int_equal(lhq_report_target_parse(out, &t, &e), LHQ_OK);
    const lhq_turn_spec cases[2] = {{LHQ_TURN_LOAD_FACTOR, 1}, {LHQ_TURN_LOAD_FACTOR, 2}};
    const int cfg[2] = {LHQ_FCS_BASIC, lhq_fcs_config_index(&ac->fcs, "full")};
    assert_true(cfg[1] >= 0);
    const char names[2][LHQ_FCS_NAME] = {"basic", "full"};
    notes s = {0};
    lhq_report_opts o = {.file = "a7d.yaml", .n_text = "1,2", .fcs_text = "basic,full",
                         .ncases = 2, .cases = cases, .nf = 2, .cfg = cfg, .fnames = names,
                         .compat = LHQ_COMPAT_NONE, .note = note, .note_arg = &s,
                         .figure_list = "unused: the page is not the thesis's"};
    lhq_report_result res;
    if (lhq_report_write(ac, &o, &t, &res, &e) != LHQ_OK)
        fail_msg("%s", e.msg);
    snprintf(path, sizeof path, "%s/index.html", out);
    char *html = slurp(path);
    assert_null(strstr(html, "trim22-riemer1984"));
    assert_null(strstr(html, "<h2 id=\"diff\">"));
    assert_null(strstr(html, ".svg\" alt=\"seed Figure"));
    assert_null(strstr(html, "Table 2-2"));
    assert_non_null(strstr(html, "<table id=\"trim24-default\">"));
    assert_string_equal(s.last, "sweep"); /* no differences section after it */
    assert_non_null(strstr(html, "<p>Left out: the data package&#39;s report.time_histories "
                                 "names none.</p>"));
    const size_t len = strlen(html);
    assert_true(len > 16 && strcmp(html + len - 15, "</body></html>\n") == 0);
    static const char *const want[] = {
        "<img src=\"bode_basic_q_delta_e.svg\" alt=\"Bode: q/delta_e, basic, n = 1, 2 g\"",
        "<img src=\"bode_basic_n_z_delta_e.svg\" alt=\"Bode: n_z/delta_e, basic, n = 1, 2 g\"",
        "<img src=\"bode_basic_p_delta_a.svg\" alt=\"Bode: p/delta_a, basic, n = 1, 2 g\"",
        "<img src=\"bode_basic_beta_delta_r.svg\" alt=\"Bode: beta/delta_r, basic, n = 1, 2 g\"",
        "<img src=\"bode_full_q_delta_e.svg\" alt=\"Bode: q/delta_ep, full, n = 1, 2 g\"",
        "<img src=\"bode_full_n_z_delta_e.svg\" alt=\"Bode: n_z/delta_ep, full, n = 1, 2 g\"",
        "<img src=\"bode_full_p_delta_a.svg\" alt=\"Bode: p/delta_ap, full, n = 1, 2 g\"",
        "<img src=\"bode_full_beta_delta_r.svg\" alt=\"Bode: beta/delta_rp, full, n = 1, 2 g\""};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++)
        if (count(html, want[i]) != 1)
            fail_msg("the page does not show %s once", want[i]);
    assert_int_equal(count(html, "<img src=\"bode_"), 8);
    check_peaks(html, ac, "basic", LHQ_FCS_BASIC, 8); /* 4 pairs x 2 load factors */
    check_peaks(html, ac, "full", cfg[1], 8);
    free(html);
    char cmd[160];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
    free(ac);
    free(yaml);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_target_parse),
        cmocka_unit_test(test_report_section),
        cmocka_unit_test(test_write),
        cmocka_unit_test(test_write_no_sweep),
        cmocka_unit_test(test_write_not_thesis),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
