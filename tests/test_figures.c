/* The seed's figure list (data/riemer1984-figures.yaml, lhq_figure_list_load):
 * its 46 cases against the Appendix F captions as docs/figures.md tabulates
 * them (an independent transcription: pairs of figures, odd mechanical, even
 * full augmentation), and the reader's refusals.  The phase branches of
 * lhq_bode_curve against analytic arguments, the label placement and axis
 * steps of the plot layer (geometry), and the Nichols chart. */
#define _GNU_SOURCE /* mkstemps */
#include "ref.h"
#include "loadhq/plot.h"
#include "plot/fig_layout.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* docs/figures.md, "The seed's Figures F1-F46": first figure of each pair,
 * load factor, output, pilot input */
static const struct {
    int first;
    double n;
    const char *out, *in;
} captions[] = {
    {1, 1, "alpha", "delta_ep"},  {3, 2, "alpha", "delta_ep"},  {5, 3, "alpha", "delta_ep"},
    {7, 1, "phi", "delta_rp"},    {11, 2, "phi", "delta_rp"},   {15, 3, "phi", "delta_rp"},
    {9, 1, "beta", "delta_rp"},   {13, 2, "beta", "delta_rp"},  {17, 3, "beta", "delta_rp"},
    {19, 1, "p", "delta_ap"},     {23, 2, "p", "delta_ap"},     {27, 3, "p", "delta_ap"},
    {21, 1, "beta", "delta_ap"},  {25, 2, "beta", "delta_ap"},  {29, 3, "beta", "delta_ap"},
    {31, 3, "alpha", "delta_ap"}, {33, 3, "alpha", "delta_rp"}, {35, 3, "q", "delta_ap"},
    {37, 3, "q", "delta_rp"},     {39, 3, "beta", "delta_ep"},  {41, 3, "p", "delta_ep"},
    {43, 3, "r", "delta_ep"},     {45, 3, "phi", "delta_ep"},
};

static char *data_path(const char *name)
{
    static char buf[LHQ_PATH_MAX];
    const char *a7d = LHQ_A7D;
    const char *slash = strrchr(a7d, '/');
    snprintf(buf, sizeof buf, "%.*s/%s", (int)(slash - a7d), a7d, name);
    return buf;
}

static void test_seed_figures(void **state)
{
    (void)state;
    lhq_figure_list *fl = malloc(sizeof *fl);
    lhq_error e;
    assert_non_null(fl);
    assert_int_equal(lhq_figure_list_load(data_path("riemer1984-figures.yaml"), fl, &e), LHQ_OK);
    assert_int_equal(fl->nfig, 46);
    assert_string_equal(fl->aircraft, LHQ_A7D); /* resolved against the list's folder */
    assert_true(fl->has_compat);
    assert_int_equal(fl->compat, LHQ_COMPAT_RIEMER1984);
    for (size_t k = 0; k < sizeof captions / sizeof captions[0]; k++)
        for (int pair = 0; pair < 2; pair++) {
            char id[8];
            snprintf(id, sizeof id, "F%d", captions[k].first + pair);
            const lhq_figure_case *f = lhq_figure_find(fl, id);
            if (!f)
                fail_msg("%s is not in the list", id);
            check_close(id, f->n, captions[k].n, 0.0);
            assert_string_equal(f->out, captions[k].out);
            assert_string_equal(f->in, captions[k].in);
            assert_string_equal(f->fcs, pair ? "full" : "mechanical");
        }
    assert_null(lhq_figure_find(fl, "F47"));
    free(fl);
}

/* a list written to a temporary file must be refused with `want` in the message */
static void refused(const char *text, const char *want)
{
    char path[] = "/tmp/lhq-figures-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, text, strlen(text)), (ssize_t)strlen(text));
    close(fd);
    lhq_figure_list *fl = malloc(sizeof *fl);
    lhq_error e;
    assert_non_null(fl);
    assert_int_not_equal(lhq_figure_list_load(path, fl, &e), LHQ_OK);
    unlink(path);
    free(fl);
    if (!strstr(e.msg, want) || !strstr(e.msg, "/tmp/lhq-figures-"))
        fail_msg("got '%s', want '%s' and the file name", e.msg, want);
}

