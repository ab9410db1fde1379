/* loadhq nltrim, nllinearize, nlsim — the non-linear 6-DOF model
 * (docs/nonlinear-model.md): its steady-turn trim beside the linear trim,
 * its numerical linearization, and its time response beside the linear
 * prediction (the seed's recommendation R1). */
#include "verb.h"
#include "loadhq/inputs.h"
#include "loadhq/nlpoint.h"
#include "loadhq/nlroll.h"
#include "loadhq/plot.h"
#include "loadhq/presets.h"
#include "loadhq/simpreset.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double d(double rad)
{
    return cli_nz(rad / LHQ_DEG);
}

/* Without --alpha-tables the non-linear model clamps its tables, unless the
 * file extends them (extrapolate: true): then the file's rule, so that the
 * non-linear trim is the one every other verb solves (lhq_trim_solve). */
static lhq_tables_mode nl_tables_for(const cli_opts *o, const lhq_aircraft *ac,
                                     lhq_tables_mode tm)
{
    return !o->alpha_tables && lhq_aero_file_extrapolates(ac) ? LHQ_TABLES_FILE : tm;
}

static int nl_modes(const char *verb, const cli_opts *o, lhq_tables_mode *tm,
                    lhq_nltrim_lateral *lat)
{
    lhq_error e;
    *tm = LHQ_TABLES_CLAMP;
    if (o->alpha_tables && lhq_tables_mode_parse(o->alpha_tables, tm, &e)) {
        cli_error(verb, "--alpha-tables: %s", e.msg);
        return -1;
    }
    *lat = LHQ_NLTRIM_COORDINATED;
    if (o->lateral) {
        if (strcmp(o->lateral, "coordinated") == 0)
            *lat = LHQ_NLTRIM_COORDINATED;
        else if (strcmp(o->lateral, "zero-aileron") == 0)
            *lat = LHQ_NLTRIM_ZERO_AILERON;
        else {
            cli_error(verb, "--lateral: expected coordinated or zero-aileron (got '%s')",
                      o->lateral);
            return -1;
        }
        /* a pull-up holds the wings level, a sideslip its beta, in their place */
        if (o->manoeuvre == LHQ_MANOEUVRE_PULL_UP || o->manoeuvre == LHQ_MANOEUVRE_SIDESLIP) {
            cli_error(verb, "--lateral applies to turns, not --manoeuvre %s",
                      lhq_manoeuvre_name(o->manoeuvre));
            return -1;
        }
    }
    return 0;
}

/* ---- nltrim ---------------------------------------------------------- */

/* The ten angles and rates printed for each trim, in the order of `keys`. */
static void nl_values(const lhq_nltrim *t, double a[10])
{
    const double v[10] = {t->alpha, t->beta, t->theta, t->phi, t->p, t->q, t->r, t->u.de,
                          t->u.dr, t->u.da};
    memcpy(a, v, sizeof v);
}

/* The case has a linear trim beside the non-linear one (nltrim_run). */
static int nl_lin_ok(const lhq_trim *l)
{
    return !isnan(l->n);
}

static void lin_values(const lhq_trim *l, double b[10])
{
    const double v[10] = {l->alpha, l->beta, l->theta, l->phi, l->p, l->q, l->r, l->de, l->dr,
                          l->da};
    memcpy(b, v, sizeof v);
}

static const char *const nltrim_opts[] = {"--allow-extrapolation", "--n", "--bank", "--turn-rate", "--json", "--csv",
                                          "--format", "--lateral", "--alpha-tables", NULL};

static const char nltrim_help[] =
    "usage: loadhq nltrim FILE [--n LIST | --bank LIST | --turn-rate LIST]\n"
    "                     [--manoeuvre M] [--gamma-deg G] [--beta-deg LIST]\n"
    "                     [--lateral coordinated|zero-aileron]\n"
    "                     [--alpha-tables clamp|file|extrapolate] [--json | --csv]\n"
    "\n"
    "Steady level turn of the non-linear model (gsl_multiroot): alpha, beta,\n"
    "delta_e, delta_a, delta_r, thrust (the throttle, for a package with an\n"
    "engine: docs/engine.md) and phi such that every rate of the non-linear\n"
    "model is zero, beside the linear trim of `loadhq trim`.\n"
    "  --manoeuvre M  level-turn (default), climbing-turn, pull-up or sideslip, with\n"
    "                 --gamma-deg G (climbing-turn, pull-up) and --beta-deg LIST\n"
    "                 (sideslip): as `loadhq trim` (docs/manoeuvres.md)\n"
    "  --lateral      coordinated: zero lateral acceleration (default);\n"
    "                 zero-aileron: no roll control input (turns only)\n"
    "  --alpha-tables beyond a derivative table: hold the end value (clamp, default),\n"
    "                 as the file says (file; the default for a file that\n"
    "                 extrapolates), or extend the end segment\n"
    "Angles in deg, rates in deg/s, thrust in lb or N and a_y in ft/s^2 or m/s^2\n"
    "(the output units: the package's, or --units below).";

/* What nltrim and nllinearize keep between check and run (c->state). */
typedef struct {
    lhq_tables_mode tm;
    lhq_nltrim_lateral lat;
} nl_modes_state;

static int nltrim_check(cli_ctx *c)
{
    nl_modes_state *s = c->state;
    if (nl_modes(c->verb->name, &c->o, &s->tm, &s->lat))
        return CLI_EUSAGE;
    if (cli_format_is(c, "m"))
        return cli_usage(c, "--format m is for linearize only");
    return CLI_OK;
}

static const char *const nltrim_keys[10] = {"alpha_deg", "beta_deg", "theta_deg", "phi_deg",
                                            "p_deg_s", "q_deg_s", "r_deg_s", "delta_e_deg",
                                            "delta_r_deg", "delta_a_deg"};

