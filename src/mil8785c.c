/* loadhq — MIL-F-8785C criteria as tables (see include/loadhq/milspec.h).
 * Values and tags: the project's reference notes on MIL-F-8785C (the
 * specification's text was not at hand; each row says how well it is
 * confirmed).  Bounds are inclusive ("within the limits"). */
#include "loadhq/milspec.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

const double lhq_bank_angles[5] = {30, 45, 50, 60, 90};

static const char *const class_names[LHQ_CLASS_COUNT] = {"I", "II-C", "II-L", "III", "IV"};

const char *lhq_class_name(lhq_ac_class c)
{
    return c >= 0 && c < LHQ_CLASS_COUNT ? class_names[c] : "?";
}

lhq_status lhq_class_parse(const char *s, lhq_ac_class *out, lhq_error *err)
{
    for (int i = 0; i < LHQ_CLASS_COUNT; i++)
        if (strcmp(s, class_names[i]) == 0) {
            *out = (lhq_ac_class)i;
            return LHQ_OK;
        }
    return lhq_error_set(err, LHQ_EVALUE, "class: '%s' is not I, II-C, II-L, III or IV", s);
}

lhq_status lhq_category_parse(const char *s, lhq_category *out, lhq_error *err)
{
    if (strlen(s) == 1 && s[0] >= 'A' && s[0] <= 'C') {
        *out = (lhq_category)(s[0] - 'A');
        return LHQ_OK;
    }
    return lhq_error_set(err, LHQ_EVALUE, "category: '%s' is not A, B or C", s);
}

/* class and category masks */
#define CL(x) (1u << (x))
#define ALLCL (CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III) | CL(LHQ_CLASS_IV))
#define CA(x) (1u << (x))
#define ALLCA (CA(LHQ_CAT_A) | CA(LHQ_CAT_B) | CA(LHQ_CAT_C))

enum { Q_SP_ZETA, Q_CAP, Q_SP_OMEGA, Q_PH_ZETA, Q_PH_T2, Q_DR_ZETA, Q_DR_ZW, Q_DR_OMEGA,
       Q_ROLL_TAU, Q_SPIRAL_T2, Q_P_OSC };

typedef struct {
    int q;              /* quantity */
    unsigned classes, cats;
    int level;
    double min, max;    /* NaN: no bound on that side */
    const char *tag;    /* V2, V1, M */
} row;

