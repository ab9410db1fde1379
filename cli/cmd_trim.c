/* loadhq trim — steady level turn trim, Tables 2-2 and 2-4 of the seed. */
#include "verb.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const trim_opts[] = {"--trim", "--n", "--bank", "--turn-rate", "--compat", "--json",
                                        "--csv", "--format", NULL};

static const char trim_help[] =
    "usage: loadhq trim FILE [--n LIST | --bank LIST | --turn-rate LIST]\n"
    "                   [--manoeuvre M] [--gamma-deg G] [--beta-deg LIST]\n"
    "                   [--compat none|riemer1984] [--trim linear|nonlinear]\n"
    "                   [--json | --csv]\n"
    "\n"
    "Trim of a steady level turn (seed Appendix D, eqs D16-D55) or another steady\n"
    "manoeuvre (docs/manoeuvres.md).\n"
    "  --n LIST          stability-axis load factors, e.g. 1,1.5,2 or 1:3:0.5 (default 1)\n"
    "  --bank LIST       stability-axis bank angles, deg (negative: left turn)\n"
    "  --turn-rate LIST  turn rates, deg/s (negative: left turn)\n"
    "  --manoeuvre M     level-turn (default), climbing-turn, pull-up (wings level,\n"
    "                    q = (n - cos gamma) g/V; --n only, n < cos gamma: push-over)\n"
    "                    or sideslip (straight, beta given: bank and surfaces solved)\n"
    "  --gamma-deg G     flight-path angle, deg (climbing-turn, pull-up; default 0)\n"
    "  --beta-deg LIST   sideslip angles, deg (sideslip only: its cases)\n"
    "  --compat P        riemer1984 reproduces the thesis (theta_e = alpha_e kinematics)\n"
    "  --trim K          nonlinear: the trim of the 6-DOF equations (coordinated; the\n"
    "                    only one of table aerodynamics), with its thrust and throttle;\n"
    "                    linear: eqs D16-D55 (default for a derivatives: package)\n"
    "  --json, --csv     machine-readable output (docs/json.md)\n"
    "A point beyond the data (tables, CL_max, surface_limits) is flagged (BEYOND THE\n"
    "DATA; JSON beyond_data); the analysis verbs refuse it unless --allow-extrapolation.\n"
    "A package with an envelope: section also gets, for each point, the limit with the\n"
    "least margin (BINDING LIMIT; JSON binding_limit).\n"
    "Angles print in degrees, rates in deg/s.";

static double d(double rad)
{
    return cli_nz(rad / LHQ_DEG);
}

/* %.10g, or empty for NaN (CSV) */
typedef struct {
    char s[32];
} num_text;

static num_text num10(double v)
{
    num_text t = {""};
    if (isfinite(v))
        snprintf(t.s, sizeof t.s, "%.10g", v);
    return t;
}

static int trim_check(cli_ctx *c)
{
    if (cli_format_is(c, "m"))
        return cli_usage(c, "--format m is for linearize only");
    return CLI_OK;
}

