/* The sim summary (simsummary.h) against analytic step responses, and
 * lhq_tf_cancel (tf.h) against a transfer function written by hand.
 *
 * References: the first-order step 1 - e^(-t/tau) enters the 2 % band of its
 * final value y(T) at t_s = -tau ln(0.02 + 0.98 e^(-T/tau)) (solve
 * e^(-t/tau) - e^(-T/tau) = 0.02 (1 - e^(-T/tau))); the second-order step
 * of damping zeta overshoots by exp(-pi zeta / sqrt(1 - zeta^2)) at
 * t_p = pi / omega_d (Ogata, Modern Control Engineering, sec. 5-3).  The
 * samples are taken every dt, so a time agrees within dt; the overshoot
 * within the curvature error at the peak, (omega_d dt)^2 / 2 of its size
 * (1e-6 here: tolerance 1e-4 %). */
#include "ref.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* both passes over y(t) = f(t), t = 0, dt, ..., T */
static void summarize(double (*f)(double), double dt, double T, int step, lhq_sim_summary *s)
{
    lhq_error e;
    const long n = lround(T / dt);
    lhq_sim_summary_init(s);
    for (long k = 0; k <= n; k++)
        assert_int_equal(lhq_sim_summary_add(s, k * dt, f(k * dt), &e), LHQ_OK);
    assert_int_equal(lhq_sim_summary_band(s, step, &e), LHQ_OK);
    for (long k = 0; k <= n; k++)
        assert_int_equal(lhq_sim_summary_settle(s, k * dt, f(k * dt), &e), LHQ_OK);
    assert_int_equal(lhq_sim_summary_finish(s, step, &e), LHQ_OK);
}

#define TAU 0.5
static double first_order(double t) { return 1.0 - exp(-t / TAU); }

static void test_first_order(void **state)
{
    (void)state;
    lhq_sim_summary s;
    const double dt = 1e-3, T = 10.0;
    summarize(first_order, dt, T, 1, &s);
    const double ts = -TAU * log(0.02 + 0.98 * exp(-T / TAU));
    assert_true(s.settled);
    assert_true(s.t_settle >= ts - 1e-12 && s.t_settle <= ts + dt);
    assert_true(fabs(s.overshoot_pct) == 0.0); /* monotone: never beyond y(T) */
    assert_true(fabs(s.final - first_order(T)) == 0.0 && s.t_peak == s.t_final);
    assert_true(fabs(s.band - 0.02 * first_order(T)) <= 1e-15);
}

#define ZETA 0.3
#define WN 2.0
static double second_order(double t)
{
    const double wd = WN * sqrt(1 - ZETA * ZETA);
    return 1.0 - exp(-ZETA * WN * t) * (cos(wd * t) + ZETA / sqrt(1 - ZETA * ZETA) * sin(wd * t));
}

static void test_second_order(void **state)
{
    (void)state;
    lhq_sim_summary s;
    const double dt = 1e-3, T = 30.0; /* e^(-18): y(T) is 1 within 2e-8 */
    summarize(second_order, dt, T, 1, &s);
    const double wd = WN * sqrt(1 - ZETA * ZETA);
    const double mp = 100.0 * exp(-LHQ_PI * ZETA / sqrt(1 - ZETA * ZETA));
    assert_true(fabs(s.overshoot_pct - mp) <= 1e-4);
    assert_true(fabs(s.t_peak - LHQ_PI / wd) <= dt);
    assert_true(s.settled && s.t_settle > LHQ_PI / wd && s.t_settle < 4.0 / (ZETA * WN) * 1.2);
    /* not a step: no overshoot */
    summarize(second_order, dt, T, 0, &s);
    assert_true(isnan(s.overshoot_pct));
}

/* t e^(-t): returns to its start, so the band is 2 % of the peak e^-1 */
static double returning(double t) { return t * exp(-t); }

static void test_returning(void **state)
{
    (void)state;
    lhq_sim_summary s;
    const double dt = 1e-3, T = 40.0;
    summarize(returning, dt, T, 0, &s);
    assert_true(fabs(s.t_peak - 1.0) <= dt && fabs(s.peak - exp(-1.0)) <= 1e-6);
    /* t e^(-t) = 0.02 e^(-1) beyond the peak, by bisection */
    double lo = 1.0, hi = 20.0, band = 0.02 * s.peak;
    for (int i = 0; i < 200; i++) {
        const double mid = 0.5 * (lo + hi);
        if (returning(mid) - returning(T) > band)
            lo = mid;
        else
            hi = mid;
    }
    assert_true(s.t_settle >= lo - 1e-9 && s.t_settle <= lo + dt);
}

/* an oscillation slower than the run, ending near its peak (the A-7D's
 * phugoid in a 42 s run; review of issue 14): it enters the band of y(T)
 * just before the end, and has not settled */
static double slow(double t) { return sin(2.0 * LHQ_PI * t / 40.0); }

static void test_slow_oscillation(void **state)
{
    (void)state;
    lhq_sim_summary s;
    for (double T = 38.0; T <= 46.0; T += 0.5) {
        summarize(slow, 1e-2, T, 0, &s);
        assert_false(s.settled);
        summarize(slow, 1e-2, T, 1, &s);
        assert_false(s.settled);
    }
}