#define NONE NAN
static const row rows[] = {
    /* 3.2.2.1.2 short-period damping, Table IV [V2] */
    {Q_SP_ZETA, ALLCL, CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 1, 0.35, 1.30, "V2"},
    {Q_SP_ZETA, ALLCL, CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 2, 0.25, 2.00, "V2"},
    {Q_SP_ZETA, ALLCL, CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 3, 0.15, NONE, "V2"},
    {Q_SP_ZETA, ALLCL, CA(LHQ_CAT_B), 1, 0.30, 2.00, "V2"},
    {Q_SP_ZETA, ALLCL, CA(LHQ_CAT_B), 2, 0.20, 2.00, "V2"},
    {Q_SP_ZETA, ALLCL, CA(LHQ_CAT_B), 3, 0.15, NONE, "V2"},
    /* 3.2.2.1.1 short-period frequency as CAP, Figures 1-3 [V1] */
    {Q_CAP, ALLCL, CA(LHQ_CAT_A), 1, 0.28, 3.6, "V1"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_A), 2, 0.16, 10.0, "V1"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_A), 3, 0.16, NONE, "V1"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_B), 1, 0.085, 3.6, "V1"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_B), 2, 0.038, 10.0, "V1"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_B), 3, 0.038, NONE, "M"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_C), 1, 0.16, 3.6, "V1"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_C), 2, 0.096, 10.0, "M"},
    {Q_CAP, ALLCL, CA(LHQ_CAT_C), 3, 0.096, NONE, "M"},
    /* 3.2.2.1.1 short-period frequency floors (Figure 1, Cat A) [V1] */
    {Q_SP_OMEGA, ALLCL, CA(LHQ_CAT_A), 1, 1.0, NONE, "V1"},
    {Q_SP_OMEGA, ALLCL, CA(LHQ_CAT_A), 2, 0.6, NONE, "V1"},
    {Q_SP_OMEGA, ALLCL, CA(LHQ_CAT_A), 3, NONE, NONE, "V1"},
    {Q_SP_OMEGA, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_C), 1, 0.87, NONE, "M"},
    {Q_SP_OMEGA, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_C), 2, 0.6, NONE, "M"},
    {Q_SP_OMEGA, CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_C), 1, 0.7, NONE, "M"},
    {Q_SP_OMEGA, CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_C), 2, 0.4, NONE, "M"},
    {Q_SP_OMEGA, ALLCL, CA(LHQ_CAT_C), 3, NONE, NONE, "M"},
    /* 3.2.1.2 phugoid [V1; Level 2 M] */
    {Q_PH_ZETA, ALLCL, ALLCA, 1, 0.04, NONE, "V1"},
    {Q_PH_ZETA, ALLCL, ALLCA, 2, 0.0, NONE, "M"},
    {Q_PH_T2, ALLCL, ALLCA, 3, 55.0, NONE, "V1"},
    /* 3.3.1.1 dutch roll, Table VI (Cat A, Class I/IV row with 0.19) [V1/V2] */
    {Q_DR_ZETA, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_A), 1, 0.19, NONE, "V1"},
    {Q_DR_ZW, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_A), 1, 0.35, NONE, "V1"},
    {Q_DR_OMEGA, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_A), 1, 1.0, NONE, "V1"},
    {Q_DR_ZETA, CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_A), 1, 0.19, NONE, "V1"},
    {Q_DR_ZW, CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_A), 1, 0.35, NONE, "V1"},
    {Q_DR_OMEGA, CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_A), 1, 0.4, NONE, "V1"},
    {Q_DR_ZETA, ALLCL, CA(LHQ_CAT_B), 1, 0.08, NONE, "V2"},
    {Q_DR_ZW, ALLCL, CA(LHQ_CAT_B), 1, 0.15, NONE, "V2"},
    {Q_DR_OMEGA, ALLCL, CA(LHQ_CAT_B), 1, 0.4, NONE, "V2"},
    {Q_DR_ZETA, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_C), 1, 0.08, NONE, "V2"},
    {Q_DR_ZW, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_C), 1, 0.15, NONE, "V2"},
    {Q_DR_OMEGA, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_C), 1, 1.0, NONE, "V2"},
    {Q_DR_ZETA, CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_C), 1, 0.08, NONE, "V2"},
    {Q_DR_ZW, CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_C), 1, 0.10, NONE, "V2"},
    {Q_DR_OMEGA, CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_C), 1, 0.4, NONE, "V2"},
    {Q_DR_ZETA, ALLCL, ALLCA, 2, 0.02, NONE, "V2"},
    {Q_DR_ZW, ALLCL, ALLCA, 2, 0.05, NONE, "V2"},
    {Q_DR_OMEGA, ALLCL, ALLCA, 2, 0.4, NONE, "V2"},
    {Q_DR_ZETA, ALLCL, ALLCA, 3, 0.0, NONE, "V2"},
    {Q_DR_ZW, ALLCL, ALLCA, 3, NONE, NONE, "V2"},
    {Q_DR_OMEGA, ALLCL, ALLCA, 3, 0.4, NONE, "V2"},
    /* 3.3.1.2 roll-mode time constant, Table VII (maximum) [V2] */
    {Q_ROLL_TAU, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 1, NONE, 1.0, "V2"},
    {Q_ROLL_TAU, CL(LHQ_CLASS_I) | CL(LHQ_CLASS_IV), CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 2, NONE, 1.4, "V2"},
    {Q_ROLL_TAU, CL(LHQ_CLASS_IIC), CA(LHQ_CAT_C), 1, NONE, 1.0, "V2"},
    {Q_ROLL_TAU, CL(LHQ_CLASS_IIC), CA(LHQ_CAT_C), 2, NONE, 1.4, "V2"},
    {Q_ROLL_TAU, CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_A), 1, NONE, 1.4, "V2"},
    {Q_ROLL_TAU, CL(LHQ_CLASS_IIC) | CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_A), 2, NONE, 3.0, "V2"},
    {Q_ROLL_TAU, ALLCL, CA(LHQ_CAT_B), 1, NONE, 1.4, "V2"},
    {Q_ROLL_TAU, ALLCL, CA(LHQ_CAT_B), 2, NONE, 3.0, "V2"},
    {Q_ROLL_TAU, CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_C), 1, NONE, 1.4, "V2"},
    {Q_ROLL_TAU, CL(LHQ_CLASS_IIL) | CL(LHQ_CLASS_III), CA(LHQ_CAT_C), 2, NONE, 3.0, "V2"},
    {Q_ROLL_TAU, ALLCL, ALLCA, 3, NONE, 10.0, "V2"},
    /* 3.3.1.3 spiral, Table VIII: minimum time to double [V2] */
    {Q_SPIRAL_T2, ALLCL, CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 1, 12.0, NONE, "V2"},
    {Q_SPIRAL_T2, ALLCL, CA(LHQ_CAT_B), 1, 20.0, NONE, "V2"},
    {Q_SPIRAL_T2, ALLCL, ALLCA, 2, 8.0, NONE, "V2"},
    {Q_SPIRAL_T2, ALLCL, ALLCA, 3, 4.0, NONE, "V2"},
    /* 3.3.2.2 roll-rate oscillation: first minimum / first peak after a step [V1] */
    {Q_P_OSC, ALLCL, CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 1, 0.60, NONE, "V1"},
    {Q_P_OSC, ALLCL, CA(LHQ_CAT_A) | CA(LHQ_CAT_C), 2, 0.25, NONE, "V1"},
    {Q_P_OSC, ALLCL, CA(LHQ_CAT_B), 1, 0.25, NONE, "V1"},
    {Q_P_OSC, ALLCL, CA(LHQ_CAT_B), 2, 0.0, NONE, "V1"},
    {Q_P_OSC, ALLCL, ALLCA, 3, NONE, NONE, "M"},
};