#define HEAD "name: t\naircraft: x.yaml\n"
static void test_refusals(void **state)
{
    (void)state;
    refused(HEAD "figures:\n  - {id: F1, n: 1, fcs: basic, out: p, in: delta_a}\n"
                 "  - {id: F1, n: 2, fcs: basic, out: p, in: delta_a}\n",
            "figures[1].id: 'F1' is given twice");
    refused(HEAD "figures:\n  - {id: F1, n: 0.5, fcs: basic, out: p, in: delta_a}\n",
            "figures[0].n: a load factor >= 1 is required (got 0.5)");
    refused(HEAD "figures:\n  - {id: F1, n: 1, fcs: basic, out: p}\n", "figures[0].in");
    refused(HEAD "figures:\n  - {id: F1, n: 1, fcs: basic, out: p, in: d, on: x}\n",
            "figures[0].on: unknown field");
    refused(HEAD "figures: F1\n", "figures: expected a list (got 'F1')");
    refused(HEAD "compat: riemer\nfigures: []\n", "compat: ");
    refused("name: t\nfigures: []\n", "aircraft");
    char *big = malloc(64 * (LHQ_FIGURES_MAX + 1) + 64);
    assert_non_null(big);
    int n = sprintf(big, HEAD "figures:\n");
    for (int i = 0; i <= LHQ_FIGURES_MAX; i++)
        n += sprintf(big + n, "  - {id: F%d, n: 1, fcs: basic, out: p, in: delta_a}\n", i);
    refused(big, "(LHQ_FIGURES_MAX)");
    free(big);
}


/* ---- the phase branch (issue 14 item 4; tf.h lhq_bode_curve) ---- */


enum { NW = 801 };

/* omega log-spaced 0.01 .. 100 rad/s */
static void omegas(double *om)
{
    for (int i = 0; i < NW; i++)
        om[i] = pow(10.0, -2.0 + 4.0 * i / (NW - 1));
}

/* the curve of the companion system on `branch` */
static void curve(int n, const double *den, const double *num, double d,
                  lhq_phase_branch branch, const double *om, double *mag, double *ph,
                  lhq_tf *t)
{
    lhq_ss *ss = malloc(sizeof *ss);
    lhq_freq_work *w = malloc(sizeof *w);
    lhq_output y;
    lhq_error e;
    int bad;
    assert_non_null(ss);
    assert_non_null(w);
    ref_companion(ss, &y, n, den, num, d);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, t, &e), LHQ_OK);
    assert_int_equal(lhq_freq_prepare(ss, &y, 0, w, &e), LHQ_OK);
    assert_int_equal(lhq_bode_curve(w, t, branch, NW, om, mag, ph, &bad), LHQ_OK);
    assert_int_equal(bad, -1);
    free(ss);
    free(w);
}

/* The conventional branch against the analytic argument, unwrapped by hand
 * (each written so that it is continuous on (0, inf) and starts in
 * (-180, 180]); 1e-8 deg: the factors are found to ~1e-12 relative (dgeev,
 * dggev on these well-conditioned companions), test_tf's tolerance for
 * analytic phases. */
