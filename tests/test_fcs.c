/* Flight control system: Table 3-1 Mechanical and Full Aug rows
 * (riemer1984), the Chapter III static gains, the 17-state model against a
 * hand derivation from eqs 2.30-2.40, and a second control law on another
 * aircraft against A + B K C. */
#include "ref.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lhq_aircraft *ac; /* the group's A-7D */

static int setup(void **state)
{
    int rc = a7d_group_setup(state);
    ac = *state;
    return rc;
}

static const char *const mode_keys[5] = {"phugoid", "short_period", "dutch_roll", "spiral",
                                         "roll"};
static const lhq_mode_kind mode_kinds[5] = {LHQ_MODE_PHUGOID, LHQ_MODE_SHORT_PERIOD,
                                            LHQ_MODE_DUTCH_ROLL, LHQ_MODE_SPIRAL, LHQ_MODE_ROLL};

static double tol_of(struct fy_node *r, const char *path, double scale)
{
    return fmax(0.01 * scale, 0.5 * pow(10.0, -ref_decimals(r, path))) + 1e-12;
}

/* Table 3-1, one configuration: every eigenvalue within 1 % of its
 * magnitude or half a unit of its last printed digit; omega_n, zeta and the
 * period likewise.
 *
 * The full-augmentation spiral: two small real roots carry spiral content
 * (the spiral couples with the yaw integrator delta_r8).  Which one the seed
 * lists is decided by the reconciled reading (shared/reference/a7d-reading.md
 * section 6, docs/validation.md): at 1 g and 2 g the seed's "spiral" is the
 * root with the smaller aircraft participation (loadhq's spiral_fcs), at 3 g
 * the other one (spiral).  That root is asserted, and the other is asserted
 * NOT to match, so that the choice is not a pick of whichever is nearer. */
static lhq_mode_kind seed_spiral_kind(const char *fcs, int g)
{
    return strcmp(fcs, "full") == 0 && g <= 2 ? LHQ_MODE_SPIRAL_FCS : LHQ_MODE_SPIRAL;
}

