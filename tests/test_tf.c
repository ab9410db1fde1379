/* Transfer functions and frequency response: zeros of hand-written systems,
 * the exact 1 g pole-zero cancellations the seed describes, Hessenberg
 * against a direct complex solve, phase unwrapping, and |phi/beta| of the
 * 1 g fully augmented dutch roll (eqs 3.5-3.7). */
#include "ref.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


static int has_root(const double *re, const double *im, int n, double complex r, double tol)
{
    for (int i = 0; i < n; i++)
        if (cabs(re[i] + I * im[i] - r) <= tol)
            return 1;
    return 0;
}

static void test_known_zeros(void **state)
{
    (void)state;
    lhq_ss *ss = malloc(sizeof *ss);
    lhq_output y;
    lhq_tf t;
    lhq_error e;
    /* (s + 2) / ((s + 1)(s + 3)) */
    ref_companion(ss, &y, 2, (double[]){3, 4}, (double[]){2, 1}, 0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(t.nzeros, 1);
    check_close("zero -2", t.zero_re[0], -2.0, 1e-10);
    check_close("K", t.gain, 1.0, 1e-10);
    check_close("static gain 2/3", t.static_gain, 2.0 / 3.0, 1e-10);
    check_close("Bode gain 2/3", t.bode_gain, 2.0 / 3.0, 1e-10);
    assert_int_equal(t.ncancel, 0);
    /* (s + 1) / ((s + 1)(s + 3)): the zero cancels the pole at -1 */
    ref_companion(ss, &y, 2, (double[]){3, 4}, (double[]){1, 1}, 0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(t.nzeros, 1);
    check_close("cancelling zero -1", t.zero_re[0], -1.0, 1e-10);
    assert_int_equal(t.ncancel, 1);
    assert_int_equal(t.zero_cancels[0], 1);
    check_close("static gain 1/3", t.static_gain, 1.0 / 3.0, 1e-10);
    /* 1 / ((s + 1)(s + 2)(s + 3)): no finite zeros */
    ref_companion(ss, &y, 3, (double[]){6, 11, 6}, (double[]){1, 0, 0}, 0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(t.nzeros, 0);
    check_close("K", t.gain, 1.0, 1e-10);
    /* (s^2 + 2 s + 5) / ((s + 1)(s + 2)(s + 3)): zeros -1 +- 2i */
    ref_companion(ss, &y, 3, (double[]){6, 11, 6}, (double[]){5, 2, 1}, 0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(t.nzeros, 2);
    assert_true(has_root(t.zero_re, t.zero_im, 2, -1.0 + 2.0 * I, 1e-10));
    assert_true(has_root(t.zero_re, t.zero_im, 2, -1.0 - 2.0 * I, 1e-10));
    check_close("static gain 5/6", t.static_gain, 5.0 / 6.0, 1e-10);
    /* feedthrough: 2 + 1/(s + 1) = (2 s + 3)/(s + 1) */
    ref_companion(ss, &y, 1, (double[]){1}, (double[]){1}, 2);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(t.nzeros, 1);
    check_close("zero -1.5", t.zero_re[0], -1.5, 1e-10);
    check_close("K = d", t.gain, 2.0, 1e-10);
    /* integrator: 1/s has no static gain, its Bode form has k = -1 */
    ref_companion(ss, &y, 1, (double[]){0}, (double[]){1}, 0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(t.origin_order, -1);
    assert_true(isnan(t.static_gain));
    free(ss);
}

/* The seed (Chapter III): at 1 g the lateral modes cancel exactly in
 * alpha/delta_e of the basic aircraft and alpha/delta_ep of the mechanical
 * one. */
static void test_one_g_cancellation(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    load_a7d(ac);
    static const struct { const char *fcs, *in; } cs[2] = {{"basic", "delta_e"},
                                                           {"mechanical", "delta_ep"}};
    for (int c = 0; c < 2; c++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0};
        lhq_error e;
        if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, lhq_point_config(ac, cs[c].fcs), p, &e))
            fail_msg("%s", e.msg);
        lhq_output y;
        lhq_tf t;
        assert_int_equal(lhq_output_row(ac, p, "alpha", &y, &e), LHQ_OK);
        assert_int_equal(lhq_tf_compute(&p->model, &y, lhq_input_index(&p->model, cs[c].in), &t,
                                        &e), LHQ_OK);
        static const lhq_mode_kind lat[3] = {LHQ_MODE_DUTCH_ROLL, LHQ_MODE_SPIRAL, LHQ_MODE_ROLL};
        for (int k = 0; k < 3; k++) {
            const lhq_mode *md = lhq_modes_find(&p->modal, lat[k]);
            assert_non_null(md);
            double best = 1e300;
            for (int z = 0; z < t.nzeros; z++)
                best = fmin(best, cabs(t.zero_re[z] + I * t.zero_im[z] - (md->re + I * md->im)));
            printf("  1 g %s alpha/%s: %s pole %.5f%+.5fi, nearest zero at distance %.2e\n",
                   cs[c].fcs, cs[c].in, lhq_mode_name(lat[k]), md->re, md->im, best);
            if (!(best <= 1e-8 * md->omega_n))
                fail_msg("%s: the %s does not cancel (distance %g)", cs[c].fcs,
                         lhq_mode_name(lat[k]), best);
        }
    }
    free(ac);
    free(p);
}

static void test_hessenberg_vs_direct(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    lhq_freq_work *w = malloc(sizeof *w);
    load_a7d(ac);
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 3.0};
    lhq_error e;
    if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, lhq_point_config(ac, "full"), p, &e))
        fail_msg("%s", e.msg);
    static const char *const outs[4] = {"alpha", "phi", "n_z", "a_y@7"};
    for (int o = 0; o < 4; o++) {
        lhq_output y;
        assert_int_equal(lhq_output_row(ac, p, outs[o], &y, &e), LHQ_OK);
        for (int in = 0; in < 3; in++) {
            assert_int_equal(lhq_freq_prepare(&p->model, &y, in, w, &e), LHQ_OK);
            const int n = p->model.nx;
            for (int k = 0; k <= 200; k++) {
                double om = pow(10.0, -2.0 + 4.0 * k / 200.0), re, im;
                assert_int_equal(lhq_freq_eval(w, om, &re, &im), LHQ_OK);
                lapack_complex_double M[LHQ_MAX_X * LHQ_MAX_X], r[LHQ_MAX_X];
                lapack_int ip[LHQ_MAX_X];
                for (int i = 0; i < n; i++) {
                    for (int j = 0; j < n; j++)
                        M[j * n + i] = (i == j ? I * om : 0.0) - LHQ_A(&p->model, i, j);
                    r[i] = LHQ_B(&p->model, i, in);
                }
                assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, n, 1, M, n, ip, r, n), 0);
                double complex g = y.d[in];
                for (int i = 0; i < n; i++)
                    g += y.c[i] * r[i];
                char wlab[96];
                snprintf(wlab, sizeof wlab, "%s/input %d at %g rad/s", outs[o], in, om);
                double cn = 0.0, bn = 0.0; /* a floor for structurally zero responses */
                for (int i = 0; i < n; i++) {
                    cn += fabs(y.c[i]);
                    bn += fabs(LHQ_B(&p->model, i, in));
                }
                check_close(wlab, cabs((re + I * im) - g), 0.0,
                            1e-10 * cabs(g) + 1e-15 * cn * bn / (1.0 + om));
            }
        }
    }
    /* static gain against -c A^-1 b + d on the basic aircraft */
    if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, &e))
        fail_msg("%s", e.msg);
    lhq_output y;
    lhq_tf t;
    assert_int_equal(lhq_output_row(ac, p, "n_z", &y, &e), LHQ_OK);
    assert_int_equal(lhq_tf_compute(&p->model, &y, 0, &t, &e), LHQ_OK);
    double A[64], b[8];
    lapack_int ip[8];
    for (int i = 0; i < 8; i++) {
        for (int j = 0; j < 8; j++)
            A[j * 8 + i] = LHQ_A(&p->model, i, j);
        b[i] = LHQ_B(&p->model, i, 0);
    }
    assert_int_equal(LAPACKE_dgesv(LAPACK_COL_MAJOR, 8, 1, A, 8, ip, b, 8), 0);
    double sg = y.d[0];
    for (int i = 0; i < 8; i++)
        sg -= y.c[i] * b[i];
    check_close("static gain n_z/delta_e at 3 g = -c A^-1 b + d", t.static_gain, sg,
                1e-7 * fabs(sg));
    free(ac);
    free(p);
    free(w);
}