static void test_conventional_branch(void **state)
{
    (void)state;
    double *om = malloc(sizeof(double) * NW), *mag = malloc(sizeof(double) * NW),
           *ph = malloc(sizeof(double) * NW), *ps = malloc(sizeof(double) * NW);
    assert_true(om && mag && ph && ps);
    omegas(om);
    lhq_tf t;
    const double r2d = 180.0 / LHQ_PI;
    /* -2/(s + 1): K < 0, 180 - atan(w) */
    curve(1, (double[]){1}, (double[]){-2}, 0, LHQ_PHASE_CONVENTIONAL, om, mag, ph, &t);
    for (int i = 0; i < NW; i++)
        check_close("-2/(s+1)", ph[i], 180.0 - atan(om[i]) * r2d, 1e-8);
    /* 1/s: -90 */
    curve(1, (double[]){0}, (double[]){1}, 0, LHQ_PHASE_CONVENTIONAL, om, mag, ph, &t);
    for (int i = 0; i < NW; i++)
        check_close("1/s", ph[i], -90.0, 1e-8);
    /* 1/s^3: -270 on the factors' branch (the seed's), +90 in (-180, 180] */
    curve(3, (double[]){0, 0, 0}, (double[]){1, 0, 0}, 0, LHQ_PHASE_CONVENTIONAL, om, mag, ph,
          &t);
    curve(3, (double[]){0, 0, 0}, (double[]){1, 0, 0}, 0, LHQ_PHASE_SEED, om, mag, ps, &t);
    for (int i = 0; i < NW; i++) {
        check_close("1/s^3 conventional", ph[i], 90.0, 1e-8);
        check_close("1/s^3 seed", ps[i], -270.0, 1e-8);
    }
    /* -(s - 1)/(s + 1) = -1 + 2/(s + 1): a right-half-plane zero and K < 0,
     * G(0) = +1: -2 atan(w) (the seed's branch starts at 360) */
    curve(1, (double[]){1}, (double[]){2}, -1, LHQ_PHASE_CONVENTIONAL, om, mag, ph, &t);
    curve(1, (double[]){1}, (double[]){2}, -1, LHQ_PHASE_SEED, om, mag, ps, &t);
    for (int i = 0; i < NW; i++) {
        check_close("-(s-1)/(s+1)", ph[i], -2.0 * atan(om[i]) * r2d, 1e-8);
        check_close("-(s-1)/(s+1) seed", ps[i], 360.0 - 2.0 * atan(om[i]) * r2d, 1e-8);
    }
    /* (s^2 - 0.2 s + 1)/(s + 1)^3: right-half-plane zeros 0.1 +- 0.995j.
     * arg(1 - w^2 - 0.2 j w) stays in the lower half-plane, so atan2 is its
     * continuous argument: atan2(-0.2 w, 1 - w^2) - 3 atan(w).  The seed's
     * branch steps by +360 where w passes 0.995 (the zero's imaginary part). */
    curve(3, (double[]){1, 3, 3}, (double[]){1, -0.2, 1}, 0, LHQ_PHASE_CONVENTIONAL, om, mag, ph,
          &t);
    curve(3, (double[]){1, 3, 3}, (double[]){1, -0.2, 1}, 0, LHQ_PHASE_SEED, om, mag, ps, &t);
    const double wz = sqrt(1.0 - 0.01);
    for (int i = 0; i < NW; i++) {
        const double w = om[i];
        const double want = (atan2(-0.2 * w, 1.0 - w * w) - 3.0 * atan(w)) * r2d;
        check_close("RHP zero pair", ph[i], want, 1e-8);
        check_close("RHP zero pair, seed", ps[i], want + (w > wz ? 360.0 : 0.0), 1e-8);
    }
    /* 1/(s^2 - 0.2 s + 1) (s + 2): an unstable pair, the mirror image, plus a lag */
    curve(3, (double[]){2, 0.6, 1.8}, (double[]){1, 0, 0}, 0, LHQ_PHASE_CONVENTIONAL, om, mag,
          ph, &t);
    for (int i = 0; i < NW; i++) {
        const double w = om[i];
        check_close("RHP pole pair", ph[i],
                    (-atan2(-0.2 * w, 1.0 - w * w) - atan(w / 2.0)) * r2d, 1e-8);
    }
    free(om);
    free(mag);
    free(ph);
    free(ps);
}

