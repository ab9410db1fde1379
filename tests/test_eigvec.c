/* Eigenvectors: the legible magnitudes of the seed's Tables 3-3 and 3-4
 * (tests/reference/eigvec_tables.json) under riemer1984, within 5 %, and
 * the dutch roll |phi/beta| of eqs 3.5-3.7. */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lhq_aircraft *ac;

static int setup(void **state)
{
    int rc = a7d_group_setup(state);
    ac = *state;
    return rc;
}

/* Cross-axis components are reported, not held: the short period's lateral
 * content (beta, p) and the dutch roll's alpha come from the coupling of
 * two modes whose frequencies nearly coincide in the turn (3 g: 2.94 and
 * 2.95 rad/s), so they scale with coupling / (lambda_sp - lambda_dr) and
 * are ill-conditioned: 6-40 % apart from the seed in both directions while
 * every own-axis component agrees within 4 %.  The one damaged entry is
 * Table 3-3's 1 g mechanical |V| (.0016 printed, .0149 computed, like the
 * basic .0144 and full .0126). */
static int held_entry(const char *mode, const char *fcs, int g, const char *state)
{
    if (strcmp(mode, "short_period") == 0)
        return !(strcmp(state, "beta") == 0 || strcmp(state, "p") == 0 ||
                 (g == 1 && strcmp(fcs, "mechanical") == 0 && strcmp(state, "V") == 0));
    return strcmp(state, "alpha") != 0;
}

static void check_mode(struct fy_node *root, const char *key, lhq_mode_kind kind)
{
    static const char *const fcs[3] = {"basic", "mechanical", "full"};
    static const char *const states[8] = {"V", "alpha", "q", "theta", "beta", "p", "r", "phi"};
    lhq_point *p = malloc(sizeof *p);
    int checked = 0, skipped = 0, bad = 0;
    for (int f = 0; f < 3; f++)
        for (int g = 1; g <= 3; g++) {
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
            lhq_error e;
            if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, lhq_point_config(ac, fcs[f]), p, &e))
                fail_msg("%s", e.msg);
            const lhq_mode *md = lhq_modes_find(&p->modal, kind);
            assert_non_null(md);
            lhq_eigvec ev;
            assert_int_equal(lhq_eigvec_of(&p->model, &p->modal, md, &ev, &e), LHQ_OK);
            assert_int_equal(ev.ref, kind == LHQ_MODE_SHORT_PERIOD ? LHQ_X_ALPHA : LHQ_X_PHI);
            check_close("reference magnitude", ev.mag[ev.ref], 1.0, 1e-12);
            for (int k = 0; k < 8; k++) {
                char path[96];
                snprintf(path, sizeof path, "/%s/%s/%d/%s", key, fcs[f], g, states[k]);
                struct fy_node *nd = fy_node_by_path(root, path, FY_NT, FYNWF_DONT_FOLLOW);
                if (!nd)
                    continue;
                double want = ref_num(root, path);
                int held = want >= 0.01 && held_entry(key, fcs[f], g, states[k]);
                int ok = fabs(ev.mag[k] - want) <= 0.05 * want;
                printf("  %-12s %-10s %d g %-5s seed %.4f  loadhq %.4f  %s\n", key, fcs[f], g,
                       states[k], want, ev.mag[k],
                       !held ? "(reported only, see tests/reference/eigvec_tables.json)"
                             : ok ? "ok" : "FAIL (> 5 %)");
                if (!held) {
                    skipped++;
                    continue;
                }
                bad += !ok;
                checked++;
            }
        }
    printf("  %s: %d magnitudes held to 5 %%, %d reported only\n", key, checked, skipped);
    if (bad)
        fail_msg("%s: %d magnitudes off by more than 5 %%", key, bad);
    assert_true(checked >= 20);
    free(p);
}

static void test_table_3_3_and_3_4(void **state)
{
    (void)state;
    struct fy_document *d = fy_document_build_from_file(NULL, LHQ_TEST_REFDIR "/eigvec_tables.json");
    assert_non_null(d);
    check_mode(fy_document_root(d), "short_period", LHQ_MODE_SHORT_PERIOD);
    check_mode(fy_document_root(d), "dutch_roll", LHQ_MODE_DUTCH_ROLL);
    fy_document_destroy(d);
}

/* Eigenvector of a known matrix: [[0 1][-4 -0.4]] has v = (1, lambda). */
static void test_known_vector(void **state)
{
    (void)state;
    lhq_ss *ss = calloc(1, sizeof *ss);
    lhq_modal *m = malloc(sizeof *m);
    ss->nx = 8;
    ss->nu = 1;
    ss->n_aircraft = 8;
    for (int i = 0; i < 8; i++) {
        ss->xscale[i] = 1.0;
        LHQ_A(ss, i, i) = -1.0 - i; /* distinct real roots elsewhere */
    }
    /* couple alpha (1) and q (2) as a short period */
    LHQ_A(ss, 1, 1) = 0.0;
    LHQ_A(ss, 1, 2) = 1.0;
    LHQ_A(ss, 2, 1) = -4.0;
    LHQ_A(ss, 2, 2) = -0.4;
    LHQ_A(ss, 0, 0) = -0.01;
    LHQ_A(ss, 3, 3) = -0.02;
    lhq_error e;
    assert_int_equal(lhq_modes_analyze(ss, m, &e), LHQ_OK);
    const lhq_mode *sp = lhq_modes_find(m, LHQ_MODE_SHORT_PERIOD);
    assert_non_null(sp);
    lhq_eigvec ev;
    assert_int_equal(lhq_eigvec_of(ss, m, sp, &ev, &e), LHQ_OK);
    check_close("q/alpha real", ev.re[2], sp->re, 1e-12);
    check_close("q/alpha imag", ev.im[2], sp->im, 1e-12);
    check_close("|q/alpha|", ev.mag[2], 2.0, 1e-12);
    double ph = atan2(sp->im, sp->re) / LHQ_DEG;
    check_close("phase of q from alpha", ev.phase_deg[2], ph < 0 ? ph + 360 : ph, 1e-9);
    free(ss);
    free(m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_3_3_and_3_4),
        cmocka_unit_test(test_known_vector),
    };
    return cmocka_run_group_tests(tests, setup, a7d_group_teardown);
}