/* The trims as JSON; non-zero when stdout failed. */
static int nltrim_json(const cli_ctx *c, lhq_nltrim_lateral lat, const lhq_nltrim *nt,
                       const lhq_trim *lt, const lhq_trim *nb)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", c->ac->name);
    j_kstr(&j, "file", c->o.file);
    j_kstr(&j, "compat", "none"); /* the non-linear model has no profile */
    j_kstr(&j, "lateral", lat == LHQ_NLTRIM_COORDINATED ? "coordinated" : "zero-aileron");
    const int level = c->o.manoeuvre == LHQ_MANOEUVRE_LEVEL_TURN;
    if (!level)
        j_kstr(&j, "manoeuvre", lhq_manoeuvre_name(c->o.manoeuvre));
    j_karr(&j, "cases");
    for (int i = 0; i < c->o.ncases; i++) {
        const lhq_nltrim *t = &nt[i];
        const lhq_trim *l = &lt[i];
        double a[10], b[10];
        nl_values(t, a);
        lin_values(l, b);
        j_obj(&j);
        j_knum(&j, "n", t->n);
        j_knum(&j, "turn_rate_deg_s", d(t->turn_rate));
        for (int k = 0; k < 10; k++)
            j_knum(&j, nltrim_keys[k], d(a[k]));
        char key[64];
        j_knum(&j, cli_ukey(key, sizeof key, "thrust", LHQ_Q_FORCE), cli_u(LHQ_Q_FORCE, t->u.thrust));
        if (c->ac->engine.present) /* the trim's unknown with an engine */
            j_knum(&j, "throttle", t->u.throttle);
        j_knum(&j, cli_ukey(key, sizeof key, "a_y", LHQ_Q_ACCEL), cli_nz(cli_u(LHQ_Q_ACCEL, t->a_y)));
        j_knum(&j, "n_z_g", t->n_z);
        j_kint(&j, "iterations", t->iterations);
        if (!level)
            j_knum(&j, "gamma_deg", d(t->gamma));
        j_karr(&j, "residuals");
        for (int k = 0; k < LHQ_NLTRIM_NU; k++)
            j_num(&j, t->residual[k]);
        j_end(&j);
        cli_beyond_json(&j, "beyond_data", nb[i].beyond);
        if (nl_lin_ok(l)) {
            j_kobj(&j, "linear");
            for (int k = 0; k < 10; k++)
                j_knum(&j, nltrim_keys[k], d(b[k]));
            cli_beyond_json(&j, "beyond_data", l->beyond);
            j_end(&j);
        } else {
            j_knum(&j, "linear", NAN); /* null: no linear trim */
        }
        j_end(&j);
    }
    j_end(&j);
    j_end(&j);
    return j_finish(&j);
}

static void nltrim_csv(const cli_ctx *c, const lhq_nltrim *nt, const lhq_trim *lt)
{
    printf("n,turn_rate_deg_s");
    for (int k = 0; k < 10; k++)
        printf(",%s", nltrim_keys[k]);
    printf(",thrust_%s,a_y_%s,n_z_g,iterations", lhq_unit_suffix(cli_units(), LHQ_Q_FORCE),
           lhq_unit_suffix(cli_units(), LHQ_Q_ACCEL));
    const int eng = c->ac->engine.present; /* the throttle column with an engine only */
    if (eng)
        printf(",throttle");
    for (int k = 0; k < 10; k++)
        printf(",linear_%s", nltrim_keys[k]);
    const int level = c->o.manoeuvre == LHQ_MANOEUVRE_LEVEL_TURN;
    if (!level)
        printf(",manoeuvre,gamma_deg");
    putchar('\n');
    for (int i = 0; i < c->o.ncases; i++) {
        const lhq_nltrim *t = &nt[i];
        double a[10], b[10];
        nl_values(t, a);
        lin_values(&lt[i], b);
        printf("%.10g,%.10g", t->n, d(t->turn_rate));
        for (int k = 0; k < 10; k++)
            printf(",%.10g", d(a[k]));
        printf(",%.10g,%.10g,%.10g,%d", cli_u(LHQ_Q_FORCE, t->u.thrust),
               cli_nz(cli_u(LHQ_Q_ACCEL, t->a_y)), t->n_z, t->iterations);
        if (eng)
            printf(",%.10g", t->u.throttle);
        for (int k = 0; k < 10; k++)
            if (nl_lin_ok(&lt[i]))
                printf(",%.10g", d(b[k]));
            else
                putchar(','); /* no linear trim: empty */
        if (!level)
            printf(",%s,%.10g", lhq_manoeuvre_name(t->manoeuvre), d(t->gamma));
        putchar('\n');
    }
}

