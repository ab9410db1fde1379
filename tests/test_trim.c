/* Steady-turn trim: the seed's Tables 2-2 and 2-4 (riemer1984 profile) and
 * the exact level-turn kinematics of the default profile. */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lhq_aircraft *ac; /* the group's A-7D, loaded by a7d_group_setup */

static int setup(void **state)
{
    int rc = a7d_group_setup(state);
    ac = *state;
    return rc;
}

static void trim_n(double n, lhq_compat c, lhq_trim *t)
{
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, n};
    lhq_error e;
    if (lhq_trim_solve(ac, &s, c, t, &e) != LHQ_OK)
        fail_msg("%s", e.msg);
}

static double half_unit(int decimals)
{
    return 0.5 * pow(10.0, -decimals) + 1e-9;
}

/* Table 2-2: every printed digit.  Columns as printed: delta alpha and
 * delta stabilator 2 decimals, bank angles 1, body load factor 2. */
static void test_table_2_2(void **state)
{
    (void)state;
    static const int dec[6] = {0, 2, 2, 1, 2, 1};
    int rows = ref_count(NULL, "/table_2_2/rows");
    assert_int_equal(rows, 5);
    for (int i = 0; i < rows; i++) {
        char p[64];
        snprintf(p, sizeof p, "/table_2_2/rows/%d", i);
        struct fy_node *r = ref_at(NULL, p);
        double n = ref_num(r, "/0");
        lhq_trim t;
        trim_n(n, LHQ_COMPAT_RIEMER1984, &t);
        double got[6] = {n, t.dalpha / LHQ_DEG, t.dde / LHQ_DEG, t.phi_s / LHQ_DEG, t.n_body,
                         t.phi / LHQ_DEG};
        static const char *names[6] = {"n", "delta alpha", "delta stabilator", "phi stab",
                                       "n body", "phi body"};
        for (int k = 1; k < 6; k++) {
            char w[96], q[8];
            snprintf(w, sizeof w, "Table 2-2 n=%g %s", n, names[k]);
            snprintf(q, sizeof q, "/%d", k);
            check_close(w, got[k], ref_num(r, q), half_unit(dec[k]));
        }
    }
}

/* The A-7D with every three-point derivative table (1, 2, 3 g) replaced by
 * the parabola through the same three points, sampled finely: a second
 * interpolant of the same data, to measure how much the lateral trim at
 * 1.5 and 2.5 g depends on how the file's breakpoints are joined. */
static void quadratic_tables(lhq_aircraft *q)
{
    for (int id = 0; id < LHQ_DERIV_COUNT; id++) {
        lhq_table *t = &q->deriv[id];
        if (t->n != 3)
            continue;
        double x0 = t->x[0], x1 = t->x[1], x2 = t->x[2], y0 = t->y[0], y1 = t->y[1],
               y2 = t->y[2];
        const int n = 31;
        assert_true(n <= LHQ_TABLE_MAX);
        for (int k = 0; k < n; k++) {
            double x = x0 + (x2 - x0) * k / (n - 1);
            t->x[k] = x;
            t->y[k] = y0 * (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2)) +
                      y1 * (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2)) +
                      y2 * (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
        }
        t->n = n;
    }
}

/* Table 2-4: every printed digit (three decimals: half a unit, 0.0005 deg)
 * of the reconciled values, except beta, delta_r, delta_a at 1.5 and 2.5 g.
 * There the seed re-read its data package (docs/a7d-data.md), which the
 * file has only at 1, 2 and 3 g; loadhq interpolates linearly.  Those six
 * entries are held to:
 *  - beta and delta_r: the interpolation uncertainty, estimated as the
 *    spread between the linear and the quadratic interpolant of the same
 *    breakpoints (exactly the midpoint error of a linear interpolant for a
 *    parabola), times 2 for a curve of unknown shape, plus half a unit of
 *    the printed digit;
 *  - delta_a: a documented deviation (docs/a7d-data.md, .121 against .104
 *    deg at 1.5 g, .323 against .339 at 2.5 g): the seed's value lies
 *    outside that interpolation band, so it is not explained by how the
 *    breakpoints are joined; asserted outside the band and within the
 *    0.02 deg that docs/a7d-data.md states. */
