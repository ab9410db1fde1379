/* loadhq eigvec — mode eigenvectors as the seed's Tables 3-2..3-6. */
#include "verb.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const ev_opts[] = {"--trim", "--allow-extrapolation", "--n", "--bank", "--turn-rate", "--compat", "--fcs",
                                      "--json", "--csv", "--format", "--plot", "--mode", NULL};

static const char ev_help[] =
    "usage: loadhq eigvec FILE [--n LIST] [--fcs LIST] [--compat PROFILE] [--json | --csv]\n"
    "\n"
    "Right eigenvector of each aircraft mode (seed Tables 3-2..3-6): dimensional\n"
    "components (reference state = 1) and non-dimensional magnitude / phase\n"
    "(V/Ve, q c/2Ve, p b/2Ve, r b/2Ve, angles in rad; eqs 3.1-3.4), normalized by\n"
    "theta (phugoid), alpha (short period) or phi (dutch roll, roll, spiral).\n"
    "Phases in deg counter-clockwise, relative to the reference component.\n"
    "  --json, --csv             for a program (--format json|csv): CSV one row per\n"
    "                            component, units in the header (docs/json.md)\n"
    "  --plot FILE --mode NAME   Argand diagrams of one mode (phugoid, short_period,\n"
    "                            dutch_roll, spiral, roll), configurations down and\n"
    "                            load factors across as the seed's Figures 3-2..3-4"
    "\n  --trim K  nonlinear: the trim of the 6-DOF equations and their numerical\n"
    "           linearization (table aerodynamics always; docs/cli.md); linear: default";

static const lhq_mode_kind kinds[] = {LHQ_MODE_PHUGOID, LHQ_MODE_SHORT_PERIOD,
                                      LHQ_MODE_DUTCH_ROLL, LHQ_MODE_SPIRAL, LHQ_MODE_SPIRAL_FCS,
                                      LHQ_MODE_ROLL};
#define NKINDS (sizeof kinds / sizeof kinds[0])

static int ev_check(cli_ctx *c)
{
    if (cli_format_is(c, "m"))
        return cli_usage(c, "--format: expected text, json or csv (got '%s')", c->o.format);
    if (c->o.mode && !c->o.plot)
        return cli_usage(c, "--mode chooses the mode of --plot; give --plot FILE too");
    return CLI_OK;
}

/* one Argand panel: the mode's components at one case (none if not found) */
static void ev_panel(lhq_argand *ag, int panel, const lhq_point *p, const char *fname,
                     lhq_mode_kind want)
{
    const lhq_mode *md = lhq_modes_find(&p->modal, want);
    snprintf(ag->title[panel], sizeof ag->title[panel], "%.*s, n = %g g",
             LHQ_UTF8_ARG(fname, 23), p->trim.n);
    lhq_utf8_clip(ag->title[panel]);
    lhq_eigvec ev;
    lhq_error e;
    if (!md || lhq_eigvec_of(&p->model, &p->modal, md, &ev, &e) != LHQ_OK)
        return;
    ag->ncomp[panel] = LHQ_NX_AIRCRAFT;
    for (int s = 0; s < LHQ_NX_AIRCRAFT; s++) {
        lhq_utf8_fit(ag->names[panel][s], sizeof ag->names[panel][s], p->model.x[s].name);
        ag->mag[panel][s] = ev.mag[s];
        ag->phase_deg[panel][s] = ev.phase_deg[s];
    }
}

static int ev_plot(const cli_ctx *c, const lhq_point *pts)
{
    const cli_opts *o = &c->o;
    const int nf = c->nf;
    lhq_mode_kind want = LHQ_MODE_KIND_COUNT;
    for (int k = 0; k < LHQ_MODE_KIND_COUNT; k++)
        if (o->mode && strcmp(o->mode, lhq_mode_name((lhq_mode_kind)k)) == 0)
            want = (lhq_mode_kind)k;
    if (want == LHQ_MODE_KIND_COUNT || want == LHQ_MODE_OTHER)
        return cli_usage(c, "--plot needs --mode phugoid, short_period, dutch_roll, spiral or "
                         "roll");
    if (o->ncases * nf > LHQ_PLOT_MAX_PANELS)
        return cli_usage(c, "--plot: at most %d panels (load factors x configurations)",
                         LHQ_PLOT_MAX_PANELS);
    lhq_argand *ag = calloc(1, sizeof *ag);
    if (!ag)
        return CLI_EDATA;
    ag->rows = nf;
    ag->cols = o->ncases;
    for (int i = 0; i < o->ncases; i++)
        for (int k = 0; k < nf; k++)
            ev_panel(ag, k * o->ncases + i, &pts[i * nf + k], c->fnames[k], want);
    const int ref = lhq_eigvec_reference(want);
    char title[220];
    snprintf(title, sizeof title, "%.*s: %.*s eigenvectors, non-dimensional, magnitude / |%s|",
             LHQ_UTF8_ARG(c->ac->name, 60), LHQ_UTF8_ARG(o->mode, 20),
             ref == LHQ_X_ALPHA ? "alpha" : ref == LHQ_X_THETA ? "theta" : "phi");
    lhq_error pe;
    lhq_status pst = lhq_plot_argand(o->plot, title, ag, &pe);
    free(ag);
    return pst ? cli_fail(&pe) : CLI_OK;
}