static void nltrim_text(const cli_ctx *c, const nl_modes_state *s, const lhq_nltrim *nt,
                        const lhq_trim *lt, const lhq_trim *nb)
{
    const lhq_aircraft *ac = c->ac;
    const lhq_manoeuvre man = c->o.manoeuvre;
    const char *tables = s->tm == LHQ_TABLES_CLAMP ? "clamp"
                         : s->tm == LHQ_TABLES_FILE ? "file" : "extrapolate";
    if (man == LHQ_MANOEUVRE_LEVEL_TURN)
        printf("%s — non-linear steady level turn trim (%s; alpha tables: %s)\n", ac->name,
               s->lat == LHQ_NLTRIM_COORDINATED ? "coordinated, a_y = 0" : "zero aileron",
               tables);
    else if (man == LHQ_MANOEUVRE_CLIMBING_TURN)
        printf("%s — non-linear steady climbing turn trim, gamma = %g deg (%s; alpha tables: "
               "%s)\n", ac->name, d(c->o.gamma),
               s->lat == LHQ_NLTRIM_COORDINATED ? "coordinated, a_y = 0" : "zero aileron",
               tables);
    else if (man == LHQ_MANOEUVRE_PULL_UP)
        printf("%s — non-linear pull-up trim, gamma = %g deg (wings level; alpha tables: %s)\n",
               ac->name, d(c->o.gamma), tables);
    else
        printf("%s — non-linear steady sideslip trim (straight; alpha tables: %s)\n", ac->name,
               tables);
    static const char *const lab[] = {"alpha (deg)", "beta (deg)", "theta (deg)",
                                      "phi, body (deg)", "p (deg/s)", "q (deg/s)",
                                      "r (deg/s)", "delta_e (deg)", "delta_r (deg)",
                                      "delta_a (deg)"};
    for (int i = 0; i < c->o.ncases; i++) {
        const lhq_nltrim *t = &nt[i];
        const lhq_trim *l = &lt[i];
        double a[10], b[10];
        nl_values(t, a);
        lin_values(l, b);
        printf("\nn = %g g, turn rate %.3f deg/s, thrust %.1f %s, n_z %.4f g, %d iterations\n",
               t->n, d(t->turn_rate), cli_u(LHQ_Q_FORCE, t->u.thrust), cli_ulabel(LHQ_Q_FORCE),
               t->n_z, t->iterations);
        if (ac->engine.present)
            printf("  throttle %.4f (power %.2f %%)\n", t->u.throttle,
                   lhq_engine_power_command(&ac->engine, t->u.throttle));
        if (!nl_lin_ok(l)) {
            printf("  %-18s %12s   (no linear trim at this point%s)\n", "quantity",
                   "non-linear", ac->aero_kind == LHQ_AERO_TABLES ? ": table aerodynamics" : "");
            for (int k = 0; k < 10; k++)
                printf("  %-18s %12.4f\n", lab[k], d(a[k]));
        } else {
            printf("  %-18s %12s %12s %12s\n", "quantity", "non-linear", "linear", "difference");
            for (int k = 0; k < 10; k++)
                printf("  %-18s %12.4f %12.4f %12.4f\n", lab[k], d(a[k]), d(b[k]),
                       cli_nz(d(a[k]) - d(b[k])));
        }
        char what[LHQ_ERRMSG_MAX];
        if (nb[i].beyond) {
            lhq_trim_beyond_text(ac, &nb[i], nb[i].beyond, what, sizeof what);
            printf("  BEYOND THE DATA (non-linear trim): %s\n", what);
        }
        if (nl_lin_ok(l) && l->beyond) {
            lhq_trim_beyond_text(ac, l, l->beyond, what, sizeof what);
            printf("  BEYOND THE DATA (linear trim): %s\n", what);
        }
    }
    puts("\nThe linear trim (eqs D23-D55) balances lift against n W without thrust; the\n"
         "non-linear one carries the thrust and its effect on the trim sideslip\n"
         "(docs/nonlinear-model.md).");
}

