/* Units, tables, rounding, inertia rotation: checked against analytic
 * results and the seed's stated conversions. */
#include "ref.h"

#include <math.h>
#include <string.h>

static void test_unit_factors(void **state)
{
    (void)state;
    /* definitions: 1 ft = 0.3048 m, 1 lb = 4.4482216152605 N, 1 slug = 14.5939029372 kg */
    check_close("ft per m", lhq_unit_factor(LHQ_UNITS_SI, LHQ_Q_LENGTH), 3.280839895013123, 1e-15);
    check_close("lb per N", lhq_unit_factor(LHQ_UNITS_SI, LHQ_Q_FORCE), 0.2248089430997105, 1e-15);
    check_close("slug per kg", lhq_unit_factor(LHQ_UNITS_SI, LHQ_Q_MASS), 0.06852176585679176,
                1e-16);
    /* 1 kg/m^3 = 0.00194032033 slug/ft^3 (standard table) */
    check_close("slug/ft3 per kg/m3", lhq_unit_factor(LHQ_UNITS_SI, LHQ_Q_DENSITY),
                0.00194032033, 1e-11);
    /* 1 slug ft^2 = 1.35581795 kg m^2 */
    check_close("kg m2 per slug ft2", 1.0 / lhq_unit_factor(LHQ_UNITS_SI, LHQ_Q_INERTIA),
                1.3558179483, 1e-9);
    /* g0 = 9.80665 m/s^2 = 32.174049 ft/s^2 */
    check_close("g0 in ft/s2", 9.80665 * lhq_unit_factor(LHQ_UNITS_SI, LHQ_Q_ACCEL), 32.17404856,
                1e-7);
    assert_true(lhq_unit_factor(LHQ_UNITS_ENGLISH, LHQ_Q_INERTIA) == 1.0);
}

static void test_round_half_up(void **state)
{
    (void)state;
    /* Applesoft INT(X*1E5+.5)/1E5: INT is floor, so halves go up */
    check_close("round 0.000125", lhq_round_half_up(0.000125, 5), 0.00013, 1e-15);
    check_close("round -0.000125", lhq_round_half_up(-0.000125, 5), -0.00012, 1e-15);
    check_close("round -32.17249", lhq_round_half_up(-32.17249, 5), -32.17249, 1e-12);
    check_close("round 4.605614", lhq_round_half_up(4.605614, 5), 4.60561, 1e-12);
}

static void test_table_eval(void **state)
{
    (void)state;
    lhq_table t = {.n = 3, .x = {0.0, 1.0, 3.0}, .y = {1.0, 3.0, 2.0}};
    double y;
    assert_int_equal(lhq_table_eval(&t, 0.5, 0, &y), LHQ_OK);
    check_close("interp 0.5", y, 2.0, 1e-15);
    assert_int_equal(lhq_table_eval(&t, 2.0, 0, &y), LHQ_OK);
    check_close("interp 2.0", y, 2.5, 1e-15);
    assert_int_equal(lhq_table_eval(&t, 3.0, 0, &y), LHQ_OK);
    check_close("end point", y, 2.0, 1e-15);
    assert_int_equal(lhq_table_eval(&t, 3.5, 0, &y), LHQ_ERANGE);
    assert_int_equal(lhq_table_eval(&t, -0.5, 0, &y), LHQ_ERANGE);
    assert_int_equal(lhq_table_eval(&t, 4.0, 1, &y), LHQ_OK);
    check_close("extrapolate 4.0 along the last segment", y, 1.5, 1e-15);
    assert_int_equal(lhq_table_eval(&t, -1.0, 1, &y), LHQ_OK);
    check_close("extrapolate -1.0 along the first segment", y, -1.0, 1e-15);
    /* mean over [0.5, 2]: integral = (2+3)/2*0.5 + (3+2.5)/2*1 = 1.25 + 2.75 = 4; / 1.5 */
    assert_int_equal(lhq_table_mean(&t, 0.5, 2.0, 0, &y), LHQ_OK);
    check_close("mean 0.5..2", y, 4.0 / 1.5, 1e-15);
    assert_int_equal(lhq_table_mean(&t, 2.0, 0.5, 0, &y), LHQ_OK);
    check_close("mean is symmetric in its ends", y, 4.0 / 1.5, 1e-15);
    assert_int_equal(lhq_table_mean(&t, 1.0, 1.0, 0, &y), LHQ_OK);
    check_close("mean of a point", y, 3.0, 1e-15);
    assert_int_equal(lhq_table_mean(&t, 0.0, 3.5, 0, &y), LHQ_ERANGE);
    lhq_table c;
    lhq_table_const(&c, -0.4584);
    assert_int_equal(lhq_table_eval(&c, 1.2, 0, &y), LHQ_OK);
    check_close("constant", y, -0.4584, 0);
}

