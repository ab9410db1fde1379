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
    "at the measured load factor and configuration.  --data defaults to the\n"
    "flight test the aircraft file names (report.flight_test).  The\n"
    "predictions use the aircraft file's weight.";

static int ft_json(const cli_ctx *c, const lhq_flighttest *ft, const lhq_ft_row *rows, int nr)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", c->ac->name);
    j_kstr(&j, "file", c->o.file);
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

static void ft_text(const cli_ctx *c, const lhq_flighttest *ft, const lhq_ft_row *rows, int nr)
{
    printf("%s against %s (compat: %s)\n", c->ac->name, ft->name, lhq_compat_name(c->o.compat));
    printf("  %-30s %-6s %-11s %12s %12s %12s %9s\n", "QUANTITY", "N (G)", "FCS", "PREDICTED",
           "MEASURED", "DIFFERENCE", "DIFF (%)");
    for (int i = 0; i < nr; i++) {
        const lhq_ft_row *r = &rows[i];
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
    if (c->ac->aero_kind == LHQ_AERO_TABLES) /* issue 12 */
        return cli_refuse_tables(c, "the flight-test comparison needs the linear trim of a "
                                 "derivatives: package");
    /* the measured data belong to the aircraft: its package names them */
    const char *data = c->o.ftdata ? c->o.ftdata : c->ac->report.flight_test;
    if (!data[0])
        return cli_usage(c, "--data: %s names no flight test (report.flight_test); give --data FILE",
                         c->o.file);
    lhq_flighttest *ft = malloc(sizeof *ft);
    lhq_point *p = malloc(sizeof *p);
    lhq_ft_row *rows = malloc(sizeof *rows * LHQ_FT_ROWS_MAX);
    int nr = 0, rc = CLI_EDATA;
    lhq_error e;
    if (ft && p && rows) {
        if (lhq_flighttest_load(data, ft, &e) != LHQ_OK)
            rc = cli_fail(&e);
        else if (lhq_flighttest_compare(c->ac, c->o.compat, ft, data, p, rows, &nr, &e))
            rc = cli_fail(&e);
        else
            rc = CLI_OK;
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

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char ft_examples[] =
    "  loadhq flighttest data/a7d.yaml --compat riemer1984     # Tables 4-2, 4-3\n";

static const cli_verb flighttest_verb = {
    .name = "flighttest",
    .help = ft_help,
    .examples = ft_examples,
    .options = ft_opts,
    .flags = CLI_VERB_AIRCRAFT,
    .run = ft_run,
};

int cmd_flighttest(int argc, char **argv)
{
    return cli_verb_main(&flighttest_verb, argc, argv);
}
