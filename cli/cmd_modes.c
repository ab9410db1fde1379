/* loadhq modes — eigenvalues and named modes, the seed's Table 3-1. */
#include "verb.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const modes_opts[] = {"--trim", "--allow-extrapolation", "--n", "--bank", "--turn-rate", "--compat", "--fcs",
                                         "--json", "--csv", "--format", "--plot", NULL};

static const char modes_help[] =
    "usage: loadhq modes FILE [--n LIST | --bank LIST | --turn-rate LIST]\n"
    "                    [--fcs NAME[,NAME...]] [--compat PROFILE] [--json | --csv]\n"
    "\n"
    "Eigenvalues of the coupled model with the phugoid, short period, dutch roll,\n"
    "spiral and roll modes named from their participation factors (seed Table 3-1).\n"
    "  --fcs LIST        basic (no flight control system, the default) and/or the\n"
    "                    configurations the file defines (flight_control.configurations)\n"
    "  --compat P        riemer1984 reproduces the thesis's numbers (docs/compat.md)\n"
    "  --allow-extrapolation  analyse a trim beyond the data (tables, CL_max,\n"
    "                    surface_limits), which is refused otherwise\n"
    "  --plot FILE       pole map (seed Figure 3-1): the aircraft modes of every\n"
    "                    configuration at each load factor (.svg, .png or .pdf)\n"
    "  --json, --csv     the same numbers for a program (--format json|csv): CSV one\n"
    "                    row per root, units in the header (docs/json.md)\n"
    "Columns: eigenvalue (1/s), natural frequency (rad/s), damping ratio, damped\n"
    "period 2 pi/omega_d (s), time constant -1/lambda of real roots (s), time to\n"
    "half (stable) or double (unstable) amplitude (s).  In augmented models a second\n"
    "real root with spiral content is spiral_fcs; control-system roots are listed\n"
    "after the aircraft modes with the state that dominates them."
    "\n  --trim K  nonlinear: the trim of the 6-DOF equations and their numerical\n"
    "           linearization (table aerodynamics always; docs/cli.md); linear: default";

static void fmt_opt(char *buf, size_t n, double v, const char *f)
{
    if (isfinite(v))
        snprintf(buf, n, f, v);
    else
        snprintf(buf, n, "-");
}

#define COLW 24

typedef void (*cell_fn)(const lhq_mode *md, const lhq_ss *ss, char *buf, size_t n);

static void cell_eig(const lhq_mode *md, const lhq_ss *ss, char *b, size_t n)
{
    (void)ss;
    if (md->oscillatory)
        snprintf(b, n, "%.4f +- %.4fi", cli_nz(md->re), md->im);
    else
        snprintf(b, n, "%.4f", cli_nz(md->re));
}
static void cell_wn(const lhq_mode *md, const lhq_ss *ss, char *b, size_t n)
{
    (void)ss;
    snprintf(b, n, "%.4f", md->omega_n);
}
static void cell_zeta(const lhq_mode *md, const lhq_ss *ss, char *b, size_t n)
{
    (void)ss;
    snprintf(b, n, "%.4f", md->zeta);
}
static void cell_period(const lhq_mode *md, const lhq_ss *ss, char *b, size_t n)
{
    (void)ss;
    fmt_opt(b, n, md->period, "%.3f");
}
static void cell_tc(const lhq_mode *md, const lhq_ss *ss, char *b, size_t n)
{
    (void)ss;
    fmt_opt(b, n, md->time_constant, "%.3f");
}
static void cell_t2(const lhq_mode *md, const lhq_ss *ss, char *b, size_t n)
{
    (void)ss;
    if (isfinite(md->t_half))
        snprintf(b, n, "%.2f (half)", md->t_half);
    else if (isfinite(md->t_double))
        snprintf(b, n, "%.2f (double)", md->t_double);
    else
        snprintf(b, n, "-");
}
static void cell_other(const lhq_mode *md, const lhq_ss *ss, char *b, size_t n)
{
    char ev[48];
    cell_eig(md, ss, ev, sizeof ev);
    snprintf(b, n, "%s %s", ev, ss->x[md->dominant_state].name);
}

/* the nth mode of a kind in a case, or NULL */
static const lhq_mode *find_nth(const lhq_modal *m, lhq_mode_kind kind, int nth)
{
    for (int j = 0; j < m->nmodes; j++)
        if (m->modes[j].kind == kind && nth-- == 0)
            return &m->modes[j];
    return NULL;
}