static void check_config(const char *fcs, const char *key)
{
    lhq_point *p = malloc(sizeof *p), *d = malloc(sizeof *d);
    int cfg = lhq_point_config(ac, fcs);
    assert_true(cfg >= 0);
    for (int g = 1; g <= 3; g++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
        lhq_error e;
        if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, cfg, p, &e) ||
            lhq_point_run(ac, &s, LHQ_COMPAT_NONE, cfg, d, &e))
            fail_msg("%s", e.msg);
        assert_int_equal(p->model.nx, 17);
        for (int k = 0; k < 5; k++) {
            const lhq_mode *md = lhq_modes_find(&p->modal, mode_kinds[k]);
            const lhq_mode *dd = lhq_modes_find(&d->modal, mode_kinds[k]);
            if (!md || !dd)
                fail_msg("%s %d g: %s not named", fcs, g, mode_keys[k]);
            char path[96], w[128];
            snprintf(path, sizeof path, "/table_3_1/modes/%s/%s/%d", mode_keys[k], key, g - 1);
            struct fy_node *r = ref_at(NULL, path);
            if (md->oscillatory) {
                double re = ref_num(r, "/eig/value/0"), im = ref_num(r, "/eig/value/1");
                double mag = hypot(re, im);
                snprintf(w, sizeof w, "%s %d g %s real", fcs, g, mode_keys[k]);
                check_close(w, md->re, re, tol_of(r, "/eig/value/0", mag));
                snprintf(w, sizeof w, "%s %d g %s imag", fcs, g, mode_keys[k]);
                check_close(w, md->im, im, tol_of(r, "/eig/value/1", mag));
                double wn = ref_num(r, "/wn/value"), z = ref_num(r, "/zeta/value");
                double T = ref_num(r, "/T/value");
                snprintf(w, sizeof w, "%s %d g %s omega_n", fcs, g, mode_keys[k]);
                check_close(w, md->omega_n, wn, tol_of(r, "/wn/value", wn));
                snprintf(w, sizeof w, "%s %d g %s zeta", fcs, g, mode_keys[k]);
                check_close(w, md->zeta, z, tol_of(r, "/zeta/value", fabs(z)));
                snprintf(w, sizeof w, "%s %d g %s period", fcs, g, mode_keys[k]);
                check_close(w, md->period, T, tol_of(r, "/T/value", T));
                printf("  %-10s %d g %-12s seed %8.4f%+8.4fi  riemer1984 %8.4f%+8.4fi  "
                       "default %8.4f%+8.4fi  moves %5.2f %%\n", fcs, g, mode_keys[k], re, im,
                       md->re, md->im, dd->re, dd->im,
                       100 * hypot(dd->re - md->re, dd->im - md->im) / md->omega_n);
            } else {
                double want = ref_num(r, "/eig/value");
                const lhq_mode *use = md;
                const char *which = mode_kinds[k] == LHQ_MODE_SPIRAL ? "spiral" : "roll";
                if (mode_kinds[k] == LHQ_MODE_SPIRAL) {
                    lhq_mode_kind sk = seed_spiral_kind(fcs, g);
                    lhq_mode_kind other = sk == LHQ_MODE_SPIRAL ? LHQ_MODE_SPIRAL_FCS
                                                                : LHQ_MODE_SPIRAL;
                    use = lhq_modes_find(&p->modal, sk);
                    if (!use)
                        fail_msg("%s %d g: %s not named", fcs, g, lhq_mode_name(sk));
                    which = lhq_mode_name(sk);
                    const lhq_mode *o = lhq_modes_find(&p->modal, other);
                    if (o && fabs(o->re - want) <= tol_of(r, "/eig/value", fabs(want)))
                        fail_msg("%s %d g: %s (%.4f) also matches the seed's spiral %.4f: the "
                                 "reading's choice is not decided by the numbers", fcs, g,
                                 lhq_mode_name(other), o->re, want);
                }
                snprintf(w, sizeof w, "%s %d g %s root (%s)", fcs, g, mode_keys[k], which);
                check_close(w, use->re, want, tol_of(r, "/eig/value", fabs(want)));
                const lhq_mode *duse = dd;
                if (use != md)
                    duse = lhq_modes_find(&d->modal, use->kind);
                printf("  %-10s %d g %-12s seed %8.4f          riemer1984 %8.4f (%s)  default "
                       "%8.4f  moves %5.2f %%\n", fcs, g, mode_keys[k], want, use->re, which,
                       duse ? duse->re : NAN,
                       duse ? 100 * fabs(duse->re - use->re) / fabs(use->re) : NAN);
            }
        }
        if (strcmp(fcs, "full") == 0)
            assert_non_null(lhq_modes_find(&p->modal, LHQ_MODE_SPIRAL_FCS));
        else
            assert_null(lhq_modes_find(&p->modal, LHQ_MODE_SPIRAL_FCS));
    }
    free(p);
    free(d);
}

static void test_table_3_1_mechanical(void **state)
{
    (void)state;
    check_config("mechanical", "mechanical");
}

static void test_table_3_1_full(void **state)
{
    (void)state;
    check_config("full", "full_augmentation");
}

/* The profile's elements one at a time against the Mechanical and Full Aug
 * rows of Table 3-1 (docs/compat.md, include/loadhq/compat.h): the profile
 * without the element (riemer1984 minus it) is compared with the published
 * roots (ref_table_3_1_outside), and the roots it takes outside the table
 * are asserted.  What the thesis's programs did, element by element:
 *  - lr (line 4150, N'da with L_r) enters A only through the roll-rate
 *    feedback: mechanical moves nothing (identity, 1e-12); full augmentation
 *    the dutch roll, roll and spiral at every load factor (a7d-reading
 *    section 4.1: up to 5 % and 4.4 %);
 *  - sensor (eq C38) acts through the a_y loop and the trim rates: nothing
 *    mechanical or at 1 g (identity); full augmentation the spiral at 2 g,
 *    the spiral and the roll at 3 g (the roll by 1.02 %, just beyond 1 %);
 *  - kinematics, partials vanish wings level: nothing at 1 g (identity);
 *    the phugoid and spiral at 2 and 3 g (full 2 g: the phugoid only);
 *  - round: the slow spiral (mechanical 2 and 3 g, full 3 g). */