static void trim_json(const cli_ctx *c, const lhq_trim *tr, jout *j)
{
    j_start(j, stdout);
    j_obj(j);
    j_kstr(j, "aircraft", c->ac->name);
    j_kstr(j, "file", c->o.file);
    j_kstr(j, "compat", lhq_compat_name(c->o.compat));
    const int level = c->o.manoeuvre == LHQ_MANOEUVRE_LEVEL_TURN;
    if (!level)
        j_kstr(j, "manoeuvre", lhq_manoeuvre_name(c->o.manoeuvre));
    j_karr(j, "cases");
    for (int i = 0; i < c->o.ncases; i++) {
        const lhq_trim *t = &tr[i];
        j_obj(j);
        j_knum(j, "n", t->n);
        j_knum(j, "alpha_deg", d(t->alpha));
        j_knum(j, "beta_deg", d(t->beta));
        j_knum(j, "phi_deg", d(t->phi));
        j_knum(j, "phi_stab_deg", d(t->phi_s));
        j_knum(j, "theta_deg", d(t->theta));
        j_knum(j, "n_body", t->n_body);
        j_knum(j, "turn_rate_deg_s", d(t->turn_rate));
        j_knum(j, "p_deg_s", d(t->p));
        j_knum(j, "q_deg_s", d(t->q));
        j_knum(j, "r_deg_s", d(t->r));
        j_knum(j, "delta_alpha_deg", d(t->dalpha));
        j_knum(j, "delta_delta_e_deg", d(t->dde));
        j_knum(j, "delta_e_deg", d(t->de));
        j_knum(j, "delta_r_deg", d(t->dr));
        j_knum(j, "delta_a_deg", d(t->da));
        j_kint(j, "iterations", t->iterations);
        if (t->nonlinear) { /* issue 12: the non-linear trim's thrust and throttle */
            char key[64];
            j_knum(j, cli_ukey(key, sizeof key, "thrust", LHQ_Q_FORCE),
                   cli_u(LHQ_Q_FORCE, t->thrust));
            j_knum(j, "throttle", t->throttle);
        }
        if (!level) {
            j_knum(j, "gamma_deg", d(t->gamma));
            j_knum(j, "elevator_gradient_deg_g", t->de_per_g / LHQ_DEG);
            j_knum(j, "elevator_gradient_turn_deg_g", t->de_per_g_turn / LHQ_DEG);
            j_knum(j, "manoeuvre_margin_pct_mac", 100.0 * t->manoeuvre_margin);
            /* the derivatives are about the cg: the point lies the margin behind it */
            j_knum(j, "manoeuvre_point_pct_mac", c->ac->cg_pct_mac + 100.0 * t->manoeuvre_margin);
        }
        cli_beyond_json(j, "beyond_data", t->beyond);
        if (c->ac->envelope.present) /* issue 11: a package with an envelope: */
            cli_binding_json(j, c->ac, t);
        j_end(j);
    }
    j_end(j);
    j_end(j);
}

static void trim_csv(const cli_ctx *c, const lhq_trim *tr)
{
    const int level = c->o.manoeuvre == LHQ_MANOEUVRE_LEVEL_TURN;
    printf("n,alpha_deg,beta_deg,phi_deg,phi_stab_deg,theta_deg,n_body,turn_rate_deg_s,"
           "p_deg_s,q_deg_s,r_deg_s,delta_alpha_deg,delta_delta_e_deg,delta_e_deg,"
           "delta_r_deg,delta_a_deg,iterations%s", level ? "" :
           ",manoeuvre,gamma_deg,elevator_gradient_deg_g,elevator_gradient_turn_deg_g,"
           "manoeuvre_margin_pct_mac,manoeuvre_point_pct_mac");
    const int nl = lhq_trim_is_nonlinear(c->ac); /* issue 12: thrust, throttle columns */
    if (nl)
        printf(",thrust_%s,throttle", lhq_unit_suffix(cli_units(), LHQ_Q_FORCE));
    putchar('\n');
    for (int i = 0; i < c->o.ncases; i++) {
        const lhq_trim *t = &tr[i];
        /* the deltas are NaN without a 1 g reference (table aerodynamics): empty */
        printf("%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%s,"
               "%s,%.10g,%.10g,%.10g,%d",
               t->n, d(t->alpha), d(t->beta), d(t->phi), d(t->phi_s), d(t->theta), t->n_body,
               d(t->turn_rate), d(t->p), d(t->q), d(t->r), num10(d(t->dalpha)).s,
               num10(d(t->dde)).s, d(t->de), d(t->dr), d(t->da), t->iterations);
        if (!level) /* NaN (a sideslip's gradients) prints as an empty field */
            printf(",%s,%.10g,%s,%s,%s,%s", lhq_manoeuvre_name(t->manoeuvre), d(t->gamma),
                   num10(t->de_per_g / LHQ_DEG).s, num10(t->de_per_g_turn / LHQ_DEG).s,
                   num10(100.0 * t->manoeuvre_margin).s,
                   num10(c->ac->cg_pct_mac + 100.0 * t->manoeuvre_margin).s);
        if (nl)
            printf(",%s,%s", num10(cli_u(LHQ_Q_FORCE, t->thrust)).s, num10(t->throttle).s);
        putchar('\n');
    }
}

