/* loadhq bode — frequency response of one output/input pair, one curve per
 * case, as CSV, JSON, a table or a figure; the seed's Figures F1-F46. */
#include "verb.h"
#include "datadir.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const bode_opts[] = {"--trim", "--allow-extrapolation", "--n", "--bank", "--turn-rate", "--compat", "--fcs",
                                        "--out", "--in", "--w", "--plot", "--csv", "--json",
                                        "--seed-figure", "--nichols", "--phase-branch", NULL};

/* The figure list of --seed-figure: the seed's Appendix F (docs/figures.md). */

static const char bode_help[] =
    "usage: loadhq bode FILE --out NAME --in NAME [--n LIST] [--fcs LIST]\n"
    "                   [--w LO:HI:COUNT] [--plot FILE.svg|.png|.pdf] [--nichols FILE]\n"
    "                   [--phase-branch conventional|seed] [--csv | --json]\n"
    "       loadhq bode [FILE] --seed-figure F1..F46 [--plot FILE] [--csv]\n"
    "\n"
    "Frequency response (magnitude dB, phase deg) of one output against one input\n"
    "(names as for loadhq tf), one curve per load factor and configuration.\n"
    "  --w LO:HI:COUNT  rad/s, log-spaced (default 0.01:100:500; also LO:HI:count=N,\n"
    "                  and LO:HI:step=DX evenly spaced: docs/cli.md, Ranges)\n"
    "  --seed-figure F  the case of the seed's Figure F (Appendix F, docs/figures.md)\n"
    "  --phase-branch B  conventional (default: continuous, starting in (-180, 180]\n"
    "                  deg) or seed (the thesis's; default under riemer1984 and\n"
    "                  --seed-figure); docs/figures.md, \"Phase\"\n"
    "  --nichols FILE  the Nichols chart of the same curves (.svg, .png or .pdf)\n"
    "The response is evaluated from one Hessenberg reduction of A; the phase follows\n"
    "the branch given by the poles and zeros.  CSV columns: case (n/fcs),\n"
    "omega_rad_s, magnitude_db, phase_deg."
    "\n  --trim K  nonlinear: the trim of the 6-DOF equations and their numerical\n"
    "           linearization (table aerodynamics always; docs/cli.md); linear: default";

typedef struct {
    char title_fig[96];  /* "seed Figure F1: " with --seed-figure */
    double lo, hi;       /* --w */
    double step;         /* --w LO:HI:step=DX: evenly spaced; 0: log-spaced */
    int npts;
    int ncurve;
    double *om, *mag[LHQ_PLOT_MAX_SERIES], *ph[LHQ_PLOT_MAX_SERIES];
    char labels[LHQ_PLOT_MAX_SERIES][64];
    char unit_out[LHQ_NAME_MAX], unit_in[LHQ_NAME_MAX];
    lhq_figure_case fig;             /* --seed-figure: its case, and the aircraft file */
    char aircraft[LHQ_PATH_MAX];
    lhq_phase_branch branch;         /* --phase-branch (bode_run: its default) */
} bode_state;

/* The figure list of --seed-figure: the one the package (FILE, or the shipped
 * default package) names in report.figure_list. */
static int seed_figure_list(cli_ctx *c, char *path, size_t size)
{
    const char *pkg = c->o.file ? c->o.file : cli_default_package("bode");
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_error e;
    int rc = CLI_OK;
    if (!ac)
        return CLI_EDATA;
    if (lhq_aircraft_load(pkg, ac, &e) != LHQ_OK)
        rc = cli_fail(&e);
    else if (!ac->report.figure_list[0])
        rc = cli_usage(c, "--seed-figure: %s names no figure list (report.figure_list)", pkg);
    else
        snprintf(path, size, "%s", ac->report.figure_list);
    free(ac);
    return rc;
}

/* --seed-figure F: the case of the figure (the package's figure list) replaces --out, --in,
 * --fcs and --n; its aircraft file and profile are the defaults */