#define PH (1u << 0)
#define DR (1u << 2)
#define SPL (1u << 3)
#define RL (1u << 4)
static void test_compat_elements_fcs(void **state)
{
    (void)state;
    static const struct {
        const char *fcs, *key;
        lhq_compat el;
        unsigned needed[3]; /* roots outside Table 3-1 without the element, 1/2/3 g */
        unsigned no_move;   /* load factors (bit g) where the element moves nothing */
    } cases[] = {
        {"mechanical", "mechanical", LHQ_COMPAT_LR_IN_NDA, {0, 0, 0}, 2 | 4 | 8},
        {"mechanical", "mechanical", LHQ_COMPAT_SENSOR, {0, 0, 0}, 2 | 4 | 8},
        {"mechanical", "mechanical", LHQ_COMPAT_ROUND5, {0, SPL, SPL}, 0},
        {"mechanical", "mechanical", LHQ_COMPAT_THETA_ALPHA, {0, PH | SPL, PH | SPL}, 2},
        {"mechanical", "mechanical", LHQ_COMPAT_PARTIALS, {0, PH | SPL, SPL}, 2},
        {"full", "full_augmentation", LHQ_COMPAT_LR_IN_NDA,
         {DR | SPL | RL, DR | SPL | RL, DR | SPL | RL}, 0},
        {"full", "full_augmentation", LHQ_COMPAT_SENSOR, {0, SPL, SPL | RL}, 2},
        {"full", "full_augmentation", LHQ_COMPAT_ROUND5, {0, 0, SPL}, 0},
        {"full", "full_augmentation", LHQ_COMPAT_THETA_ALPHA, {0, PH, PH | SPL}, 2},
        {"full", "full_augmentation", LHQ_COMPAT_PARTIALS, {0, PH | SPL, PH | SPL}, 2},
    };
    lhq_point *p = malloc(sizeof *p), *all = malloc(sizeof *all);
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        int cfg = lhq_point_config(ac, cases[k].fcs);
        assert_true(cfg >= 0);
        for (int g = 1; g <= 3; g++) {
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
            lhq_error e;
            lhq_mode_kind sk = seed_spiral_kind(cases[k].fcs, g);
            if (lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984, cfg, all, &e) ||
                lhq_point_run(ac, &s, LHQ_COMPAT_RIEMER1984 & ~cases[k].el, cfg, p, &e))
                fail_msg("%s", e.msg);
            assert_int_equal(ref_table_3_1_outside(&all->modal, cases[k].key, g, sk), 0);
            unsigned out = ref_table_3_1_outside(&p->modal, cases[k].key, g, sk);
            printf("  %-10s %d g riemer1984 without %-22s", cases[k].fcs, g,
                   lhq_compat_name(cases[k].el));
            for (int m = 0; m < 5; m++) {
                lhq_mode_kind kind = m == 3 ? sk : mode_kinds[m];
                const lhq_mode *a = lhq_modes_find(&p->modal, kind);
                const lhq_mode *b = lhq_modes_find(&all->modal, kind);
                assert_non_null(b);
                double mv = a ? hypot(a->re - b->re, a->im - b->im) / b->omega_n : NAN;
                printf(" %s %6.2f%%%s", mode_keys[m], 100 * mv, out & (1u << m) ? "*" : "");
                if (cases[k].no_move & (1u << g)) {
                    char w[128];
                    snprintf(w, sizeof w, "%s %d g %s: %s moves nothing", cases[k].fcs, g,
                             mode_keys[m], lhq_compat_name(cases[k].el));
                    assert_non_null(a);
                    check_close(w, mv, 0.0, 1e-12);
                }
            }
            puts("  (* outside Table 3-1)");
            if (out != cases[k].needed[g - 1])
                fail_msg("%s %d g, riemer1984 without %s: roots outside Table 3-1 are %#x, "
                         "expected %#x (bits: phugoid, short period, dutch roll, spiral, roll)",
                         cases[k].fcs, g, lhq_compat_name(cases[k].el), out,
                         cases[k].needed[g - 1]);
        }
    }
    free(p);
    free(all);
}