/* The Hessenberg solve per frequency against the one it replaced (LAPACK's
 * banded LU, zgbsv with kl = 1, on the same H, Q^T b, c Q), kept here as the
 * reference: the same elimination, so equal to rounding (1e-12 relative, with
 * the 1e-15 floor of test_hessenberg_vs_direct for structurally small
 * responses); and a second-order system against 1 / (w0^2 - w^2 + 2 j z w0 w). */
static void test_hessenberg_vs_band(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    lhq_freq_work *w = malloc(sizeof *w);
    load_a7d(ac);
    lhq_error e;
    static const char *const outs[3] = {"q", "beta", "n_z@10"};
    static const char *const cfgs[2] = {"full", "basic"};
    for (int cf = 0; cf < 2; cf++)
        for (int nn = 1; nn <= 3; nn++) {
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, (double)nn};
            int cfg = cf == 0 ? lhq_point_config(ac, cfgs[cf]) : LHQ_FCS_BASIC;
            if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, cfg, p, &e))
                fail_msg("%s", e.msg);
            const int n = p->model.nx;
            for (int o = 0; o < 3; o++) {
                lhq_output y;
                assert_int_equal(lhq_output_row(ac, p, outs[o], &y, &e), LHQ_OK);
                for (int in = 0; in < p->model.nu; in++) {
                    assert_int_equal(lhq_freq_prepare(&p->model, &y, in, w, &e), LHQ_OK);
                    double cn = 0.0, bn = 0.0;
                    for (int i = 0; i < n; i++) {
                        cn += fabs(w->c[i]);
                        bn += fabs(w->b[i]);
                    }
                    for (int k = 0; k <= 60; k++) {
                        double om = pow(10.0, -2.0 + 4.0 * k / 60.0), re, im;
                        assert_int_equal(lhq_freq_eval(w, om, &re, &im), LHQ_OK);
                        const int kl = 1, ku = n - 1, ldab = 2 * kl + ku + 1;
                        lapack_complex_double ab[(LHQ_MAX_X + 2) * LHQ_MAX_X], r[LHQ_MAX_X];
                        lapack_int ip[LHQ_MAX_X];
                        for (int j = 0; j < n; j++) {
                            for (int q = 0; q < ldab; q++)
                                ab[j * ldab + q] = 0.0;
                            for (int i = j - ku < 0 ? 0 : j - ku; i <= (j + 1 < n ? j + 1 : n - 1); i++)
                                ab[j * ldab + kl + ku + i - j] =
                                    (i == j ? I * om : 0.0) - w->h[j * n + i];
                            r[j] = w->b[j];
                        }
                        assert_int_equal(
                            LAPACKE_zgbsv(LAPACK_COL_MAJOR, n, kl, ku, 1, ab, ldab, ip, r, n), 0);
                        double complex g = w->d;
                        for (int i = 0; i < n; i++)
                            g += w->c[i] * r[i];
                        char lab[96];
                        snprintf(lab, sizeof lab, "%s %d g %s/input %d at %g rad/s", cfgs[cf], nn,
                                 outs[o], in, om);
                        check_close(lab, cabs((re + I * im) - g), 0.0,
                                    1e-12 * cabs(g) + 1e-15 * cn * bn / (1.0 + om));
                    }
                }
            }
        }
    /* x'' + 2 z w0 x' + w0^2 x = u, y = x */
    lhq_ss *ss = calloc(1, sizeof *ss);
    assert_non_null(ss);
    lhq_output y;
    const double w0 = 3.0, z = 0.2, den[2] = {w0 * w0, 2.0 * z * w0}, num[2] = {1.0, 0.0};
    ref_companion(ss, &y, 2, den, num, 0.0);
    assert_int_equal(lhq_freq_prepare(ss, &y, 0, w, &e), LHQ_OK);
    for (int k = 0; k <= 40; k++) {
        double om = pow(10.0, -1.0 + 3.0 * k / 40.0), re, im;
        assert_int_equal(lhq_freq_eval(w, om, &re, &im), LHQ_OK);
        double complex g = 1.0 / (w0 * w0 - om * om + 2.0 * I * z * w0 * om);
        check_close("second order", cabs(re + I * im - g), 0.0, 1e-14 * cabs(g));
    }
    free(ss);
    free(ac);
    free(p);
    free(w);
}