static int bode_seed_figure(cli_ctx *c, bode_state *st)
{
    cli_opts *o = &c->o;
    lhq_figure_list *fl = malloc(sizeof *fl);
    lhq_error e;
    int rc = CLI_OK;
    if (!fl)
        return CLI_EDATA;
    const lhq_figure_case *f = NULL;
    char list[LHQ_PATH_MAX];
    rc = seed_figure_list(c, list, sizeof list);
    if (rc == CLI_OK && lhq_figure_list_load(list, fl, &e) != LHQ_OK)
        rc = cli_fail(&e);
    else if (rc == CLI_OK && !(f = lhq_figure_find(fl, o->seed_figure)))
        rc = cli_usage(c, "--seed-figure: '%s' is not one of %s..%s", o->seed_figure,
                       fl->nfig ? fl->fig[0].id : "", fl->nfig ? fl->fig[fl->nfig - 1].id : "");
    if (rc != CLI_OK) {
        free(fl);
        return rc;
    }
    st->fig = *f;
    snprintf(st->aircraft, sizeof st->aircraft, "%s", fl->aircraft);
    if (!o->file)
        o->file = st->aircraft;
    o->out = st->fig.out;
    o->in = st->fig.in;
    o->fcs = st->fig.fcs;
    o->cases[0].kind = LHQ_TURN_LOAD_FACTOR;
    o->cases[0].value = st->fig.n;
    o->ncases = 1;
    if (!o->compat_given && fl->has_compat) {
        o->compat = fl->compat;
        o->compat_given = 1;
    }
    snprintf(st->title_fig, sizeof st->title_fig, "seed Figure %s: ", st->fig.id);
    free(fl);
    return CLI_OK;
}

static int bode_check(cli_ctx *c)
{
    bode_state *st = c->state;
    const cli_opts *o = &c->o;
    if (o->seed_figure) {
        int rc = bode_seed_figure(c, st);
        if (rc != CLI_OK)
            return rc;
    }
    if (!o->file)
        return cli_missing_file(c);
    if (!o->out || !o->in)
        return cli_usage(c, "give --out and --in (or --seed-figure)");
    if (o->phase_branch && strcmp(o->phase_branch, "seed") == 0)
        st->branch = LHQ_PHASE_SEED;
    else if (o->phase_branch && strcmp(o->phase_branch, "conventional") == 0)
        st->branch = LHQ_PHASE_CONVENTIONAL;
    else if (o->phase_branch)
        return cli_usage(c, "--phase-branch: expected conventional or seed (got '%s')",
                         o->phase_branch);
    lhq_fig_format ff;
    lhq_error fe;
    if (o->nichols && lhq_fig_format_of(o->nichols, &ff, &fe) != LHQ_OK)
        return cli_usage(c, "--nichols: %s", fe.msg + strlen("plot: "));
    st->lo = 0.01;
    st->hi = 100.0;
    st->npts = 500;
    if (o->w) {
        /* a bare third number is the count (log-spaced), as before; step=DX
         * spaces evenly (docs/cli.md, "Ranges") */
        cli_range r;
        if (cli_parse_range("bode", "--w", o->w, 1, &r))
            return CLI_EUSAGE;
        st->lo = r.lo;
        st->hi = r.hi;
        st->step = r.is_count ? 0.0 : r.step;
        st->npts = r.count > 4096 ? 4097 : (int)r.count;
        if (!(st->lo > 0) || !(st->hi > st->lo) || st->npts < 2 || st->npts > 4096)
            return cli_usage(c, "--w: expected LO:HI:COUNT (or LO:HI:count=N, log-spaced, or "
                             "LO:HI:step=DX) with 0 < LO < HI, 2 <= COUNT <= 4096 (got '%s')",
                             o->w);
    }
    return CLI_OK;
}

/* curve k: the response of --out to --in at case k (load factor k / nf,
 * configuration k % nf); usage errors for names the model does not have */