/* The conventional branch of any curve: the lowest frequency's phase in
 * (-180, 180] and no step between neighbours larger than its factors allow
 * (continuous); the seed's branch is lhq_bode_point's bit for bit and
 * the factors' atan2 sum (an independent evaluation of the seed's rule). */
static void test_branches_a7d(void **state)
{
    lhq_aircraft *ac = *state;
    lhq_point *p = malloc(sizeof *p);
    lhq_freq_work *w = malloc(sizeof *w);
    double *om = malloc(sizeof(double) * NW), *mag = malloc(sizeof(double) * NW),
           *ph = malloc(sizeof(double) * NW), *ps = malloc(sizeof(double) * NW);
    assert_true(p && w && om && mag && ph && ps);
    omegas(om);
    static const struct {
        double n;
        const char *fcs, *out, *in;
    } cases[] = {{3, "full", "phi", "delta_rp"}, {3, "mechanical", "phi", "delta_rp"},
                 {1, "mechanical", "p", "delta_ap"}, {3, "full", "beta", "delta_ep"}};
    int jumps = 0;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        lhq_turn_spec s = {.kind = LHQ_TURN_LOAD_FACTOR, .value = cases[k].n};
        lhq_error e;
        lhq_output y;
        lhq_tf t;
        int bad;
        assert_int_equal(lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984,
                                       lhq_point_config(ac, cases[k].fcs), p, &e), LHQ_OK);
        int in = lhq_input_index(&p->model, cases[k].in);
        assert_true(in >= 0);
        assert_int_equal(lhq_output_row(ac, p, cases[k].out, &y, &e), LHQ_OK);
        assert_int_equal(lhq_tf_compute(&p->model, &y, in, &t, &e), LHQ_OK);
        assert_int_equal(lhq_freq_prepare(&p->model, &y, in, w, &e), LHQ_OK);
        assert_int_equal(lhq_bode_curve(w, &t, LHQ_PHASE_SEED, NW, om, mag, ps, &bad), LHQ_OK);
        assert_int_equal(lhq_bode_curve(w, &t, LHQ_PHASE_CONVENTIONAL, NW, om, mag, ph, &bad),
                         LHQ_OK);
        assert_true(ph[0] > -180.0 && ph[0] <= 180.0);
        for (int i = 0; i < NW; i++) {
            double m1, p1;
            assert_int_equal(lhq_bode_point(w, &t, om[i], &m1, &p1), LHQ_OK);
            assert_memory_equal(&p1, &ps[i], sizeof p1);
            double f = t.gain < 0 ? LHQ_PI : 0.0;
            for (int z = 0; z < t.nzeros; z++)
                f += atan2(om[i] - t.zero_im[z], -t.zero_re[z]);
            for (int q = 0; q < t.npoles; q++)
                f -= atan2(om[i] - t.pole_im[q], -t.pole_re[q]);
            /* G itself and its factors agree to ~1e-9 rad here */
            check_close("seed branch: the factors' atan2 sum", ps[i], f * 180.0 / LHQ_PI, 1e-4);
            /* the two branches differ by whole turns */
            const double turns = (ps[i] - ph[i]) / 360.0;
            check_close("whole turns", turns, round(turns), 1e-9);
            if (i > 0) {
                /* |d arg(j w - r)/d w| <= 1/|Re r|: over the step, at most
                 * dw/|Re r| rad per root (and half a turn); 1e-6 rad rounding */
                const double dw = om[i] - om[i - 1];
                double bound = 1e-6;
                for (int z = 0; z < t.nzeros; z++)
                    bound += fmin(LHQ_PI, dw / fabs(t.zero_re[z]));
                for (int q = 0; q < t.npoles; q++)
                    bound += fmin(LHQ_PI, dw / fabs(t.pole_re[q]));
                if (fabs(ph[i] - ph[i - 1]) > bound * 180.0 / LHQ_PI)
                    fail_msg("case %zu: conventional phase steps %g deg at %g rad/s (bound %g)",
                             k, ph[i] - ph[i - 1], om[i], bound * 180.0 / LHQ_PI);
                jumps += fabs(ps[i] - ps[i - 1]) > 300.0;
            }
        }
    }
    /* the seed's branch does step by a turn in these cases (why the option exists) */
    assert_true(jumps > 0);
    free(p);
    free(w);
    free(om);
    free(mag);
    free(ph);
    free(ps);
}

