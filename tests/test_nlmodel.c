/* Non-linear model: invariants of the rigid-body equations and the
 * integrator, trim against the linear trim, numerical against analytic
 * linearization (issue 6 acceptance; docs/nonlinear-model.md). */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lhq_aircraft *load(const char *name)
{
    lhq_aircraft *ac = malloc(sizeof *ac);
    assert_non_null(ac);
    if (name)
        load_data(name, ac);
    else
        load_a7d(ac);
    return ac;
}

/* Body-axis angular momentum I omega (Ixz = integral x z dm). */
static void ang_mom(const lhq_aircraft *ac, double p, double q, double r, double h[3])
{
    h[0] = ac->Ix * p - ac->Ixz * r;
    h[1] = ac->Iy * q;
    h[2] = ac->Iz * r - ac->Ixz * p;
}

/* Body -> north-east-down of a vector (transpose of the Euler 3-2-1 matrix). */
static void body_to_ned(double ph, double th, double ps, const double b[3], double o[3])
{
    double cf = cos(ph), sf = sin(ph), ct = cos(th), st = sin(th), cp = cos(ps), sp = sin(ps);
    double C[3][3] = {{ct * cp, ct * sp, -st},
                      {sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct},
                      {cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct}};
    for (int i = 0; i < 3; i++)
        o[i] = C[0][i] * b[0] + C[1][i] * b[1] + C[2][i] * b[2];
}

static double *run(const lhq_nl_model *m, const lhq_nl_controls *u, const double *x0,
                   double dt, int nsteps)
{
    lhq_nlsim_spec s;
    memset(&s, 0, sizeof s);
    s.model = *m;
    s.u0 = *u;
    s.dt = dt;
    s.nsteps = nsteps;
    s.eps_rel = 1e-13;
    s.eps_abs = 1e-13;
    double *out = malloc(sizeof(double) * (size_t)(nsteps + 1) * LHQ_NLSIM_NCOL);
    assert_non_null(out);
    lhq_error e;
    lhq_nlsim_stats st;
    if (lhq_nlsim_run(&s, x0, out, &st, &e) != LHQ_OK)
        fail_msg("nlsim: %s", e.msg);
    return out;
}

/* With aerodynamics and gravity off, a tumbling body keeps its kinetic
 * energy, its angular momentum (magnitude in body axes and vector in the
 * earth frame) and its speed: 100 s with Ixz != 0, to 1e-9 relative. */
static void test_tumbling_conservation(void **state)
{
    (void)state;
    lhq_aircraft *ac = load("twin-english.yaml");
    lhq_nl_model m = {ac, LHQ_TABLES_FILE, ac->alpha0, 1, 1};
    lhq_nl_controls u = {0, 0, 0, 0};
    double x0[LHQ_NL_NX] = {0};
    x0[LHQ_NL_V] = 500.0;
    x0[LHQ_NL_ALPHA] = 0.05;
    x0[LHQ_NL_BETA] = 0.02;
    x0[LHQ_NL_P] = 0.3;
    x0[LHQ_NL_Q] = 0.2;
    x0[LHQ_NL_R] = 1.0;
    const int ns = 1000;
    double *o = run(&m, &u, x0, 0.1, ns);
    double h0[3], H0[3];
    ang_mom(ac, x0[LHQ_NL_P], x0[LHQ_NL_Q], x0[LHQ_NL_R], h0);
    body_to_ned(0, 0, 0, h0, H0);
    const double T0 = 0.5 * (x0[LHQ_NL_P] * h0[0] + x0[LHQ_NL_Q] * h0[1] + x0[LHQ_NL_R] * h0[2]);
    const double hm0 = sqrt(h0[0] * h0[0] + h0[1] * h0[1] + h0[2] * h0[2]);
    double worst_T = 0, worst_h = 0, worst_H = 0, worst_V = 0, max_th = 0;
    for (int k = 0; k <= ns; k++) {
        const double *x = o + (size_t)k * LHQ_NLSIM_NCOL + LHQ_NLSIM_X0;
        double h[3], H[3];
        ang_mom(ac, x[LHQ_NL_P], x[LHQ_NL_Q], x[LHQ_NL_R], h);
        body_to_ned(x[LHQ_NL_PHI], x[LHQ_NL_THETA], x[LHQ_NL_PSI], h, H);
        double T = 0.5 * (x[LHQ_NL_P] * h[0] + x[LHQ_NL_Q] * h[1] + x[LHQ_NL_R] * h[2]);
        double hm = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        worst_T = fmax(worst_T, fabs(T - T0) / T0);
        worst_h = fmax(worst_h, fabs(hm - hm0) / hm0);
        for (int i = 0; i < 3; i++)
            worst_H = fmax(worst_H, fabs(H[i] - H0[i]) / hm0);
        worst_V = fmax(worst_V, fabs(x[LHQ_NL_V] - 500.0) / 500.0);
        max_th = fmax(max_th, fabs(x[LHQ_NL_THETA]));
    }
    printf("  tumbling 100 s: |dT|/T %.2e, |d|H||/|H| %.2e, |dH_earth|/|H| %.2e, |dV|/V %.2e, "
           "max |theta| %.1f deg\n", worst_T, worst_h, worst_H, worst_V, max_th / LHQ_DEG);
    assert_true(worst_T < 1e-9);
    assert_true(worst_h < 1e-9);
    assert_true(worst_H < 1e-9);
    assert_true(worst_V < 1e-9);
    free(o);
    free(ac);
}

/* Gravity only: the body keeps its attitude (no moments, no rates) and the
 * centre of gravity follows x = V0 t, h = h0 - g t^2 / 2; in body axes
 * w = g t, so alpha = atan(g t / V0). */