static int nltrim_run(cli_ctx *c)
{
    nl_modes_state *s = c->state;
    const cli_opts *o = &c->o;
    s->tm = nl_tables_for(o, c->ac, s->tm);
    lhq_nltrim *nt = malloc(sizeof *nt * (size_t)o->ncases);
    lhq_trim *lt = malloc(sizeof *lt * (size_t)o->ncases);
    lhq_trim *nb = malloc(sizeof *nb * (size_t)o->ncases); /* the non-linear trims' data flags */
    int rc = CLI_EDATA;
    if (!nt || !lt || !nb)
        goto out;
    for (int i = 0; i < o->ncases; i++) {
        lhq_error e;
        if (lhq_nltrim_solve(c->ac, &o->cases[i], s->lat, s->tm, &nt[i], &e) != LHQ_OK ||
            lhq_nltrim_as_trim(c->ac, &nt[i], s->tm, &nb[i], &e) != LHQ_OK) {
            rc = cli_fail(&e);
            goto out;
        }
        /* the linear trim beside it, when there is one (issue 12: none for table
         * aerodynamics; issue 18 item 1: none beyond a table that does not extrapolate) */
        if (lhq_trim_solve_linear(c->ac, &o->cases[i], LHQ_COMPAT_NONE, &lt[i], &e) != LHQ_OK) {
            memset(&lt[i], 0, sizeof lt[i]);
            lt[i].n = NAN; /* NaN n: no linear trim (nl_lin_ok) */
        }
    }
    if (cli_format_is(c, "json")) {
        if (nltrim_json(c, s->lat, nt, lt, nb))
            goto out;
    } else if (cli_format_is(c, "csv")) {
        nltrim_csv(c, nt, lt);
    } else {
        nltrim_text(c, s, nt, lt, nb);
    }
    rc = CLI_OK;
out:
    free(nt);
    free(lt);
    free(nb);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char nltrim_examples[] =
    "  loadhq nltrim data/a7d.yaml --n 1.5,2,3\n"
    "  loadhq nltrim data/a7d.yaml --n 2 --alpha-tables clamp --json\n";

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char nllin_examples[] =
    "  loadhq nllinearize data/a7d.yaml --n 3 --format json\n";

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char nlsim_examples[] =
    "  loadhq nlsim data/a7d.yaml --n 3 --preset roll-full --release-at 1.5 --plot roll.svg --overlay-linear\n"
    "  loadhq nlsim data/a7d.yaml --n 3 --fcs full --preset roll-full --magnitude 25 --release-at 3 --csv > roll.csv\n";

static const cli_verb nltrim_verb = {
    .name = "nltrim",
    .help = nltrim_help,
    .examples = nltrim_examples,
    .options = nltrim_opts,
    .flags = CLI_VERB_AIRCRAFT,
    .state_size = sizeof(nl_modes_state),
    .check = nltrim_check,
    .run = nltrim_run,
};

int cmd_nltrim(int argc, char **argv)
{
    return cli_verb_main(&nltrim_verb, argc, argv);
}

/* ---- nllinearize ------------------------------------------------------ */

static const char *const nllin_opts[] = {"--allow-extrapolation", "--n", "--bank", "--turn-rate", "--format", "--json",
                                         "--csv", "--fcs", "--lateral", "--alpha-tables", NULL};

static const char nllin_help[] =
    "usage: loadhq nllinearize FILE [--n N | --bank DEG | --turn-rate DEG_S] [--fcs NAME]\n"
    "                          [--lateral coordinated|zero-aileron]\n"
    "                          [--alpha-tables clamp|file|extrapolate]\n"
    "                          [--format text|json|csv|m]\n"
    "\n"
    "A and B of the non-linear model at its trim by central differences, in the state\n"
    "and input order of `loadhq linearize` (V, alpha, q, theta, beta, p, r, phi;\n"
    "delta_e, delta_r, delta_a).  With --fcs the linear part of the flight control\n"
    "system is closed around it as in linearize.";

static int nllin_check(cli_ctx *c)
{
    nl_modes_state *s = c->state;
    if (nl_modes(c->verb->name, &c->o, &s->tm, &s->lat))
        return CLI_EUSAGE;
    if (c->o.ncases != 1)
        return cli_usage(c, "give a single operating point (got %d)", c->o.ncases);
    return CLI_OK;
}

static int nllin_run(cli_ctx *c)
{
    nl_modes_state *s = c->state;
    s->tm = nl_tables_for(&c->o, c->ac, s->tm);
    if (c->nf != 1) {
        if (c->nf > 1)
            cli_usage(c, "--fcs: give a single configuration (got %d)", c->nf);
        return CLI_EUSAGE;
    }
    lhq_point *pt = malloc(sizeof *pt);
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_error e;
    int rc = CLI_EDATA;
    if (!pt || !t)
        goto out;
    if (lhq_point_model_nltrim(c->ac, &c->o.cases[0], s->lat, s->tm, LHQ_COMPAT_NONE, c->cfg[0],
                               LHQ_NLPOINT_NUMERICAL, t, pt, &e)) {
        rc = cli_fail(&e);
        goto out;
    }
    cli_print_model(c->o.format, c->ac, c->o.file, "none", c->fnames[0], &pt->trim, &pt->model,
                    " (numerical, non-linear model)");
    rc = CLI_OK;
out:
    free(pt);
    free(t);
    return rc;
}

static const cli_verb nllin_verb = {
    .name = "nllinearize",
    .help = nllin_help,
    .examples = nllin_examples,
    .options = nllin_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .state_size = sizeof(nl_modes_state),
    .check = nllin_check,
    .run = nllin_run,
};

int cmd_nllinearize(int argc, char **argv)
{
    return cli_verb_main(&nllin_verb, argc, argv);
}

/* ---- nlsim ------------------------------------------------------------- */

static const char *const nlsim_opts[] = {"--allow-extrapolation", "--n", "--bank", "--turn-rate", "--fcs", "--input",
                                         "--on", "--magnitude", "--period", "--dt",
                                         "--duration", "--release-at", "--csv", "--json",
                                         "--plot", "--overlay-linear", "--preset", "--lateral",
                                         "--alpha-tables", "--unlimit", NULL};

static const char nlsim_help[] =
    "usage: loadhq nlsim FILE [--n N] [--fcs NAME]\n"
    "        (--preset NAME | --input step|pulse|doublet --on INPUT\n"
    "         --magnitude M [--period S])\n"
    "        [--release-at S] [--dt S] [--duration S] [--csv | --json]\n"
    "        [--plot FILE.svg] [--overlay-linear] [--alpha-tables clamp|file|extrapolate]\n"
    "        [--unlimit delta_e,delta_r,delta_a]\n"
    "\n"
    "Time response of the non-linear model from its trim (GSL rk8pd under error\n"
    "control, restarted at every input change), surfaces saturated at the file's\n"
    "surface_limits.  The input is held over each --dt (default 0.01 s) and ends at\n"
    "--release-at (an abrupt roll termination).  --preset NAME: an input of the file's\n"
    "presets section (for: nlsim; docs/data-format.md) on the pilot input that drives\n"
    "its surface (the shipped ones: docs/nonlinear-model.md, Presets).\n"
    "The summary gives the peak sideslip, the roll-mode time constant fitted to the\n"
    "initial roll rate (63 % of its peak), the time to bank through 30, 50 and 90 deg,\n"
    "and the same from the linear model.  --overlay-linear draws the linear prediction\n"
    "dashed on the figure.  With --fcs NAME the control system flies in the loop with\n"
    "its limiters, feel spring and a_y switch, the inputs are the pilot's (lb), and the\n"
    "roll presets take a fraction of --magnitude (the full-deflection stick force) or,\n"
    "without it, of the force whose static gain commands the full aileron travel.\n"
    "--unlimit removes the travel of the named surfaces (e.g. the rudder the control\n"
    "system would command without its 6 deg stop).";

/* "%12.3f", or "-" for a quantity that does not exist */
static void col12(double v)
{
    if (isnan(v))
        printf(" %12s", "-");
    else
        printf(" %12.3f", v);
}

/* ---- nlsim's passes --------------------------------------------------
 * Nothing of the run is stored (issue 9 item 6): lhq_nlroll_summarize flies
 * it for the summary, errors included, before anything is written, and
 * lhq_nlroll_pass once more to write the rows (include/loadhq/nlroll.h). */

/* Column c of nlsim in the display units: its factor and its name (the
 * English a_y_ft_s2 becomes a_y_m_s2; V, x_north, y_east, h keep their state
 * names, in the unit of docs/json.md). */
static double nl_col_factor(int c)
{
    const char *nm = lhq_nlsim_column(c);
    if (strcmp(nm, "V") == 0)
        return cli_u(LHQ_Q_SPEED, 1.0);
    if (strcmp(nm, "x_north") == 0 || strcmp(nm, "y_east") == 0 || strcmp(nm, "h") == 0)
        return cli_u(LHQ_Q_LENGTH, 1.0);
    if (strcmp(nm, "a_y_ft_s2") == 0)
        return cli_u(LHQ_Q_ACCEL, 1.0);
    return 1.0;
}

static const char *nl_col_name(int c, char *buf, size_t len)
{
    const char *nm = lhq_nlsim_column(c);
    if (strcmp(nm, "a_y_ft_s2") == 0)
        return cli_ukey(buf, len, "a_y", LHQ_Q_ACCEL);
    return nm;
}

/* Third pass: the rows, CSV (arg NULL) or into the JSON array. */
typedef struct {
    jout *j;                 /* NULL: CSV */
    const lhq_aircraft *ac;  /* the power column only with a power lag */
} rows_out;

static int row_sample(void *arg, int k, const double *r, const double *xk, const double *uk)
{
    (void)k, (void)xk, (void)uk;
    const rows_out *ro = arg;
    jout *j = ro->j;
    if (j) {
        j_arr(j);
        for (int c = 0; c < LHQ_NLSIM_NCOL; c++)
            if (lhq_nlsim_column_shown(ro->ac, c))
                j_num(j, cli_units() == LHQ_UNITS_ENGLISH ? r[c] : r[c] * nl_col_factor(c));
        j_end(j);
    } else {
        for (int c = 0; c < LHQ_NLSIM_NCOL; c++)
            if (lhq_nlsim_column_shown(ro->ac, c))
                printf("%s%.10g", c ? "," : "",
                       (cli_units() == LHQ_UNITS_ENGLISH ? r[c] : r[c] * nl_col_factor(c)) + 0.0);
        putchar('\n');
    }
    return 0;
}

/* Passes one and two: the summary and the figure, every error found before
 * anything is written.  need_tau: the roll time constants are printed. */
static lhq_status nl_summarize(const lhq_nlroll_run *r, const cli_opts *o, double n,
                               const char *fname, int need_tau, lhq_nlroll_summary *sm,
                               lhq_error *e)
{
    lhq_nlroll_curves *cv = NULL;
    if (o->plot && !(cv = lhq_nlroll_curves_alloc(r->nsteps)))
        return lhq_error_set(e, LHQ_ENOMEM, "out of memory");
    lhq_status s = lhq_nlroll_summarize(r, need_tau, cv, sm, e);
    if (!s && cv)
        s = lhq_plot_nlroll(o->plot, r, cv, n, fname, o->preset ? o->preset : o->input,
                            o->overlay_linear, e);
    lhq_nlroll_curves_free(cv);
    return s;
}

/* the 30, 50 and 90 deg of lhq_bank_angles */
static const int bank_idx[3] = {0, 2, 4};

static void json_model(jout *j, const lhq_roll_acc *a)
{
    j_knum(j, "peak_beta_deg", a->peak_beta / LHQ_DEG);
    j_knum(j, "peak_p_deg_s", a->peak_p / LHQ_DEG);
    j_knum(j, "roll_time_constant_s", a->tau);
    j_knum(j, "t_bank_30_s", a->t_bank[bank_idx[0]]);
    j_knum(j, "t_bank_50_s", a->t_bank[bank_idx[1]]);
    j_knum(j, "t_bank_90_s", a->t_bank[bank_idx[2]]);
}

/* The JSON document: the summary, then the rows streamed by pass three.
 * Returns 0, 1 with e set, or -1 after a message. */
static int nl_json(const lhq_nlroll_run *r, const cli_opts *o, double n, const char *fname,
                   const lhq_nlroll_summary *sm, lhq_error *e)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", r->ac->name);
    j_kstr(&j, "file", o->file);
    j_kstr(&j, "compat", "none"); /* the non-linear model has no profile */
    j_knum(&j, "n", n);
    j_kstr(&j, "fcs", fname);
    j_kstr(&j, "input", r->pt->model.u[r->ex.input].name);
    j_knum(&j, "magnitude", r->basic ? r->ex.magnitude / LHQ_DEG : r->ex.magnitude);
    j_kstr(&j, "magnitude_unit", r->basic ? "deg" : r->pt->model.u[r->ex.input].unit);
    j_knum(&j, "dt_s", o->dt);
    j_kobj(&j, "summary");
    json_model(&j, &sm->n);
    j_kint(&j, "saturated_samples", sm->saturated);
    j_kint(&j, "limit_events", sm->st.events);
    j_knum(&j, "peak_delta_r_deg", sm->nl_peak_dr / LHQ_DEG);
    j_kobj(&j, "linear");
    json_model(&j, &sm->l);
    j_knum(&j, "peak_surface_deg", sm->lin_peak_surf / LHQ_DEG);
    j_knum(&j, "peak_delta_r_deg", sm->lin_peak_dr / LHQ_DEG);
    j_end(&j);
    j_end(&j);
    j_karr(&j, "columns");
    for (int c = 0; c < LHQ_NLSIM_NCOL; c++) {
        char nm[64];
        if (lhq_nlsim_column_shown(r->ac, c))
            j_str(&j, nl_col_name(c, nm, sizeof nm));
    }
    j_end(&j);
    j_karr(&j, "rows");
    rows_out ro = {&j, r->ac};
    if (lhq_nlroll_pass(r, row_sample, &ro, NULL, e))
        return 1;
    j_end(&j);
    j_end(&j);
    return j_finish(&j) ? -1 : 0;
}

