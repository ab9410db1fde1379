/* loadhq report — the flight-test comparison (seed Tables 4-2, 4-3):
 * equilibrium alpha, p, q, r in the steady turns, and the short-period /
 * Dutch-roll omega_n, zeta, T_d, n/alpha, |phi/beta| at each measured load
 * factor and configuration, predicted beside measured. */
#include "report/report_page.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "loadhq/flighttest.h"
#include "loadhq/hqparams.h"
#include "loadhq/modes.h"
#include "loadhq/trim.h"

static double nz(double x)
{
    return (x < 1e-12 && x > -1e-12) ? 0.0 : x;
}

typedef struct {
    const char *what;
    double n;
    const char *fcs;
    double pred, meas;
    int estimate;
} ft_row;

static void ft_print(FILE *h, const ft_row *r)
{
    double d = r->pred - r->meas;
    char pct[16] = "-";
    if (r->meas != 0.0)
        snprintf(pct, sizeof pct, "%+.0f", 100.0 * d / fabs(r->meas));
    fprintf(h, "<tr><td>%s</td><td class=\"n\">%g</td><td>", r->what, r->n);
    lhq_rep_esc(h, r->fcs);
    fprintf(h, "</td><td class=\"n\">%.4g</td><td class=\"n\">%.4g</td><td class=\"n\">%+.4g"
               "</td><td class=\"n\">%s</td><td>%s</td></tr>\n",
            nz(r->pred), r->meas, nz(d), pct, r->estimate ? "pilot estimate" : "");
}

/* The rows of the comparison; *nr of them. */
static lhq_status ft_rows(lhq_report_page *pg, const char *path, const lhq_flighttest *ft,
                          ft_row *rows, int *nr, lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    lhq_compat compat = pg->o->compat;
    lhq_point *p = &pg->work[0];
    lhq_status st;
    for (int i = 0; i < ft->neq; i++) {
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
                rows[(*nr)++] = (ft_row){v[k].w, q->n, "trim", v[k].pr, v[k].me, 0};
    }
    for (int i = 0; i < ft->nmodes; i++) {
        const lhq_ft_mode *q = &ft->modes[i];
        int cfg = lhq_point_config(ac, q->fcs);
        if (cfg < LHQ_FCS_BASIC)
            return lhq_error_set(err, LHQ_EVALUE, "%s: configuration '%s' is not defined in %s",
                                 path, q->fcs, ac->source);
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
                rows[(*nr)++] = (ft_row){v[k].w, q->n, q->fcs, v[k].pr, v[k].me,
                                         k == 1 && q->pilot_estimate};
    }
    return LHQ_OK;
}

lhq_status lhq_rep_sec_flighttest(lhq_report_page *pg, lhq_error *err)
{
    lhq_rep_section(pg, "flight test", "ft", "Flight test (Tables 4-2, 4-3)");
    FILE *h = pg->html;
    const char *path = pg->o->flight_test ? pg->o->flight_test : pg->ac->report.flight_test;
    if (!path[0]) {
        fputs("<p>The data file names no flight test (<code>report.flight_test</code>).</p>\n",
              h);
        return LHQ_OK;
    }
    lhq_flighttest *ft = malloc(sizeof *ft);
    ft_row *rows = malloc(sizeof *rows * 8 * LHQ_FT_MAX);
    int nr = 0;
    lhq_error e;
    lhq_status st = (ft && rows) ? LHQ_OK : lhq_error_set(&e, LHQ_ENOMEM, "out of memory");
    if (!st)
        st = lhq_flighttest_load(path, ft, &e);
    if (!st)
        st = ft_rows(pg, path, ft, rows, &nr, &e);
    if (st) {
        lhq_error_set(err, st, "section 'flight test' failed (no report written): %s", e.msg);
    } else {
        fputs("<p>", h);
        lhq_rep_esc(h, pg->ac->name);
        fputs(" against ", h);
        lhq_rep_esc(h, ft->name);
        fprintf(h, " (compat: %s)</p>\n<table><tr><th>QUANTITY</th><th>N (G)</th><th>FCS</th>"
                   "<th>PREDICTED</th><th>MEASURED</th><th>DIFFERENCE</th><th>DIFF (%%)</th>"
                   "<th></th></tr>\n", lhq_compat_name(pg->o->compat));
        for (int i = 0; i < nr; i++)
            ft_print(h, &rows[i]);
        fputs("</table>\n", h);
    }
    free(ft);
    free(rows);
    return st;
}
