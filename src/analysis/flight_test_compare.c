/* loadhq — the predictions beside the measured values of a flight test
 * (include/loadhq/flighttest.h), as `loadhq flighttest` and the report
 * tabulate them. */
#include "loadhq/flighttest.h"
#include "loadhq/hqparams.h"
#include "loadhq/units.h"

#include <math.h>
#include <string.h>

lhq_status lhq_flighttest_compare(const lhq_aircraft *ac, lhq_compat compat,
                                  const lhq_flighttest *ft, const char *ft_path,
                                  lhq_point *p, lhq_ft_row *rows, int *nr, lhq_error *err)
{
    lhq_status st;
    *nr = 0;
    for (int i = 0; i < ft->neq; i++) { /* Table 4-2: the trimmed turn */
        const lhq_ft_equilibrium *q = &ft->eq[i];
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, q->n};
        lhq_trim t;
        if ((st = lhq_trim_solve(ac, &s, compat, &t, err)))
            return st;
        const struct { const char *w; double pr, me; } v[4] = {
            {"alpha (deg)", t.alpha / LHQ_DEG, q->alpha_deg}, {"p (deg/s)", t.p / LHQ_DEG, q->p_deg_s},
            {"q (deg/s)", t.q / LHQ_DEG, q->q_deg_s}, {"r (deg/s)", t.r / LHQ_DEG, q->r_deg_s}};
        for (int k = 0; k < 4; k++)
            if (!isnan(v[k].me))
                rows[(*nr)++] = (lhq_ft_row){v[k].w, q->n, "trim", v[k].pr, v[k].me, 0};
    }
    for (int i = 0; i < ft->nmodes; i++) { /* Table 4-3: the modes at the configuration */
        const lhq_ft_mode *q = &ft->modes[i];
        int cfg = lhq_point_config(ac, q->fcs);
        if (cfg < LHQ_FCS_BASIC)
            return lhq_error_set(err, LHQ_EVALUE, "%s: configuration '%s' is not defined in %s",
                                 ft_path, q->fcs, ac->source);
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, q->n};
        lhq_hqparams hq;
        if ((st = lhq_point_run(ac, &s, compat, cfg, p, err)) ||
            (st = lhq_hqparams_compute(ac, p, cfg, &hq, err)))
            return st;
        int sp = strcmp(q->mode, "short_period") == 0;
        const lhq_mode *md = lhq_modes_find(&p->modal, sp ? LHQ_MODE_SHORT_PERIOD
                                                          : LHQ_MODE_DUTCH_ROLL);
        if (!md)
            continue;
        const struct { const char *w; double pr, me; } v[5] = {
            {sp ? "short period omega_n (rad/s)" : "dutch roll omega_n (rad/s)", md->omega_n, q->omega_n},
            {sp ? "short period zeta" : "dutch roll zeta", md->zeta, q->zeta},
            {sp ? "short period T_d (s)" : "dutch roll T_d (s)", md->period, q->t_d},
            {"n/alpha (g/rad)", hq.n_alpha, q->n_alpha},
            {"dutch roll |phi/beta|", hq.phi_beta_eigvec, q->phi_beta}};
        for (int k = 0; k < 5; k++)
            if (!isnan(v[k].me))
                rows[(*nr)++] = (lhq_ft_row){v[k].w, q->n, q->fcs, v[k].pr, v[k].me,
                                             k == 1 && q->pilot_estimate};
    }
    return LHQ_OK;
}