static int bode_curve(cli_ctx *c, bode_state *st, int k, lhq_point *p, lhq_freq_work *fw)
{
    const cli_opts *o = &c->o;
    const int nf = c->nf, npts = st->npts;
    lhq_error e;
    if (lhq_point_run(c->ac, &o->cases[k / nf], o->compat, c->cfg[k % nf], p, &e) != LHQ_OK)
        return cli_fail(&e);
    int in = lhq_input_index(&p->model, o->in);
    lhq_output y;
    lhq_tf t;
    if (in < 0)
        return cli_usage(c, "--in: '%s' is not an input of the %s model", o->in,
                         c->fnames[k % nf]);
    if (lhq_output_row(c->ac, p, o->out, &y, &e) != LHQ_OK)
        return cli_usage(c, "--out: %s", e.msg);
    /* the output in the display units: |G| scales by its factor, the phase does not */
    const char *ulab;
    const double fy = cli_usignal(y.unit, &ulab);
    snprintf(st->unit_out, sizeof st->unit_out, "%s", ulab);
    snprintf(st->unit_in, sizeof st->unit_in, "%s", p->model.u[in].unit);
    if (lhq_tf_compute(&p->model, &y, in, &t, &e) != LHQ_OK ||
        lhq_freq_prepare(&p->model, &y, in, fw, &e) != LHQ_OK)
        return cli_fail(&e);
    if (t.identically_zero) { /* no magnitude in dB to draw or print */
        lhq_error_set(&e, LHQ_EVALUE, "%s: bode: %s does not respond to %s at n = %g g, fcs %s: "
                      "G(s) = 0, no path from the input to the output (loadhq tf)",
                      c->ac->source, o->out, o->in, p->trim.n, c->fnames[k % nf]);
        return cli_fail(&e);
    }
    double *mag = st->mag[k] = malloc(sizeof(double) * (size_t)npts);
    double *ph = st->ph[k] = malloc(sizeof(double) * (size_t)npts);
    if (!mag || !ph)
        return CLI_EDATA;
    st->ncurve = k + 1;
    int bad; /* a pole on the j omega axis: NaN, a gap */
    lhq_status bs = lhq_bode_curve(fw, &t, st->branch, npts, st->om, mag, ph, &bad);
    if (bs != LHQ_OK) {
        lhq_error_set(&e, bs, "%s: bode: the response of %s to %s at %g rad/s is not "
                      "finite (the model overflows double precision)", c->ac->source,
                      o->out, o->in, st->om[bad >= 0 ? bad : 0]);
        return cli_fail(&e);
    }
    for (int i = 0; fy != 1.0 && i < npts; i++)
        mag[i] += 20.0 * log10(fy);
    snprintf(st->labels[k], sizeof st->labels[k], "%g/%s", p->trim.n, c->fnames[k % nf]);
    return CLI_OK;
}

static int bode_plot(const cli_ctx *c, const bode_state *st)
{
    char title[400];
    snprintf(title, sizeof title, "%s%.*s/%.*s at %.*s, (%s)/(%s)", st->title_fig,
             LHQ_UTF8_ARG(c->o.out, 30), LHQ_UTF8_ARG(c->o.in, 30),
             LHQ_UTF8_ARG(c->ac->name, 60), st->unit_out, st->unit_in);
    lhq_utf8_clip(title);
    const char *lp[LHQ_PLOT_MAX_SERIES];
    const double *mp[LHQ_PLOT_MAX_SERIES], *pp[LHQ_PLOT_MAX_SERIES];
    for (int k = 0; k < st->ncurve; k++) {
        lp[k] = st->labels[k];
        mp[k] = st->mag[k];
        pp[k] = st->ph[k];
    }
    lhq_error e;
    if (c->o.plot &&
        lhq_plot_bode(c->o.plot, title, st->ncurve, lp, st->npts, st->om, mp, pp, &e) != LHQ_OK)
        return cli_fail(&e);
    char ntitle[440];
    snprintf(ntitle, sizeof ntitle, "Nichols chart, %s", title);
    if (c->o.nichols && lhq_plot_nichols(c->o.nichols, ntitle, st->ncurve, lp, st->npts, st->om,
                                         mp, pp, &e) != LHQ_OK)
        return cli_fail(&e);
    return CLI_OK;
}

static void bode_csv(const bode_state *st)
{
    puts("case,omega_rad_s,magnitude_db,phase_deg");
    for (int k = 0; k < st->ncurve; k++)
        for (int i = 0; i < st->npts; i++) {
            esc_csv(stdout, st->labels[k]);
            if (isnan(st->mag[k][i])) /* a pole on the j omega axis: empty fields */
                printf(",%.10g,,\n", st->om[i]);
            else
                printf(",%.10g,%.10g,%.10g\n", st->om[i], st->mag[k][i], st->ph[k][i]);
        }
}

static void j_numbers(jout *j, const char *key, const double *v, int n)
{
    j_karr(j, key);
    for (int i = 0; i < n; i++)
        j_num(j, v[i]);
    j_end(j);
}

static int bode_json(const cli_ctx *c, const bode_state *st)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", c->ac->name);
    j_kstr(&j, "file", c->o.file);
    j_kstr(&j, "output", c->o.out);
    j_kstr(&j, "input", c->o.in);
    j_kstr(&j, "compat", lhq_compat_name(c->o.compat));
    j_karr(&j, "cases");
    for (int k = 0; k < st->ncurve; k++) {
        j_obj(&j);
        j_kstr(&j, "case", st->labels[k]);
        j_numbers(&j, "omega_rad_s", st->om, st->npts);
        j_numbers(&j, "magnitude_db", st->mag[k], st->npts);
        j_numbers(&j, "phase_deg", st->ph[k], st->npts);
        j_end(&j);
    }
    j_end(&j);
    j_end(&j);
    return j_finish(&j) ? CLI_EDATA : CLI_OK;
}