/* 3.3.4.1 roll performance, Class IV: bank angle (deg) and times (s) for
 * Levels 1/2/3 by speed range and category [V1] */
static const struct {
    int range;
    int cat;
    double angle, t[3];
} roll_iv[] = {
    {0, LHQ_CAT_A, 30, {1.1, 1.6, 2.6}}, {1, LHQ_CAT_A, 30, {1.1, 1.5, 2.0}},
    {2, LHQ_CAT_A, 90, {1.3, 1.7, 2.6}}, {3, LHQ_CAT_A, 50, {1.1, 1.3, 2.6}},
    {0, LHQ_CAT_B, 90, {2.0, 2.8, 3.7}}, {1, LHQ_CAT_B, 90, {1.7, 2.5, 3.4}},
    {2, LHQ_CAT_B, 90, {1.7, 2.5, 3.4}}, {3, LHQ_CAT_B, 90, {1.7, 2.5, 3.4}},
    {0, LHQ_CAT_C, 30, {1.1, 1.3, 2.0}}, {1, LHQ_CAT_C, 30, {1.1, 1.3, 2.0}},
    {2, LHQ_CAT_C, 30, {1.1, 1.3, 2.0}}, {3, LHQ_CAT_C, 30, {1.1, 1.3, 2.0}},
};

static const struct {
    const char *id, *paragraph, *mode, *quantity;
} qinfo[] = {
    [Q_SP_ZETA] = {"short_period_damping", "3.2.2.1.2", "short_period", "zeta_sp"},
    [Q_CAP] = {"short_period_cap", "3.2.2.1.1", "short_period", "CAP (1/(s^2 g))"},
    [Q_SP_OMEGA] = {"short_period_frequency", "3.2.2.1.1", "short_period", "omega_nsp (rad/s)"},
    [Q_PH_ZETA] = {"phugoid", "3.2.1.2", "phugoid", "zeta_p; T2 (s) when unstable"},
    [Q_PH_T2] = {"phugoid", "3.2.1.2", "phugoid", ""},
    [Q_DR_ZETA] = {"dutch_roll_damping", "3.3.1.1", "dutch_roll", "zeta_d"},
    [Q_DR_ZW] = {"dutch_roll_zeta_omega", "3.3.1.1", "dutch_roll", "zeta_d omega_nd (rad/s)"},
    [Q_DR_OMEGA] = {"dutch_roll_frequency", "3.3.1.1", "dutch_roll", "omega_nd (rad/s)"},
    [Q_ROLL_TAU] = {"roll_mode_time_constant", "3.3.1.2", "roll", "tau_R (s)"},
    [Q_SPIRAL_T2] = {"spiral_time_to_double", "3.3.1.3", "spiral", "T2 (s; inf when stable)"},
    [Q_P_OSC] = {"roll_rate_oscillation", "3.3.2.2", "roll", "p_min / p_max after a step"},
};

