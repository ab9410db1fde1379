/* loadhq gains — static gain from each pilot input to each surface of the
 * flight control system alone (the seed's Chapter III conversion table). */
#include "verb.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const gains_opts[] = {"--allow-extrapolation", "--n", "--bank", "--turn-rate", "--fcs", "--json",
                                         "--compat", NULL};

static const char gains_help[] =
    "usage: loadhq gains FILE --fcs NAME [--n N | --bank DEG | --turn-rate DEG_S] [--json]\n"
    "\n"
    "Static gain (s -> 0) from each pilot input to each surface through the flight\n"
    "control system alone, the aircraft's signals held at zero, in rad per input unit\n"
    "(rad/lb) and in dB (20 log10).  The seed's Chapter III table lists -dB: the number\n"
    "to add to an output/pilot-force Bode magnitude to get output/surface.  Gains\n"
    "scheduled against the trim (flight_control schedules) are taken at the operating point.\n"
    "A surface an integrator reaches from the input has no finite static gain (null).";

typedef double gainset[LHQ_NU_AIRCRAFT][LHQ_FCS_MAX_INPUTS];

static const char *const surf[LHQ_NU_AIRCRAFT] = {"delta_e", "delta_r", "delta_a"};

static int gains_check(cli_ctx *c)
{
    if (!cli_format_is(c, "json") && !cli_format_is(c, "text"))
        return cli_usage(c, "--csv is not available; use --json");
    return CLI_OK;
}

/* one input-to-surface gain: a JSON object or a text row */
static void gain_row(const cli_ctx *c, jout *jw, int json, double n, int k, int j, double v)
{
    const char *input = c->ac->fcs.inputs[k].name;
    double db = (isfinite(v) && v != 0.0) ? 20.0 * log10(fabs(v)) : NAN;
    if (json) {
        j_obj(jw);
        j_kstr(jw, "input", input);
        j_kstr(jw, "output", surf[j]);
        j_knum(jw, "rad_per_lb", v);
        j_knum(jw, "db", db);
        j_end(jw);
        return;
    }
    char a[32], b[32];
    if (isfinite(v))
        snprintf(a, sizeof a, "%.6g", cli_nz(v));
    else
        snprintf(a, sizeof a, "none (integrator)");
    if (isfinite(db))
        snprintf(b, sizeof b, "%.2f", db);
    else
        snprintf(b, sizeof b, "-");
    printf("  %-8.4g %-10s %-10s %18s %12s\n", n, input, surf[j], a, b);
}

static void gains_print(const cli_ctx *c, const gainset *g, const double *nn)
{
    const int json = cli_format_is(c, "json");
    jout jw;
    j_start(&jw, stdout);
    if (json) {
        j_obj(&jw);
        j_kstr(&jw, "aircraft", c->ac->name);
        j_kstr(&jw, "file", c->o.file);
        j_kstr(&jw, "compat", lhq_compat_name(c->o.compat));
        j_kstr(&jw, "fcs", c->fnames[0]);
        j_karr(&jw, "cases");
    } else {
        printf("%s — static gains of the flight control system, fcs %s\n", c->ac->name,
               c->fnames[0]);
        printf("  %-8s %-10s %-10s %18s %12s\n", "N (G)", "INPUT", "SURFACE", "GAIN (RAD/UNIT)",
               "GAIN (DB)");
    }
    for (int i = 0; i < c->o.ncases; i++) {
        if (json) {
            j_obj(&jw);
            j_knum(&jw, "n", nn[i]);
            j_karr(&jw, "gains");
        }
        for (int k = 0; k < c->ac->fcs.ninputs; k++)
            for (int j = 0; j < LHQ_NU_AIRCRAFT; j++)
                gain_row(c, &jw, json, nn[i], k, j, g[i][j][k]);
        if (json) {
            j_end(&jw);
            j_end(&jw);
        }
    }
    if (json) {
        j_end(&jw);
        j_end(&jw);
        j_finish(&jw);
    }
}

static int gains_run(cli_ctx *c)
{
    if (c->ac->aero_kind == LHQ_AERO_TABLES) /* issue 12 */
        return cli_refuse_tables(c, "the gains are scheduled on the linear trim of a "
                                 "derivatives: package");
    if (c->cfg[0] == LHQ_FCS_BASIC || c->nf != 1)
        return cli_usage(c, "--fcs: give one configuration of the file's flight control system");
    /* compute every case first: nothing reaches stdout when one fails */
    gainset *g = malloc(sizeof *g * (size_t)c->o.ncases);
    double *nn = malloc(sizeof *nn * (size_t)c->o.ncases);
    int rc = g && nn ? CLI_OK : CLI_EDATA;
    for (int i = 0; rc == CLI_OK && i < c->o.ncases; i++) {
        lhq_trim t;
        lhq_error e;
        if (lhq_trim_solve(c->ac, &c->o.cases[i], c->o.compat, &t, &e) != LHQ_OK ||
            lhq_trim_check_data(c->ac, &t, 0, &e) != LHQ_OK ||
            lhq_fcs_static_gains(c->ac, &t, c->cfg[0], g[i], &e) != LHQ_OK)
            rc = cli_fail(&e);
        else
            nn[i] = t.n;
    }
    if (rc == CLI_OK)
        gains_print(c, g, nn);
    free(g);
    free(nn);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char gains_examples[] =
    "  loadhq gains data/a7d.yaml --n 1,2,3 --fcs mechanical   # the Chapter III gain table\n";

static const cli_verb gains_verb = {
    .name = "gains",
    .help = gains_help,
    .examples = gains_examples,
    .options = gains_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .check = gains_check,
    .run = gains_run,
};

int cmd_gains(int argc, char **argv)
{
    return cli_verb_main(&gains_verb, argc, argv);
}