static void bode_text(const cli_ctx *c, const bode_state *st)
{
    printf("%s%s/%s (%s/%s), compat %s\n", st->title_fig, c->o.out, c->o.in, st->unit_out,
           st->unit_in, lhq_compat_name(c->o.compat));
    printf("  %-13s", "omega (rad/s)");
    for (int k = 0; k < st->ncurve; k++)
        printf("  %-12s %-12s", st->labels[k], "");
    printf("\n  %-13s", "");
    for (int k = 0; k < st->ncurve; k++)
        printf("  %-12s %-12s", "mag (dB)", "phase (deg)");
    putchar('\n');
    int step = st->npts > 40 ? st->npts / 40 : 1;
    for (int i = 0; i < st->npts; i += step) {
        printf("  %-13.5g", st->om[i]);
        for (int k = 0; k < st->ncurve; k++)
            if (isnan(st->mag[k][i])) /* a pole on the j omega axis */
                printf("  %-12s %-12s", "-", "-");
            else
                printf("  %-12.3f %-12.2f", st->mag[k][i], st->ph[k][i]);
        putchar('\n');
    }
}

static int bode_curves(cli_ctx *c, bode_state *st)
{
    if (c->o.ncases * c->nf > LHQ_PLOT_MAX_SERIES)
        return cli_usage(c, "at most %d curves (load factors x configurations)",
                         LHQ_PLOT_MAX_SERIES);
    const double l0 = log10(st->lo), l1 = log10(st->hi);
    for (int i = 0; i < st->npts; i++)
        st->om[i] = st->step > 0 ? st->lo + i * st->step
                                 : pow(10.0, l0 + (l1 - l0) * i / (st->npts - 1));
    lhq_point *p = malloc(sizeof *p);
    lhq_freq_work *fw = malloc(sizeof *fw);
    int rc = p && fw ? CLI_OK : CLI_EDATA;
    for (int k = 0; rc == CLI_OK && k < c->o.ncases * c->nf; k++)
        rc = bode_curve(c, st, k, p, fw);
    free(p);
    free(fw);
    return rc;
}

static int bode_run(cli_ctx *c)
{
    if (c->o.seed_figure && c->ac->aero_kind == LHQ_AERO_TABLES) /* issue 12 */
        return cli_refuse_tables(c, "a seed figure reproduces the A-7D of riemer1984");
    bode_state *st = c->state;
    /* the phase's default branch (docs/figures.md, "Phase"), once the profile is
     * resolved: the seed's for its figures and its whole profile, so that the
     * thesis reproduction is unchanged */
    if (!c->o.phase_branch)
        st->branch = c->o.seed_figure || c->o.compat == LHQ_COMPAT_RIEMER1984
                         ? LHQ_PHASE_SEED : LHQ_PHASE_CONVENTIONAL;
    st->om = malloc(sizeof(double) * (size_t)st->npts);
    int rc = st->om ? bode_curves(c, st) : CLI_EDATA;
    if (rc == CLI_OK && (c->o.plot || c->o.nichols))
        rc = bode_plot(c, st);
    if (rc == CLI_OK && cli_format_is(c, "csv"))
        bode_csv(st);
    else if (rc == CLI_OK && cli_format_is(c, "json"))
        rc = bode_json(c, st);
    else if (rc == CLI_OK && !c->o.plot && !c->o.nichols)
        bode_text(c, st);
    for (int k = 0; k < LHQ_PLOT_MAX_SERIES; k++) {
        free(st->mag[k]);
        free(st->ph[k]);
    }
    free(st->om);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char bode_examples[] =
    "  loadhq bode data/a7d.yaml --n 1,2,3 --fcs full --out q --in delta_ep --w 0.1:100:200 --csv\n"
    "  loadhq bode data/a7d.yaml --n 2 --out alpha --in delta_e --plot alpha-de.svg\n"
    "  loadhq bode --seed-figure F19 --plot f19.png      # the seed's Figure F19\n";

static const cli_verb bode_verb = {
    .name = "bode",
    .help = bode_help,
    .examples = bode_examples,
    .options = bode_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS | CLI_VERB_FILE_OPTIONAL,
    .state_size = sizeof(bode_state),
    .check = bode_check,
    .run = bode_run,
};

int cmd_bode(int argc, char **argv)
{
    return cli_verb_main(&bode_verb, argc, argv);
}