static void test_phase_unwrapping(void **state)
{
    (void)state;
    lhq_ss *ss = malloc(sizeof *ss);
    lhq_freq_work *w = malloc(sizeof *w);
    lhq_output y;
    lhq_tf t;
    lhq_error e;
    /* 1/s^3: -270 deg at every frequency (not +90) */
    ref_companion(ss, &y, 3, (double[]){0, 0, 0}, (double[]){1, 0, 0}, 0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(lhq_freq_prepare(ss, &y, 0, w, &e), LHQ_OK);
    for (double om = 0.01; om < 100; om *= 1.7) {
        double mag, ph;
        assert_int_equal(lhq_bode_point(w, &t, om, &mag, &ph), LHQ_OK);
        check_close("1/s^3 phase", ph, -270.0, 1e-8);
        check_close("1/s^3 magnitude", mag, -60.0 * log10(om), 1e-8);
    }
    /* lightly damped pair wn = 1, zeta = .01: 0 -> -180 deg through -90 at wn, monotonic */
    ref_companion(ss, &y, 2, (double[]){1, 0.02}, (double[]){1, 0}, 0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, &t, &e), LHQ_OK);
    assert_int_equal(lhq_freq_prepare(ss, &y, 0, w, &e), LHQ_OK);
    double last = 1.0, mag, ph;
    for (int k = 0; k <= 2000; k++) {
        double om = pow(10.0, -2.0 + 4.0 * k / 2000.0);
        assert_int_equal(lhq_bode_point(w, &t, om, &mag, &ph), LHQ_OK);
        assert_true(ph <= last + 1e-9 && ph > -180.0 && ph < 1e-9);
        last = ph;
    }
    assert_int_equal(lhq_bode_point(w, &t, 1.0, &mag, &ph), LHQ_OK);
    check_close("phase at wn", ph, -90.0, 1e-8);
    check_close("resonance 1/(2 zeta)", mag, 20 * log10(50.0), 1e-8);
    free(ss);
    free(w);
}