/* one row: label, then one cell per load factor for configuration k */
static void row(const char *label, const lhq_point *pts, int nn, int nf, int k,
                lhq_mode_kind kind, int nth, cell_fn fn)
{
    printf("  %-26s", label);
    for (int i = 0; i < nn; i++) {
        const lhq_point *p = &pts[i * nf + k];
        const lhq_mode *md = find_nth(&p->modal, kind, nth);
        char b[64];
        if (md)
            fn(md, &p->model, b, sizeof b);
        else
            snprintf(b, sizeof b, "%s", kind == LHQ_MODE_OTHER ? "" : "(not found)");
        printf(" %-*s", COLW, b);
    }
    putchar('\n');
}

static const struct {
    lhq_mode_kind k;
    const char *title;
    int osc;
} mode_rows[] = {{LHQ_MODE_PHUGOID, "PHUGOID", 1},      {LHQ_MODE_SHORT_PERIOD, "SHORT PERIOD", 1},
                 {LHQ_MODE_DUTCH_ROLL, "DUTCH ROLL", 1}, {LHQ_MODE_SPIRAL, "SPIRAL", 0},
                 {LHQ_MODE_SPIRAL_FCS, "SPIRAL (FCS-COUPLED ROOT)", 0}, {LHQ_MODE_ROLL, "ROLL", 0}};

/* Why a row is "(not found)": the naming rule of src/analysis/modes.c
 * (name_modes, class_score) in words, and the roots left unnamed with their
 * share of the rule's states.  The two shares repeat modes.c's
 * NAME_THRESHOLD and SPIRAL_THRESHOLD: keep them in step. */
#define NAME_SHARE 0.25
#define SPIRAL_SHARE 0.05

static const struct {
    lhq_mode_kind k;
    const char *name, *states, *rule;
} why_rule[] = {
    {LHQ_MODE_PHUGOID, "phugoid", "V+theta",
     "the complex pair with the largest share of speed and pitch attitude (V + theta) in its "
     "participation (stability axes), above 25 %; the three oscillatory modes are named "
     "best share first"},
    {LHQ_MODE_SHORT_PERIOD, "short period", "alpha+q",
     "the complex pair with the largest share of alpha + q in its participation (stability "
     "axes), above 25 %; the three oscillatory modes are named best share first"},
    {LHQ_MODE_DUTCH_ROLL, "dutch roll", "beta+r",
     "the complex pair with the largest share of beta + r in its participation (stability "
     "axes), above 25 %; the three oscillatory modes are named best share first"},
    {LHQ_MODE_ROLL, "roll", "p",
     "the real root with the largest share of roll rate p in its participation (stability "
     "axes), above 25 %, named after the oscillatory modes"},
    {LHQ_MODE_SPIRAL, "spiral", "phi+V",
     "the real root left after the roll with the largest share of bank and speed (phi + V; a "
     "loaded spiral trades one for the other) in its participation, above 5 %, and some "
     "lateral motion; in an augmented model, failing that, the complex pair with that "
     "largest share (the spiral coalesced with a control-system root)"},
    {LHQ_MODE_SPIRAL_FCS, "spiral_fcs", "phi+V",
     "a second real root with a bank-and-speed (phi + V) share above 5 %, in a model with "
     "control-system states"},
};

static double why_share(lhq_mode_kind k, const lhq_mode *md)
{
    const double *p = md->participation;
    switch (k) {
    case LHQ_MODE_PHUGOID: return p[LHQ_X_V] + p[LHQ_X_THETA];
    case LHQ_MODE_SHORT_PERIOD: return p[LHQ_X_ALPHA] + p[LHQ_X_Q];
    case LHQ_MODE_DUTCH_ROLL: return p[LHQ_X_BETA] + p[LHQ_X_R];
    case LHQ_MODE_ROLL: return p[LHQ_X_P];
    default: return p[LHQ_X_PHI] + p[LHQ_X_V];
    }
}

/* One case's reason: the unnamed roots (the three with the largest share of
 * the rule's states), and what keeps the best of them from the name. */