/* The text summary. */
static void nl_text(const lhq_nlroll_run *r, const cli_opts *o, double n, const char *fname,
                    const lhq_nlroll_summary *sm)
{
    static const char *const snames[3] = {"delta_e", "delta_r", "delta_a"};
    const lhq_aircraft *ac = r->ac;
    const lhq_signal *in = &r->pt->model.u[r->ex.input];
    const lhq_roll_acc *sn = &sm->n, *sl = &sm->l;
    printf("%s — non-linear time response at n = %g g, fcs %s (surfaces within "
           "surface_limits)\n", ac->name, n, fname);
    printf("input: %s on %s, %.4g %s%s; dt %g s, %g s; %d samples at a surface limit, %d "
           "limit events; %ld right-hand-side evaluations\n",
           o->preset ? o->preset : o->input, in->name,
           r->basic ? r->ex.magnitude / LHQ_DEG : r->ex.magnitude, r->basic ? "deg" : in->unit,
           o->release_at > 0 ? " (released)" : "", o->dt, o->duration, sm->saturated,
           sm->st.events, sm->st.evaluations);
    printf("alpha visited %.2f to %.2f deg\n\n", sm->st.alpha_min / LHQ_DEG,
           sm->st.alpha_max / LHQ_DEG);
    printf("  %-38s %12s %12s\n", "quantity (from the trim)", "non-linear", "linear");
    printf("  %-38s %12.3f %12.3f\n", "peak |beta| (deg)", sn->peak_beta / LHQ_DEG,
           sl->peak_beta / LHQ_DEG);
    printf("  %-38s %12.3f %12.3f\n", "peak |p| (deg/s)", sn->peak_p / LHQ_DEG,
           sl->peak_p / LHQ_DEG);
    printf("  %-38s", "roll time constant, 63 % of p (s)");
    col12(sn->tau);
    col12(sl->tau);
    putchar('\n');
    static const char *const bl[3] = {"time to bank 30 deg (s)", "time to bank 50 deg (s)",
                                      "time to bank 90 deg (s)"};
    for (int mm = 0; mm < 3; mm++) {
        printf("  %-38s", bl[mm]);
        col12(sn->t_bank[bank_idx[mm]]);
        col12(sl->t_bank[bank_idx[mm]]);
        putchar('\n');
    }
    char lab[64];
    snprintf(lab, sizeof lab, "peak |%s| (deg)", snames[r->sj]);
    printf("  %-38s %12.3f %12.3f\n", lab, sm->peak_nl / LHQ_DEG, sm->lin_peak_surf / LHQ_DEG);
    if (r->sj != LHQ_U_DR)
        printf("  %-38s %12.3f %12.3f\n", "peak |delta_r| (deg)", sm->nl_peak_dr / LHQ_DEG,
               sm->lin_peak_dr / LHQ_DEG);
    if (ac->limits.has[LHQ_U_DR])
        printf("  (rudder travel %.3g to %.3g deg)\n", ac->limits.lo[LHQ_U_DR] / LHQ_DEG,
               ac->limits.hi[LHQ_U_DR] / LHQ_DEG);
    else
        puts("  (rudder travel not limited in this run)");
    if (lhq_trim_is_nonlinear(ac))
        puts("\n(-: not reached or no roll.  The linear model is the numerical linearization at\n"
             "the non-linear trim, flown with the same input history; it has no limits.)");
    else
        puts("\n(-: not reached or no roll.  The linear model is the analytic model at the linear trim,\n"
             "flown with the same input history; it has no limits.)");
}