static void trim_text(const cli_ctx *c, const lhq_trim *tr)
{
    const int nc = c->o.ncases;
    const lhq_manoeuvre man = c->o.manoeuvre;
    if (man == LHQ_MANOEUVRE_LEVEL_TURN)
        printf("%s — steady level turn trim (compat: %s)\n\n", c->ac->name,
               lhq_compat_name(c->o.compat));
    else if (man == LHQ_MANOEUVRE_SIDESLIP)
        printf("%s — steady sideslip trim (compat: %s)\n\n", c->ac->name,
               lhq_compat_name(c->o.compat));
    else
        printf("%s — steady %s trim, gamma = %g deg (compat: %s)\n\n", c->ac->name,
               man == LHQ_MANOEUVRE_PULL_UP ? "pull-up" : "climbing turn",
               d(c->o.gamma), lhq_compat_name(c->o.compat));
    if (c->ac->aero_kind == LHQ_AERO_TABLES) {
        puts("Delta alpha solver table left out: table aerodynamics have no 1 g reference trim");
    } else {
        puts("Delta alpha solver (seed Table 2-2 layout; deltas from the 1 g trim)");
        puts("  DELTA ALPHA  DELTA STAB   STABILITY AXIS        BODY AXIS");
        puts("  (DEG)        (DEG)        LOAD (G)  BANK (DEG)  LOAD (G)  BANK (DEG)");
        for (int i = 0; i < nc; i++) {
            const lhq_trim *t = &tr[i];
            printf("  %9.2f  %10.2f   %8.2f  %10.1f  %8.2f  %10.1f\n", d(t->dalpha), d(t->dde),
                   t->n, d(t->phi_s), cli_nz(t->n_body), d(t->phi));
        }
    }
    puts("\nBody axes equilibrium values (seed Table 2-4 layout; load factor in stability axes)");
    puts("  LOAD    ALPHA    BETA     BANK     P        Q        R        ELEV     RUDDER   "
         "AILERON  THETA    TURN RATE  ITER");
    puts("  (G)     (DEG)    (DEG)    (DEG)    (DEG/S)  (DEG/S)  (DEG/S)  (DEG)    (DEG)    "
         "(DEG)    (DEG)    (DEG/S)");
    for (int i = 0; i < nc; i++) {
        const lhq_trim *t = &tr[i];
        printf("  %-6.3g %7.3f  %7.3f  %7.3f  %7.3f  %7.3f  %7.3f  %7.3f  %7.3f  %7.3f  %7.3f  "
               "%9.3f  %4d\n",
               t->n, d(t->alpha), d(t->beta), d(t->phi), d(t->p), d(t->q), d(t->r), d(t->de),
               d(t->dr), d(t->da), d(t->theta), d(t->turn_rate), t->iterations);
    }
    if (lhq_trim_is_nonlinear(c->ac)) {
        /* issue 12: what the non-linear trim solves beside the attitude */
        puts("\nNon-linear trim (the 6-DOF equations): thrust along the thrust line");
        printf("  LOAD    THRUST (%s)  THROTTLE\n", cli_ulabel(LHQ_Q_FORCE));
        for (int i = 0; i < nc; i++) {
            const lhq_trim *t = &tr[i];
            printf("  %-6.3g %12.1f  ", t->n, cli_u(LHQ_Q_FORCE, t->thrust));
            if (isfinite(t->throttle))
                printf("%8.4f\n", t->throttle);
            else
                printf("%8s\n", "-");
        }
    }
    if (man != LHQ_MANOEUVRE_LEVEL_TURN && man != LHQ_MANOEUVRE_SIDESLIP &&
        lhq_trim_is_nonlinear(c->ac)) {
        puts("\nElevator per g and manoeuvre margin left out: the non-linear trim does not "
             "solve them");
    } else if (man != LHQ_MANOEUVRE_LEVEL_TURN && man != LHQ_MANOEUVRE_SIDESLIP) {
        /* the manoeuvre-point quantities (docs/manoeuvres.md) */
        puts("\nElevator per g and stick-fixed manoeuvre margin (local derivatives at the trim)");
        puts("  LOAD    GAMMA    ELEV PER G  ELEV PER G IN  MANOEUVRE MARGIN  MANOEUVRE POINT");
        puts("  (G)     (DEG)    (DEG/G)     A TURN (DEG/G) (% MAC)           (% MAC)");
        for (int i = 0; i < nc; i++) {
            const lhq_trim *t = &tr[i];
            const double hm = c->ac->cg_pct_mac + 100.0 * t->manoeuvre_margin;
            printf("  %-6.3g %7.3f  %10.4f  %13.4f  %16.2f  ", t->n, d(t->gamma),
                   cli_nz(t->de_per_g / LHQ_DEG), cli_nz(t->de_per_g_turn / LHQ_DEG),
                   cli_nz(100.0 * t->manoeuvre_margin));
            if (isfinite(hm)) /* the cg is informational in a package: may be absent */
                printf("%15.2f\n", hm);
            else
                printf("%15s\n", "-");
        }
    }
    for (int i = 0, first = 1; i < nc; i++) {
        /* analyses refuse these points unless --allow-extrapolation */
        char what[LHQ_ERRMSG_MAX];
        if (!tr[i].beyond)
            continue;
        lhq_trim_beyond_text(c->ac, &tr[i], tr[i].beyond, what, sizeof what);
        printf("%sBEYOND THE DATA at n = %g: %s\n", first ? "\n" : "", tr[i].n, what);
        first = 0;
    }
    if (c->ac->envelope.present) { /* issue 11: the limit nearest each point */
        putchar('\n');
        for (int i = 0; i < nc; i++)
            cli_binding_text(c->ac, &tr[i]);
    }
}