static void why_case(const lhq_point *p, size_t r)
{
    const lhq_modal *m = &p->modal;
    const lhq_mode_kind k = why_rule[r].k;
    const int osc = k == LHQ_MODE_PHUGOID || k == LHQ_MODE_SHORT_PERIOD ||
                    k == LHQ_MODE_DUTCH_ROLL;
    printf("  n = %g g: ", p->trim.n);
    if (p->model.n_aircraft < LHQ_NX_AIRCRAFT) {
        printf("the model has %d aircraft states, not the %d the naming reads\n",
               p->model.n_aircraft, LHQ_NX_AIRCRAFT);
        return;
    }
    if (k == LHQ_MODE_SPIRAL_FCS && p->model.nx == p->model.n_aircraft) {
        printf("the model has no control-system states\n");
        return;
    }
    int idx[3], n = 0;
    for (int j = 0; j < m->nmodes; j++) {
        if (m->modes[j].kind != LHQ_MODE_OTHER)
            continue;
        const double s = why_share(k, &m->modes[j]);
        int at = n < 3 ? n++ : 3;
        while (at > 0 && why_share(k, &m->modes[idx[at - 1]]) < s) {
            if (at < 3)
                idx[at] = idx[at - 1];
            at--;
        }
        if (at < 3)
            idx[at] = j;
    }
    if (!n) {
        printf("every root is named as another mode\n");
        return;
    }
    printf("unnamed root%s", n > 1 ? "s" : "");
    for (int i = 0; i < n; i++) {
        const lhq_mode *md = &m->modes[idx[i]];
        if (md->oscillatory)
            printf("%s %.4g +- %.4gi (%s %.0f %%)", i ? "," : "", cli_nz(md->re), md->im,
                   why_rule[r].states, 100.0 * why_share(k, md));
        else
            printf("%s %.4g (%s %.0f %%)", i ? "," : "", cli_nz(md->re), why_rule[r].states,
                   100.0 * why_share(k, md));
    }
    const lhq_mode *best = &m->modes[idx[0]];
    const double thr = k == LHQ_MODE_SPIRAL || k == LHQ_MODE_SPIRAL_FCS ? SPIRAL_SHARE
                                                                       : NAME_SHARE;
    if (osc && !best->oscillatory && why_share(k, best) > thr)
        printf(": real roots, not an oscillation");
    else if (!osc && best->oscillatory && why_share(k, best) > thr)
        printf(": a complex pair, not a real root");
    else if (why_share(k, best) <= thr)
        printf(": none above %.0f %%", 100.0 * thr);
    putchar('\n');
}

/* After the rows of a mode for configuration k: the rule, then each case
 * where the mode was not found. */
static void why_not_found(const cli_ctx *c, const lhq_point *pts, int k, lhq_mode_kind kind)
{
    const int nn = c->o.ncases, nf = c->nf;
    size_t r = 0;
    while (r < sizeof why_rule / sizeof why_rule[0] && why_rule[r].k != kind)
        r++;
    if (r == sizeof why_rule / sizeof why_rule[0])
        return;
    int first = 1, plain = kind == LHQ_MODE_SPIRAL_FCS;
    for (int i = 0; i < nn; i++) /* a model without control-system states: one line */
        plain &= pts[i * nf + k].model.nx == pts[i * nf + k].model.n_aircraft;
    if (plain) {
        printf("  not found: the %s is %s; this model has none\n", why_rule[r].name,
               why_rule[r].rule);
        return;
    }
    for (int i = 0; i < nn; i++) {
        const lhq_point *p = &pts[i * nf + k];
        if (find_nth(&p->modal, kind, 0))
            continue;
        if (first)
            printf("  not found: the %s is %s\n", why_rule[r].name, why_rule[r].rule);
        first = 0;
        why_case(p, r);
    }
}

/* the rows of one mode kind, for every configuration */
static void table_mode(const cli_ctx *c, const lhq_point *pts, size_t m)
{
    const int nn = c->o.ncases, nf = c->nf;
    int any = 0;
    for (int i = 0; i < nn * nf; i++)
        any |= lhq_modes_find(&pts[i].modal, mode_rows[m].k) != NULL;
    if (!any && mode_rows[m].k == LHQ_MODE_SPIRAL_FCS)
        return;
    printf("%s\n", mode_rows[m].title);
    const lhq_mode_kind kind = mode_rows[m].k;
    for (int k = 0; k < nf; k++) {
        if (nf > 1)
            printf(" %s\n", c->fnames[k]);
        row("eigenvalue (1/s)", pts, nn, nf, k, kind, 0, cell_eig);
        if (mode_rows[m].osc) {
            row("omega_n (rad/s)", pts, nn, nf, k, kind, 0, cell_wn);
            row("zeta", pts, nn, nf, k, kind, 0, cell_zeta);
            row("period 2pi/wd (s)", pts, nn, nf, k, kind, 0, cell_period);
        } else {
            row("time constant (s)", pts, nn, nf, k, kind, 0, cell_tc);
        }
        row("time to half/double (s)", pts, nn, nf, k, kind, 0, cell_t2);
        why_not_found(c, pts, k, kind);
    }
}

