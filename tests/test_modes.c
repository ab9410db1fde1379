/* Modal analysis: analytic roots, and the Basic rows of the seed's Table
 * 3-1 under riemer1984, with the default profile's movement printed. */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void test_analytic_roots(void **state)
{
    (void)state;
    /* blocks: [[0 1][-wn^2 -2 zeta wn]] with wn = 2, zeta = 0.3; -0.5; +0.1 */
    lhq_ss *ss = calloc(1, sizeof *ss);
    lhq_modal *m = malloc(sizeof *m);
    ss->nx = 4;
    ss->nu = 1;
    ss->n_aircraft = 0;
    double wn = 2.0, z = 0.3;
    LHQ_A(ss, 0, 1) = 1.0;
    LHQ_A(ss, 1, 0) = -wn * wn;
    LHQ_A(ss, 1, 1) = -2 * z * wn;
    LHQ_A(ss, 2, 2) = -0.5;
    LHQ_A(ss, 3, 3) = 0.1;
    lhq_error e;
    assert_int_equal(lhq_modes_analyze(ss, m, &e), LHQ_OK);
    assert_int_equal(m->nmodes, 3);
    int seen = 0;
    for (int i = 0; i < m->nmodes; i++) {
        const lhq_mode *md = &m->modes[i];
        assert_int_equal(md->kind, LHQ_MODE_OTHER);
        if (md->oscillatory) {
            double wd = wn * sqrt(1 - z * z);
            check_close("re", md->re, -z * wn, 1e-12);
            check_close("im", md->im, wd, 1e-12);
            check_close("omega_n", md->omega_n, wn, 1e-12);
            check_close("zeta", md->zeta, z, 1e-12);
            check_close("period", md->period, 2 * LHQ_PI / wd, 1e-12);
            check_close("t_half", md->t_half, log(2) / (z * wn), 1e-12);
            assert_true(isnan(md->time_constant));
            seen |= 1;
        } else if (md->re < 0) {
            check_close("time constant", md->time_constant, 2.0, 1e-12);
            check_close("t_half", md->t_half, 2 * log(2), 1e-12);
            assert_true(isnan(md->t_double));
            seen |= 2;
        } else {
            check_close("t_double", md->t_double, log(2) / 0.1, 1e-12);
            check_close("time constant (unstable, negative)", md->time_constant, -10.0, 1e-12);
            seen |= 4;
        }
    }
    assert_int_equal(seen, 7);
    /* a non-finite matrix is refused */
    LHQ_A(ss, 0, 0) = NAN;
    assert_int_equal(lhq_modes_analyze(ss, m, &e), LHQ_EVALUE);
    free(ss);
    free(m);
}

static const char *const mode_keys[5] = {"phugoid", "short_period", "dutch_roll", "spiral",
                                         "roll"};
static const lhq_mode_kind mode_kinds[5] = {LHQ_MODE_PHUGOID, LHQ_MODE_SHORT_PERIOD,
                                            LHQ_MODE_DUTCH_ROLL, LHQ_MODE_SPIRAL, LHQ_MODE_ROLL};

/* within 1 % of the reference or half a unit of its last printed digit */
static void check_pub(const char *what, double got, struct fy_node *node, const char *path)
{
    double want = ref_num(node, path);
    double tol = fmax(0.01 * fabs(want), 0.5 * pow(10.0, -ref_decimals(node, path))) + 1e-12;
    check_close(what, got, want, tol);
}