static void test_table_2_4(void **state)
{
    (void)state;
    static const char *cols[] = {"alpha_deg", "beta_deg", "phi_deg", "p_deg_s", "q_deg_s",
                                 "r_deg_s", "delta_e_deg", "delta_r_deg", "delta_a_deg"};
    lhq_aircraft *quad = malloc(sizeof *quad);
    memcpy(quad, ac, sizeof *quad);
    quadratic_tables(quad);
    int rows = ref_count(NULL, "/table_2_4/rows");
    assert_int_equal(rows, 5);
    for (int i = 0; i < rows; i++) {
        char p[64];
        snprintf(p, sizeof p, "/table_2_4/rows/%d", i);
        struct fy_node *r = ref_at(NULL, p);
        double n = ref_num(r, "/n_stab");
        lhq_trim t, tq;
        trim_n(n, LHQ_COMPAT_RIEMER1984, &t);
        lhq_turn_spec sq = {LHQ_TURN_LOAD_FACTOR, n};
        lhq_error e;
        if (lhq_trim_solve(quad, &sq, LHQ_COMPAT_RIEMER1984, &tq, &e) != LHQ_OK)
            fail_msg("%s", e.msg);
        double got[9] = {t.alpha, t.beta, t.phi, t.p, t.q, t.r, t.de, t.dr, t.da};
        double gq[9] = {tq.alpha, tq.beta, tq.phi, tq.p, tq.q, tq.r, tq.de, tq.dr, tq.da};
        int interpolated = fabs(n - 1.5) < 1e-9 || fabs(n - 2.5) < 1e-9;
        for (int k = 0; k < 9; k++) {
            char q[64], w[128];
            snprintf(q, sizeof q, "/%s/value", cols[k]);
            double want = ref_num(r, q), g = got[k] / LHQ_DEG;
            int d = ref_decimals(r, q);
            double half = half_unit(d < 3 ? 3 : d); /* the table prints 3 */
            int lateral = k == 1 || k == 7 || k == 8;
            snprintf(w, sizeof w, "Table 2-4 n=%g %s", n, cols[k]);
            if (lateral && interpolated) {
                double band = 2.0 * fabs(g - gq[k] / LHQ_DEG) + half;
                printf("  Table 2-4 n=%.1f %-12s loadhq %8.4f (quadratic %8.4f)  seed %8.3f  "
                       "difference %+.4f deg, interpolation band %.4f%s\n", n, cols[k], g,
                       gq[k] / LHQ_DEG, want, g - want, band,
                       k == 8 ? " (documented deviation)" : "");
                /* the bound docs/a7d-data.md states for all six */
                check_close(w, g, want, 0.02);
                if (k == 8) {
                    if (fabs(g - want) <= band)
                        fail_msg("%s: now within the interpolation band (%.4f <= %.4f): "
                                 "update docs/a7d-data.md", w, fabs(g - want), band);
                } else {
                    snprintf(w, sizeof w, "Table 2-4 n=%g %s, interpolation band", n, cols[k]);
                    check_close(w, g, want, band);
                }
            } else
                check_close(w, g, want, half);
        }
    }
    free(quad);
}

/* Default profile: the exact geometry of a level turn.  The stability x
 * axis is horizontal, so the angular velocity (psi-dot about the vertical)
 * has no component along it, and the side-force balance holds exactly. */