/* Component s per unit of the reference, in the display units (V in m/s per
 * rad for SI; the non-dimensional magnitude and the phase do not change). */
static double ev_f(const lhq_point *p, const lhq_eigvec *ev, int s)
{
    return cli_usignal(p->model.x[s].unit, NULL) / cli_usignal(p->model.x[ev->ref].unit, NULL);
}

static void ev_json_mode(jout *j, const lhq_point *p, const lhq_mode *md, const lhq_eigvec *ev)
{
    j_obj(j);
    j_kstr(j, "name", lhq_mode_name(md->kind));
    j_key(j, "eigenvalue");
    j_pair(j, md->re, md->im);
    j_kstr(j, "reference", p->model.x[ev->ref].name);
    j_karr(j, "components");
    for (int s = 0; s < LHQ_NX_AIRCRAFT; s++) {
        j_obj(j);
        j_kstr(j, "state", p->model.x[s].name);
        j_key(j, "dimensional");
        const double f = ev_f(p, ev, s);
        j_pair(j, f != 1.0 ? ev->re[s] * f : ev->re[s], f != 1.0 ? ev->im[s] * f : ev->im[s]);
        j_knum(j, "magnitude", ev->mag[s]);
        j_knum(j, "phase_deg", ev->phase_deg[s]);
        j_end(j);
    }
    j_end(j);
    j_end(j);
}

static void ev_text_mode(const lhq_point *p, const char *fname, const lhq_mode *md,
                         const lhq_eigvec *ev)
{
    printf("\n%s, n = %g g, fcs %s: lambda = %.4f %+.4fi, normalized by %s\n",
           lhq_mode_name(md->kind), p->trim.n, fname, md->re, md->im, p->model.x[ev->ref].name);
    printf("  %-7s %-28s %-12s %s\n", "STATE", "DIMENSIONAL (UNIT/REF UNIT)", "MAGNITUDE",
           "PHASE (DEG)");
    for (int s = 0; s < LHQ_NX_AIRCRAFT; s++) {
        char dim[40];
        const double f = ev_f(p, ev, s);
        snprintf(dim, sizeof dim, "%.4g %+.4gi", cli_nz(f != 1.0 ? ev->re[s] * f : ev->re[s]),
                 cli_nz(f != 1.0 ? ev->im[s] * f : ev->im[s]));
        printf("  %-7s %-28s %-12.4f %05.1f\n", p->model.x[s].name, dim, ev->mag[s],
               ev->phase_deg[s]);
    }
}

/* CSV (docs/json.md, eigvec): one row per component of every mode of every
 * case, the JSON's fields with the case's and the mode's repeated, and the
 * unit of the dimensional component (the state's per the reference's) */
static const char ev_csv_header[] =
    "n,fcs,compat,mode,eigenvalue_re_per_s,eigenvalue_im_per_s,reference,state,"
    "dimensional_re,dimensional_im,dimensional_unit,magnitude,phase_deg\n";