/* Chapter III conversion table (seed-tables.json chapter_3_gain_conversion_dB):
 * the seed lists -20 log10 of the static surface/pilot-force gain. */
static void test_chapter_3_gains(void **state)
{
    (void)state;
    struct fy_node *t = ref_at(NULL, "/chapter_3_gain_conversion_dB");
    int mech = lhq_point_config(ac, "mechanical"), full = lhq_point_config(ac, "full");
    double cas_c[3], cas_tol[3];
    for (int g = 1; g <= 3; g++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
        lhq_trim tr;
        lhq_error e;
        double gm[LHQ_NU_AIRCRAFT][LHQ_FCS_MAX_INPUTS], gf[LHQ_NU_AIRCRAFT][LHQ_FCS_MAX_INPUTS];
        if (lhq_trim_solve(ac, &s, LHQ_COMPAT_NONE, &tr, &e) ||
            lhq_fcs_static_gains(ac, &tr, mech, gm, &e) ||
            lhq_fcs_static_gains(ac, &tr, full, gf, &e))
            fail_msg("%s", e.msg);
        char p[96], w[96];
        snprintf(p, sizeof p, "/elevator/mechanical/%dg", g);
        snprintf(w, sizeof w, "%d g mechanical elevator dB", g);
        check_close(w, -20 * log10(gm[0][0]), ref_num(t, p), 0.1);
        snprintf(w, sizeof w, "%d g rudder dB (mechanical)", g);
        check_close(w, -20 * log10(gm[1][1]), ref_num(t, "/rudder/mechanical"), 0.1);
        snprintf(w, sizeof w, "%d g rudder dB (full)", g);
        check_close(w, -20 * log10(gf[1][1]), ref_num(t, "/rudder/full_augmentation"), 0.1);
        snprintf(w, sizeof w, "%d g aileron dB (mechanical)", g);
        check_close(w, -20 * log10(gm[2][2]), ref_num(t, "/aileron/mechanical"), 0.1);
        /* Full augmentation: NOT reproduced, a documented deviation
         * (docs/validation.md, "Chapter III static-gain table": the seed's
         * full-augmentation conversions cannot be derived from the control
         * system of its Appendix C and program).  Asserted as a deviation:
         * loadhq's gain lies outside the seed's printed 0.05 dB, so that a
         * change that reproduced the seed (or moved the gain) fails here
         * and the documentation is revisited. */
        snprintf(p, sizeof p, "/elevator/full_augmentation/%dg", g);
        double fe = -20 * log10(gf[0][0]), fa = -20 * log10(gf[2][2]);
        double se = ref_num(t, p), sa = ref_num(t, "/aileron/full_augmentation");
        printf("  %d g full aug: elevator %.2f dB (seed %.1f), aileron %.2f dB (seed %.1f): "
               "documented deviation\n", g, fe, se, fa, sa);
        snprintf(w, sizeof w, "%d g full-aug elevator dB differs from the seed (documented)", g);
        if (!(fabs(fe - se) > 0.05))
            fail_msg("%s: loadhq %.3f, seed %.1f now agree: update docs/validation.md", w, fe, se);
        if (!(fabs(fa - sa) > 0.05))
            fail_msg("%d g full-aug aileron dB: loadhq %.3f, seed %.1f now agree: update "
                     "docs/validation.md", g, fa, sa);
        /* What the seed's own numbers say (docs/validation.md): its three
         * elevator values are K_T/32 plus one CAS contribution c that does
         * not change with load factor.  c from each printed value, with the
         * printed half unit (0.05 dB) propagated: dG = G ln10/20 * 0.05. */
        double Gs = pow(10.0, -se / 20.0);
        cas_c[g - 1] = Gs - (g == 1 ? 0.05 : g == 2 ? 0.075 : 0.1) / 32.0;
        cas_tol[g - 1] = Gs * log(10.0) / 20.0 * 0.05;
        /* the control system alone is the sum of its parallel paths */
        double KT = g == 1 ? 0.05 : g == 2 ? 0.075 : 0.1;
        /* (gains are the limit s -> 0 taken at s = 1e-9: relative error ~1e-9) */
        check_close("elevator full = K_T/(2 K_fs) + K_s", gf[0][0], KT * 0.5 / 16 + 0.0054, 1e-10);
        check_close("aileron full = mech + .063/3", gf[2][2],
                    2.0 / 12.8 * 1.238 / 12.5 + 0.063 / 3, 1e-10);
    }
    for (int g = 2; g <= 3; g++) {
        char w[96];
        snprintf(w, sizeof w, "seed's implied CAS contribution, %d g against 1 g (rad/lb)", g);
        check_close(w, cas_c[g - 1], cas_c[0], cas_tol[g - 1] + cas_tol[0]);
    }
    /* ... and it is not eq 2.32's K_s = .0054 rad/lb (prose), which loadhq uses */
    printf("  seed's elevator CAS contribution %.3e rad/lb (K_s = .0054)\n", cas_c[0]);
    assert_true(fabs(cas_c[0] - 0.0054) > cas_tol[0]);
}