/* ---- layout (src/plot/fig_layout.c) ---- */

/* Greedy placement: no two placed boxes overlap, none covers a marker or the
 * box to avoid, all lie in the frame; points far apart all get the first position (right). */
static void test_label_placement(void **state)
{
    (void)state;
    enum { N = 60 };
    double x[N], y[N], w[N], h[N];
    lhq_fig_box box[N], frame = {0, 0, 100, 80}, legend = {60, 60, 100, 80};
    int ring[N];
    unsigned long r = 12345;
    for (int i = 0; i < N; i++) { /* a dense cluster and a spread, deterministic */
        r = r * 6364136223846793005UL + 1442695040888963407UL;
        double u = (double)(r >> 11) / 9007199254740992.0;
        r = r * 6364136223846793005UL + 1442695040888963407UL;
        double v = (double)(r >> 11) / 9007199254740992.0;
        x[i] = i < 20 ? 40 + 8 * u : 100 * u;
        y[i] = i < 20 ? 30 + 6 * v : 80 * v;
        w[i] = 6 + (i % 4);
        h[i] = 2.5;
    }
    const double rm = 0.8;
    int placed = lhq_fig_place_labels(N, x, y, w, h, rm, 0.5, &frame, 1, &legend, box, ring);
    int count = 0;
    for (int i = 0; i < N; i++) {
        if (!ring[i])
            continue;
        count++;
        assert_true(box[i].x0 >= 0 && box[i].x1 <= 100 && box[i].y0 >= 0 && box[i].y1 <= 80);
        check_close("box width", box[i].x1 - box[i].x0, w[i], 1e-12);
        assert_false(fmin(box[i].x1, legend.x1) > fmax(box[i].x0, legend.x0) &&
                     fmin(box[i].y1, legend.y1) > fmax(box[i].y0, legend.y0));
        for (int j = 0; j < N; j++) {
            /* an independent overlap test: the intervals' intersection */
            const lhq_fig_box m = {x[j] - rm, y[j] - rm, x[j] + rm, y[j] + rm};
            assert_false(fmin(box[i].x1, m.x1) > fmax(box[i].x0, m.x0) &&
                         fmin(box[i].y1, m.y1) > fmax(box[i].y0, m.y0));
            if (j != i && ring[j])
                assert_false(fmin(box[i].x1, box[j].x1) > fmax(box[i].x0, box[j].x0) &&
                             fmin(box[i].y1, box[j].y1) > fmax(box[i].y0, box[j].y0));
        }
    }
    assert_int_equal(placed, count);
    assert_true(placed > N / 2); /* most find a place, even in the cluster */
    /* three points far apart: each to the right of its marker, at the gap */
    double fx[3] = {10, 50, 10}, fy[3] = {10, 40, 70}, fw[3] = {5, 5, 5}, fh[3] = {2, 2, 2};
    assert_int_equal(lhq_fig_place_labels(3, fx, fy, fw, fh, rm, 0.5, &frame, 0, NULL, box, ring), 3);
    for (int i = 0; i < 3; i++) {
        assert_int_equal(ring[i], 1);
        check_close("right of the marker", box[i].x0, fx[i] + rm + 0.5, 1e-12);
        check_close("centred", 0.5 * (box[i].y0 + box[i].y1), fy[i], 1e-12);
    }
    /* at the frame's right edge the label goes elsewhere, still inside */
    fx[0] = 99;
    assert_int_equal(lhq_fig_place_labels(1, fx, fy, fw, fh, rm, 0.5, &frame, 0, NULL, box, ring), 1);
    assert_true(box[0].x1 <= 100 && box[0].x1 <= 99);
}