/* level of one quantity: the best level whose row holds */
static void level_of(int q, double v, lhq_ac_class cls, lhq_category cat, double extra_min[4],
                     lhq_hq_result *r)
{
    r->criterion = qinfo[q].id;
    r->paragraph = qinfo[q].paragraph;
    r->mode = qinfo[q].mode;
    r->quantity = qinfo[q].quantity;
    r->value = v;
    r->level = 4;
    r->confirmed = 1;
    snprintf(r->boundary, sizeof r->boundary, "outside every Level 3 bound");
    if (isnan(v)) {
        r->level = 4;
        snprintf(r->boundary, sizeof r->boundary, "mode not found");
        return;
    }
    for (int L = 1; L <= 3; L++) {
        for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
            const row *w = &rows[i];
            if (w->q != q || w->level != L || !(w->classes & CL(cls)) || !(w->cats & CA(cat)))
                continue;
            double mn = w->min;
            if (extra_min && !isnan(mn))
                mn += extra_min[L];
            int ok = (isnan(mn) || v >= mn) && (isnan(w->max) || v <= w->max);
            if (ok) {
                r->level = L;
                r->confirmed = strcmp(w->tag, "M") != 0;
                if (!isnan(mn) && !isnan(w->max))
                    snprintf(r->boundary, sizeof r->boundary, "Level %d: %g to %g [%s]", L, mn,
                             w->max, w->tag);
                else if (!isnan(mn))
                    snprintf(r->boundary, sizeof r->boundary, "Level %d: >= %g [%s]", L, mn,
                             w->tag);
                else if (!isnan(w->max))
                    snprintf(r->boundary, sizeof r->boundary, "Level %d: <= %g [%s]", L, w->max,
                             w->tag);
                else
                    snprintf(r->boundary, sizeof r->boundary, "Level %d: no bound [%s]", L,
                             w->tag);
                return;
            }
        }
    }
}

/* the bounds of quantity q at one level: 0 when the table has no row */
static int bounds_of(int q, lhq_ac_class cls, lhq_category cat, int level, double *mn,
                     double *mx, int *confirmed)
{
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const row *w = &rows[i];
        if (w->q == q && w->level == level && (w->classes & CL(cls)) && (w->cats & CA(cat))) {
            *mn = w->min;
            *mx = w->max;
            *confirmed = strcmp(w->tag, "M") != 0;
            return 1;
        }
    }
    return 0;
}

lhq_status lhq_hq_sp_region(lhq_ac_class cls, lhq_category cat, int level, lhq_sp_region *out,
                            lhq_error *err)
{
    if ((int)cls < 0 || cls >= LHQ_CLASS_COUNT || (int)cat < 0 || cat >= LHQ_CAT_COUNT ||
        level < 1 || level > 3)
        return lhq_error_set(err, LHQ_EINVAL, "short-period region: class %d, category %d, "
                             "level %d", (int)cls, (int)cat, level);
    double wmax;
    int c1, c2;
    if (!bounds_of(Q_CAP, cls, cat, level, &out->cap_min, &out->cap_max, &c1) ||
        !bounds_of(Q_SP_OMEGA, cls, cat, level, &out->omega_min, &wmax, &c2))
        return lhq_error_set(err, LHQ_ERANGE, "short-period region: no Level %d bounds for "
                             "Class %s, Category %c", level, lhq_class_name(cls), 'A' + cat);
    out->confirmed = c1 && c2;
    return LHQ_OK;
}