/* Eqs 2.30-2.40 written out, as the program's lines 4540-5570 assemble them
 * from the basic A and B, the Z and Y derivatives, with the trim constant,
 * for the given switches (QD/PP = cas, RI = yaw stabilization, NY = a_y). */
static void hand_17(const lhq_point *p, const lhq_accel_rows *acc, double KT, int cas, int yaw,
                    int ay, double A[17][17], double B[17][3])
{
    const lhq_ss *b = &p->basic;
    double a8[8][17] = {{0}}, b8[8][3] = {{0}};
    memset(A, 0, sizeof(double) * 17 * 17);
    memset(B, 0, sizeof(double) * 17 * 3);
    for (int i = 0; i < 8; i++) {
        for (int j = 0; j < 8; j++)
            a8[i][j] = LHQ_A(b, i, j);
        double be = LHQ_B(b, i, 0), br = LHQ_B(b, i, 1), ba = LHQ_B(b, i, 2);
        a8[i][2] += 0.25 * cas * be;                       /* eq 2.30: .25 q */
        a8[i][5] += 0.02 * cas * yaw * br + 0.1 * cas * ba; /* eq 2.33 and ARI */
        a8[i][8] = KT * be;                                /* delta_em2 */
        a8[i][9] = be;                                     /* delta_e2 */
        a8[i][11] = 0.2 * yaw * br + ba;                   /* delta_am3 */
        a8[i][13] = 0.2 * yaw * br + ba;                   /* delta_a3 */
        a8[i][14] = br;                                    /* delta_r3 */
        a8[i][15] = 0.003 * br;                            /* delta_r6 */
        a8[i][16] = br;                                    /* delta_r8 */
        b8[i][1] = 0.001 * br;                             /* delta_rp */
    }
    for (int i = 0; i < 8; i++) {
        for (int j = 0; j < 17; j++)
            A[i][j] = a8[i][j];
        for (int j = 0; j < 3; j++)
            B[i][j] = b8[i][j];
    }
    /* a_z in terms of the 17 states: Z rows of eq C13 with delta_e substituted */
    double az[17] = {0};
    for (int j = 0; j < 8; j++)
        az[j] = acc->az_x[j];
    az[2] += 0.25 * cas * acc->az_u[0];
    az[8] = KT * acc->az_u[0];
    az[9] = acc->az_u[0];
    /* eq 2.31: delta_em2' = .5 (delta_ep + 9.6 qdot - .0855 a_z) - 16 delta_em2 */
    for (int j = 0; j < 17; j++)
        A[8][j] = 0.5 * 9.6 * A[2][j] - 0.5 * 0.0855 * az[j];
    A[8][8] -= 16.0;
    for (int j = 0; j < 3; j++)
        B[8][j] = 0.5 * 9.6 * B[2][j];
    B[8][0] += 0.5;
    /* eq 2.32 */
    for (int j = 0; j < 17; j++)
        A[9][j] = cas * 1.8182 * (0.003794 * A[2][j] - 0.00054 * az[j]);
    A[9][9] -= 1.8182;
    for (int j = 0; j < 3; j++)
        B[9][j] = cas * 1.8182 * 0.003794 * B[2][j];
    B[9][0] += cas * 1.8182 * 0.0054;
    /* eqs 2.34, 2.35 (1.238), 2.36 and C24 */
    A[10][10] = -12.8;
    B[10][2] = 2.0;
    A[11][10] = 1.238;
    A[11][11] = -12.5;
    A[12][12] = -3.0;
    B[12][2] = 0.063 * cas;
    A[13][12] = 10.0;
    A[13][13] = -10.0;
    /* eq 2.38 with .011 */
    for (int j = 0; j < 17; j++)
        A[14][j] = yaw * (0.25 * A[6][j] - 0.011 * A[5][j]);
    A[14][14] -= 1.0;
    for (int j = 0; j < 3; j++)
        B[14][j] = yaw * (0.25 * B[6][j] - 0.011 * B[5][j]);
    /* eq 2.39: 2 a_y + 14 rdot - 2 delta_r6, a_y of eq C46 with the surfaces substituted */
    double ayv[17] = {0};
    for (int j = 0; j < 8; j++)
        ayv[j] = acc->ay_x[j];
    double ydr = acc->ay_u[1], yda = acc->ay_u[2];
    ayv[5] += 0.02 * cas * yaw * ydr + 0.1 * cas * yda;
    ayv[11] = 0.2 * yaw * ydr + yda;
    ayv[13] = 0.2 * yaw * ydr + yda;
    ayv[14] = ydr;
    ayv[15] = 0.003 * ydr;
    ayv[16] = ydr;
    for (int j = 0; j < 17; j++)
        A[15][j] = ay * (2.0 * ayv[j] + 14.0 * A[6][j]);
    A[15][15] -= 2.0;
    B[15][1] = ay * (2.0 * 0.001 * ydr + 14.0 * B[6][1]);
    B[15][0] = ay * 14.0 * B[6][0];
    B[15][2] = ay * 14.0 * B[6][2];
    /* eq 2.40 */
    A[16][15] = 0.0009;
}