static void test_free_fall(void **state)
{
    (void)state;
    lhq_aircraft *ac = load("twin-english.yaml");
    lhq_nl_model m = {ac, LHQ_TABLES_FILE, ac->alpha0, 1, 0};
    lhq_nl_controls u = {0, 0, 0, 0};
    double x0[LHQ_NL_NX] = {0};
    x0[LHQ_NL_V] = 500.0;
    x0[LHQ_NL_H] = 20000.0;
    const int ns = 100;
    double *o = run(&m, &u, x0, 0.1, ns);
    const double g = ac->g;
    double worst = 0;
    for (int k = 0; k <= ns; k++) {
        const double *x = o + (size_t)k * LHQ_NLSIM_NCOL + LHQ_NLSIM_X0;
        double t = 0.1 * k;
        double want_h = 20000.0 - 0.5 * g * t * t, want_x = 500.0 * t;
        double want_a = atan2(g * t, 500.0), want_V = hypot(500.0, g * t);
        worst = fmax(worst, fabs(x[LHQ_NL_H] - want_h) / 20000.0);
        worst = fmax(worst, fabs(x[LHQ_NL_XN] - want_x) / (want_x + 1.0));
        worst = fmax(worst, fabs(x[LHQ_NL_ALPHA] - want_a));
        worst = fmax(worst, fabs(x[LHQ_NL_V] - want_V) / want_V);
        worst = fmax(worst, fabs(x[LHQ_NL_YE]) + fabs(x[LHQ_NL_THETA]) + fabs(x[LHQ_NL_PHI]));
    }
    printf("  free fall 10 s: worst relative error %.2e\n", worst);
    assert_true(worst < 1e-10);
    free(o);
    free(ac);
}

/* Largest element difference of two models, relative to the element or, for
 * an element below 1e-4 of the largest of its row (analytically zero ones,
 * where the differences are rounding), to that 1e-4. */
static double compare(const lhq_ss *a, const lhq_ss *b, const char *what, int verbose)
{
    double worst = 0;
    for (int i = 0; i < a->nx; i++) {
        double rowmax = 0;
        for (int j = 0; j < a->nx; j++)
            rowmax = fmax(rowmax, fabs(LHQ_A(a, i, j)));
        for (int j = 0; j < a->nx + a->nu; j++) {
            double x = j < a->nx ? LHQ_A(a, i, j) : LHQ_B(a, i, j - a->nx);
            double y = j < a->nx ? LHQ_A(b, i, j) : LHQ_B(b, i, j - b->nx);
            double rel = fabs(x - y) / fmax(fabs(x), 1e-4 * rowmax);
            if (verbose && rel > 1e-6)
                printf("    %s %s(%d,%d): analytic %.9g numerical %.9g (%.2e)\n", what,
                       j < a->nx ? "A" : "B", i + 1, j < a->nx ? j + 1 : j - a->nx + 1, x, y,
                       rel);
            worst = fmax(worst, rel);
        }
    }
    return worst;
}

/* For a file of scalar derivatives the numerical linearization of the
 * non-linear model at its trim is the analytic model (default profile) at
 * that point, to 1e-6 relative on every element of A and B. */
static void test_linearize_scalar(void **state)
{
    (void)state;
    lhq_aircraft *ac = load("twin-english.yaml");
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_trim *lt = malloc(sizeof *lt);
    lhq_ss *an = malloc(sizeof *an), *nu = malloc(sizeof *nu);
    for (int n = 1; n <= 3; n++) {
        lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, n};
        lhq_error e;
        if (lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_FILE, t, &e))
            fail_msg("%s", e.msg);
        if (lhq_nltrim_as_trim(ac, t, LHQ_TABLES_FILE, lt, &e) ||
            lhq_linearize(ac, lt, LHQ_COMPAT_NONE, an, &e))
            fail_msg("%s", e.msg);
        lhq_nl_model m = {ac, LHQ_TABLES_FILE, t->alpha, 0, 0};
        if (lhq_nl_linearize(&m, t, nu, &e))
            fail_msg("%s", e.msg);
        double w = compare(an, nu, "scalar", 1);
        printf("  scalar-derivative aircraft, n = %d: largest relative difference %.2e\n", n, w);
        assert_true(w < 1e-6);
    }
    free(t);
    free(lt);
    free(an);
    free(nu);
    free(ac);
}

/* The same with the linear part of a flight control system: the A-7D's
 * network on a copy of the A-7D whose derivatives are constants
 * (tests/data/a7d-scalar.yaml), analytic (lhq_linearize, lhq_accel_rows_at)
 * against numerical (lhq_nl_linearize, lhq_nl_accel_rows), each closed with
 * lhq_fcs_assemble: the 17-state models agree to 1e-6. */
static void test_linearize_scalar_fcs(void **state)
{
    (void)state;
    lhq_aircraft *ac = load("a7d-scalar.yaml");
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_trim *lt = malloc(sizeof *lt);
    lhq_ss *b1 = malloc(sizeof *b1), *b2 = malloc(sizeof *b2);
    lhq_ss *m1 = malloc(sizeof *m1), *m2 = malloc(sizeof *m2);
    lhq_fcs_work *wk = malloc(sizeof *wk);
    static const char *const cfgs[2] = {"mechanical", "full"};
    for (int n = 1; n <= 3; n++)
        for (int k = 0; k < 2; k++) {
            lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, n};
            lhq_error e;
            int cfg = lhq_fcs_config_index(&ac->fcs, cfgs[k]);
            lhq_accel_rows a1, a2;
            lhq_nl_model m = {ac, LHQ_TABLES_FILE, 0.0, 0, 0};
            if (lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_FILE, t, &e) ||
                lhq_nltrim_as_trim(ac, t, LHQ_TABLES_FILE, lt, &e) ||
                lhq_linearize(ac, lt, LHQ_COMPAT_NONE, b1, &e))
                fail_msg("%s", e.msg);
            lhq_accel_rows_at(ac, lt, &a1);
            m.alpha_ref = t->alpha;
            if (lhq_nl_linearize(&m, t, b2, &e) || lhq_nl_accel_rows(&m, t, &a2, &e) ||
                lhq_fcs_assemble(ac, lt, b1, &a1, cfg, LHQ_COMPAT_NONE, wk, m1, NULL, &e) ||
                lhq_fcs_assemble(ac, lt, b2, &a2, cfg, LHQ_COMPAT_NONE, wk, m2, NULL, &e))
                fail_msg("%s", e.msg);
            double w = compare(m1, m2, cfgs[k], 1);
            printf("  scalar-derivative A-7D with the %s control system, n = %d: %d states, "
                   "largest relative difference %.2e\n", cfgs[k], n, m1->nx, w);
            assert_true(w < 1e-6);
        }
    free(t);
    free(lt);
    free(b1);
    free(b2);
    free(m1);
    free(m2);
    free(wk);
    free(ac);
}

