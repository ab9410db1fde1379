/* loadhq flighttest — predictions beside the measured values of a flight test. */
#include "cli.h"
#include "datadir.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const ft_opts[] = {"--allow-extrapolation", "--compat", "--json", "--data", NULL};

static void ft_help(void)
{
    puts("usage: loadhq flighttest FILE [--data FLIGHTTEST.yaml] [--compat P] [--json]\n"
         "\n"
         "Predicted against measured, with differences: equilibrium alpha, p, q, r in the\n"
         "steady turns, and short-period / dutch-roll omega_n, zeta, T_d, n/alpha, |phi/beta|\n"
         "at the measured load factor and configuration.  --data defaults to the A-7D's\n"
         "(seed Tables 4-2, 4-3).  The predictions use the aircraft file's weight.");
}

typedef struct {
    const char *what;
    double n;
    const char *fcs;
    double pred, meas;
    int estimate;
} row;

int cmd_flighttest(int argc, char **argv)
{
    cli_opts o;
    if (cli_parse(argc, argv, 2, "flighttest", ft_opts, &o))
        return CLI_EUSAGE;
    if (o.help) {
        ft_help();
        return CLI_OK;
    }
    const char *data = o.ftdata ? o.ftdata : cli_data_file("flighttest", "a7d-flight-test.yaml");
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_flighttest *ft = malloc(sizeof *ft);
    lhq_point *p = malloc(sizeof *p);
    row *rows = malloc(sizeof(row) * 8 * LHQ_FT_MAX);
    int nr = 0, rc = CLI_EDATA;
    lhq_error e;
    if (!ac || !ft || !p || !rows || cli_load(&o, ac))
        goto out;
    if (lhq_flighttest_load(data, ft, &e) != LHQ_OK)
        goto fail;
    for (int i = 0; i < ft->neq; i++) {
        const lhq_ft_equilibrium *q = &ft->eq[i];
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, q->n};
        lhq_trim t;
        if (lhq_trim_solve(ac, &s, o.compat, &t, &e) != LHQ_OK)
            goto fail;
        const struct { const char *w; double pr, me; } v[4] = {
            {"alpha (deg)", t.alpha / LHQ_DEG, q->alpha_deg}, {"p (deg/s)", t.p / LHQ_DEG, q->p_deg_s},
            {"q (deg/s)", t.q / LHQ_DEG, q->q_deg_s}, {"r (deg/s)", t.r / LHQ_DEG, q->r_deg_s}};
        for (int k = 0; k < 4; k++)
            if (!isnan(v[k].me))
                rows[nr++] = (row){v[k].w, q->n, "trim", v[k].pr, v[k].me, 0};
    }
    for (int i = 0; i < ft->nmodes; i++) {
        const lhq_ft_mode *q = &ft->modes[i];
        int cfg = lhq_point_config(ac, q->fcs);
        if (cfg < LHQ_FCS_BASIC) {
            fprintf(stderr, "loadhq: %s: configuration '%s' is not defined in %s\n", data, q->fcs,
                    o.file);
            goto out;
        }
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, q->n};
        lhq_hqparams h;
        if (lhq_point_run(ac, &s, o.compat, cfg, p, &e) != LHQ_OK ||
            lhq_hqparams_compute(ac, p, cfg, &h, &e) != LHQ_OK)
            goto fail;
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
                rows[nr++] = (row){v[k].w, q->n, q->fcs, v[k].pr, v[k].me,
                                   k == 1 && q->pilot_estimate};
    }
    if (strcmp(o.format, "json") == 0) {
        jout j;
        j_start(&j, stdout);
        j_obj(&j);
        j_kstr(&j, "aircraft", ac->name);
        j_kstr(&j, "flight_test", ft->name);
        j_kstr(&j, "compat", lhq_compat_name(o.compat));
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
        if (j_finish(&j))
            goto out;
    } else {
        printf("%s against %s (compat: %s)\n", ac->name, ft->name, lhq_compat_name(o.compat));
        printf("  %-30s %-6s %-11s %12s %12s %12s %9s\n", "QUANTITY", "N (G)", "FCS",
               "PREDICTED", "MEASURED", "DIFFERENCE", "DIFF (%)");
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
    rc = CLI_OK;
    goto out;
fail:
    fprintf(stderr, "loadhq: %s\n", e.msg);
out:
    free(ac);
    free(ft);
    free(p);
    free(rows);
    return rc;
}