/* eqs 3.5-3.7: 1 g full augmentation dutch roll.  |phi/beta| = 1/.34 = 2.94
 * from the eigenvector (held to 5 %).  The seed's Bode estimate, 3.16 (10 dB),
 * comes from |phi/delta_rp| = -46 dB and |beta/delta_rp| = -56 dB read off its
 * plots "at omega_d" (printed in whole dB: half a unit, 0.5 dB).
 *
 * Where to evaluate: at omega_d as reconciled, 1.988 rad/s (seed-tables.json,
 * Table 3-1 1 g full augmentation dutch roll; the printed imaginary part
 * 1.541 contradicts the same row's period 3.160 s, which gives 1.988, and
 * its omega_n 2.090 and zeta .3024, which give 1.992), because eqs 3.5-3.7 say the readings were
 * taken at omega_d.  There |phi/delta_rp| agrees with the seed's -46 dB
 * within 0.5 dB; |beta/delta_rp| does not (about -55.2 dB): a documented
 * deviation (docs/validation.md, "Zeros and frequency response"), asserted
 * as such, with its explanation asserted too: at 1.541 rad/s, the value
 * Table 3-1 prints, both readings agree within 0.5 dB, i.e. the seed read
 * its plots at its misprinted frequency. */
static void test_phi_beta(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    lhq_freq_work *w = malloc(sizeof *w);
    load_a7d(ac);
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0};
    lhq_error e;
    if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, lhq_point_config(ac, "full"), p, &e))
        fail_msg("%s", e.msg);
    const lhq_mode *dr = lhq_modes_find(&p->modal, LHQ_MODE_DUTCH_ROLL);
    lhq_eigvec ev;
    assert_int_equal(lhq_eigvec_of(&p->model, &p->modal, dr, &ev, &e), LHQ_OK);
    double eig = 1.0 / hypot(ev.re[LHQ_X_BETA], ev.im[LHQ_X_BETA]);
    struct fy_node *r = ref_at(NULL, "/other_published_numbers/0");
    check_close("|phi/beta| eigenvector", eig, ref_num(r, "/eigenvector_estimate"),
                0.05 * ref_num(r, "/eigenvector_estimate"));
    struct fy_document *bd = fy_document_build_from_file(NULL, LHQ_TEST_REFDIR "/chapter3_bode.json");
    assert_non_null(bd);
    struct fy_node *br = fy_document_root(bd);
    const double om_printed = ref_num(br, "/omega_d_printed_rad_s");
    struct fy_node *dr_ref = ref_at(NULL, "/table_3_1/modes/dutch_roll/full_augmentation/0");
    assert_true(ref_num(dr_ref, "/eig/printed/1") == om_printed);
    const double om_d = ref_num(dr_ref, "/eig/value/1"); /* reconciled: 1.988 */
    /* the reconciled omega_d is the row's period: 2 pi / T to the printed
     * digits (T 3.160 s: 2 pi 0.0005/T^2 = 3.2e-4; omega_d printed to 5e-4);
     * omega_n sqrt(1 - zeta^2) gives 1.992, 0.2 % from it */
    check_close("reconciled omega_d = 2 pi / T", om_d, 2 * LHQ_PI / ref_num(dr_ref, "/T/value"),
                5e-4 + 3.2e-4);
    const double want[2] = {ref_num(br, "/phi_over_delta_rp_db"), ref_num(br, "/beta_over_delta_rp_db")};
    const double prec = ref_num(br, "/reading_precision_db");
    double at_printed[2], at_true[2];
    static const char *const o2[2] = {"phi", "beta"};
    for (int k = 0; k < 2; k++) {
        lhq_output y;
        lhq_tf t;
        double ph;
        assert_int_equal(lhq_output_row(ac, p, o2[k], &y, &e), LHQ_OK);
        int in = lhq_input_index(&p->model, "delta_rp");
        assert_int_equal(lhq_tf_compute(&p->model, &y, in, &t, &e), LHQ_OK);
        assert_int_equal(lhq_freq_prepare(&p->model, &y, in, w, &e), LHQ_OK);
        assert_int_equal(lhq_bode_point(w, &t, om_printed, &at_printed[k], &ph), LHQ_OK);
        assert_int_equal(lhq_bode_point(w, &t, om_d, &at_true[k], &ph), LHQ_OK);
        char lab[128];
        snprintf(lab, sizeof lab, "|%s/delta_rp| at the reconciled omega_d %.3f rad/s (dB)",
                 o2[k], om_d);
        if (k == 0)
            check_close(lab, at_true[k], want[k], prec);
        else if (!(fabs(at_true[k] - want[k]) > prec))
            fail_msg("%s: %.3f now within %.1f dB of the seed's %.0f: update docs/validation.md",
                     lab, at_true[k], prec, want[k]);
        /* the explanation of the deviation: the seed read at 1.541 rad/s */
        snprintf(lab, sizeof lab, "|%s/delta_rp| at the printed %.3f rad/s (dB)", o2[k],
                 om_printed);
        check_close(lab, at_printed[k], want[k], prec);
    }
    printf("  1 g full aug |phi/beta|: eigenvector %.3f (seed %.2f); Bode at %.3f rad/s %.3f "
           "(%.2f, %.2f dB; seed %.2f from %.0f, %.0f dB), at the true omega_d %.3f rad/s "
           "%.3f (%.2f, %.2f dB)\n", eig, ref_num(r, "/eigenvector_estimate"), om_printed,
           pow(10.0, (at_printed[0] - at_printed[1]) / 20.0), at_printed[0], at_printed[1],
           ref_num(r, "/bode_estimate"), want[0], want[1], om_d,
           pow(10.0, (at_true[0] - at_true[1]) / 20.0), at_true[0], at_true[1]);
    fy_document_destroy(bd);
    free(ac);
    free(p);
    free(w);
}