/* A trim that cannot be found says which residuals are left and how large;
 * one beyond a surface's travel names the unknown and the limit. */
static void test_trim_failures(void **state)
{
    (void)state;
    lhq_aircraft *ac = load("twin-english.yaml");
    lhq_error e;
    lhq_nltrim t;
    lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, 2.0};
    /* an elevator with no effect: lift and pitching moment cannot both balance */
    lhq_table_const(&ac->deriv[LHQ_CL_DE], 0.0);
    lhq_table_const(&ac->deriv[LHQ_CM_DE], 0.0);
    lhq_table_const(&ac->deriv[LHQ_CD_DE], 0.0);
    assert_int_equal(lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_FILE, &t, &e),
                     LHQ_ENOCONV);
    printf("  %s\n", e.msg);
    assert_non_null(strstr(e.msg, "residuals left:"));
    assert_true(strstr(e.msg, "alphadot V/g") || strstr(e.msg, "qdot"));
    assert_non_null(strstr(e.msg, "delta_e"));
    free(ac);
    /* the A-7D at 3 g with an elevator of +-5 deg travel */
    ac = load(NULL);
    ac->limits.lo[0] = -5.0 * LHQ_DEG;
    ac->limits.hi[0] = 5.0 * LHQ_DEG;
    sp.value = 3.0;
    assert_int_equal(lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, &t, &e),
                     LHQ_ERANGE);
    printf("  %s\n", e.msg);
    /* The message names the elevator the turn needs.  Reference: the same
     * trim with the file's own travel (-26.5 to 6.75 deg, Table E1), solved
     * independently here, printed to the message's 2 decimals (half a unit:
     * 0.005 deg); and the seed's Table 2-4 3 g elevator, -7.608 deg, within
     * the 2 % by which the non-linear trim may differ from the seed's linear
     * one (docs/validation.md; at 3 g the thrust component D23 leaves out). */
    const char *at = strstr(e.msg, "delta_e = ");
    assert_non_null(at);
    char *end;
    double de_msg = strtod(at + strlen("delta_e = "), &end);
    assert_non_null(strstr(end, " deg, beyond its travel -5 to 5 deg"));
    {
        lhq_aircraft *wide = load(NULL);
        lhq_nltrim tw;
        if (lhq_nltrim_solve(wide, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, &tw, &e))
            fail_msg("%s", e.msg);
        check_close("delta_e named by the message against the trim with the full travel",
                    de_msg, tw.u.de / LHQ_DEG, 0.005 + 1e-9);
        assert_true(ref_num(NULL, "/table_2_4/rows/4/n_stab") == 3.0);
        double seed_de = ref_num(NULL, "/table_2_4/rows/4/delta_e_deg/value");
        check_close("delta_e against Table 2-4 at 3 g", de_msg, seed_de, 0.02 * fabs(seed_de));
        free(wide);
    }
    /* n below 1 and a bank of 90 deg are the linear trim's errors */
    sp.value = 0.5;
    assert_int_equal(lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, &t, &e),
                     LHQ_ERANGE);
    assert_non_null(strstr(e.msg, "below 1"));
    free(ac);
}