static void test_table_3_1_basic(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p), *d = malloc(sizeof *d);
    load_a7d(ac);
    puts("  Table 3-1 basic: riemer1984 vs seed, and how far the default profile moves");
    for (int g = 1; g <= 3; g++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
        lhq_error e;
        if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, LHQ_FCS_BASIC, p, &e) ||
            lhq_point_run(ac, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, d, &e))
            fail_msg("%s", e.msg);
        for (int k = 0; k < 5; k++) {
            const lhq_mode *md = lhq_modes_find(&p->modal, mode_kinds[k]);
            const lhq_mode *dd = lhq_modes_find(&d->modal, mode_kinds[k]);
            if (!md || !dd)
                fail_msg("%d g: mode %s not named (%s profile)", g, mode_keys[k],
                         md ? "default" : "riemer1984");
            char path[96], w[96];
            snprintf(path, sizeof path, "/table_3_1/modes/%s/basic/%d", mode_keys[k], g - 1);
            struct fy_node *r = ref_at(NULL, path);
            assert_int_equal((int)ref_num(r, "/n"), g);
            double lam_ref = md->oscillatory ? hypot(ref_num(r, "/eig/value/0"),
                                                     ref_num(r, "/eig/value/1"))
                                             : fabs(ref_num(r, "/eig/value"));
            double tol_pct = 0.01 * lam_ref;
            if (md->oscillatory) {
                snprintf(w, sizeof w, "%d g %s real part", g, mode_keys[k]);
                check_close(w, md->re, ref_num(r, "/eig/value/0"),
                            fmax(tol_pct, 0.5 * pow(10, -ref_decimals(r, "/eig/value/0"))));
                snprintf(w, sizeof w, "%d g %s imaginary part", g, mode_keys[k]);
                check_close(w, md->im, ref_num(r, "/eig/value/1"),
                            fmax(tol_pct, 0.5 * pow(10, -ref_decimals(r, "/eig/value/1"))));
                snprintf(w, sizeof w, "%d g %s omega_n", g, mode_keys[k]);
                check_pub(w, md->omega_n, r, "/wn/value");
                snprintf(w, sizeof w, "%d g %s zeta", g, mode_keys[k]);
                check_pub(w, md->zeta, r, "/zeta/value");
                snprintf(w, sizeof w, "%d g %s period", g, mode_keys[k]);
                check_pub(w, md->period, r, "/T/value");
                printf("  %d g %-12s seed %8.4f%+8.4fi  riemer1984 %8.4f%+8.4fi  default "
                       "%8.4f%+8.4fi  moves %5.2f %%\n", g, mode_keys[k],
                       ref_num(r, "/eig/value/0"), ref_num(r, "/eig/value/1"), md->re, md->im,
                       dd->re, dd->im, 100 * hypot(dd->re - md->re, dd->im - md->im) / md->omega_n);
            } else {
                snprintf(w, sizeof w, "%d g %s root", g, mode_keys[k]);
                check_close(w, md->re, ref_num(r, "/eig/value"),
                            fmax(tol_pct, 0.5 * pow(10, -ref_decimals(r, "/eig/value"))));
                printf("  %d g %-12s seed %8.4f          riemer1984 %8.4f          default "
                       "%8.4f          moves %5.2f %%\n", g, mode_keys[k],
                       ref_num(r, "/eig/value"), md->re, dd->re,
                       100 * fabs(dd->re - md->re) / fabs(md->re));
            }
        }
    }
    free(ac);
    free(p);
    free(d);
}

/* Naming on another aircraft: all five modes found and the roll root close
 * to the classical one-degree approximation L'_p (A(6,6)). */
static void test_naming_other_aircraft(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    load_data("twin-english.yaml", ac);
    for (double n = 1.0; n <= 2.01; n += 0.5) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, n};
        lhq_error e;
        if (lhq_point_run(ac, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, &e))
            fail_msg("%s", e.msg);
        for (int k = 0; k < 5; k++)
            if (!lhq_modes_find(&p->modal, mode_kinds[k]))
                fail_msg("n = %g: %s not named", n, mode_keys[k]);
        const lhq_mode *roll = lhq_modes_find(&p->modal, LHQ_MODE_ROLL);
        check_close("roll ~ L'p", roll->re, LHQ_A(&p->model, 5, 5),
                    0.15 * fabs(LHQ_A(&p->model, 5, 5)));
        const lhq_mode *sp = lhq_modes_find(&p->modal, LHQ_MODE_SHORT_PERIOD);
        const lhq_mode *ph = lhq_modes_find(&p->modal, LHQ_MODE_PHUGOID);
        assert_true(sp->omega_n > 5 * ph->omega_n);
    }
    free(ac);
    free(p);
}

/* The profile's elements one at a time, against the seed's Table 3-1 Basic
 * rows (docs/compat.md, include/loadhq/compat.h).  For each element, the
 * profile without it (riemer1984 minus the element) is compared with the
 * published roots (ref_table_3_1_outside: 1 % of |lambda| or half a unit of
 * the last printed digit), and the roots it takes outside the table are
 * asserted: the element is what reproduces them.
 *  - lr (line 4150) touches only B: no basic root moves (identity, 1e-12);
 *  - sensor (eq C38) acts only through the a_y loop: none in the basic
 *    aircraft (identity, 1e-12);
 *  - kinematics and partials vanish wings level (no trim rates, beta_e = 0,
 *    a CD table): at 1 g no root moves (identity, 1e-12);
 *  - round (Table 3-1 came from the printed 5-decimal matrices): the slow
 *    spiral at 2 g (-.0031 printed to 4 decimals: half a unit is 1.6 %, the
 *    unrounded matrices miss by 4 %); at 3 g it moves the spiral by 3 %, but
 *    -.013 is printed to 3 decimals (half a unit 3.8 %), so the table cannot
 *    tell;
 *  - kinematics (theta_e = alpha_e): the phugoid and the spiral at 2 and 3 g;
 *  - partials (eqs B78-B86 as printed): the phugoid and spiral at 2 g, the
 *    spiral at 3 g.
 * With all five every Basic root is within the table (test_table_3_1_basic). */