lhq_status lhq_hq_evaluate(const lhq_hq_inputs *in, lhq_ac_class cls, lhq_category cat,
                           lhq_hq_eval *out, lhq_error *err)
{
    if (cls < 0 || cls >= LHQ_CLASS_COUNT || cat < 0 || cat >= LHQ_CAT_COUNT)
        return lhq_error_set(err, LHQ_EINVAL, "hq: class or category out of range");
    memset(out, 0, sizeof *out);
    lhq_hq_result *r = out->r;
    level_of(Q_SP_ZETA, in->sp_zeta, cls, cat, NULL, &r[out->n++]);
    level_of(Q_CAP, in->cap, cls, cat, NULL, &r[out->n++]);
    level_of(Q_SP_OMEGA, in->sp_omega_n, cls, cat, NULL, &r[out->n++]);
    /* phugoid: damping for Levels 1-2; an unstable one's time to double for Level 3 */
    lhq_hq_result ph;
    level_of(Q_PH_ZETA, in->ph_zeta, cls, cat, NULL, &ph);
    if (ph.level > 2 && !isnan(in->ph_re)) {
        double t2 = in->ph_re > 0 ? log(2.0) / in->ph_re : INFINITY;
        lhq_hq_result p3;
        level_of(Q_PH_T2, t2, cls, cat, NULL, &p3);
        if (p3.level <= 3) {
            ph.level = 3;
            ph.confirmed = p3.confirmed;
            snprintf(ph.boundary, sizeof ph.boundary, "zeta_p %.4g < 0; T2 %.4g s: %.50s",
                     in->ph_zeta, t2, p3.boundary);
        }
    }
    r[out->n++] = ph;
    /* dutch roll: zeta_d omega_nd minimum raised when omega_nd^2 |phi/beta| > 20 (M) */
    double x = in->dr_omega_n * in->dr_omega_n * in->phi_beta, extra[4] = {0};
    int adjusted = isfinite(x) && x > 20.0;
    if (adjusted) {
        extra[1] = 0.014 * (x - 20.0);
        extra[2] = 0.009 * (x - 20.0);
        extra[3] = 0.005 * (x - 20.0);
    }
    level_of(Q_DR_ZETA, in->dr_zeta, cls, cat, NULL, &r[out->n++]);
    level_of(Q_DR_ZW, in->dr_zeta * in->dr_omega_n, cls, cat, adjusted ? extra : NULL,
             &r[out->n]);
    if (adjusted) {
        r[out->n].confirmed = 0; /* the adjustment is recalled, not confirmed */
        size_t l = strlen(r[out->n].boundary);
        snprintf(r[out->n].boundary + l, sizeof r[out->n].boundary - l,
                 " (raised: omega^2|phi/beta| = %.4g > 20, M)", x);
    }
    out->n++;
    level_of(Q_DR_OMEGA, in->dr_omega_n, cls, cat, NULL, &r[out->n++]);
    level_of(Q_ROLL_TAU, in->roll_tau, cls, cat, NULL, &r[out->n++]);
    double t2s = isnan(in->spiral_re) ? NAN : in->spiral_re > 0 ? log(2.0) / in->spiral_re : INFINITY;
    level_of(Q_SPIRAL_T2, t2s, cls, cat, NULL, &r[out->n++]);
    if (!isnan(in->p_osc_ratio))
        level_of(Q_P_OSC, in->p_osc_ratio, cls, cat, NULL, &r[out->n++]);
    /* roll performance, Class IV (the other classes' tables are not in loadhq yet) */
    if (cls == LHQ_CLASS_IV && in->speed_range >= 0 && in->speed_range <= 3) {
        for (size_t i = 0; i < sizeof roll_iv / sizeof roll_iv[0]; i++) {
            if (roll_iv[i].range != in->speed_range || roll_iv[i].cat != (int)cat)
                continue;
            int a = 0;
            while (a < 5 && lhq_bank_angles[a] != roll_iv[i].angle)
                a++;
            if (a == 5)
                break; /* a table row for an angle lhq_roll_step does not time */
            /* not reached in the simulated time: worse than any level */
            double t = isnan(in->t_bank[a]) ? INFINITY : in->t_bank[a];
            lhq_hq_result *q = &r[out->n++];
            q->criterion = "roll_performance";
            q->paragraph = "3.3.4.1";
            q->mode = "roll";
            q->quantity = "time to bank (s)";
            q->value = t;
            q->confirmed = 1;
            q->level = 4;
            snprintf(q->boundary, sizeof q->boundary, "%g deg in more than %g s [V1]",
                     roll_iv[i].angle, roll_iv[i].t[2]);
            for (int L = 0; L < 3; L++)
                if (t <= roll_iv[i].t[L]) {
                    q->level = L + 1;
                    snprintf(q->boundary, sizeof q->boundary, "Level %d: %g deg in <= %g s [V1]",
                             L + 1, roll_iv[i].angle, roll_iv[i].t[L]);
                    break;
                }
            break;
        }
    }
    out->overall = 1;
    for (int i = 0; i < out->n; i++)
        if (r[i].level > out->overall)
            out->overall = r[i].level;
    return LHQ_OK;
}