/* The A-7D non-linear trim against the linear trim (default profile). */
static void test_trim_a7d(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    for (int n = 1; n <= 3; n++) {
        lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, n};
        lhq_error e;
        lhq_nltrim t;
        lhq_trim lt;
        if (lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, &t, &e))
            fail_msg("%s", e.msg);
        assert_int_equal(lhq_trim_solve(ac, &sp, LHQ_COMPAT_NONE, &lt, &e), LHQ_OK);
        const char *nm[] = {"alpha", "phi", "theta", "beta", "delta_e", "delta_r", "delta_a",
                            "p", "q", "r"};
        double a[] = {t.alpha, t.phi, t.theta, t.beta, t.u.de, t.u.dr, t.u.da, t.p, t.q, t.r};
        double b[] = {lt.alpha, lt.phi, lt.theta, lt.beta, lt.de, lt.dr, lt.da, lt.p, lt.q, lt.r};
        /* The seed's trim (eqs D23-D24) balances lift against n W alone; the
         * non-linear trim also carries the thrust's component T sin(alpha)
         * normal to the flight path.  Moved into D24 it predicts alpha and
         * delta_e; theta follows from zero flight-path angle, which with the
         * trim sideslip (the linear trim's kinematics take beta = 0) is
         * tan(theta) = (sin b sin phi + sin a cos b cos phi)/(cos a cos b). */
        const double *c = lt.coeffs.c, qS = ac->qbar * ac->S;
        const double CW = ac->weight / qS, qh = t.q * ac->cbar / (2.0 * ac->V);
        double r1 = -c[LHQ_CM_Q] * qh;
        double r2 = (n - 1.0) * CW - c[LHQ_CL_Q] * qh - t.u.thrust * sin(t.alpha) / qS;
        double det = c[LHQ_CM_ALPHA] * c[LHQ_CL_DE] - c[LHQ_CM_DE] * c[LHQ_CL_ALPHA];
        double pa = ac->alpha0 + (r1 * c[LHQ_CL_DE] - c[LHQ_CM_DE] * r2) / det;
        double pde = ac->de0 + (c[LHQ_CM_ALPHA] * r2 - c[LHQ_CL_ALPHA] * r1) / det;
        double pth = atan2(sin(t.beta) * sin(t.phi) + sin(pa) * cos(t.beta) * cos(t.phi),
                           cos(pa) * cos(t.beta));
        printf("  n = %d: thrust %.1f lb, %d iterations\n", n, t.u.thrust, t.iterations);
        for (int i = 0; i < 10; i++) {
            double tol = fmax(0.02 * fabs(b[i]), 0.05 * LHQ_DEG);
            int within = fabs(a[i] - b[i]) <= tol;
            printf("    %-8s non-linear %9.4f  linear %9.4f deg%s  %s\n", nm[i], a[i] / LHQ_DEG,
                   b[i] / LHQ_DEG, i >= 7 ? "/s" : "  ", within ? "within 2 % or 0.05 deg" :
                   "beyond: D23 has L = n W (no thrust term), theta has beta = 0");
            if (!within) {
                /* only the longitudinal attitude may differ, and the thrust term explains it */
                assert_true(i == 0 || i == 2 || i == 4);
            }
        }
        printf("    with T sin(alpha) in D24: alpha %.4f, delta_e %.4f, theta %.4f deg\n",
               pa / LHQ_DEG, pde / LHQ_DEG, pth / LHQ_DEG);
        check_close("alpha: D24 with thrust vs non-linear", pa, t.alpha, 0.005 * LHQ_DEG);
        check_close("delta_e: D24 with thrust vs non-linear", pde, t.u.de, 0.005 * LHQ_DEG);
        check_close("theta: D24 with thrust vs non-linear", pth, t.theta, 0.005 * LHQ_DEG);
        /* the trim is a steady level turn of the non-linear model */
        for (int i = 0; i < LHQ_NLTRIM_NU; i++)
            assert_true(fabs(t.residual[i]) < 1e-10);
        check_close("coordinated: a_y", t.a_y, 0.0, 1e-9);
    }
    free(ac);
}

/* The A-7D copy whose tables are frozen at the trim alpha: every derivative a
 * constant, CD a short table of slope CD_alpha through its trim value. */
static void freeze_tables(lhq_aircraft *ac, double alpha)
{
    lhq_error e;
    lhq_coeffs c;
    ac->extrapolate = 1;
    double cd;
    assert_int_equal(lhq_aero_cd(ac, alpha, LHQ_TABLES_CLAMP, &cd, &e), LHQ_OK);
    for (int id = 0; id < LHQ_DERIV_COUNT; id++) {
        lhq_table *t = &ac->deriv[id];
        double a = t->n > 1 ? fmin(fmax(alpha, t->x[0]), t->x[t->n - 1]) : alpha;
        assert_int_equal(lhq_table_eval(t, a, 1, &c.c[id]), LHQ_OK);
    }
    for (int id = 0; id < LHQ_DERIV_COUNT; id++)
        if (id != LHQ_CD)
            lhq_table_const(&ac->deriv[id], c.c[id]);
    lhq_table *t = &ac->deriv[LHQ_CD];
    t->n = 2;
    t->x[0] = alpha - LHQ_DEG;
    t->x[1] = alpha + LHQ_DEG;
    t->y[0] = cd - c.c[LHQ_CD_ALPHA] * LHQ_DEG;
    t->y[1] = cd + c.c[LHQ_CD_ALPHA] * LHQ_DEG;
}

/* With alpha tables the numerical and analytic models differ only in the
 * alpha column: the seed's linearization (eqs B75-B81) takes the derivatives
 * as constants, so it drops d(C_k)/d(alpha) times the trim value of the
 * variable C_k multiplies (beta_e, p_e, r_e, delta_r_e, delta_a_e in a turn),
 * and the CD table's own slope where the file's CD_alpha differs from it.
 * Freezing the tables at the trim alpha removes the whole difference. */
