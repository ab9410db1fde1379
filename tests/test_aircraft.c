/* The data package: Table 2-1 quantities, derivative tables, inertia axes. */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Replace the first occurrence of `from` (must exist) by `to`. */
static char *replace(const char *text, const char *from, const char *to)
{
    const char *p = strstr(text, from);
    if (!p)
        fail_msg("test setup: '%s' not in the file", from);
    size_t a = (size_t)(p - text), lf = strlen(from), lt = strlen(to), lr = strlen(p + lf);
    char *o = malloc(a + lt + lr + 1);
    memcpy(o, text, a);
    memcpy(o + a, to, lt);
    memcpy(o + a + lt, p + lf, lr + 1);
    return o;
}

static void test_table_2_1(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    load_a7d(ac);
    struct fy_node *t = ref_at(NULL, "/table_2_1");
    check_close("V (Table 2-1)", ac->V, ref_num(t, "/true_airspeed_ft_s"), 0);
    check_close("rho (Table 2-1)", ac->rho, ref_num(t, "/density_slug_ft3"), 0);
    check_close("g (Table 2-1)", ac->g, ref_num(t, "/gravity_ft_s2"), 0);
    /* m = W/g: Table 2-1 prints 787.57 */
    check_close("mass (Table 2-1, 2 decimals)", ac->mass, ref_num(t, "/mass_slug"), 0.005);
    /* qbar: the programs use 0.5 rho V^2 = 301.327; Table 2-1 prints 301.3 */
    check_close("qbar = 0.5 rho V^2", ac->qbar, 301.32737932, 1e-6);
    check_close("qbar (Table 2-1, 1 decimal)", ac->qbar, ref_num(t, "/dynamic_pressure_lb_ft2"),
                0.05);
    check_close("S", ac->S, ref_num(t, "/wing_area_ft2"), 0);
    check_close("b", ac->b, ref_num(t, "/span_ft"), 0);
    check_close("cbar", ac->cbar, ref_num(t, "/mac_ft"), 0);
    check_close("alpha0", ac->alpha0 / LHQ_DEG, 4.36, 1e-12);
    check_close("delta_e0", ac->de0 / LHQ_DEG, -4.17, 1e-12);
    /* body-axis inertias the thesis used (a7d-reading section 1) */
    check_close("Ix", ac->Ix, 15480.53, 0);
    check_close("Ixz", ac->Ixz, 3161.87, 0);
    free(ac);
}

static void test_derivative_tables(void **state)
{
    (void)state;
    lhq_aircraft *ac = malloc(sizeof *ac);
    load_a7d(ac);
    lhq_coeffs c;
    lhq_error e;
    /* at the 3 g trim alpha the table gives the 3 g column of Table 2-3 */
    assert_int_equal(lhq_aircraft_coeffs(ac, 10.579 * LHQ_DEG, &c, &e), LHQ_OK);
    check_close("Cl_p at 10.579 deg", c.c[LHQ_CLL_P], -0.2344, 1e-12);
    check_close("CY_beta at 10.579 deg", c.c[LHQ_CY_BETA], -0.7735, 1e-12);
    /* midway between the 1 g and 2 g breakpoints: linear interpolation */
    double mid = 0.5 * (4.36 + 7.47) * LHQ_DEG;
    assert_int_equal(lhq_aircraft_coeffs(ac, mid, &c, &e), LHQ_OK);
    check_close("Cn_p midway", c.c[LHQ_CN_P], 0.5 * (-0.00224 - 0.0222), 1e-12);
    check_close("Cm_alpha constant", c.c[LHQ_CM_ALPHA], -0.4584, 0);
    /* outside the tables: an error naming the derivative */
    assert_int_equal(lhq_aircraft_coeffs(ac, 12.0 * LHQ_DEG, &c, &e), LHQ_ERANGE);
    assert_non_null(strstr(e.msg, "derivatives.CD"));
    assert_non_null(strstr(e.msg, "a7d.yaml"));
    free(ac);
}

static void test_stability_axis_inertia(void **state)
{
    (void)state;
    /* the same aircraft with the Table 2-1 stability-axis inertias: the
     * loader applies the exact rotation */
    size_t len;
    char *txt = ref_slurp(LHQ_A7D, &len);
    char *t2 = replace(txt, "  axes: body\n  ixx: 15480.53              # slug ft^2\n"
                            "  iyy: 69528\n  izz: 78890.13\n  ixz: 3161.87\n",
                       "  axes: stability\n  reference_alpha_deg: 4.36\n  ixx: 15365\n"
                       "  iyy: 69528\n  izz: 79005\n  ixz: -1664\n");
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_error e;
    assert_int_equal(lhq_aircraft_load_buffer(t2, strlen(t2), "stab.yaml", ac, &e), LHQ_OK);
    check_close("Ix", ac->Ix, 15480.53, 0.01);
    check_close("Iz", ac->Iz, 78889.47, 0.01);
    check_close("Ixz", ac->Ixz, 3179.33, 0.01);
    free(ac);
    free(t2);
    free(txt);
}

static void test_si_twin_loads_same_data(void **state)
{
    (void)state;
    lhq_aircraft *en = malloc(sizeof *en), *si = malloc(sizeof *si);
    load_data("twin-english.yaml", en);
    load_data("twin-si.yaml", si);
    /* SI values were written to 12 significant digits */
    check_close("V", si->V, en->V, 1e-9 * en->V);
    check_close("rho", si->rho, en->rho, 1e-9 * en->rho);
    check_close("mass", si->mass, en->mass, 1e-9 * en->mass);
    check_close("weight", si->weight, en->weight, 1e-9 * en->weight);
    check_close("S", si->S, en->S, 1e-9 * en->S);
    check_close("b", si->b, en->b, 1e-9 * en->b);
    check_close("Ix", si->Ix, en->Ix, 1e-9 * en->Ix);
    check_close("Ixz", si->Ixz, en->Ixz, 1e-9 * fabs(en->Ixz));
    check_close("g", si->g, en->g, 1e-9 * en->g);
    assert_int_equal(si->units_given, LHQ_UNITS_SI);
    free(en);
    free(si);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_2_1),
        cmocka_unit_test(test_derivative_tables),
        cmocka_unit_test(test_stability_axis_inertia),
        cmocka_unit_test(test_si_twin_loads_same_data),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