/* control-system roots, per configuration, after the aircraft modes */
static void table_other(const cli_ctx *c, const lhq_point *pts)
{
    const int nn = c->o.ncases, nf = c->nf;
    for (int k = 0; k < nf; k++) {
        const int nother = lhq_points_max_kind(pts, nn, nf, k, LHQ_MODE_OTHER);
        if (!nother)
            continue;
        printf("OTHER ROOTS%s%s (not aircraft modes; dominant state)\n", nf > 1 ? ", " : "",
               nf > 1 ? c->fnames[k] : "");
        for (int r = 0; r < nother; r++)
            row("eigenvalue (1/s), state", pts, nn, nf, k, LHQ_MODE_OTHER, r, cell_other);
    }
}

static void modes_text(const cli_ctx *c, const lhq_point *pts)
{
    const int nn = c->o.ncases, nf = c->nf;
    printf("%s — modal characteristics (compat: %s)\n", c->ac->name,
           lhq_compat_name(c->o.compat));
    printf("(seed Table 3-1 layout: modes down, load factors across; roots named from "
           "participation factors)\n\n");
    printf("  %-26s", "");
    for (int i = 0; i < nn; i++) {
        char h[48];
        snprintf(h, sizeof h, "n = %.4g g", pts[i * nf].trim.n);
        printf(" %-*s", COLW, h);
    }
    putchar('\n');
    for (size_t m = 0; m < sizeof mode_rows / sizeof mode_rows[0]; m++)
        table_mode(c, pts, m);
    table_other(c, pts);
}

static void modes_json_mode(jout *j, const lhq_point *p, const lhq_mode *md)
{
    j_obj(j);
    j_kstr(j, "name", lhq_mode_name(md->kind));
    j_key(j, "eigenvalue");
    j_pair(j, md->re, md->im);
    j_knum(j, "omega_n_rad_s", md->omega_n);
    j_knum(j, "zeta", md->zeta);
    j_knum(j, "period_s", md->period);
    j_knum(j, "time_constant_s", md->time_constant);
    j_knum(j, "t_half_s", md->t_half);
    j_knum(j, "t_double_s", md->t_double);
    j_knum(j, "aircraft_participation", md->aircraft_participation);
    j_kstr(j, "dominant_state", p->model.x[md->dominant_state].name);
    j_end(j);
}

static int modes_json(const cli_ctx *c, const lhq_point *pts)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", c->ac->name);
    j_kstr(&j, "file", c->o.file);
    j_kstr(&j, "compat", lhq_compat_name(c->o.compat));
    j_karr(&j, "cases");
    for (int i = 0; i < c->o.ncases; i++)
        for (int k = 0; k < c->nf; k++) {
            const lhq_point *p = &pts[i * c->nf + k];
            j_obj(&j);
            j_knum(&j, "n", p->trim.n);
            j_kstr(&j, "fcs", c->fnames[k]);
            j_kstr(&j, "compat", lhq_compat_name(c->o.compat));
            j_knum(&j, "alpha_deg", p->trim.alpha / LHQ_DEG);
            j_kint(&j, "n_states", p->model.nx);
            j_karr(&j, "modes");
            for (int q = 0; q < p->modal.nmodes; q++)
                modes_json_mode(&j, p, &p->modal.modes[q]);
            j_end(&j);
            j_end(&j);
        }
    j_end(&j);
    j_end(&j);
    return j_finish(&j) ? CLI_EDATA : CLI_OK;
}

/* CSV (docs/json.md, modes): one row per root of every case, the fields of
 * the JSON with the case's repeated on each row (one table, one header) */
static const char modes_csv_header[] =
    "n,fcs,compat,alpha_deg,n_states,mode,eigenvalue_re_per_s,eigenvalue_im_per_s,"
    "omega_n_rad_s,zeta,period_s,time_constant_s,t_half_s,t_double_s,"
    "aircraft_participation,dominant_state\n";

static void modes_csv(const cli_ctx *c, const lhq_point *pts)
{
    fputs(modes_csv_header, stdout);
    for (int i = 0; i < c->o.ncases; i++)
        for (int k = 0; k < c->nf; k++) {
            const lhq_point *p = &pts[i * c->nf + k];
            for (int q = 0; q < p->modal.nmodes; q++) {
                const lhq_mode *md = &p->modal.modes[q];
                const double v[] = {md->re, md->im, md->omega_n, md->zeta, md->period,
                                    md->time_constant, md->t_half, md->t_double,
                                    md->aircraft_participation};
                cli_csv_num(stdout, p->trim.n);
                putchar(',');
                esc_csv(stdout, c->fnames[k]);
                putchar(',');
                esc_csv(stdout, lhq_compat_name(c->o.compat));
                putchar(',');
                cli_csv_num(stdout, p->trim.alpha / LHQ_DEG);
                printf(",%d,", p->model.nx);
                esc_csv(stdout, lhq_mode_name(md->kind));
                for (size_t f = 0; f < sizeof v / sizeof v[0]; f++) {
                    putchar(',');
                    cli_csv_num(stdout, v[f]);
                }
                putchar(',');
                esc_csv(stdout, p->model.x[md->dominant_state].name);
                putchar('\n');
            }
        }
}