static void test_linearize_a7d(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_trim *lt = malloc(sizeof *lt);
    lhq_ss *an = malloc(sizeof *an), *nu = malloc(sizeof *nu);
    for (int n = 1; n <= 3; n++) {
        lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, n};
        lhq_error e;
        if (lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, t, &e))
            fail_msg("%s", e.msg);
        if (lhq_nltrim_as_trim(ac, t, LHQ_TABLES_CLAMP, lt, &e) ||
            lhq_linearize(ac, lt, LHQ_COMPAT_NONE, an, &e))
            fail_msg("%s", e.msg);
        lhq_nl_model m = {ac, LHQ_TABLES_CLAMP, t->alpha, 0, 0};
        if (lhq_nl_linearize(&m, t, nu, &e))
            fail_msg("%s", e.msg);
        printf("  A-7D, n = %d, numerical vs analytic beyond 1e-6 (all in the alpha column):\n", n);
        double wa = compare(an, nu, "a7d", 1);
        /* Wings level (1 g) the trim beta, p, r, delta_r, delta_a are zero, so
         * the dropped d(C_k)/d(alpha) x (trim value) terms vanish identically
         * and the two models agree to the linearization's 1e-6; in the turn
         * they do not (docs/validation.md: dpdot/dalpha 0.42 at 2 g, 0.88 1/s^2
         * at 3 g, zero in the analytic model). */
        if (n == 1)
            assert_true(wa < 1e-6);
        else {
            assert_true(wa > 1e-2);
            assert_true(LHQ_A(an, LHQ_X_P, LHQ_X_ALPHA) == 0.0);
            assert_true(fabs(LHQ_A(nu, LHQ_X_P, LHQ_X_ALPHA)) > 0.1);
        }
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 11; j++)
                if (j != LHQ_X_ALPHA) {
                    double x = j < 8 ? LHQ_A(an, i, j) : LHQ_B(an, i, j - 8);
                    double y = j < 8 ? LHQ_A(nu, i, j) : LHQ_B(nu, i, j - 8);
                    double rowmax = 0;
                    for (int k = 0; k < 8; k++)
                        rowmax = fmax(rowmax, fabs(LHQ_A(an, i, k)));
                    assert_true(fabs(x - y) <= 1e-6 * fmax(fabs(x), 1e-4 * rowmax));
                }
        /* the same with the tables frozen at the trim alpha */
        lhq_aircraft *fz = malloc(sizeof *fz);
        memcpy(fz, ac, sizeof *fz);
        freeze_tables(fz, t->alpha);
        lhq_nl_model mf = {fz, LHQ_TABLES_CLAMP, t->alpha, 0, 0};
        if (lhq_nltrim_as_trim(fz, t, LHQ_TABLES_CLAMP, lt, &e) ||
            lhq_linearize(fz, lt, LHQ_COMPAT_NONE, an, &e) || lhq_nl_linearize(&mf, t, nu, &e))
            fail_msg("%s", e.msg);
        double w = compare(an, nu, "frozen", 1);
        printf("  A-7D, n = %d, tables frozen at the trim alpha: largest relative difference "
               "%.2e\n", n, w);
        assert_true(w < 1e-6);
        free(fz);
    }
    free(t);
    free(lt);
    free(an);
    free(nu);
    free(ac);
}

/* The numerical Jacobian of the non-linear loop (aircraft + control system
 * with its limiters, spring and switch acting) at the trim, against the
 * linear assembly of lhq_fcs_assemble around the numerical aircraft model:
 * the linear model is the network with every non-linear element at its
 * small-signal gain. */
static lhq_status loop_models(const lhq_aircraft *ac, double n, int cfg, lhq_nltrim *t,
                              lhq_nlfcs *fc, lhq_ss *num, lhq_ss *lin, lhq_fcs_work *work,
                              lhq_error *e)
{
    lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, n};
    lhq_status st;
    if ((st = lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, t, e)))
        return st;
    lhq_nl_model m = {ac, LHQ_TABLES_CLAMP, t->alpha, 0, 0};
    if ((st = lhq_nlfcs_init(&m, t, cfg, fc, e)))
        return st;
    lhq_ss basic;
    lhq_accel_rows acc;
    if ((st = lhq_nl_linearize(&m, t, &basic, e)) || (st = lhq_nl_accel_rows(&m, t, &acc, e)) ||
        (st = lhq_fcs_assemble(ac, &fc->trim, &basic, &acc, cfg, LHQ_COMPAT_NONE, work, lin,
                               NULL, e)))
        return st;
    /* central differences of the loop over the 8 aircraft and nxi control states and the
     * pilot inputs */
    const int nxi = fc->nxi, nx = LHQ_NX_AIRCRAFT + nxi, nu = fc->nu;
    const double h0 = cbrt(2.220446049250313e-16);
    double y0[LHQ_NL_NX + LHQ_MAX_X] = {0}, u0[LHQ_FCS_MAX_INPUTS] = {0};
    lhq_nltrim_state(ac, t, y0);
    *num = *lin;
    for (int j = 0; j < nx + nu; j++) {
        double yp[LHQ_NL_NX + LHQ_MAX_X], ym[LHQ_NL_NX + LHQ_MAX_X];
        double up[LHQ_FCS_MAX_INPUTS], um[LHQ_FCS_MAX_INPUTS];
        memcpy(yp, y0, sizeof yp);
        memcpy(ym, y0, sizeof ym);
        memcpy(up, u0, sizeof up);
        memcpy(um, u0, sizeof um);
        int jy = j < LHQ_NX_AIRCRAFT ? j : LHQ_NL_NX + (j - LHQ_NX_AIRCRAFT);
        double h;
        if (j < nx) {
            h = h0 * fmax(fabs(y0[jy]), j == LHQ_X_V ? ac->V : 1.0);
            yp[jy] += h;
            ym[jy] -= h;
        } else {
            h = h0;
            up[j - nx] += h;
            um[j - nx] -= h;
        }
        double fp[LHQ_NL_NX + LHQ_MAX_X], fm[LHQ_NL_NX + LHQ_MAX_X], app[3];
        if ((st = lhq_nlfcs_derivs(fc, yp, up, NULL, fp, NULL, app, NULL, e)) ||
            (st = lhq_nlfcs_derivs(fc, ym, um, NULL, fm, NULL, app, NULL, e)))
            return st;
        for (int i = 0; i < nx; i++) {
            int iy = i < LHQ_NX_AIRCRAFT ? i : LHQ_NL_NX + (i - LHQ_NX_AIRCRAFT);
            double d = (fp[iy] - fm[iy]) / (2.0 * h);
            if (j < nx)
                num->A[i * nx + j] = d;
            else
                num->B[i * nu + (j - nx)] = d;
        }
    }
    return LHQ_OK;
}

static void test_fcs_small_signal(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_nlfcs *fc = malloc(sizeof *fc);
    lhq_ss *num = malloc(sizeof *num), *lin = malloc(sizeof *lin);
    lhq_fcs_work *work = malloc(sizeof *work);
    static const char *const cfgs[3] = {"mechanical", "yaw-stab", "full"};
    for (int n = 1; n <= 3; n++)
        for (int k = 0; k < 3; k++) {
            lhq_error e;
            int cfg = lhq_fcs_config_index(&ac->fcs, cfgs[k]);
            assert_true(cfg >= 0);
            if (loop_models(ac, n, cfg, t, fc, num, lin, work, &e))
                fail_msg("%s", e.msg);
            double w = compare(lin, num, cfgs[k], 1);
            printf("  non-linear loop vs linear assembly, %s, n = %d: largest relative "
                   "difference %.2e\n", cfgs[k], n, w);
            assert_true(w < 1e-6);
        }
    free(t);
    free(fc);
    free(num);
    free(lin);
    free(work);
    free(ac);
}