/* Transmission zeros of (A, b, c^T, 0) as the finite generalized eigenvalues
 * of the Rosenbrock pencil ([A b; c^T 0], [I 0; 0 0]) (LAPACK dggev: an
 * independent method from the library's numerator polynomial).  Returns the
 * real zero nearest `near`. */
static double real_zero_near(const lhq_ss *m, int out_state, int in, double near)
{
    const int n = m->nx, N = n + 1;
    double *M = calloc((size_t)N * N, sizeof *M), *E = calloc((size_t)N * N, sizeof *E);
    double *ar = malloc(N * sizeof *ar), *ai = malloc(N * sizeof *ai), *be = malloc(N * sizeof *be);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            M[i + (size_t)j * N] = LHQ_A(m, i, j);
        M[i + (size_t)n * N] = LHQ_B(m, i, in);
        E[i + (size_t)i * N] = 1.0;
    }
    M[n + (size_t)out_state * N] = 1.0;
    assert_int_equal(LAPACKE_dggev(LAPACK_COL_MAJOR, 'N', 'N', N, M, N, E, N, ar, ai, be, NULL,
                                   1, NULL, 1), 0);
    double best = NAN;
    for (int i = 0; i < N; i++) {
        if (fabs(be[i]) < 1e-12 * (fabs(ar[i]) + 1) || ai[i] != 0.0)
            continue; /* infinite or complex */
        double z = ar[i] / be[i];
        if (isnan(best) || fabs(z - near) < fabs(best - near))
            best = z;
    }
    free(M);
    free(E);
    free(ar);
    free(ai);
    free(be);
    return best;
}

