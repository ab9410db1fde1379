/* loadhq flighttest — predictions beside the measured values of a flight test. */
#include "verb.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const ft_opts[] = {"--allow-extrapolation", "--compat", "--json", "--data", NULL};

static const char ft_help[] =
    "usage: loadhq flighttest FILE [--data FLIGHTTEST.yaml] [--compat P] [--json]\n"
    "\n"
    "Predicted against measured, with differences: equilibrium alpha, p, q, r in the\n"
    "steady turns, and short-period / dutch-roll omega_n, zeta, T_d, n/alpha, |phi/beta|\n"
    "at the measured load factor and configuration.  --data defaults to\n"
    "a7d-flight-test.yaml of the data directory (seed Tables 4-2, 4-3).  The\n"
    "predictions use the aircraft file's weight.";

typedef struct {
    const char *what;
    double n;
    const char *fcs;
    double pred, meas;
    int estimate;
} row;

/* the predicted trim beside each measured equilibrium (seed Table 4-2) */
static int ft_equilibria(const cli_ctx *c, const lhq_flighttest *ft, row *rows, int *nr)
{
    for (int i = 0; i < ft->neq; i++) {
        const lhq_ft_equilibrium *q = &ft->eq[i];
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, q->n};
        lhq_trim t;
        lhq_error e;
        if (lhq_trim_solve(c->ac, &s, c->o.compat, &t, &e) != LHQ_OK)
            return cli_fail(&e);
        const struct { const char *w; double pr, me; } v[4] = {
            {"alpha (deg)", t.alpha / LHQ_DEG, q->alpha_deg}, {"p (deg/s)", t.p / LHQ_DEG, q->p_deg_s},
            {"q (deg/s)", t.q / LHQ_DEG, q->q_deg_s}, {"r (deg/s)", t.r / LHQ_DEG, q->r_deg_s}};
        for (int k = 0; k < 4; k++)
            if (!isnan(v[k].me))
                rows[(*nr)++] = (row){v[k].w, q->n, "trim", v[k].pr, v[k].me, 0};
    }
    return CLI_OK;
}

/* the predicted mode beside each measured one (seed Table 4-3) */
static int ft_modes(const cli_ctx *c, const char *data, const lhq_flighttest *ft, lhq_point *p,
                    row *rows, int *nr)
{
    for (int i = 0; i < ft->nmodes; i++) {
        const lhq_ft_mode *q = &ft->modes[i];
        int cfg = lhq_point_config(c->ac, q->fcs);
        if (cfg < LHQ_FCS_BASIC) {
            fprintf(stderr, "loadhq: %s: configuration '%s' is not defined in %s\n", data, q->fcs,
                    c->o.file);
            return CLI_EDATA;
        }
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, q->n};
        lhq_hqparams h;
        lhq_error e;
        if (lhq_point_run(c->ac, &s, c->o.compat, cfg, p, &e) != LHQ_OK ||
            lhq_hqparams_compute(c->ac, p, cfg, &h, &e) != LHQ_OK)
            return cli_fail(&e);
        int sp = strcmp(q->mode, "short_period") == 0;
        const lhq_mode *md = lhq_modes_find(&p->modal, sp ? LHQ_MODE_SHORT_PERIOD
                                                          : LHQ_MODE_DUTCH_ROLL);
        if (!md)
            continue;
        const struct { const char *w; double pr, me; } v[5] = {
            {sp ? "short period omega_n (rad/s)" : "dutch roll omega_n (rad/s)", md->omega_n, q->omega_n},
            {sp ? "short period zeta" : "dutch roll zeta", md->zeta, q->zeta},
            {sp ? "short period T_d (s)" : "dutch roll T_d (s)", md->period, q->t_d},
            {"n/alpha (g/rad)", h.n_alpha, q->n_alpha},
            {"dutch roll |phi/beta|", h.phi_beta_eigvec, q->phi_beta}};
        for (int k = 0; k < 5; k++)
            if (!isnan(v[k].me))
                rows[(*nr)++] = (row){v[k].w, q->n, q->fcs, v[k].pr, v[k].me,
                                      k == 1 && q->pilot_estimate};
    }
    return CLI_OK;
}

static int ft_json(const cli_ctx *c, const lhq_flighttest *ft, const row *rows, int nr)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", c->ac->name);
    j_kstr(&j, "flight_test", ft->name);
    j_kstr(&j, "compat", lhq_compat_name(c->o.compat));
    j_karr(&j, "rows");
    for (int i = 0; i < nr; i++) {
        j_obj(&j);
        j_kstr(&j, "quantity", rows[i].what);
        j_knum(&j, "n", rows[i].n);
        j_kstr(&j, "fcs", rows[i].fcs);
        j_knum(&j, "predicted", rows[i].pred);
        j_knum(&j, "measured", rows[i].meas);
        j_knum(&j, "difference", rows[i].pred - rows[i].meas);
        j_kbool(&j, "pilot_estimate", rows[i].estimate);
        j_end(&j);
    }
    j_end(&j);
    j_end(&j);
    return j_finish(&j) ? CLI_EDATA : CLI_OK;
}

static void ft_text(const cli_ctx *c, const lhq_flighttest *ft, const row *rows, int nr)
{
    printf("%s against %s (compat: %s)\n", c->ac->name, ft->name, lhq_compat_name(c->o.compat));
    printf("  %-30s %-6s %-11s %12s %12s %12s %9s\n", "QUANTITY", "N (G)", "FCS", "PREDICTED",
           "MEASURED", "DIFFERENCE", "DIFF (%)");
    for (int i = 0; i < nr; i++) {
        const row *r = &rows[i];
        double d = r->pred - r->meas;
        char pct[16] = "-";
        if (r->meas != 0.0)
            snprintf(pct, sizeof pct, "%+.0f", 100.0 * d / fabs(r->meas));
        printf("  %-30s %-6g %-11s %12.4g %12.4g %+12.4g %9s%s\n", r->what, r->n, r->fcs,
               cli_nz(r->pred), r->meas, cli_nz(d), pct, r->estimate ? "  (pilot estimate)" : "");
    }
}

static int ft_run(cli_ctx *c)
{
    const char *data = c->o.ftdata ? c->o.ftdata : LOADHQ_DATADIR "/a7d-flight-test.yaml";
    lhq_flighttest *ft = malloc(sizeof *ft);
    lhq_point *p = malloc(sizeof *p);
    row *rows = malloc(sizeof(row) * 8 * LHQ_FT_MAX);
    int nr = 0, rc = CLI_EDATA;
    lhq_error e;
    if (ft && p && rows) {
        if (lhq_flighttest_load(data, ft, &e) != LHQ_OK)
            rc = cli_fail(&e);
        else
            rc = ft_equilibria(c, ft, rows, &nr);
        if (rc == CLI_OK)
            rc = ft_modes(c, data, ft, p, rows, &nr);
        if (rc == CLI_OK && cli_format_is(c, "json"))
            rc = ft_json(c, ft, rows, nr);
        else if (rc == CLI_OK)
            ft_text(c, ft, rows, nr);
    }
    free(ft);
    free(p);
    free(rows);
    return rc;
}

static const cli_verb flighttest_verb = {
    .name = "flighttest",
    .help = ft_help,
    .options = ft_opts,
    .flags = CLI_VERB_AIRCRAFT,
    .run = ft_run,
};

int cmd_flighttest(int argc, char **argv)
{
    return cli_verb_main(&flighttest_verb, argc, argv);
}