/* Doublets of decreasing size: the non-linear response approaches the linear
 * one, the difference over the amplitude falling in proportion to the
 * amplitude (full augmentation, 2 g; pitch doublet on the stick, rudder
 * doublet on the pedals below the a_y switch's threshold).  The A-7D's tables
 * have a breakpoint at 7.47 deg, 0.06 deg above the non-linear 2 g trim: a
 * pitch doublet of 0.4 lb already crosses it (the slopes change there, and the
 * difference stops scaling), so the pitch amplitudes stay below 0.1 lb. */
static void test_fcs_doublets_converge(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_nlfcs *fc = malloc(sizeof *fc);
    lhq_ss *num = malloc(sizeof *num), *lin = malloc(sizeof *lin);
    lhq_fcs_work *work = malloc(sizeof *work);
    lhq_expm_work *ew = malloc(sizeof *ew);
    const int cfg = lhq_fcs_config_index(&ac->fcs, "full");
    lhq_error e;
    if (loop_models(ac, 2.0, cfg, t, fc, num, lin, work, &e))
        fail_msg("%s", e.msg);
    const double dt = 0.02;
    const int ns = 300;
    double *rows = malloc(sizeof(double) * (ns + 1) * LHQ_NLSIM_NCOL);
    double *xs = malloc(sizeof(double) * (ns + 1) * LHQ_MAX_X);
    static const int st8[6] = {LHQ_X_ALPHA, LHQ_X_Q, LHQ_X_BETA, LHQ_X_P, LHQ_X_R, LHQ_X_PHI};
    const char *what[2] = {"pitch doublet (delta_ep)", "rudder doublet (delta_rp)"};
    const double amp0[2] = {0.1, 4.0};
    for (int d = 0; d < 2; d++) {
        double errs[3];
        for (int a = 0; a < 3; a++) {
            double A = amp0[d] * pow(0.1, a);
            lhq_excitation ex = {LHQ_EXC_DOUBLET, d == 0 ? 0 : 1, A, 2.5, NULL, 0};
            lhq_nlsim_spec sp;
            memset(&sp, 0, sizeof sp);
            sp.model = (lhq_nl_model){ac, LHQ_TABLES_CLAMP, t->alpha, 0, 0};
            sp.u0 = t->u;
            sp.exc = &ex;
            sp.dt = dt;
            sp.nsteps = ns;
            sp.fcs = fc;
            sp.eps_rel = 1e-12;
            sp.eps_abs = 1e-15;
            double x0[LHQ_NL_NX];
            lhq_nltrim_state(ac, t, x0);
            lhq_nlsim_stats stt;
            if (lhq_nlsim_run(&sp, x0, rows, &stt, &e) ||
                lhq_sim_run(lin, &ex, NULL, dt, ns, NULL, 0, xs, NULL, ew, &e))
                fail_msg("%s", e.msg);
            double worst = 0;
            for (int i = 0; i < 6; i++) {
                double peak = 0, diff = 0;
                for (int k = 0; k <= ns; k++) {
                    double xl = xs[(size_t)k * lin->nx + st8[i]];
                    double xn = rows[(size_t)k * LHQ_NLSIM_NCOL + LHQ_NLSIM_X0 + st8[i]] -
                                x0[st8[i]];
                    peak = fmax(peak, fabs(xl));
                    diff = fmax(diff, fabs(xn - xl));
                }
                worst = fmax(worst, diff / peak);
                if (getenv("LHQ_DEBUG"))
                    printf("    state %d: peak %.3e diff %.3e\n", st8[i], peak, diff);
            }
            errs[a] = worst;
            printf("  %s %.3g lb: largest difference / peak of the linear response %.3e\n",
                   what[d], A, worst);
        }
        /* proportional to the amplitude: each tenth of the input, a tenth of the error */
        for (int a = 0; a < 2; a++) {
            double ratio = errs[a] / errs[a + 1];
            assert_true(ratio > 5.0 && ratio < 20.0);
        }
    }
    free(rows);
    free(xs);
    free(ew);
    free(t);
    free(fc);
    free(num);
    free(lin);
    free(work);
    free(ac);
}

/* Limits: a full roll command on the mechanical aircraft drives the aileron
 * into the 16 deg travel of the mechanical path, on the fully augmented one
 * the rudder into its 6 deg; no sample exceeds a limit, and the limit is
 * reached exactly (the mode change is located, not smeared). */