/* the aircraft roots of one case (both of a pair), as Figure 3-1 */
static void pole_roots(lhq_polemap *pm, int k, int i, const lhq_modal *md)
{
    int n = 0;
    for (int j = 0; j < md->nmodes && n < LHQ_PLOT_MAX_ROOTS - 1; j++) {
        if (md->modes[j].kind == LHQ_MODE_OTHER)
            continue; /* the aircraft modes, as Figure 3-1 */
        pm->re[k][i][n] = md->modes[j].re;
        pm->im[k][i][n++] = md->modes[j].im;
        if (md->modes[j].oscillatory) {
            pm->re[k][i][n] = md->modes[j].re;
            pm->im[k][i][n++] = -md->modes[j].im;
        }
    }
    pm->nroots[k][i] = n;
}

static int modes_plot(const cli_ctx *c, const lhq_point *pts)
{
    const int nf = c->nf;
    lhq_polemap *pm = calloc(1, sizeof *pm);
    if (!pm)
        return CLI_EDATA;
    pm->nseries = nf;
    pm->ncases = c->o.ncases;
    for (int k = 0; k < nf && k < LHQ_PLOT_MAX_SERIES; k++)
        pm->labels[k] = c->fnames[k];
    for (int i = 0; i < pm->ncases; i++) {
        pm->n[i] = pts[i * nf].trim.n;
        for (int k = 0; k < nf && k < LHQ_PLOT_MAX_SERIES; k++)
            pole_roots(pm, k, i, &pts[i * nf + k].modal);
    }
    char title[200];
    snprintf(title, sizeof title, "%.*s: aircraft modes, n = %g to %g g",
             LHQ_UTF8_ARG(c->ac->name, 120), pm->n[0], pm->n[pm->ncases - 1]);
    lhq_utf8_clip(title);
    lhq_error pe;
    lhq_status pst = lhq_plot_polemap(c->o.plot, title, pm, -1e300, &pe);
    free(pm);
    return pst ? cli_fail(&pe) : CLI_OK;
}

static int modes_check(cli_ctx *c)
{
    if (cli_format_is(c, "m"))
        return cli_usage(c, "--format: expected text, json or csv (got '%s')", c->o.format);
    return CLI_OK;
}

static int modes_run(cli_ctx *c)
{
    if (c->o.plot && c->o.ncases > LHQ_PLOT_MAX_CASES) /* a pole map holds that many, no more */
        return cli_usage(c, "--plot: %d load factors exceed the limit of %d (LHQ_PLOT_MAX_CASES)",
                         c->o.ncases, LHQ_PLOT_MAX_CASES);
    lhq_point *pts = NULL;
    int rc = CLI_EDATA;
    if (!cli_run_points(&c->o, c->ac, c->cfg, c->nf, &pts)) {
        rc = c->o.plot ? modes_plot(c, pts) : CLI_OK;
        /* with --plot, the JSON document or CSV table still follows; the text does not */
        if (rc == CLI_OK && cli_format_is(c, "json"))
            rc = modes_json(c, pts);
        else if (rc == CLI_OK && cli_format_is(c, "csv"))
            modes_csv(c, pts);
        else if (rc == CLI_OK && !c->o.plot)
            modes_text(c, pts);
    }
    free(pts);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char modes_examples[] =
    "  loadhq modes data/a7d.yaml --n 1,2,3                    # Table 3-1, basic aircraft\n"
    "  loadhq modes data/a7d.yaml --n 1,2,3 --fcs basic,mechanical,full --compat riemer1984\n"
    "  loadhq modes data/a7d.yaml --n 1:3:0.5 --fcs full --csv > modes.csv\n"
    "  loadhq modes data/a7d.yaml --n 1,2,3 --plot poles.svg\n";

static const cli_verb modes_verb = {
    .name = "modes",
    .help = modes_help,
    .examples = modes_examples,
    .options = modes_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .check = modes_check,
    .run = modes_run,
};

int cmd_modes(int argc, char **argv)
{
    return cli_verb_main(&modes_verb, argc, argv);
}