static void test_exact_kinematics(void **state)
{
    (void)state;
    for (double n = 1.0; n <= 3.01; n += 0.5) {
        lhq_trim t;
        trim_n(n, LHQ_COMPAT_NONE, &t);
        double ca = cos(t.alpha), sa = sin(t.alpha), V = ac->V, g = ac->g;
        double cb = cos(t.beta), sb = sin(t.beta);
        double u = V * ca * cb, v = V * sb, w_ = V * sa * cb; /* body velocity */
        char w[96];
        snprintf(w, sizeof w, "n=%g |omega| = psi-dot", n);
        check_close(w, sqrt(t.p * t.p + t.q * t.q + t.r * t.r), fabs(t.turn_rate), 1e-12);
        /* omega is vertical and the velocity horizontal: no rate about the velocity */
        snprintf(w, sizeof w, "n=%g wind-axis roll rate omega . V/|V| = 0", n);
        check_close(w, (t.p * u + t.q * v + t.r * w_) / V, 0.0, 1e-12);
        /* the local vertical in body axes from wind axes banked by phi_s */
        snprintf(w, sizeof w, "n=%g level: sin theta = sin a cos phi_s + cos a sin b sin phi_s",
                 n);
        check_close(w, sin(t.theta), sa * cos(t.phi_s) + ca * sb * sin(t.phi_s), 1e-12);
        /* eq D6 with beta: no aerodynamic side force in the trim (D55) */
        snprintf(w, sizeof w, "n=%g Y balance g sin phi cos theta = r u - p w (eq D6)", n);
        check_close(w, g * sin(t.phi) * cos(t.theta), t.r * u - t.p * w_, 1e-9);
        /* body z: n_body g = g cos phi cos theta + q u - p v (eq D49) */
        snprintf(w, sizeof w, "n=%g Z balance n_body g = g cos phi cos theta + q u - p v", n);
        check_close(w, t.n_body * g, g * cos(t.phi) * cos(t.theta) + t.q * u - t.p * v, 1e-9);
        snprintf(w, sizeof w, "n=%g turn rate g tan(phi_s)/V (eq D16)", n);
        check_close(w, t.turn_rate, g * tan(t.phi_s) / V, 1e-15);
    }
}

/* sin(gamma) of a trim from its attitude, alpha and beta: minus the
 * velocity's component along the local vertical, both in body axes. */
static double sin_gamma(const lhq_trim *t)
{
    double ca = cos(t->alpha), sa = sin(t->alpha), cb = cos(t->beta), sb = sin(t->beta);
    return ca * cb * sin(t->theta) -
           (sin(t->phi) * sb + cos(t->phi) * sa * cb) * cos(t->theta);
}

/* The default trim is level whatever its sideslip: three packages whose turn
 * rates give beta != 0 through the rate derivatives of D55, left and right
 * turns.  (Before, theta and bank were those of beta = 0 and the turn
 * climbed or sank by |sin gamma| up to 1e-2.)  riemer1984:kinematics keeps
 * the thesis's attitude, theta = alpha, which is not level. */
static void test_level_with_sideslip(void **state)
{
    (void)state;
    static const char *const files[] = {"twin-english.yaml", "b747-stability.yaml",
                                        "b747-body20.yaml"};
    lhq_aircraft *pk = malloc(sizeof *pk);
    for (int f = 0; f < 4; f++) {
        const lhq_aircraft *a = ac;
        if (f > 0) {
            load_data(files[f - 1], pk);
            a = pk;
        }
        static const double cases[][2] = {{1.5, 1}, {2.0, -1}, {3.0, 1}, {3.0, -1}};
        for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
            double n = cases[k][0];
            lhq_turn_spec s = {LHQ_TURN_BANK, cases[k][1] * acos(1.0 / n)};
            lhq_trim t;
            lhq_error e;
            if (lhq_trim_solve(a, &s, LHQ_COMPAT_NONE, &t, &e) != LHQ_OK)
                fail_msg("%s", e.msg);
            char w[LHQ_PATH_MAX + 128];
            if (!(fabs(t.beta) > 1e-5))
                fail_msg("%s n=%g: beta %g: no sideslip to test with", a->source, n, t.beta);
            snprintf(w, sizeof w, "%s n=%g bank %+g: sin gamma (beta %.3g deg)", a->source, n,
                     cases[k][1], t.beta / LHQ_DEG);
            check_close(w, sin_gamma(&t), 0.0, 1e-12);
        }
    }
    /* the compat element: theta = alpha climbs at 2 g (D34-D53, wings level only) */
    lhq_trim r;
    trim_n(2.0, LHQ_COMPAT_THETA_ALPHA, &r);
    assert_true(fabs(sin_gamma(&r)) > 1e-3);
    free(pk);
}

/* riemer1984: D34-D47 are consistent with D16 under their own assumption
 * theta = alpha: the body rates have magnitude psi-dot. */