static void test_fcs_limits(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_nlfcs *fc = malloc(sizeof *fc);
    const double dt = 0.01;
    const int ns = 300;
    double *rows = malloc(sizeof(double) * (ns + 1) * LHQ_NLSIM_NCOL);
    static const char *const cfgs[2] = {"mechanical", "full"};
    const double nn[2] = {1.0, 3.0};
    for (int c = 0; c < 2; c++) {
        lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, nn[c]};
        lhq_error e;
        if (lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, t, &e))
            fail_msg("%s", e.msg);
        lhq_nl_model m = {ac, LHQ_TABLES_CLAMP, t->alpha, 0, 0};
        if (lhq_nlfcs_init(&m, t, lhq_fcs_config_index(&ac->fcs, cfgs[c]), fc, &e))
            fail_msg("%s", e.msg);
        lhq_excitation ex = {LHQ_EXC_STEP, 2, -40.0, 0.0, NULL, 0};
        lhq_nlsim_spec s;
        memset(&s, 0, sizeof s);
        s.model = m;
        s.u0 = t->u;
        s.exc = &ex;
        s.dt = dt;
        s.nsteps = ns;
        s.release_at = 1.5;
        s.fcs = fc;
        double x0[LHQ_NL_NX];
        lhq_nltrim_state(ac, t, x0);
        lhq_nlsim_stats st;
        if (lhq_nlsim_run(&s, x0, rows, &st, &e))
            fail_msg("%s", e.msg);
        const double lim_a = c == 0 ? 16.0 * LHQ_DEG : ac->limits.hi[2];
        int at_a = 0, at_r = 0;
        for (int k = 0; k <= ns; k++) {
            const double *r = rows + (size_t)k * LHQ_NLSIM_NCOL;
            for (int j = 0; j < 3; j++) {
                assert_true(r[LHQ_NLSIM_DE + j] >= ac->limits.lo[j]);
                assert_true(r[LHQ_NLSIM_DE + j] <= ac->limits.hi[j]);
            }
            assert_true(fabs(r[LHQ_NLSIM_DA]) <= lim_a * (1 + 1e-14));
            at_a += fabs(fabs(r[LHQ_NLSIM_DA]) - lim_a) < 1e-12;
            at_r += fabs(fabs(r[LHQ_NLSIM_DR]) - ac->limits.hi[1]) < 1e-12;
        }
        printf("  %s, n = %g, 40 lb step roll: %d samples with the aileron at %.0f deg, %d with "
               "the rudder at 6 deg, %d limit events\n", cfgs[c], nn[c], at_a, lim_a / LHQ_DEG,
               at_r, st.events);
        assert_true(at_a > 10);
        assert_true(st.events >= 2);
        if (c == 1)
            assert_true(at_r > 0);
    }
    free(rows);
    free(t);
    free(fc);
    free(ac);
}

/* lhq_nlsim_each (rows handed over one at a time, issue 9 item 6) against
 * lhq_nlsim_run with the same inputs as a stored table: an input function
 * giving the table's rows yields bit-identical rows and statistics, basic
 * and with the control system in the loop (limits acting), and a callback
 * that stops at sample 50 ends the run there. */
typedef struct {
    const double *tab;
    int nu;
} tab_src;

static void tab_input(void *ctx, int k, double *u)
{
    const tab_src *ts = ctx;
    memcpy(u, ts->tab + (size_t)k * (size_t)ts->nu, sizeof(double) * (size_t)ts->nu);
}

typedef struct {
    const double *rows;
    int calls, mismatches, stop_at;
} row_check;

static int check_row(void *ctx, int k, const double *row)
{
    row_check *c = ctx;
    c->calls++;
    c->mismatches += k != c->calls - 1 ||
                     memcmp(row, c->rows + (size_t)k * LHQ_NLSIM_NCOL,
                            sizeof(double) * LHQ_NLSIM_NCOL) != 0;
    return k == c->stop_at;
}

static void test_nlsim_each(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_nlfcs *fc = malloc(sizeof *fc);
    const int ns = 200, nu = 3;
    double *rows = malloc(sizeof(double) * (ns + 1) * LHQ_NLSIM_NCOL);
    double *tab = calloc((size_t)(ns + 1) * nu, sizeof(double));
    assert_true(t && fc && rows && tab);
    for (int k = 0; k <= ns; k++) /* a doublet on the roll input, beyond the travel */
        tab[(size_t)k * nu + 2] = k < 50 ? -0.6 : k < 100 ? 0.6 : 0.0;
    lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, 3.0};
    lhq_error e;
    if (lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, t, &e))
        fail_msg("%s", e.msg);
    lhq_nl_model m = {ac, LHQ_TABLES_CLAMP, t->alpha, 0, 0};
    for (int c = 0; c < 2; c++) {
        if (c == 1) {
            if (lhq_nlfcs_init(&m, t, lhq_fcs_config_index(&ac->fcs, "full"), fc, &e))
                fail_msg("%s", e.msg);
            for (int k = 0; k <= ns; k++) /* 40 lb on delta_ap */
                tab[(size_t)k * nu + 2] *= 40.0 / 0.6;
        }
        lhq_excitation ex = {LHQ_EXC_TABLE, 0, 0.0, 0.0, tab, ns + 1};
        lhq_nlsim_spec s;
        memset(&s, 0, sizeof s);
        s.model = m;
        s.u0 = t->u;
        s.exc = &ex;
        s.dt = 0.01;
        s.nsteps = ns;
        s.fcs = c ? fc : NULL;
        double x0[LHQ_NL_NX];
        lhq_nltrim_state(ac, t, x0);
        lhq_nlsim_stats st1, st2;
        if (lhq_nlsim_run(&s, x0, rows, &st1, &e))
            fail_msg("%s", e.msg);
        tab_src ts = {tab, nu};
        s.exc = NULL;
        s.input = tab_input;
        s.input_ctx = &ts;
        row_check rc = {rows, 0, 0, -1};
        if (lhq_nlsim_each(&s, x0, check_row, &rc, &st2, &e))
            fail_msg("%s", e.msg);
        assert_int_equal(rc.calls, ns + 1);
        assert_int_equal(rc.mismatches, 0);
        assert_true(st1.evaluations == st2.evaluations && st1.events == st2.events &&
                    st1.alpha_min == st2.alpha_min && st1.alpha_max == st2.alpha_max &&
                    st1.saturated_samples == st2.saturated_samples);
        assert_true(st1.saturated_samples > 0);
        row_check early = {rows, 0, 0, 50};
        if (lhq_nlsim_each(&s, x0, check_row, &early, NULL, &e))
            fail_msg("%s", e.msg);
        assert_int_equal(early.calls, 51);
        assert_int_equal(early.mismatches, 0);
    }
    free(tab);
    free(rows);
    free(t);
    free(fc);
    free(ac);
}