static void ev_csv_mode(const cli_ctx *c, const lhq_point *p, const char *fname,
                        const lhq_mode *md, const lhq_eigvec *ev)
{
    const char *ref_unit;
    cli_usignal(p->model.x[ev->ref].unit, &ref_unit);
    for (int s = 0; s < LHQ_NX_AIRCRAFT; s++) {
        const char *unit;
        cli_usignal(p->model.x[s].unit, &unit);
        const double f = ev_f(p, ev, s);
        cli_csv_num(stdout, p->trim.n);
        putchar(',');
        esc_csv(stdout, fname);
        putchar(',');
        esc_csv(stdout, lhq_compat_name(c->o.compat));
        putchar(',');
        esc_csv(stdout, lhq_mode_name(md->kind));
        putchar(',');
        cli_csv_num(stdout, md->re);
        putchar(',');
        cli_csv_num(stdout, md->im);
        putchar(',');
        esc_csv(stdout, p->model.x[ev->ref].name);
        putchar(',');
        esc_csv(stdout, p->model.x[s].name);
        putchar(',');
        /* the numbers of the JSON's "dimensional" pair, computed the same way */
        cli_csv_num(stdout, f != 1.0 ? ev->re[s] * f : ev->re[s]);
        putchar(',');
        cli_csv_num(stdout, f != 1.0 ? ev->im[s] * f : ev->im[s]);
        putchar(',');
        char u[64];
        snprintf(u, sizeof u, "%s per %s", unit, ref_unit);
        esc_csv(stdout, u);
        putchar(',');
        cli_csv_num(stdout, ev->mag[s]);
        putchar(',');
        cli_csv_num(stdout, ev->phase_deg[s]);
        putchar('\n');
    }
}

/* the eigenvectors of one case's modes, as JSON, CSV or text */
static int ev_case(const cli_ctx *c, jout *j, int json, const lhq_point *p, const char *fname)
{
    const int csv = cli_format_is(c, "csv");
    if (json) {
        j_obj(j);
        j_knum(j, "n", p->trim.n);
        j_kstr(j, "fcs", fname);
        j_kstr(j, "compat", lhq_compat_name(c->o.compat));
        j_karr(j, "modes");
    }
    for (size_t k = 0; k < NKINDS; k++) {
        const lhq_mode *md = lhq_modes_find(&p->modal, kinds[k]);
        if (!md)
            continue;
        lhq_eigvec ev;
        lhq_error e;
        if (lhq_eigvec_of(&p->model, &p->modal, md, &ev, &e) != LHQ_OK)
            return cli_fail(&e);
        if (json)
            ev_json_mode(j, p, md, &ev);
        else if (csv)
            ev_csv_mode(c, p, fname, md, &ev);
        else
            ev_text_mode(p, fname, md, &ev);
    }
    if (json) {
        j_end(j);
        j_end(j);
    }
    return CLI_OK;
}

static int ev_print(const cli_ctx *c, const lhq_point *pts)
{
    const int json = cli_format_is(c, "json");
    /* every eigenvector first, so that an error leaves nothing on stdout */
    for (int i = 0; i < c->o.ncases * c->nf; i++)
        for (size_t k = 0; k < NKINDS; k++) {
            const lhq_mode *md = lhq_modes_find(&pts[i].modal, kinds[k]);
            lhq_eigvec ev;
            lhq_error e;
            if (md && lhq_eigvec_of(&pts[i].model, &pts[i].modal, md, &ev, &e) != LHQ_OK)
                return cli_fail(&e);
        }
    jout j;
    j_start(&j, stdout);
    if (json) {
        j_obj(&j);
        j_kstr(&j, "aircraft", c->ac->name);
        j_kstr(&j, "file", c->o.file);
        j_kstr(&j, "compat", lhq_compat_name(c->o.compat));
        j_karr(&j, "cases");
    } else if (cli_format_is(c, "csv")) {
        fputs(ev_csv_header, stdout);
    } else {
        printf("%s — mode eigenvectors (compat: %s)\n", c->ac->name,
               lhq_compat_name(c->o.compat));
    }
    for (int i = 0; i < c->o.ncases * c->nf; i++) {
        int rc = ev_case(c, &j, json, &pts[i], c->fnames[i % c->nf]);
        if (rc != CLI_OK)
            return rc;
    }
    if (json) {
        j_end(&j);
        j_end(&j);
        if (j_finish(&j))
            return CLI_EDATA;
    }
    return CLI_OK;
}

static int ev_run(cli_ctx *c)
{
    lhq_point *pts = NULL;
    int rc = CLI_EDATA;
    if (!cli_run_points(&c->o, c->ac, c->cfg, c->nf, &pts))
        rc = c->o.plot ? ev_plot(c, pts) : ev_print(c, pts);
    free(pts);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char ev_examples[] =
    "  loadhq eigvec data/a7d.yaml --n 1,2,3 --csv\n"
    "  loadhq eigvec data/a7d.yaml --n 1,2,3 --fcs full --mode dutch_roll --plot argand.svg\n";

static const cli_verb eigvec_verb = {
    .name = "eigvec",
    .help = ev_help,
    .examples = ev_examples,
    .options = ev_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .check = ev_check,
    .run = ev_run,
};

int cmd_eigvec(int argc, char **argv)
{
    return cli_verb_main(&eigvec_verb, argc, argv);
}