static void test_compat_kinematics(void **state)
{
    (void)state;
    lhq_trim t;
    trim_n(2.0, LHQ_COMPAT_RIEMER1984, &t);
    check_close("theta = alpha", t.theta, t.alpha, 0);
    check_close("|omega| = psi-dot", sqrt(t.p * t.p + t.q * t.q + t.r * t.r), t.turn_rate, 1e-12);
    /* the longitudinal trim does not depend on the profile */
    lhq_trim d;
    trim_n(2.0, LHQ_COMPAT_NONE, &d);
    check_close("alpha independent of profile", d.alpha, t.alpha, 0);
    check_close("delta_e independent of profile", d.de, t.de, 0);
}

static void test_turn_specs(void **state)
{
    (void)state;
    lhq_trim a, b, c, l;
    lhq_error e;
    trim_n(2.0, LHQ_COMPAT_NONE, &a);
    lhq_turn_spec bank = {LHQ_TURN_BANK, 60.0 * LHQ_DEG};
    assert_int_equal(lhq_trim_solve(ac, &bank, LHQ_COMPAT_NONE, &b, &e), LHQ_OK);
    check_close("bank 60 deg is n = 2", b.n, 2.0, 1e-12);
    check_close("same alpha", b.alpha, a.alpha, 1e-12);
    check_close("same delta_a", b.da, a.da, 1e-12);
    lhq_turn_spec rate = {LHQ_TURN_RATE, a.turn_rate};
    assert_int_equal(lhq_trim_solve(ac, &rate, LHQ_COMPAT_NONE, &c, &e), LHQ_OK);
    check_close("turn rate spec gives n = 2", c.n, 2.0, 1e-12);
    /* a left turn is the mirror image */
    lhq_turn_spec left = {LHQ_TURN_BANK, -60.0 * LHQ_DEG};
    assert_int_equal(lhq_trim_solve(ac, &left, LHQ_COMPAT_NONE, &l, &e), LHQ_OK);
    check_close("left: phi", l.phi, -a.phi, 1e-12);
    check_close("left: p", l.p, -a.p, 1e-12);
    check_close("left: q", l.q, a.q, 1e-12);
    check_close("left: r", l.r, -a.r, 1e-12);
    check_close("left: beta", l.beta, -a.beta, 1e-12);
    check_close("left: delta_r", l.dr, -a.dr, 1e-12);
    check_close("left: delta_a", l.da, -a.da, 1e-12);
    check_close("left: delta_e", l.de, a.de, 1e-12);
    assert_int_equal(a.iterations, 2); /* constant longitudinal derivatives: one move, one check */
    lhq_trim one;
    trim_n(1.0, LHQ_COMPAT_NONE, &one);
    assert_int_equal(one.iterations, 1);
    check_close("1 g: alpha0", one.alpha, ac->alpha0, 0);
    check_close("1 g: beta", one.beta, 0.0, 1e-15);
}

/* A lift slope that varies with alpha: the converged trim satisfies the
 * lift and moment increments with the chord-mean slopes (D24). */
static void test_iterated_trim(void **state)
{
    (void)state;
    lhq_aircraft *v = malloc(sizeof *v);
    memcpy(v, ac, sizeof *v);
    lhq_table *t = &v->deriv[LHQ_CL_ALPHA];
    t->n = 3;
    t->x[0] = 4.36 * LHQ_DEG;
    t->x[1] = 7.47 * LHQ_DEG;
    t->x[2] = 10.579 * LHQ_DEG;
    t->y[0] = 4.4404;
    t->y[1] = 4.2;
    t->y[2] = 3.7;
    v->extrapolate = 1;
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 3.0};
    lhq_trim r;
    lhq_error e;
    assert_int_equal(lhq_trim_solve(v, &s, LHQ_COMPAT_NONE, &r, &e), LHQ_OK);
    assert_true(r.iterations > 2);
    double CLa, n = 3.0;
    lhq_table_mean(t, v->alpha0, r.alpha, 1, &CLa);
    double CW = v->weight / (v->qbar * v->S), mu = 2 * v->mass / (v->rho * v->S * v->cbar);
    double qh = (n * n - 1) * CW / (2 * mu * n);
    double lift = CLa * r.dalpha + 0.5959 * r.dde + 1.956 * qh;
    double mom = -0.4584 * r.dalpha - 0.9053 * r.dde - 3.95 * qh;
    check_close("lift increment = (n-1) W/qS", lift, (n - 1) * CW, 1e-10);
    check_close("pitching moment balance", mom, 0.0, 1e-10);
    assert_true(r.alpha > 10.579 * LHQ_DEG); /* lower slope: more alpha needed */
    free(v);
}