/* hqparams against independent references: 1/T_theta2 against the real zero
 * of theta/delta_e from the Rosenbrock pencil (and the 2-DOF numerator zero
 * written from A and B, 1 %), n/alpha = (V/g)/T_theta2 (eq 5.3) from that
 * zero, CAP = omega_sp^2/(n/alpha) with omega_sp from LAPACK dgeev of A. */
static void test_hqparams(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    load_a7d(ac);
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0};
    lhq_error e;
    if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, &e))
        fail_msg("%s", e.msg);
    lhq_hqparams h;
    assert_int_equal(lhq_hqparams_compute(ac, p, LHQ_FCS_BASIC, &h, &e), LHQ_OK);
    const lhq_ss *m = &p->model;
    double Aaa = LHQ_A(m, 1, 1), Aqa = LHQ_A(m, 2, 1), Ba = LHQ_B(m, 1, 0), Bq = LHQ_B(m, 2, 0);
    double z2 = -(Aaa * Bq - Aqa * Ba) / Bq; /* q/delta_e = (Bq s + Aqa Ba - Aaa Bq)/den */
    check_close("1/T_theta2 against the 2-DOF zero", h.inv_t_theta2, z2, 0.01 * z2);
    /* the zero of theta/delta_e: s = -1/T_theta2 (eigenvalue rounding ~1e-12
     * of the pencil's norm; 1e-9 relative) */
    double zt = -real_zero_near(m, LHQ_X_THETA, 0, -z2);
    check_close("1/T_theta2 against the Rosenbrock zero of theta/delta_e", h.inv_t_theta2, zt,
                1e-9 * zt);
    double na = ac->V / ac->g * zt;
    check_close("n/alpha = (V/g)/T_theta2 (eq 5.3), independent zero", h.n_alpha, na, 1e-9 * na);
    check_close("n/alpha from the constant-speed model", h.n_alpha_tf, h.n_alpha,
                0.02 * h.n_alpha);
    /* omega_sp: the complex pair of A of the largest modulus at 1 g (short
     * period 2.94 rad/s against the dutch roll's 2.38, Table 3-1) */
    {
        double Ac[64], wr[8], wi[8];
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                Ac[i + 8 * j] = LHQ_A(m, i, j);
        assert_int_equal(LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', 8, Ac, 8, wr, wi, NULL, 1,
                                       NULL, 1), 0);
        double wsp = 0;
        for (int i = 0; i < 8; i++)
            if (wi[i] != 0.0)
                wsp = fmax(wsp, hypot(wr[i], wi[i]));
        check_close("CAP = omega_sp^2 / (n/alpha), independent omega_sp and n/alpha", h.cap,
                    wsp * wsp / na, 1e-9 * h.cap);
    }
    assert_int_equal(h.pitch_in, 0);
    assert_int_equal(h.rudder_in, 1);
    assert_int_equal(h.aileron_in, 2);
    /* the full A-7D control system: the pilot inputs are found by what they move */
    if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, lhq_point_config(ac, "full"), p, &e))
        fail_msg("%s", e.msg);
    assert_int_equal(lhq_hqparams_compute(ac, p, lhq_point_config(ac, "full"), &h, &e), LHQ_OK);
    assert_string_equal(p->model.u[h.pitch_in].name, "delta_ep");
    assert_string_equal(p->model.u[h.rudder_in].name, "delta_rp");
    assert_string_equal(p->model.u[h.aileron_in].name, "delta_ap");
    double want = ref_num(NULL, "/other_published_numbers/0/eigenvector_estimate");
    check_close("|phi/beta| eigenvector, 1 g full (eqs 3.5-3.7)", h.phi_beta_eigvec, want,
                0.05 * want);
    free(ac);
    free(p);
}

