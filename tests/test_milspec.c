/* MIL-F-8785C levels: each criterion on hand-made inputs just inside and just
 * outside a boundary, and the seed's Chapter V conclusions for the A-7D
 * (Class IV, Category A). */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* a comfortable Level 1 aircraft; tests move one quantity at a time */
static lhq_hq_inputs good(void)
{
    lhq_hq_inputs in = {.sp_omega_n = 3.0, .sp_zeta = 0.6, .n_alpha = 20.0, .cap = 0.45,
                        .ph_zeta = 0.1, .ph_re = -0.01, .dr_omega_n = 2.0, .dr_zeta = 0.3,
                        .phi_beta = 1.0, .roll_tau = 0.4, .spiral_re = -0.02,
                        .t_bank = {NAN, NAN, NAN, NAN, NAN}, .p_osc_ratio = NAN,
                        .speed_range = -1};
    return in;
}

static int level(const lhq_hq_inputs *in, lhq_ac_class c, lhq_category cat, const char *crit)
{
    lhq_hq_eval ev;
    lhq_error e;
    assert_int_equal(lhq_hq_evaluate(in, c, cat, &ev, &e), LHQ_OK);
    for (int i = 0; i < ev.n; i++)
        if (strcmp(ev.r[i].criterion, crit) == 0)
            return ev.r[i].level;
    fail_msg("no criterion %s", crit);
    return -1;
}

#define EPS 1e-9