static void expect_error(lhq_turn_kind k, double v, lhq_status code, const char *needle)
{
    lhq_turn_spec s = {k, v};
    lhq_trim t;
    lhq_error e = {0};
    lhq_status st = lhq_trim_solve(ac, &s, LHQ_COMPAT_NONE, &t, &e);
    if (st != code)
        fail_msg("value %g: status %s, expected %s (%s)", v, lhq_status_name(st),
                 lhq_status_name(code), e.msg);
    if (!strstr(e.msg, needle))
        fail_msg("value %g: message '%s' lacks '%s'", v, e.msg, needle);
    assert_null(strchr(e.msg, '\n'));
}

static void test_impossible_turns(void **state)
{
    (void)state;
    expect_error(LHQ_TURN_LOAD_FACTOR, 0.5, LHQ_ERANGE, "n = 0.5 is below 1");
    expect_error(LHQ_TURN_LOAD_FACTOR, 50.0, LHQ_ERANGE, "n = 50");
    expect_error(LHQ_TURN_LOAD_FACTOR, 3.5, LHQ_ERANGE, "outside the table");
    expect_error(LHQ_TURN_LOAD_FACTOR, NAN, LHQ_EVALUE, "non-finite");
    expect_error(LHQ_TURN_BANK, 95.0 * LHQ_DEG, LHQ_ERANGE, "bank angle 95");
    expect_error(LHQ_TURN_RATE, 1.0, LHQ_ERANGE, "exceeds");
}

/* Trims beyond the data: the bits against the package's own limits (CL_e
 * = n W/(qbar S) by eq D19 against CL_max, delta_e against its travel), and
 * the analyses' refusal unless the caller allows extrapolation. */
static void test_beyond_data(void **state)
{
    (void)state;
    lhq_aircraft *nav = malloc(sizeof *nav);
    lhq_point *p = malloc(sizeof *p);
    load_data("navion.yaml", nav);
    const double CW = nav->weight / (nav->qbar * nav->S);
    for (int n = 1; n <= 8; n++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, n};
        lhq_trim t;
        lhq_error e;
        if (lhq_trim_solve(nav, &s, LHQ_COMPAT_NONE, &t, &e) != LHQ_OK)
            fail_msg("%s", e.msg);
        unsigned want = (n * CW > nav->CL_max ? LHQ_BEYOND_CL_MAX : 0u) |
                        (t.de < nav->limits.lo[0] || t.de > nav->limits.hi[0] ? LHQ_BEYOND_DE
                                                                               : 0u);
        assert_int_equal(t.beyond, want);
        nav->allow_extrapolation = 0;
        lhq_status st = lhq_point_run(nav, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, &e);
        assert_int_equal(st, want ? LHQ_ERANGE : LHQ_OK);
        if (want)
            assert_non_null(strstr(e.msg, "above CL_max = 1.6"));
        nav->allow_extrapolation = 1;
        assert_int_equal(lhq_point_run(nav, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, &e), LHQ_OK);
        if (n == 8) /* the example of the issue: elevator far beyond its -25 deg stop */
            assert_int_equal(want, LHQ_BEYOND_CL_MAX | LHQ_BEYOND_DE);
        if (n <= 3)
            assert_int_equal(want, 0);
    }
    /* the A-7D at 1-3 g lies inside its tables (4.36 to 10.58 deg) */
    for (int n = 1; n <= 3; n++) {
        lhq_trim t;
        trim_n(n, LHQ_COMPAT_NONE, &t);
        assert_int_equal(t.beyond, 0);
    }
    free(nav);
    free(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_2_2),       cmocka_unit_test(test_table_2_4),
        cmocka_unit_test(test_exact_kinematics), cmocka_unit_test(test_compat_kinematics),
        cmocka_unit_test(test_turn_specs),      cmocka_unit_test(test_iterated_trim),
        cmocka_unit_test(test_impossible_turns), cmocka_unit_test(test_level_with_sideslip),
        cmocka_unit_test(test_beyond_data),
    };
    return cmocka_run_group_tests(tests, setup, a7d_group_teardown);
}