/* The summary, the figure and the output in o->format.  Returns 0, 1 with
 * e set, or -1 after a message. */
static int nl_output(const lhq_nlroll_run *r, const cli_opts *o, double n, const char *fname,
                     lhq_error *e)
{
    const int csv = strcmp(o->format, "csv") == 0, json = strcmp(o->format, "json") == 0;
    lhq_nlroll_summary sm;
    if (nl_summarize(r, o, n, fname, !csv, &sm, e))
        return 1;
    if (json)
        return nl_json(r, o, n, fname, &sm, e);
    if (!csv) {
        nl_text(r, o, n, fname, &sm);
        return 0;
    }
    for (int c = 0; c < LHQ_NLSIM_NCOL; c++) {
        char nm[64];
        if (lhq_nlsim_column_shown(r->ac, c))
            printf("%s%s", c ? "," : "", nl_col_name(c, nm, sizeof nm));
    }
    putchar('\n');
    rows_out ro = {NULL, r->ac};
    return lhq_nlroll_pass(r, row_sample, &ro, NULL, e) ? 1 : 0;
}

/* The run's context, set up by cmd_nlsim and its steps. */
typedef struct {
    const cli_opts *o;
    lhq_tables_mode tm;
    lhq_nltrim_lateral lat;
    lhq_aircraft *ac;
    lhq_nltrim *t;
    lhq_point *pt;
    lhq_expm_work *w;
    lhq_nlfcs *fc;
    const lhq_preset *pr;       /* --preset: the file's, else NULL */
    int kind, cfg, basic, sj;   /* lhq_exc_kind; configuration; the surface shown */
    char fname[LHQ_FCS_NAME];
    lhq_excitation ex;
    lhq_error e;
} nl_ctx;

/* --input step|pulse|doublet with --magnitude and --period, before the file
 * is read.  Returns CLI_OK or CLI_EUSAGE after the message. */
static int nl_given_kind(nl_ctx *c)
{
    const cli_opts *o = c->o;
    if (!o->preset && !o->input) {
        cli_error("nlsim", "give --preset or --input (see loadhq nlsim --help)");
        return CLI_EUSAGE;
    }
    if (o->preset)
        return CLI_OK;
    if (strcmp(o->input, "step") == 0)
        c->kind = LHQ_EXC_STEP;
    else if (strcmp(o->input, "pulse") == 0)
        c->kind = LHQ_EXC_PULSE;
    else if (strcmp(o->input, "doublet") == 0)
        c->kind = LHQ_EXC_DOUBLET;
    else {
        cli_error("nlsim", "--input: '%s' is not step, pulse or doublet", o->input);
        return CLI_EUSAGE;
    }
    if (!o->have_magnitude) {
        cli_error("nlsim", "--magnitude: give the input's size (deg for a surface, the "
                  "pilot input's unit, e.g. lb, with a control system)");
        return CLI_EUSAGE;
    }
    if (c->kind != LHQ_EXC_STEP && (!o->have_period || !(o->period > 0))) {
        cli_error("nlsim", "--period: a %s needs a positive period in s", o->input);
        return CLI_EUSAGE;
    }
    return CLI_OK;
}