static int trim_print(const cli_ctx *c, const lhq_trim *tr)
{
    if (cli_format_is(c, "json")) {
        jout j;
        trim_json(c, tr, &j);
        if (j_finish(&j))
            return CLI_EDATA;
    } else if (cli_format_is(c, "csv")) {
        trim_csv(c, tr);
    } else {
        trim_text(c, tr);
    }
    return CLI_OK;
}

static int trim_run(cli_ctx *c)
{
    lhq_trim *tr = malloc(sizeof(lhq_trim) * (size_t)c->o.ncases);
    int rc = tr ? CLI_OK : CLI_EDATA;
    for (int i = 0; rc == CLI_OK && i < c->o.ncases; i++) {
        lhq_error e;
        if (lhq_trim_solve(c->ac, &c->o.cases[i], c->o.compat, &tr[i], &e) != LHQ_OK)
            rc = cli_fail(&e);
    }
    if (rc == CLI_OK)
        rc = trim_print(c, tr);
    free(tr);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char trim_examples[] =
    "  loadhq trim data/a7d.yaml --n 1:3:0.5                  # Tables 2-2 and 2-4\n"
    "  loadhq trim data/a7d.yaml --bank 30,45,60 --json\n"
    "  loadhq trim data/a7d.yaml --manoeuvre pull-up --n 2,3 --csv\n";

static const cli_verb trim_verb = {
    .name = "trim",
    .help = trim_help,
    .examples = trim_examples,
    .options = trim_opts,
    .flags = CLI_VERB_AIRCRAFT,
    .check = trim_check,
    .run = trim_run,
};

int cmd_trim(int argc, char **argv)
{
    return cli_verb_main(&trim_verb, argc, argv);
}