/* entering the band only in the run's second half: not settled */
static double late(double t) { return t < 9.5 ? 0.0 : 1.0; }

static void test_not_settled(void **state)
{
    (void)state;
    lhq_sim_summary s;
    summarize(late, 0.1, 10.0, 1, &s);
    assert_false(s.settled);
    lhq_error e;
    lhq_sim_summary_init(&s);
    assert_int_equal(lhq_sim_summary_band(&s, 1, &e), LHQ_EINVAL);
    assert_int_equal(lhq_sim_summary_add(&s, 0.0, NAN, &e), LHQ_EVALUE);
}

/* G = 2 (s + 2 + 2e-9)(s^2 + 6 s + 25)(s + 5) / ((s + 1)(s + 2)(s^2 + 6 s + 25)):
 * after cancelling, 2 (s + 5)/(s + 1), whose Bode form is 10 (1 + s/5)/(1 + s) */
static void test_cancel(void **state)
{
    (void)state;
    lhq_tf t, r;
    lhq_error e;
    memset(&t, 0, sizeof t);
    const double pr[4] = {-1, -2, -3, -3}, pi[4] = {0, 0, 4, -4};
    const double zr[4] = {-2 - 2e-9, -3, -3, -5}, zi[4] = {0, 4, -4, 0};
    t.npoles = t.nzeros = 4;
    memcpy(t.pole_re, pr, sizeof pr);
    memcpy(t.pole_im, pi, sizeof pi);
    memcpy(t.zero_re, zr, sizeof zr);
    memcpy(t.zero_im, zi, sizeof zi);
    t.zero_cancels[0] = t.zero_cancels[1] = t.zero_cancels[2] = 1;
    t.ncancel = 3;
    t.gain = 2.0;
    t.bode_gain = 2.0 * (2 + 2e-9) * 25.0 * 5.0 / (1.0 * 2.0 * 25.0);
    t.static_gain = t.bode_gain;
    assert_int_equal(lhq_tf_cancel(&t, &r, &e), LHQ_OK);
    assert_int_equal(r.npoles, 1);
    assert_int_equal(r.nzeros, 1);
    assert_int_equal(r.ncancel, 0);
    assert_true(r.pole_re[0] == -1 && r.zero_re[0] == -5 && r.gain == 2.0);
    assert_true(fabs(r.bode_gain - 10.0) <= 1e-12 * 10.0);
    /* a zero marked but with no pole near it: not from lhq_tf_compute */
    t.zero_cancels[3] = 1;
    t.ncancel = 4;
    assert_int_equal(lhq_tf_cancel(&t, &r, &e), LHQ_EVALUE);
    assert_non_null(strstr(e.msg, "no pole lies within"));
    assert_int_equal(lhq_tf_cancel(&t, &t, &e), LHQ_EINVAL);
}

/* the A-7D's 1 g phi/delta_a: the library's cancellations removed, the
 * cancelled form is the same function away from the roots */
static void test_cancel_a7d(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    assert_non_null(ac);
    assert_non_null(p);
    load_a7d(ac);
    lhq_tf t, r;
    lhq_output y;
    lhq_error e;
    lhq_turn_spec c;
    memset(&c, 0, sizeof c);
    c.kind = LHQ_TURN_LOAD_FACTOR;
    c.value = 1.0;
    assert_int_equal(lhq_point_run(ac, &c, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, &e), LHQ_OK);
    assert_int_equal(lhq_output_row(ac, p, "phi", &y, &e), LHQ_OK);
    assert_int_equal(lhq_tf_compute(&p->model, &y, lhq_input_index(&p->model, "delta_a"), &t, &e),
                     LHQ_OK);
    assert_true(t.ncancel >= 2);
    assert_int_equal(lhq_tf_cancel(&t, &r, &e), LHQ_OK);
    assert_int_equal(r.npoles, t.npoles - t.ncancel);
    assert_int_equal(r.nzeros, t.nzeros - t.ncancel);
    /* G(s) at s = 0.7 + 1.3i from both root lists: the pairs agree to 1e-6 */
    const double complex s0 = 0.7 + 1.3 * I;
    double complex g1 = t.gain, g2 = r.gain;
    for (int i = 0; i < t.nzeros; i++)
        g1 *= s0 - (t.zero_re[i] + I * t.zero_im[i]);
    for (int i = 0; i < t.npoles; i++)
        g1 /= s0 - (t.pole_re[i] + I * t.pole_im[i]);
    for (int i = 0; i < r.nzeros; i++)
        g2 *= s0 - (r.zero_re[i] + I * r.zero_im[i]);
    for (int i = 0; i < r.npoles; i++)
        g2 /= s0 - (r.pole_re[i] + I * r.pole_im[i]);
    assert_true(cabs(g1 - g2) <= 1e-5 * cabs(g1));
    assert_true(fabs(r.bode_gain - t.bode_gain) <= 1e-5 * fabs(t.bode_gain));
    free(p);
    free(ac);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_first_order), cmocka_unit_test(test_second_order),
        cmocka_unit_test(test_returning),   cmocka_unit_test(test_not_settled), cmocka_unit_test(test_slow_oscillation),
        cmocka_unit_test(test_cancel),      cmocka_unit_test(test_cancel_a7d),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