/* The file's nlsim preset --preset NAME.  Returns CLI_OK or CLI_EUSAGE after
 * the message. */
static int nl_find_preset(nl_ctx *c)
{
    const cli_opts *o = c->o;
    if (lhq_preset_find(&c->ac->presets, c->ac->source, LHQ_PRESET_FOR_NLSIM, o->preset,
                        &c->pr, &c->e)) {
        char names[LHQ_PRESETS_MAX * (LHQ_NAME_MAX + 4)];
        lhq_preset_names(&c->ac->presets, LHQ_PRESET_FOR_NLSIM, names, sizeof names);
        if (names[0])
            cli_error("nlsim", "--preset: '%s' is not %s", o->preset, names);
        else
            cli_error("nlsim", "--preset: %s", c->e.msg);
        return CLI_EUSAGE;
    }
    if (c->pr->kind == LHQ_PRESET_INITIAL) {
        cli_error("nlsim", "--preset %s: an initial condition is a sim preset", o->preset);
        return CLI_EUSAGE;
    }
    c->kind = c->pr->kind == LHQ_PRESET_STEP ? LHQ_EXC_STEP
              : c->pr->kind == LHQ_PRESET_PULSE ? LHQ_EXC_PULSE : LHQ_EXC_DOUBLET;
    return CLI_OK;
}

/* --unlimit delta_e,delta_r,delta_a: those surfaces' travel removed.
 * Returns CLI_OK or CLI_EUSAGE after the message. */