static void test_boundaries(void **state)
{
    (void)state;
    lhq_hq_inputs in = good();
    lhq_hq_eval ev;
    lhq_error e;
    assert_int_equal(lhq_hq_evaluate(&in, LHQ_CLASS_IV, LHQ_CAT_A, &ev, &e), LHQ_OK);
    assert_int_equal(ev.overall, 1);
    /* short-period damping, Cat A: 0.35 / 0.25 / 0.15 lower, 1.30 / 2.0 upper */
    in.sp_zeta = 0.35;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_damping"), 1);
    in.sp_zeta = 0.35 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_damping"), 2);
    in.sp_zeta = 0.15 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_damping"), 4);
    in.sp_zeta = 1.30 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_damping"), 2);
    in.sp_zeta = 0.30; /* Cat B Level 1 starts at 0.30 */
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_B, "short_period_damping"), 1);
    in = good();
    /* CAP, Cat A: 0.28..3.6 Level 1, 0.16..10 Level 2 */
    in.cap = 0.28;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_cap"), 1);
    in.cap = 0.28 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_cap"), 2);
    in.cap = 3.6 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_cap"), 2);
    in.cap = 10.0 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_cap"), 3);
    in.cap = 0.16 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_cap"), 4);
    in = good();
    /* omega_sp floor, Cat A: 1.0 / 0.6 */
    in.sp_omega_n = 1.0 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_frequency"), 2);
    in.sp_omega_n = 0.6 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_frequency"), 3);
    in = good();
    /* phugoid: zeta 0.04 / 0; unstable: time to double >= 55 s for Level 3 */
    in.ph_zeta = 0.04;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "phugoid"), 1);
    in.ph_zeta = 0.04 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "phugoid"), 2);
    in.ph_zeta = -0.01;
    in.ph_re = log(2.0) / 55.0 - EPS; /* T2 just over 55 s */
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "phugoid"), 3);
    in.ph_re = log(2.0) / 55.0 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "phugoid"), 4);
    in = good();
    /* dutch roll, Class IV Cat A: zeta 0.19, zeta*omega 0.35, omega 1.0; Level 2: .02, .05, .4 */
    in.dr_zeta = 0.19 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_damping"), 2);
    in.dr_zeta = 0.02 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_damping"), 3);
    in = good();
    in.dr_zeta = 0.35 / in.dr_omega_n - EPS; /* zeta above 0.19, zeta*omega just under .35 */
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_zeta_omega"), 2);
    in.dr_zeta = 0.35 / in.dr_omega_n + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_zeta_omega"), 1);
    /* omega^2 |phi/beta| = 4 * 10 = 40 > 20: Level 1 minimum 0.35 + 0.014 * 20 = 0.63 */
    in.phi_beta = 10.0;
    in.dr_zeta = 0.63 / 2.0 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_zeta_omega"), 2);
    in.dr_zeta = 0.63 / 2.0 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_zeta_omega"), 1);
    in = good();
    in.dr_omega_n = 1.0 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_frequency"), 2);
    in.dr_omega_n = 0.4 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_frequency"), 4);
    assert_int_equal(level(&in, LHQ_CLASS_III, LHQ_CAT_B, "dutch_roll_frequency"), 4);
    in = good();
    /* roll mode: Class IV Cat A 1.0 / 1.4 / 10 s; Class III Cat A 1.4 / 3.0 */
    in.roll_tau = 1.0 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_mode_time_constant"), 2);
    assert_int_equal(level(&in, LHQ_CLASS_III, LHQ_CAT_A, "roll_mode_time_constant"), 1);
    in.roll_tau = 10.0 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_mode_time_constant"), 4);
    in = good();
    /* spiral: time to double 12 / 8 / 4 s (Cat A), 20 s Level 1 in Cat B; stable passes */
    in.spiral_re = log(2.0) / 12.0 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "spiral_time_to_double"), 1);
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_B, "spiral_time_to_double"), 2);
    in.spiral_re = log(2.0) / 4.0 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "spiral_time_to_double"), 4);
    in.spiral_re = -1.0;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "spiral_time_to_double"), 1);
    /* roll-rate oscillation, Cat A: 0.60 / 0.25 */
    in.p_osc_ratio = 0.60;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_rate_oscillation"), 1);
    in.p_osc_ratio = 0.60 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_rate_oscillation"), 2);
    in.p_osc_ratio = 0.25 - EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_rate_oscillation"), 3);
    in = good();
    /* roll performance, Class IV Cat A medium speed: 90 deg in 1.3 / 1.7 / 2.6 s */
    in.speed_range = 2;
    in.t_bank[4] = 1.3;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_performance"), 1);
    in.t_bank[4] = 1.3 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_performance"), 2);
    in.t_bank[4] = 2.6 + EPS;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_performance"), 4);
    in.t_bank[4] = NAN; /* 90 deg not reached in the simulated time */
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_performance"), 4);
    in.speed_range = 3; /* high speed: 50 deg in 1.1 s */
    in.t_bank[2] = 1.1;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_performance"), 1);
    /* a missing mode is reported worse than Level 3 */
    in = good();
    in.dr_omega_n = NAN;
    assert_int_equal(level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "dutch_roll_frequency"), 4);
}

/* Chapter V: with full augmentation the phugoid fails Level 1 at 2 g and 3 g;
 * the dutch roll moves away from the boundaries as n grows; the roll mode is
 * Level 1 at every load factor. */