/* The A-7D's non-linear loop of configuration `cfg` at its coordinated trim at
 * n g, and the index of block `name`. */
static void loop_at(const lhq_aircraft *ac, double n, const char *cfg, lhq_nltrim *t,
                    lhq_nlfcs *fc)
{
    lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, n};
    lhq_error e;
    if (lhq_nltrim_solve(ac, &sp, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, t, &e))
        fail_msg("%s", e.msg);
    lhq_nl_model m = {ac, LHQ_TABLES_CLAMP, t->alpha, 0, 0};
    if (lhq_nlfcs_init(&m, t, lhq_fcs_config_index(&ac->fcs, cfg), fc, &e))
        fail_msg("%s", e.msg);
}

static int block_index(const lhq_aircraft *ac, const char *name)
{
    for (int i = 0; i < ac->fcs.nblocks; i++)
        if (!strcmp(ac->fcs.blocks[i].name, name))
            return i;
    fail_msg("no block %s", name);
    return -1;
}

/* The A-7D's feel spring beyond its breakout: with the stick displaced 0.5 in
 * the spring pushes back with 32 x 0.25 + 2.909 x 0.25 = 8.727 lb, not the
 * 16 lb of the first gradient, so d(delta_em2)/dt differs from the linear
 * network's by k (16 - 8.727) = 3.636 in/s; the free mode picks the second
 * gradient. */
static void test_fcs_spring(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_nlfcs *fc = malloc(sizeof *fc);
    lhq_error e;
    loop_at(ac, 1.0, "mechanical", t, fc);
    const int b = block_index(ac, "delta_em2");
    assert_true(ac->fcs.blocks[b].spring);
    const int xi = fc->net[0].xi0[b];
    double y[LHQ_NL_NX + LHQ_MAX_X] = {0}, u[LHQ_FCS_MAX_INPUTS] = {0};
    lhq_nltrim_state(ac, t, y);
    y[LHQ_NL_NX + xi] = 0.5;
    double f1[LHQ_NL_NX + LHQ_MAX_X], f2[LHQ_NL_NX + LHQ_MAX_X], app[3];
    lhq_nlfcs_mode md, fr;
    if (lhq_nlfcs_derivs(fc, y, u, NULL, f1, &md, app, NULL, &e))
        fail_msg("%s", e.msg);
    assert_int_equal(md.s[b], 1);
    fr = md;
    fr.s[b] = 0; /* the first gradient throughout: the linear network */
    if (lhq_nlfcs_derivs(fc, y, u, &fr, f2, NULL, app, NULL, &e))
        fail_msg("%s", e.msg);
    double diff = f1[LHQ_NL_NX + xi] - f2[LHQ_NL_NX + xi];
    printf("  feel spring at 0.5 in: d(delta_em2)/dt %.4f in/s against %.4f linear (%.4f)\n",
           f1[LHQ_NL_NX + xi], f2[LHQ_NL_NX + xi], diff);
    check_close("spring: second gradient beyond the breakout", diff,
                0.5 * (32.0 * 0.5 - (32.0 * 0.25 + 2.909 * 0.25)), 1e-12);
    free(t);
    free(fc);
    free(ac);
}

/* The a_y switch of the full configuration opens while the pedal commands
 * more than .02 rad (20 lb at .001 rad/lb): with sideslip the a_y lag
 * delta_r6 is driven at 10 lb of pedal and not at 25 lb. */
static void test_fcs_ay_switch(void **state)
{
    (void)state;
    lhq_aircraft *ac = load(NULL);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_nlfcs *fc = malloc(sizeof *fc);
    lhq_error e;
    loop_at(ac, 1.0, "full", t, fc);
    assert_int_equal(fc->ncond, 1);
    const int b = block_index(ac, "delta_r6");
    const int xi = fc->net[0].xi0[b];
    double y[LHQ_NL_NX + LHQ_MAX_X] = {0}, u[LHQ_FCS_MAX_INPUTS] = {0};
    lhq_nltrim_state(ac, t, y);
    y[LHQ_NL_BETA] = 2.0 * LHQ_DEG;
    double f[LHQ_NL_NX + LHQ_MAX_X], app[3];
    lhq_nlfcs_mode md;
    const double pedal[3] = {10.0, 19.9, 25.0};
    const int open[3] = {0, 0, 1};
    for (int k = 0; k < 3; k++) {
        u[1] = pedal[k];
        if (lhq_nlfcs_derivs(fc, y, u, NULL, f, &md, app, NULL, &e))
            fail_msg("%s", e.msg);
        printf("  pedal %.1f lb: a_y loop %s, d(delta_r6)/dt %.4g\n", pedal[k],
               md.opened ? "open" : "closed", f[LHQ_NL_NX + xi]);
        assert_int_equal(md.opened != 0, open[k]);
        if (open[k])
            check_close("open a_y loop: delta_r6 not driven", f[LHQ_NL_NX + xi], 0.0, 1e-15);
        else
            assert_true(fabs(f[LHQ_NL_NX + xi]) > 0.1);
    }
    free(t);
    free(fc);
    free(ac);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tumbling_conservation),
        cmocka_unit_test(test_free_fall),
        cmocka_unit_test(test_linearize_scalar),
        cmocka_unit_test(test_linearize_scalar_fcs),
        cmocka_unit_test(test_trim_a7d),
        cmocka_unit_test(test_trim_failures),
        cmocka_unit_test(test_linearize_a7d),
        cmocka_unit_test(test_fcs_small_signal),
        cmocka_unit_test(test_fcs_doublets_converge),
        cmocka_unit_test(test_fcs_limits),
        cmocka_unit_test(test_fcs_spring),
        cmocka_unit_test(test_fcs_ay_switch),
        cmocka_unit_test(test_nlsim_each),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