static void test_hand_derived(void **state)
{
    (void)state;
    static const struct { const char *name; int cas, yaw, ay; } cf[] = {
        {"full", 1, 1, 1}, {"mechanical", 0, 0, 0}, {"cas-no-ay", 1, 1, 0}, {"yaw-stab", 0, 1, 1}};
    lhq_point *p = malloc(sizeof *p);
    for (size_t c = 0; c < sizeof cf / sizeof cf[0]; c++)
        for (double n = 1.0; n <= 3.0; n += 1.0) {
            lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, n};
            lhq_error e;
            /* the seed's sensor model (a_y + 7 rdot): riemer1984:sensor alone */
            if (lhq_point_model(ac, &s, LHQ_COMPAT_SENSOR, lhq_point_config(ac, cf[c].name), p, &e))
                fail_msg("%s", e.msg);
            lhq_accel_rows acc;
            lhq_accel_rows_at(ac, &p->trim, &acc);
            double A[17][17], B[17][3];
            double KT = n == 1 ? 0.05 : n == 2 ? 0.075 : 0.1;
            hand_17(p, &acc, KT, cf[c].cas, cf[c].yaw, cf[c].ay, A, B);
            for (int i = 0; i < 17; i++) {
                for (int j = 0; j < 17; j++) {
                    char w[96];
                    snprintf(w, sizeof w, "%s n=%g A(%d,%d)", cf[c].name, n, i + 1, j + 1);
                    check_close(w, LHQ_A(&p->model, i, j), A[i][j], 1e-9 * fabs(A[i][j]) + 1e-13);
                }
                for (int j = 0; j < 3; j++) {
                    char w[96];
                    snprintf(w, sizeof w, "%s n=%g B(%d,%d)", cf[c].name, n, i + 1, j + 1);
                    check_close(w, LHQ_B(&p->model, i, j), B[i][j], 1e-9 * fabs(B[i][j]) + 1e-13);
                }
            }
        }
    free(p);
}

/* The sensor 7 ft ahead of the cg also feels the turn's own rates: the
 * default adds d[omega x (omega x r)] to 2 a_y + 14 rdot (row 16). */