static int nl_unlimit(nl_ctx *c)
{
    const cli_opts *o = c->o;
    char ub[LHQ_CLI_LIST_MAX];
    if (lhq_strlcpy_checked(ub, sizeof ub, o->unlimit, strlen(o->unlimit))) {
        cli_error("nlsim", "--unlimit: %zu bytes exceed the limit of %d (LHQ_CLI_LIST_MAX)",
                  strlen(o->unlimit), LHQ_CLI_LIST_MAX - 1);
        return CLI_EUSAGE;
    }
    char *save = NULL;
    for (char *tok = strtok_r(ub, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        int j = !strcmp(tok, "delta_e") ? 0 : !strcmp(tok, "delta_r") ? 1
                : !strcmp(tok, "delta_a") ? 2 : -1;
        if (j < 0) {
            cli_error("nlsim", "--unlimit: '%s' is not delta_e, delta_r or delta_a", tok);
            return CLI_EUSAGE;
        }
        c->ac->limits.has[j] = 0;
    }
    return CLI_OK;
}

/* A preset's input, size and period into ex.  Returns CLI_OK, -1 with e set
 * or an exit code after the message. */
static int nl_preset_input(nl_ctx *c)
{
    static const char *const surf[3] = {"delta_e", "delta_r", "delta_a"};
    const cli_opts *o = c->o;
    const lhq_preset *pr = c->pr;
    lhq_excitation *ex = &c->ex;
    if (c->basic || !pr->input[0]) {
        if (lhq_input_for_surface(c->ac, &c->pt->trim, c->cfg, pr->surface, &ex->input, &c->e))
            return -1;
    } else {
        ex->input = lhq_input_index(&c->pt->model, pr->input);
    }
    if (ex->input < 0) {
        lhq_error_set(&c->e, LHQ_EVALUE, "%s: nlsim --preset %s: no input of configuration %s "
                      "moves %s", c->ac->source, pr->name, c->fname, surf[pr->surface]);
        return -1;
    }
    if (pr->travel_fraction > 0) {
        /* a fraction of the aileron travel, rolling into the turn */
        lhq_status rs = lhq_roll_step_size(c->ac, &c->pt->trim, c->cfg, ex->input,
                                           c->t->turn_rate, c->t->u.da, pr->travel_fraction,
                                           o->have_magnitude ? o->magnitude : NAN,
                                           &ex->magnitude, &c->e);
        if (rs == LHQ_EVALUE && !o->have_magnitude) { /* the size may then come from --magnitude */
            fprintf(stderr, "loadhq: %s; give --magnitude\n", c->e.msg);
            return CLI_EDATA;
        }
        return rs ? -1 : CLI_OK;
    }
    const double def = c->basic ? pr->surface_magnitude_deg : pr->magnitude;
    if (!o->have_magnitude && isnan(def)) {
        cli_error("nlsim", "--preset %s: the file gives no %s; give --magnitude", pr->name,
                  c->basic ? "surface_magnitude_deg" : "magnitude");
        return CLI_EUSAGE;
    }
    ex->magnitude = o->have_magnitude ? o->magnitude : def;
    ex->period = o->have_period ? o->period : pr->period;
    if (!(ex->period > 0) && ex->kind != LHQ_EXC_STEP) {
        const lhq_mode *md = lhq_modes_find_named(&c->pt->modal, pr->period_mode);
        if (!md) {
            fprintf(stderr, "loadhq: %s: --preset %s: no %s mode to take the period from; give "
                    "--period\n", o->file, pr->name, pr->period_mode);
            return CLI_EDATA;
        }
        ex->period = md->period;
    }
    if (c->basic)
        ex->magnitude *= LHQ_DEG;
    return CLI_OK;
}

/* --on INPUT with the sizes given.  Returns CLI_OK or CLI_EUSAGE after the message. */
static int nl_given_input(nl_ctx *c)
{
    const cli_opts *o = c->o;
    const lhq_ss *ss = &c->pt->model;
    const int nu = ss->nu;
    if (!o->on) {
        cli_error("nlsim", "--on: give the input (%s)", c->basic ? "delta_e, delta_r, delta_a"
                  : "a pilot input of the file");
        return CLI_EUSAGE;
    }
    for (int j = 0; j < nu; j++)
        if (strcmp(ss->u[j].name, o->on) == 0)
            c->ex.input = j;
    if (c->ex.input < 0) {
        cli_error("nlsim", "--on: '%s' is not an input of this model (%s%s%s%s%s)", o->on,
                  ss->u[0].name, nu > 1 ? ", " : "", nu > 1 ? ss->u[1].name : "",
                  nu > 2 ? ", " : "", nu > 2 ? ss->u[2].name : "");
        return CLI_EUSAGE;
    }
    c->ex.magnitude = o->magnitude * (c->basic ? LHQ_DEG : 1.0);
    c->ex.period = o->period;
    return CLI_OK;
}

/* Check what the run would not use, trim both models.  Returns CLI_OK,
 * -1 with e set or an exit code after the message. */
static int nl_setup(cli_ctx *cc, nl_ctx *c)
{
    const cli_opts *o = c->o;
    if (!c->t || !c->pt || !c->w)
        return CLI_EDATA;
    if (cc->nf != 1) {
        if (cc->nf > 1)
            cli_usage(cc, "--fcs: give a single configuration");
        return CLI_EUSAGE;
    }
    c->cfg = cc->cfg[0];
    memcpy(c->fname, cc->fnames[0], sizeof c->fname);
    c->basic = c->cfg == LHQ_FCS_BASIC;
    if (o->preset && nl_find_preset(c))
        return CLI_EUSAGE;
    /* an option the run would not use is refused, not ignored: the basic aircraft's
     * roll presets are a fraction of the aileron travel, and every roll preset is a
     * step (no period) */
    const int frac = c->pr && c->pr->travel_fraction > 0;
    if (frac && ((c->basic && o->have_magnitude) || o->have_period)) {
        cli_error("nlsim", o->have_period
                               ? "--period: the roll presets are steps; they take no period"
                               : "--magnitude: the roll presets of the basic aircraft take a "
                                 "fraction of the aileron travel (surface_limits); --magnitude "
                                 "is the full stick force of a control system (--fcs)");
        return CLI_EUSAGE;
    }
    if (o->unlimit && nl_unlimit(c))
        return CLI_EUSAGE;
    c->tm = nl_tables_for(o, c->ac, c->tm);
    if (lhq_nltrim_solve(c->ac, &o->cases[0], c->lat, c->tm, c->t, &c->e) ||
        lhq_nltrim_as_trim(c->ac, c->t, c->tm, &c->pt->trim, &c->e) ||
        lhq_trim_check_data(c->ac, &c->pt->trim, LHQ_BEYOND_TABLES, &c->e))
        return -1;
    /* the linear model (also gives the static gains and input names) */
    if (lhq_point_run(c->ac, &o->cases[0], LHQ_COMPAT_NONE, c->cfg, c->pt, &c->e))
        return -1;
    return CLI_OK;
}

/* Fly the run and write it.  Returns CLI_OK, -1 with e set, CLI_EDATA. */
static int nl_fly(nl_ctx *c)
{
    const cli_opts *o = c->o;
    const lhq_nltrim *t = c->t;
    lhq_nlroll_run *run = malloc(sizeof *run);
    if (!run)
        return CLI_EDATA;
    lhq_nlroll_init(run, c->ac, c->tm, t, c->pt, c->fc, c->w, &c->ex,
                    c->pr ? c->pr->surface : c->basic ? c->ex.input : LHQ_U_DA, o->dt,
                    o->duration, o->release_at);
    int orc = nl_output(run, o, t->n, c->fname, &c->e);
    free(run);
    return orc > 0 ? -1 : orc < 0 ? CLI_EDATA : CLI_OK;
}

/* Everything after the options.  Returns an exit code; -1: e is to be printed. */
static int nl_main(cli_ctx *cc, nl_ctx *c)
{
    int rc = nl_setup(cc, c);
    if (rc)
        return rc;
    if (!c->basic) {
        const lhq_nl_model m = {c->ac, c->tm, c->t->alpha, 0, 0};
        c->fc = malloc(sizeof *c->fc);
        if (!c->fc)
            return CLI_EDATA;
        if (lhq_nlfcs_init(&m, c->t, c->cfg, c->fc, &c->e))
            return -1;
    }
    c->ex = (lhq_excitation){(lhq_exc_kind)c->kind, -1, 0.0, 0.0, NULL, 0};
    rc = c->pr ? nl_preset_input(c) : nl_given_input(c);
    return rc ? rc : nl_fly(c);
}

/* Usage checks that need no aircraft; nlsim's step defaults to 0.01 s. */
static int nlsim_check(cli_ctx *cc)
{
    nl_ctx *c = cc->state;
    c->o = &cc->o;
    if (nl_modes("nlsim", &cc->o, &c->tm, &c->lat))
        return CLI_EUSAGE;
    if (!cc->o.have_dt)
        cc->o.dt = 0.01;
    if (cc->o.ncases != 1)
        return cli_usage(cc, "give a single operating point");
    if (cli_check_steps("nlsim", &cc->o) || nl_given_kind(c))
        return CLI_EUSAGE;
    return CLI_OK;
}

static int nlsim_run(cli_ctx *cc)
{
    nl_ctx *c = cc->state;
    c->ac = cc->ac;
    c->t = malloc(sizeof *c->t);
    c->pt = malloc(sizeof *c->pt);
    c->w = malloc(sizeof *c->w);
    int rc = nl_main(cc, c);
    if (rc < 0)
        rc = cli_fail(&c->e);
    free(c->t);
    free(c->pt);
    free(c->w);
    free(c->fc);
    return rc;
}

static const cli_verb nlsim_verb = {
    .name = "nlsim",
    .help = nlsim_help,
    .examples = nlsim_examples,
    .options = nlsim_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .state_size = sizeof(nl_ctx),
    .check = nlsim_check,
    .run = nlsim_run,
};

int cmd_nlsim(int argc, char **argv)
{
    return cli_verb_main(&nlsim_verb, argc, argv);
}