static void test_seed_conclusions(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p = malloc(sizeof *p);
    load_a7d(ac);
    static const char *const fcs[2] = {"mechanical", "full"};
    double last_margin[2] = {-1, -1};
    for (int g = 1; g <= 3; g++)
        for (int f = 0; f < 2; f++) {
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
            lhq_error e;
            lhq_hqparams h;
            int cfg = lhq_point_config(ac, fcs[f]);
            if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, cfg, p, &e) ||
                lhq_hqparams_compute(ac, p, cfg, &h, &e))
                fail_msg("%s", e.msg);
            const lhq_mode *sp = lhq_modes_find(&p->modal, LHQ_MODE_SHORT_PERIOD);
            const lhq_mode *ph = lhq_modes_find(&p->modal, LHQ_MODE_PHUGOID);
            const lhq_mode *dr = lhq_modes_find(&p->modal, LHQ_MODE_DUTCH_ROLL);
            const lhq_mode *ro = lhq_modes_find(&p->modal, LHQ_MODE_ROLL);
            const lhq_mode *spi = lhq_modes_find(&p->modal, LHQ_MODE_SPIRAL);
            lhq_hq_inputs in = {.sp_omega_n = sp->omega_n, .sp_zeta = sp->zeta,
                                .n_alpha = h.n_alpha, .cap = h.cap, .ph_zeta = ph->zeta,
                                .ph_re = ph->re, .dr_omega_n = dr->omega_n, .dr_zeta = dr->zeta,
                                .phi_beta = h.phi_beta_eigvec, .roll_tau = ro->time_constant,
                                .spiral_re = spi->re, .t_bank = {NAN, NAN, NAN, NAN, NAN},
                                .p_osc_ratio = NAN, .speed_range = -1};
            int lph = level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "phugoid");
            int lro = level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "roll_mode_time_constant");
            int lcap = level(&in, LHQ_CLASS_IV, LHQ_CAT_A, "short_period_cap");
            double margin = dr->zeta * dr->omega_n - 0.35;
            printf("  %d g %-10s phugoid zeta %+.4f -> Level %d; roll tau %.3f s -> Level %d; "
                   "n/alpha %.1f g/rad, CAP %.3f -> Level %d; dutch roll zeta*omega margin %.3f\n",
                   g, fcs[f], ph->zeta, lph, ro->time_constant, lro, h.n_alpha, h.cap, lcap,
                   margin);
            assert_int_equal(lro, 1);
            if (f == 1 && g >= 2 && lph == 1)
                fail_msg("full augmentation, %d g: the phugoid should fail Level 1", g);
            assert_true(margin > last_margin[f]);
            last_margin[f] = margin;
        }
    free(ac);
    free(p);
}

/* The short-period regions of Figure 1 (Category A): CAP 0.28-3.6 with
 * omega >= 1 (Level 1), 0.16-10 with omega >= 0.6 (Level 2), CAP >= 0.16
 * (Level 3); the Level 1 floor meets the lower CAP line at n/alpha 1/0.28 =
 * 3.5714 g/rad, the Level 2 one at 0.36/0.16 = 2.25 (the reference notes'
 * vertices).  Category C's Level 2 floor is recalled (tag M). */
static void test_sp_regions(void **state)
{
    (void)state;
    lhq_sp_region r;
    lhq_error e;
    assert_int_equal(lhq_hq_sp_region(LHQ_CLASS_IV, LHQ_CAT_A, 1, &r, &e), LHQ_OK);
    check_close("Cat A L1 CAP min", r.cap_min, 0.28, 0);
    check_close("Cat A L1 CAP max", r.cap_max, 3.6, 0);
    check_close("Cat A L1 omega floor", r.omega_min, 1.0, 0);
    check_close("L1 vertex n/alpha", r.omega_min * r.omega_min / r.cap_min, 3.5714, 1e-4);
    assert_true(r.confirmed);
    assert_int_equal(lhq_hq_sp_region(LHQ_CLASS_IV, LHQ_CAT_A, 2, &r, &e), LHQ_OK);
    check_close("L2 vertex n/alpha", r.omega_min * r.omega_min / r.cap_min, 2.25, 1e-12);
    check_close("Cat A L2 CAP max", r.cap_max, 10.0, 0);
    assert_int_equal(lhq_hq_sp_region(LHQ_CLASS_IV, LHQ_CAT_A, 3, &r, &e), LHQ_OK);
    check_close("Cat A L3 CAP min", r.cap_min, 0.16, 0);
    assert_true(isnan(r.cap_max) && isnan(r.omega_min));
    assert_int_equal(lhq_hq_sp_region(LHQ_CLASS_IV, LHQ_CAT_C, 2, &r, &e), LHQ_OK);
    assert_false(r.confirmed);
    assert_int_equal(lhq_hq_sp_region(LHQ_CLASS_IV, LHQ_CAT_A, 4, &r, &e), LHQ_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_boundaries),
                                       cmocka_unit_test(test_sp_regions),
                                       cmocka_unit_test(test_seed_conclusions)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