static void test_sensor_turn_terms(void **state)
{
    (void)state;
    lhq_point *a = malloc(sizeof *a), *b = malloc(sizeof *b);
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 3.0};
    lhq_error e;
    int full = lhq_point_config(ac, "full");
    if (lhq_point_model(ac, &s, LHQ_COMPAT_NONE, full, a, &e) ||
        lhq_point_model(ac, &s, LHQ_COMPAT_SENSOR, full, b, &e))
        fail_msg("%s", e.msg);
    /* y component of d[w x (w x r)] for r = (x, 0, 0):
     * dp (w_y x) + w_y (dp x) ... = x (q_e dp + p_e dq) */
    double x = 7.0, pe = a->trim.p, qe = a->trim.q;
    check_close("row delta_r6, column p", LHQ_A(&a->model, 15, LHQ_X_P) - LHQ_A(&b->model, 15, LHQ_X_P),
                2.0 * x * qe, 1e-12);
    check_close("row delta_r6, column q", LHQ_A(&a->model, 15, LHQ_X_Q) - LHQ_A(&b->model, 15, LHQ_X_Q),
                2.0 * x * pe, 1e-12);
    check_close("row delta_r6, column r", LHQ_A(&a->model, 15, LHQ_X_R) - LHQ_A(&b->model, 15, LHQ_X_R),
                0.0, 1e-12);
    free(a);
    free(b);
}

/* A second control law on another aircraft: a pitch damper delta_e = K q +
 * delta_ep gives A + B K C; a pitch-acceleration feedback delta_e =
 * Kd qdot + delta_ep closes an algebraic loop, A + B_e Kd A_q / (1 - Kd B_qe). */
static void test_second_control_law(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/twin-english.yaml", LHQ_TEST_DATA);
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    char buf[8192];
    size_t n = fread(buf, 1, sizeof buf - 512, f);
    fclose(f);
    buf[n] = '\0';
    const double K = -0.3, Kd = 0.05;
    char add[512];
    snprintf(add, sizeof add,
             "flight_control:\n"
             "  inputs: {delta_ep: lb}\n"
             "  switches: [accel]\n"
             "  configurations: {damper: [], accel: [accel]}\n"
             "  blocks:\n"
             "    - {name: delta_e, type: sum, in: {q: %g, delta_ep: 1, qdot: {gain: %g, when: accel}}}\n",
             K, Kd);
    strcat(buf, add);
    lhq_aircraft *t = malloc(sizeof *t);
    lhq_error e;
    if (lhq_aircraft_load_buffer(buf, strlen(buf), "damper.yaml", t, &e))
        fail_msg("%s", e.msg);
    lhq_point *p = malloc(sizeof *p);
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 2.0};
    if (lhq_point_model(t, &s, LHQ_COMPAT_NONE, lhq_point_config(t, "damper"), p, &e))
        fail_msg("%s", e.msg);
    assert_int_equal(p->model.nx, 8);
    assert_int_equal(p->model.nu, 1);
    for (int i = 0; i < 8; i++) {
        for (int j = 0; j < 8; j++) {
            double want = LHQ_A(&p->basic, i, j) + (j == LHQ_X_Q ? LHQ_B(&p->basic, i, 0) * K : 0);
            check_close("A + B K C", LHQ_A(&p->model, i, j), want, 1e-12 * (1 + fabs(want)));
        }
        check_close("B for delta_ep", LHQ_B(&p->model, i, 0), LHQ_B(&p->basic, i, 0), 1e-15);
    }
    if (lhq_point_model(t, &s, LHQ_COMPAT_NONE, lhq_point_config(t, "accel"), p, &e))
        fail_msg("%s", e.msg);
    double bq = LHQ_B(&p->basic, LHQ_X_Q, 0), den = 1.0 - Kd * bq;
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            /* qdot = A_q x + B_qe delta_e: the sensed qdot is the basic q row;
             * the damper's K q reaches it only through delta_e, i.e. through
             * den (an earlier version added K to this row times 0.0). */
            double aq = LHQ_A(&p->basic, LHQ_X_Q, j);
            double want = LHQ_A(&p->basic, i, j) +
                          LHQ_B(&p->basic, i, 0) * (K * (j == LHQ_X_Q) + Kd * aq) / den;
            check_close("algebraic loop closed exactly", LHQ_A(&p->model, i, j), want,
                        1e-10 * (1 + fabs(want)));
        }
    /* the identity the loop implies for the q row itself: qdot (1 - Kd B_qe)
     * = A_q x + B_qe K q, i.e. A_cl(q, j) = (A_q,j + B_qe K [j = q]) / den */
    for (int j = 0; j < 8; j++) {
        double want = (LHQ_A(&p->basic, LHQ_X_Q, j) + bq * K * (j == LHQ_X_Q)) / den;
        check_close("closed q row = (A_q + B_qe K e_q)/(1 - Kd B_qe)", LHQ_A(&p->model, LHQ_X_Q, j),
                    want, 1e-10 * (1 + fabs(want)));
    }
    free(t);
    free(p);
}