/* No result is ever non-finite with LHQ_OK: G = 1e308 (s + 1)/(s^2 + 3 s + 2e-5)
 * has a static gain 1e308 / 2e-5 = 5e312 beyond double range (an error naming
 * it, not inf), while 1e300 (s + 1)/(s^2 + 3 s + 2) is representable (gain
 * 5e299, zero -1); a station n_z@1e308 is refused where it is parsed. */
static void test_not_finite(void **state)
{
    (void)state;
    lhq_ss *ss = malloc(sizeof *ss);
    lhq_output y;
    lhq_tf *t = malloc(sizeof *t);
    lhq_error e;
    const double den1[2] = {2e-5, 3.0}, num1[2] = {1e308, 1e308};
    ref_companion(ss, &y, 2, den1, num1, 0.0);
    assert_int_equal(lhq_tf_compute(ss, &y, 0, t, &e), LHQ_EVALUE);
    assert_non_null(strstr(e.msg, "is not finite"));
    const double den2[2] = {2.0, 3.0}, num2[2] = {1e300, 1e300};
    ref_companion(ss, &y, 2, den2, num2, 0.0);
    if (lhq_tf_compute(ss, &y, 0, t, &e))
        fail_msg("%s", e.msg);
    check_close("static gain 1e300/2", t->static_gain, 5e299, 1e-12 * 5e299);
    assert_int_equal(t->nzeros, 1);
    check_close("zero", t->zero_re[0], -1.0, 1e-12);
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    load_a7d(ac);
    lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, 2.0};
    if (lhq_point_run(ac, &sp, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, &e))
        fail_msg("%s", e.msg);
    assert_int_equal(lhq_output_row(ac, p, "n_z@1e308", &y, &e), LHQ_EVALUE);
    assert_non_null(strstr(e.msg, "spans"));
    assert_int_equal(lhq_output_row(ac, p, "a_y@-400", &y, &e), LHQ_EVALUE);
    assert_int_equal(lhq_output_row(ac, p, "n_z@30", &y, &e), LHQ_OK);
    free(ac);
    free(p);
    free(ss);
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_known_zeros),       cmocka_unit_test(test_one_g_cancellation),
        cmocka_unit_test(test_hessenberg_vs_direct), cmocka_unit_test(test_hessenberg_vs_band),
        cmocka_unit_test(test_phase_unwrapping),
        cmocka_unit_test(test_phi_beta),          cmocka_unit_test(test_hqparams),
        cmocka_unit_test(test_not_finite),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