static void test_inertia_rotation(void **state)
{
    (void)state;
    /* a7d-reading section 1: the exact rotation of Table 2-1's
     * stability-axis inertias at alpha = 4.36 deg */
    const double s[4] = {15365, 69528, 79005, -1664};
    double b[4];
    lhq_inertia_stability_to_body(s, 4.36 * LHQ_DEG, b);
    check_close("Ix body", b[0], 15480.53, 0.01);
    check_close("Iy body", b[1], 69528, 0);
    check_close("Iz body", b[2], 78889.47, 0.01);
    check_close("Ixz body", b[3], 3179.33, 0.01);
    /* invariants of a rotation: trace and determinant of the x-z block */
    check_close("trace", b[0] + b[2], s[0] + s[2], 1e-9);
    check_close("det", b[0] * b[2] - b[3] * b[3], s[0] * s[2] - s[3] * s[3], 1e-3);
    /* rotating back by -alpha recovers the input */
    double back[4];
    lhq_inertia_stability_to_body(b, -4.36 * LHQ_DEG, back);
    for (int i = 0; i < 4; i++)
        check_close("round trip", back[i], s[i], 1e-8);
}

static void test_compat_names(void **state)
{
    (void)state;
    lhq_compat c;
    lhq_error e;
    assert_int_equal(lhq_compat_parse("riemer1984", &c, &e), LHQ_OK);
    assert_int_equal(c, LHQ_COMPAT_RIEMER1984);
    assert_string_equal(lhq_compat_name(c), "riemer1984");
    assert_int_equal(lhq_compat_parse("none", &c, &e), LHQ_OK);
    assert_int_equal(c, LHQ_COMPAT_NONE);
    assert_int_equal(lhq_compat_parse("riemer1984:lr,riemer1984:kinematics", &c, &e), LHQ_OK);
    assert_int_equal(c, LHQ_COMPAT_LR_IN_NDA | LHQ_COMPAT_THETA_ALPHA);
    assert_string_equal(lhq_compat_name(c), "riemer1984:lr,riemer1984:kinematics");
    assert_int_equal(lhq_compat_parse("riemer1984:lr,riemer1984:round,riemer1984:kinematics,"
                                      "riemer1984:sensor,riemer1984:partials", &c, &e), LHQ_OK);
    assert_string_equal(lhq_compat_name(c), "riemer1984");
    assert_int_equal(c, LHQ_COMPAT_RIEMER1984);
    /* every combination has a name that parses back to itself */
    for (lhq_compat m = 0; m < 32; m++) {
        lhq_compat back;
        assert_int_equal(lhq_compat_parse(lhq_compat_name(m), &back, &e), LHQ_OK);
        assert_int_equal(back, m);
    }
    assert_int_equal(lhq_compat_parse("riemer1984,bogus", &c, &e), LHQ_EVALUE);
    assert_non_null(strstr(e.msg, "'bogus'"));
    assert_int_equal(lhq_compat_parse("", &c, &e), LHQ_EVALUE);
    assert_int_equal(lhq_compat_parse("riemer", &c, &e), LHQ_EVALUE);
    assert_non_null(strstr(e.msg, "riemer"));
}

static void test_error_is_one_line(void **state)
{
    (void)state;
    lhq_error e;
    lhq_error_set(&e, LHQ_EVALUE, "a\nb\rc");
    assert_null(strchr(e.msg, '\n'));
    assert_null(strchr(e.msg, '\r'));
    assert_string_equal(lhq_status_name(LHQ_EMISSING), "missing-field");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_unit_factors),     cmocka_unit_test(test_round_half_up),
        cmocka_unit_test(test_table_eval),       cmocka_unit_test(test_inertia_rotation),
        cmocka_unit_test(test_compat_names),     cmocka_unit_test(test_error_is_one_line),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