/* A loop of gain 1 through the aircraft: tests/data/fcs-singular-loop.yaml has
 * B(q, delta_e) = qbar S c Cm_de / Iyy = 256 * 256 * 8 * (-1/8) / 65536 = -1
 * exactly and delta_e = 0.001 stick + K qdot, so 1 - K B = 1 + K: with the
 * file's K = -(1 - 1e-16) the loop is singular to working precision, with
 * K = -1 exactly singular (both refused, naming the configuration and the
 * block), and with K = -0.5 closed exactly: qdot = (a x + 0.001 B stick) / 0.5,
 * the basic row doubled. */
static void test_singular_loop(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/fcs-singular-loop.yaml", LHQ_TEST_DATA);
    lhq_aircraft *t = malloc(sizeof *t);
    lhq_point *p = malloc(sizeof *p);
    lhq_error e;
    if (lhq_aircraft_load(path, t, &e))
        fail_msg("%s", e.msg);
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 2.0};
    const int cfg = lhq_point_config(t, "direct");
    lhq_fcs_term *tq = NULL;
    for (int i = 0; i < t->fcs.blocks[0].nterms; i++)
        if (!strcmp(t->fcs.blocks[0].terms[i].signal, "qdot"))
            tq = &t->fcs.blocks[0].terms[i];
    assert_non_null(tq);
    const double ks[2] = {tq->gain, -1.0};
    for (int k = 0; k < 2; k++) {
        tq->gain = ks[k];
        assert_int_equal(lhq_point_model(t, &s, LHQ_COMPAT_NONE, cfg, p, &e), LHQ_ESINGULAR);
        assert_non_null(strstr(e.msg, "configuration 'direct': a loop without dynamics is "
                                      "singular"));
        assert_non_null(strstr(e.msg, "blocks with direct feedthrough: delta_e"));
    }
    tq->gain = -0.5;
    if (lhq_point_model(t, &s, LHQ_COMPAT_NONE, cfg, p, &e))
        fail_msg("%s", e.msg);
    assert_true(LHQ_B(&p->basic, LHQ_X_Q, LHQ_U_DE) == -1.0);
    for (int j = 0; j < LHQ_NX_AIRCRAFT; j++)
        check_close("closed qdot row = 2 x the basic row", LHQ_A(&p->model, LHQ_X_Q, j),
                    2.0 * LHQ_A(&p->basic, LHQ_X_Q, j), 1e-12 * (1.0 + fabs(LHQ_A(&p->basic, LHQ_X_Q, j))));
    check_close("closed B(q, stick) = 0.001 B / 0.5", LHQ_B(&p->model, LHQ_X_Q, 0), -0.002, 1e-15);
    free(t);
    free(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_3_1_mechanical), cmocka_unit_test(test_table_3_1_full),
        cmocka_unit_test(test_compat_elements_fcs),
        cmocka_unit_test(test_chapter_3_gains),      cmocka_unit_test(test_hand_derived),
        cmocka_unit_test(test_sensor_turn_terms),    cmocka_unit_test(test_second_control_law),
        cmocka_unit_test(test_singular_loop),
    };
    return cmocka_run_group_tests(tests, setup, a7d_group_teardown);
}