#define PH (1u << 0)
#define SPL (1u << 3)
static void test_compat_elements(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p), *full = malloc(sizeof *full);
    load_a7d(ac);
    static const struct {
        lhq_compat el;
        unsigned needed[3]; /* roots outside Table 3-1 without the element, 1/2/3 g */
        unsigned no_move;   /* load factors (bit g) where the element moves nothing */
    } cases[] = {
        {LHQ_COMPAT_LR_IN_NDA, {0, 0, 0}, 2 | 4 | 8},
        {LHQ_COMPAT_SENSOR, {0, 0, 0}, 2 | 4 | 8},
        {LHQ_COMPAT_ROUND5, {0, SPL, 0}, 0},
        {LHQ_COMPAT_THETA_ALPHA, {0, PH | SPL, PH | SPL}, 2},
        {LHQ_COMPAT_PARTIALS, {0, PH | SPL, SPL}, 2},
    };
    for (int g = 1; g <= 3; g++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
        lhq_error e;
        if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, LHQ_FCS_BASIC, full, &e))
            fail_msg("%s", e.msg);
        assert_int_equal(ref_table_3_1_outside(&full->modal, "basic", g, LHQ_MODE_SPIRAL), 0);
        for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
            if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984 & ~cases[k].el, LHQ_FCS_BASIC, p, &e))
                fail_msg("%s", e.msg);
            unsigned out = ref_table_3_1_outside(&p->modal, "basic", g, LHQ_MODE_SPIRAL);
            printf("  %d g riemer1984 without %-22s", g, lhq_compat_name(cases[k].el));
            for (int m = 0; m < 5; m++) {
                const lhq_mode *a = lhq_modes_find(&p->modal, mode_kinds[m]);
                const lhq_mode *b = lhq_modes_find(&full->modal, mode_kinds[m]);
                assert_non_null(a);
                assert_non_null(b);
                double mv = hypot(a->re - b->re, a->im - b->im) / b->omega_n;
                printf(" %s %6.2f%%%s", mode_keys[m], 100 * mv, out & (1u << m) ? "*" : "");
                if (cases[k].no_move & (1u << g)) {
                    char w[96];
                    snprintf(w, sizeof w, "%d g %s: %s moves nothing", g, mode_keys[m],
                             lhq_compat_name(cases[k].el));
                    check_close(w, mv, 0.0, 1e-12);
                }
            }
            puts("  (* outside Table 3-1)");
            if (out != cases[k].needed[g - 1])
                fail_msg("%d g, riemer1984 without %s: roots outside Table 3-1 are %#x, expected "
                         "%#x (bits: phugoid, short period, dutch roll, spiral, roll)", g,
                         lhq_compat_name(cases[k].el), out, cases[k].needed[g - 1]);
        }
    }
    free(ac);
    free(p);
    free(full);
}

/* Naming must not depend on where the body axes sit in the airframe: the
 * Boeing 747 of Roskam (tests/data/b747-*.yaml) with its body axes on the
 * 1 g stability axes and 20 deg from them is one physical aircraft, so its
 * roots agree to rounding (independent of naming) and every root must get
 * the same name.  Before the stability-axis participation the 20 deg
 * package named the roll root "other" at 2 and 3 g. */
static void test_naming_axes_invariant(void **state)
{
    (void)state;
    lhq_aircraft *a = malloc(sizeof *a), *b = malloc(sizeof *b);
    lhq_point *pa = malloc(sizeof *pa), *pb = malloc(sizeof *pb);
    load_data("b747-stability.yaml", a);
    load_data("b747-body20.yaml", b);
    for (int g = 1; g <= 3; g++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
        lhq_error e;
        if (lhq_point_run(a, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, pa, &e) ||
            lhq_point_run(b, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, pb, &e))
            fail_msg("%s", e.msg);
        /* the body alpha differs by the rotation, the physics does not */
        check_close("trim alpha - 20 deg", pb->trim.alpha - 20 * LHQ_DEG, pa->trim.alpha, 1e-12);
        for (int k = 0; k < 5; k++)
            if (!lhq_modes_find(&pa->modal, mode_kinds[k]) ||
                !lhq_modes_find(&pb->modal, mode_kinds[k]))
                fail_msg("%d g: %s not named in both packages", g, mode_keys[k]);
        assert_int_equal(pa->modal.nmodes, pb->modal.nmodes);
        for (int i = 0; i < pa->modal.nmodes; i++) {
            const lhq_mode *x = &pa->modal.modes[i], *y = &pb->modal.modes[i];
            if (x->kind != y->kind)
                fail_msg("%d g: root %d is %s in stability axes, %s with the body axes 20 deg "
                         "off", g, i, lhq_mode_name(x->kind), lhq_mode_name(y->kind));
            check_close("eigenvalue, relative", hypot(x->re - y->re, x->im - y->im) / x->omega_n,
                        0.0, 1e-10);
        }
    }
    free(a);
    free(b);
    free(pa);
    free(pb);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_analytic_roots),
        cmocka_unit_test(test_table_3_1_basic),
        cmocka_unit_test(test_naming_other_aircraft),
        cmocka_unit_test(test_compat_elements),
        cmocka_unit_test(test_naming_axes_invariant),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