/* Axis limits are whole multiples of the step (grid lines on the ticks),
 * the step one of the allowed, at most 8 intervals when one allows it. */
static void test_axis_steps(void **state)
{
    (void)state;
    const double cases[][2] = {{-222, 447}, {-5, 3}, {-900, 175}, {0, 0}, {-179.9, -90.1},
                               {-3000, 3000}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double lo = cases[k][0], hi = cases[k][1];
        double s = lhq_fig_phase_axis(&lo, &hi);
        assert_true(s == 30 || s == 45 || s == 90 || s == 180 || s == 360);
        check_close("lo multiple", remainder(lo, s), 0.0, 1e-9);
        check_close("hi multiple", remainder(hi, s), 0.0, 1e-9);
        assert_true(lo <= cases[k][0] && hi >= cases[k][1] && hi > lo);
        if (s < 360)
            assert_true((hi - lo) / s <= 8.0 + 1e-9);
    }
    double lo = -123.4, hi = -0.2, s = lhq_fig_db_axis(&lo, &hi);
    check_close("dB step", s, 20.0, 0.0); /* -140..0: 7 intervals; 10 would be 13 */
    check_close("dB lo", lo, -140.0, 0.0);
    check_close("dB hi", hi, 0.0, 0.0);
}

/* ---- the Nichols chart ---- */


static void test_nichols(void **state)
{
    (void)state;
    char path[] = "/tmp/lhq-nichols-XXXXXX.svg";
    int fd = mkstemps(path, 4);
    assert_true(fd >= 0);
    close(fd);
    double *om = malloc(sizeof(double) * NW), *mag[2], *ph[2];
    assert_non_null(om);
    omegas(om);
    lhq_tf t;
    for (int s = 0; s < 2; s++) {
        mag[s] = malloc(sizeof(double) * NW);
        ph[s] = malloc(sizeof(double) * NW);
        assert_true(mag[s] && ph[s]);
    }
    curve(3, (double[]){1, 3, 3}, (double[]){1, -0.2, 1}, 0, LHQ_PHASE_CONVENTIONAL, om, mag[0],
          ph[0], &t);
    curve(1, (double[]){0}, (double[]){1}, 0, LHQ_PHASE_CONVENTIONAL, om, mag[1], ph[1], &t);
    mag[1][400] = ph[1][400] = NAN; /* a gap */
    const char *labels[2] = {"rhp zeros", "integrator #1"};
    lhq_error e;
    assert_int_equal(lhq_plot_nichols(path, "Nichols test", 2, labels, NW, om,
                                      (const double *const *)mag, (const double *const *)ph,
                                      &e), LHQ_OK);
    ref_svg_valid(path);
    /* refused: frequencies not increasing, nothing finite */
    double om2[3] = {1, 0.5, 2}, m2[3] = {0, 0, 0}, p2[3] = {0, 0, 0};
    const double *mp[1] = {m2}, *pp[1] = {p2};
    assert_int_equal(lhq_plot_nichols(path, "x", 1, labels, 3, om2, mp, pp, &e), LHQ_EINVAL);
    assert_non_null(strstr(e.msg, "positive and increasing"));
    om2[1] = 1.5;
    m2[0] = m2[1] = m2[2] = NAN;
    assert_int_equal(lhq_plot_nichols(path, "x", 1, labels, 3, om2, mp, pp, &e), LHQ_EVALUE);
    unlink(path);
    for (int s = 0; s < 2; s++) {
        free(mag[s]);
        free(ph[s]);
    }
    free(om);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_seed_figures),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_conventional_branch),
        cmocka_unit_test_setup_teardown(test_branches_a7d, a7d_group_setup, a7d_group_teardown),
        cmocka_unit_test(test_label_placement),
        cmocka_unit_test(test_axis_steps),
        cmocka_unit_test(test_nichols),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
