/* Roll responses against analytic references: the roll-mode time constant
 * fitted sample by sample (lhq_roll_acc, nlsim's summary) on a synthesized
 * first-order roll; lhq_roll_step / lhq_roll_metrics on a 1-DOF roll model
 * (time to bank solved independently by bisection) and on a second-order
 * roll rate (oscillation ratio 1 - M, M the overshoot); the aileron that
 * rolls into the turn; and the one input-selection rule on the case where a
 * bare-gain rule picks the wrong input. */
#include "ref.h"
#include "loadhq/inputs.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* p(t) = p_ss (1 - e^(-t/tau)), phi(t) = p_ss (t - tau (1 - e^(-t/tau))) */
static double p1(double p_ss, double tau, double t)
{
    return p_ss * (1.0 - exp(-t / tau));
}

static double phi1(double p_ss, double tau, double t)
{
    return p_ss * (t - tau * (1.0 - exp(-t / tau)));
}

/* The time phi1 reaches target, by bisection (phi1 increases for p_ss > 0). */
static double bank_time(double p_ss, double tau, double target)
{
    double lo = 0.0, hi = 1.0;
    while (phi1(p_ss, tau, hi) < target)
        hi *= 2.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15; i++) {
        double mid = 0.5 * (lo + hi);
        if (phi1(p_ss, tau, mid) < target)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* The two passes of nlsim's summary on samples of a first-order roll. */
static void test_tau_fit(void **state)
{
    (void)state;
    const double tau = 0.4, p_ss = -0.8, dt = 0.01; /* a roll to the left */
    const int ns = 1000;                             /* 10 s = 25 tau */
    lhq_roll_acc a;
    lhq_roll_acc_init(&a);
    for (int k = 0; k <= ns; k++) {
        const double t = k * dt;
        lhq_roll_acc_rates(&a, p1(p_ss, tau, t), 0.0, 0.0);
        lhq_roll_acc_add(&a, k, t, 1e9, dt, phi1(p_ss, tau, t), p1(p_ss, tau, t), 0.0);
    }
    lhq_roll_acc_settle(&a);
    assert_false(a.tau_done);
    int done = 0;
    for (int k = 0; k <= ns && !done; k++)
        done = lhq_roll_acc_tau(&a, k, k * dt, 1e9, p1(p_ss, tau, k * dt));
    assert_true(done);
    /* the 63.2 % level of the peak, p_ss (1 - e^-25) at the last sample:
     * t = -tau ln(1 - .632 peak / p_ss), i.e. 1.0005 tau */
    const double peak = fabs(p1(p_ss, tau, ns * dt));
    check_close("peak |p|", a.peak_p, peak, 0.0);
    const double want = -tau * log(1.0 - LHQ_ROLL_TAU_LEVEL * peak / fabs(p_ss));
    /* linear interpolation of the concave |p| between samples: the level is
     * reached early by at most (dt^2/8) max|p''| / |p'(t_star)| =
     * dt^2 / (8 tau) e^(t_star / tau) */
    const double tol = dt * dt / (8.0 * tau) * exp(want / tau);
    check_close("roll time constant at the 63.2 % level", a.tau, want, tol);
    check_close("... which is the first-order tau", a.tau, tau, 1e-3 * tau + tol);
    /* times to bank through lhq_bank_angles against bisection; convex |phi|:
     * error at most (dt^2/8) (|p_ss|/tau) / |p(t)| */
    for (int b = 0; b < LHQ_N_BANK; b++) {
        const double tb = bank_time(fabs(p_ss), tau, lhq_bank_angles[b] * LHQ_DEG);
        const double tb_tol = dt * dt / 8.0 * (fabs(p_ss) / tau) / fabs(p1(p_ss, tau, tb));
        check_close("time to bank (streamed)", a.t_bank[b], tb, tb_tol);
    }
    /* a released input: |p| peaks only up to t_end, and tau is looked for
     * only there (t_end before the level: none) */
    lhq_roll_acc r;
    lhq_roll_acc_init(&r);
    for (int k = 0; k <= ns; k++) {
        const double t = k * dt;
        lhq_roll_acc_rates(&r, p1(p_ss, tau, t), 0.0, 0.0);
        lhq_roll_acc_add(&r, k, t, 0.2, dt, phi1(p_ss, tau, t), p1(p_ss, tau, t), 0.0);
    }
    check_close("peak |p| up to t_end", r.peak_p, fabs(p1(p_ss, tau, 0.2)), 1e-15);
}

/* p from rounding beside a real pitch rate: "no roll", NaN metrics. */
static void test_no_roll(void **state)
{
    (void)state;
    lhq_roll_acc a;
    lhq_roll_acc_init(&a);
    for (int k = 0; k <= 100; k++) {
        const double q = 0.1 * sin(0.1 * k), p = 1e-9 * q;
        lhq_roll_acc_rates(&a, p, q, 0.0);
        lhq_roll_acc_add(&a, k, 0.01 * k, 1e9, 0.01, 1.0 * k, p, 0.0); /* phi passes every angle */
    }
    lhq_roll_acc_settle(&a);
    assert_true(a.tau_done);
    assert_true(isnan(a.tau));
    for (int b = 0; b < LHQ_N_BANK; b++)
        assert_true(isnan(a.t_bank[b]));
}

/* An 8-state model whose only dynamics are p' = L_p p + L_da delta_a, phi' = p. */
static lhq_ss *roll_model(double L_p, double L_da)
{
    lhq_ss *ss = calloc(1, sizeof *ss);
    ss->nx = ss->n_aircraft = LHQ_NX_AIRCRAFT;
    ss->nu = 3;
    LHQ_A(ss, LHQ_X_P, LHQ_X_P) = L_p;
    LHQ_B(ss, LHQ_X_P, LHQ_U_DA) = L_da;
    LHQ_A(ss, LHQ_X_PHI, LHQ_X_P) = 1.0;
    return ss;
}

static void test_roll_step_first_order(void **state)
{
    (void)state;
    const double L_p = -2.5, L_da = 8.0, da = 0.2, dt = 0.01; /* tau .4 s, p_ss .64 rad/s */
    const double tau = -1.0 / L_p, p_ss = -L_da * da / L_p;
    lhq_ss *ss = roll_model(L_p, L_da);
    lhq_expm_work *w = malloc(sizeof *w);
    double tb[LHQ_N_BANK], ratio;
    lhq_error e;
    assert_int_equal(lhq_roll_step(ss, LHQ_U_DA, da, dt, 10.0, tb, &ratio, w, &e), LHQ_OK);
    for (int b = 0; b < LHQ_N_BANK; b++) {
        const double want = bank_time(p_ss, tau, lhq_bank_angles[b] * LHQ_DEG);
        /* the discrete response is exact at the samples (zero-order hold of a
         * step); between them phi is interpolated linearly: the bound above */
        const double tol = dt * dt / 8.0 * (p_ss / tau) / p1(p_ss, tau, want) + 1e-12;
        check_close("lhq_roll_step time to bank", tb[b], want, tol);
    }
    check_close("first-order roll rate does not oscillate", ratio, 1.0, 0.0);
    /* 90 deg needs 1.57 / .64 + .4 = 2.85 s: not reached in 2 s */
    assert_int_equal(lhq_roll_step(ss, LHQ_U_DA, da, dt, 2.0, tb, &ratio, w, &e), LHQ_OK);
    assert_true(isnan(tb[4]));
    free(ss);
    free(w);
}

/* p'' + 2 zeta w p' + w^2 p = w^2 K u (p' carried in the r slot): the step
 * response's first peak K (1 + M) at pi/w_d and first minimum K (1 - M^2) at
 * 2 pi/w_d, M = exp(-zeta pi / sqrt(1 - zeta^2)): ratio 1 - M. */
static void test_roll_oscillation_ratio(void **state)
{
    (void)state;
    const double wn = 3.0, zeta = 0.15, K = 0.5, dt = 0.001;
    lhq_ss *ss = roll_model(0.0, 0.0);
    LHQ_A(ss, LHQ_X_P, LHQ_X_P) = 0.0;
    LHQ_A(ss, LHQ_X_P, LHQ_X_R) = 1.0;
    LHQ_A(ss, LHQ_X_R, LHQ_X_P) = -wn * wn;
    LHQ_A(ss, LHQ_X_R, LHQ_X_R) = -2.0 * zeta * wn;
    LHQ_B(ss, LHQ_X_R, LHQ_U_DA) = wn * wn * K;
    LHQ_B(ss, LHQ_X_P, LHQ_U_DA) = 0.0;
    lhq_expm_work *w = malloc(sizeof *w);
    double tb[LHQ_N_BANK], ratio;
    lhq_error e;
    assert_int_equal(lhq_roll_step(ss, LHQ_U_DA, 1.0, dt, 5.0, tb, &ratio, w, &e), LHQ_OK);
    const double M = exp(-zeta * acos(-1.0) / sqrt(1.0 - zeta * zeta));
    /* peak and minimum taken at the nearest samples: p' = 0 there and
     * |p''| = w^2 |K - p| <= w^2 K M, so each is off by at most
     * eps = w^2 K M dt^2 / 2; the ratio mn/pk, pk = K (1 + M) >= K, by at
     * most 2 eps / K = w^2 M dt^2 (9e-6 here) */
    const double tol = wn * wn * M * dt * dt;
    check_close("roll-rate oscillation ratio, second order", ratio, 1.0 - M, tol);
    free(ss);
    free(w);
}

/* Cl_da < 0 (the A-7D's): a negative aileron rolls right, into a right turn. */
static void test_roll_into_turn(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    load_a7d(ac);
    lhq_coeffs cf;
    lhq_error e;
    assert_int_equal(lhq_aircraft_coeffs(ac, ac->alpha0, &cf, &e), LHQ_OK);
    for (int s = -1; s <= 1; s += 2) {
        double dir, travel;
        assert_int_equal(lhq_roll_into_turn(ac, s * 0.1, &dir, &travel, &e), LHQ_OK);
        /* the rolling moment Cl_da dir has the sign of the turn */
        assert_true(cf.c[LHQ_CLL_DA] * dir * s > 0);
        /* surface_limits.delta_a_deg [-25, 25] */
        check_close("aileron travel into the turn", travel, 25.0 * LHQ_DEG, 1e-15);
        /* basic aircraft: a step of 1/2 the travel from neutral, from the trim aileron */
        double m;
        lhq_trim t;
        memset(&t, 0, sizeof t);
        assert_int_equal(lhq_roll_step_size(ac, &t, LHQ_FCS_BASIC, LHQ_U_DA, s * 0.1, 0.01, 0.5,
                                            NAN, &m, &e), LHQ_OK);
        check_close("half-travel step", m, dir * 0.5 * 25.0 * LHQ_DEG - 0.01, 1e-15);
    }
    ac->limits.has[LHQ_U_DA] = 0;
    double dir, travel;
    assert_int_equal(lhq_roll_into_turn(ac, 0.1, &dir, &travel, &e), LHQ_EMISSING);
    assert_non_null(strstr(e.msg, "surface_limits.delta_a_deg"));
    free(ac);
}

/* One rule for "which pilot input drives a surface" (hq, sim, nlsim).  The
 * A-7D's aileron stick moves the rudder through the interconnect by more rad
 * per lb than the pedal does (.0073 against .001): a rule taking the largest
 * bare gain to the rudder (nlsim's before) flew its rudder doublet on the
 * aileron stick.  The share rule takes the pedal. */
static void test_input_for_surface(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    load_a7d(ac);
    lhq_error e;
    const int full = lhq_point_config(ac, "full");
    assert_true(full >= 0);
    lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, 2.0};
    assert_int_equal(lhq_point_model(ac, &sp, LHQ_COMPAT_NONE, full, p, &e), LHQ_OK);
    int ep = -1, rp = -1, ap = -1;
    for (int k = 0; k < ac->fcs.ninputs; k++) {
        if (!strcmp(ac->fcs.inputs[k].name, "delta_ep"))
            ep = k;
        if (!strcmp(ac->fcs.inputs[k].name, "delta_rp"))
            rp = k;
        if (!strcmp(ac->fcs.inputs[k].name, "delta_ap"))
            ap = k;
    }
    double g[LHQ_NU_AIRCRAFT][LHQ_FCS_MAX_INPUTS];
    assert_int_equal(lhq_fcs_static_gains(ac, &p->trim, full, g, &e), LHQ_OK);
    assert_true(fabs(g[LHQ_U_DR][ap]) > fabs(g[LHQ_U_DR][rp])); /* the case */
    int in;
    assert_int_equal(lhq_input_for_surface(ac, &p->trim, full, LHQ_U_DR, &in, &e), LHQ_OK);
    assert_int_equal(in, rp);
    assert_int_equal(lhq_input_for_surface(ac, &p->trim, full, LHQ_U_DA, &in, &e), LHQ_OK);
    assert_int_equal(in, ap);
    assert_int_equal(lhq_input_for_surface(ac, &p->trim, full, LHQ_U_DE, &in, &e), LHQ_OK);
    assert_int_equal(in, ep);
    /* the hq parameters use the same */
    lhq_hqparams h;
    assert_int_equal(lhq_point_run(ac, &sp, LHQ_COMPAT_NONE, full, p, &e), LHQ_OK);
    assert_int_equal(lhq_hqparams_compute(ac, p, full, &h, &e), LHQ_OK);
    assert_int_equal(h.rudder_in, rp);
    /* the basic aircraft: the surface itself */
    assert_int_equal(lhq_input_for_surface(ac, &p->trim, LHQ_FCS_BASIC, LHQ_U_DR, &in, &e),
                     LHQ_OK);
    assert_int_equal(in, LHQ_U_DR);
    free(ac);
    free(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tau_fit),
        cmocka_unit_test(test_no_roll),
        cmocka_unit_test(test_roll_step_first_order),
        cmocka_unit_test(test_roll_oscillation_ratio),
        cmocka_unit_test(test_roll_into_turn),
        cmocka_unit_test(test_input_for_surface),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
