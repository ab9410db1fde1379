/* loadhq report — the frequency responses.  On the thesis reproduction
 * (report.riemer1984) the seed's Bode figures (Appendix F): every figure of
 * the caller's figure list (lhq_report_opts.figure_list) whose configuration
 * is in the package's report.seed_figure_configurations, drawn as `loadhq
 * bode --seed-figure` draws it.  On any other page (issue 14 item 3) the
 * classic pairs of every configuration of the page at its load factors,
 * under the page's profile: q and n_z to the elevator's input, p to the
 * aileron's, beta to the rudder's, the input being the one that drives the
 * surface (lhq_input_for_surface: the surface itself on the basic
 * aircraft, the pilot input with a control system).  Both from the
 * library's transfer function and frequency response, as `loadhq bode`. */
#include "report/report_page.h"

#include "loadhq/figurelist.h"
#include "loadhq/inputs.h"
#include "loadhq/plot.h"
#include "loadhq/text.h"
#include "loadhq/tf.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BODE_NPTS 500 /* bode's default --w 0.01:100:500 */

/* The configuration index of a name the package defines, -2 when none. */
int lhq_rep_config_of(const lhq_aircraft *ac, const char *name)
{
    if (strcmp(name, "basic") == 0)
        return LHQ_FCS_BASIC;
    int k = lhq_fcs_config_index(&ac->fcs, name);
    return k >= 0 ? k : -2;
}

static int wanted(const lhq_aircraft *ac, const char *fcs)
{
    for (int i = 0; i < ac->report.nseed_configs; i++)
        if (strcmp(ac->report.seed_configs[i], fcs) == 0)
            return 1;
    return 0;
}

typedef struct {
    double om[BODE_NPTS], mag[BODE_NPTS], ph[BODE_NPTS];
    lhq_point p;
    lhq_freq_work fw;
    lhq_tf tf;
} bode_work;

/* The response of one figure's case, as bode_curve computes it. */
static lhq_status one_curve(lhq_report_page *pg, const lhq_figure_case *f, lhq_compat compat,
                            bode_work *w, char *title, size_t tn, lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    const int cfg = lhq_rep_config_of(ac, f->fcs);
    if (cfg == -2)
        return lhq_error_set(err, LHQ_EVALUE, "figure %s: configuration '%s' is not defined in "
                             "%s", f->id, f->fcs, ac->source);
    const lhq_turn_spec spec = {LHQ_TURN_LOAD_FACTOR, f->n};
    lhq_status st = lhq_point_run(ac, &spec, compat, cfg, &w->p, err);
    if (st)
        return st;
    int in = lhq_input_index(&w->p.model, f->in);
    if (in < 0)
        return lhq_error_set(err, LHQ_EVALUE, "figure %s: '%s' is not an input of the %s model",
                             f->id, f->in, f->fcs);
    lhq_output y;
    if ((st = lhq_output_row(ac, &w->p, f->out, &y, err)) ||
        (st = lhq_tf_compute(&w->p.model, &y, in, &w->tf, err)) ||
        (st = lhq_freq_prepare(&w->p.model, &y, in, &w->fw, err)))
        return st;
    /* the output in the page's units: |G| scales by its factor, the phase does not */
    const char *ulab;
    const double fy = lhq_unit_signal(pg->o->units, y.unit, &ulab);
    for (int i = 0; i < BODE_NPTS; i++) {
        lhq_status bs = lhq_bode_point(&w->fw, &w->tf, w->om[i], &w->mag[i], &w->ph[i]);
        if (bs == LHQ_OK && fy != 1.0)
            w->mag[i] += 20.0 * log10(fy);
        if (bs == LHQ_ESINGULAR)
            w->mag[i] = w->ph[i] = NAN; /* a pole on the j omega axis: a gap */
        else if (bs)
            return lhq_error_set(err, bs, "figure %s: the response of %s to %s at %g rad/s is "
                                 "not finite", f->id, f->out, f->in, w->om[i]);
    }
    snprintf(title, tn, "seed Figure %s: %.*s/%.*s at %.*s, (%s)/(%s)", f->id,
             LHQ_UTF8_ARG(f->out, 30), LHQ_UTF8_ARG(f->in, 30), LHQ_UTF8_ARG(ac->name, 60),
             ulab, w->p.model.u[in].unit);
    lhq_utf8_clip(title);
    return LHQ_OK;
}

static lhq_status one_figure(lhq_report_page *pg, const lhq_figure_case *f, lhq_compat compat,
                             bode_work *w, lhq_error *err)
{
    char title[400], name[LHQ_NAME_MAX + 8], alt[LHQ_NAME_MAX + 16], path[LHQ_REPORT_PATH_MAX];
    char label[64];
    snprintf(name, sizeof name, "%s.svg", f->id);
    snprintf(alt, sizeof alt, "seed Figure %s", f->id);
    lhq_status st = one_curve(pg, f, compat, w, title, sizeof title, err);
    if (!st)
        st = lhq_rep_fig_path(pg, path, sizeof path, name, err);
    if (st)
        return st;
    snprintf(label, sizeof label, "%g/%s", w->p.trim.n, f->fcs);
    const char *lp[1] = {label};
    const double *mp[1] = {w->mag}, *pp[1] = {w->ph};
    if ((st = lhq_plot_bode(path, title, 1, lp, BODE_NPTS, w->om, mp, pp, err)))
        return st;
    return lhq_rep_img(pg, name, alt, "48%", err);
}

static lhq_status bode_figures(lhq_report_page *pg, const lhq_figure_list *fl, bode_work *w,
                               lhq_error *err)
{
    const lhq_compat compat = fl->has_compat ? fl->compat : pg->o->compat;
    const double l0 = log10(0.01), l1 = log10(100.0);
    for (int i = 0; i < BODE_NPTS; i++)
        w->om[i] = pow(10.0, l0 + (l1 - l0) * i / (BODE_NPTS - 1));
    /* a fold per configuration (the page's height: 46 figures a row each;
     * the list alternates configurations), closed, the figures in the
     * list's order within it; the summary names every figure it holds */
    lhq_status st = LHQ_OK;
    for (int k = 0; !st && k < fl->nfig; k++) {
        const char *fcs = fl->fig[k].fcs;
        int seen = !wanted(pg->ac, fcs), nf = 0;
        for (int j = 0; !seen && j < k; j++)
            seen = strcmp(fl->fig[j].fcs, fcs) == 0;
        if (seen)
            continue;
        char id[48], list[1024] = "";
        size_t a = 0;
        for (int j = k; j < fl->nfig; j++)
            if (strcmp(fl->fig[j].fcs, fcs) == 0) {
                if (a + strlen(fl->fig[j].id) + 8 < sizeof list)
                    a += (size_t)snprintf(list + a, sizeof list - a, "%s%s", nf ? ", " : "",
                                          fl->fig[j].id);
                else if (!strstr(list, ", ..."))
                    a += (size_t)snprintf(list + a, sizeof list - a, ", ...");
                nf++;
            }
        char summary[sizeof list + LHQ_NAME_MAX + 64];
        snprintf(summary, sizeof summary, "Configuration %s: %d Bode plot%s (%s %s)", fcs, nf,
                 nf == 1 ? "" : "s", nf == 1 ? "Figure" : "Figures", list);
        snprintf(id, sizeof id, "bode-fig-%d", k);
        lhq_rep_fold_begin(pg, id, summary, 0);
        for (int j = k; !st && j < fl->nfig; j++)
            if (strcmp(fl->fig[j].fcs, fcs) == 0)
                st = one_figure(pg, &fl->fig[j], compat, w, err);
        lhq_rep_fold_end(pg);
    }
    return st;
}

/* The generic section: the work of one figure (up to LHQ_PLOT_MAX_SERIES
 * load factors as its curves). */
typedef struct {
    double om[BODE_NPTS], mag[LHQ_PLOT_MAX_SERIES][BODE_NPTS], ph[LHQ_PLOT_MAX_SERIES][BODE_NPTS];
    lhq_freq_work fw;
    lhq_tf tf;
    char labels[LHQ_PLOT_MAX_SERIES][32];
    double *peak_db, *peak_om; /* [pair][case] of the configuration drawn: the largest |G| on
                                * the grid and its frequency (NaN: not drawn) */
    char in_names[4][LHQ_NAME_MAX];
} pair_work;

/* the classic pairs: output, the surface whose input drives it */
static const struct {
    const char *out;
    int surface;
} pairs[] = {{"q", LHQ_U_DE}, {"n_z", LHQ_U_DE}, {"p", LHQ_U_DA}, {"beta", LHQ_U_DR}};

static const char *const surface_names[LHQ_NU_AIRCRAFT] = {"delta_e", "delta_r", "delta_a"};

/* The response of output `out` to input `in` of one analysed point into
 * curve c of w, in the page's units (as one_curve); its unit label. */
static lhq_status pair_curve(lhq_report_page *pg, const lhq_point *p, const lhq_output *y,
                             int in, pair_work *w, int c, lhq_error *err)
{
    lhq_status st;
    if ((st = lhq_tf_compute(&p->model, y, in, &w->tf, err)) ||
        (st = lhq_freq_prepare(&p->model, y, in, &w->fw, err)))
        return st;
    const char *ulab;
    const double fy = lhq_unit_signal(pg->o->units, y->unit, &ulab);
    /* the conventional branch, as `loadhq bode` draws it (docs/figures.md, "Phase");
     * the seed's figures above keep the seed's */
    int bad = -1;
    lhq_status bs = lhq_bode_curve(&w->fw, &w->tf, LHQ_PHASE_CONVENTIONAL, BODE_NPTS, w->om,
                                   w->mag[c], w->ph[c], &bad);
    if (bs)
        return lhq_error_set(err, bs, "the response of %s to %s at n = %g g, %g rad/s is "
                             "not finite", y->name, p->model.u[in].name, p->trim.n,
                             bad >= 0 ? w->om[bad] : NAN);
    if (fy != 1.0)
        for (int i = 0; i < BODE_NPTS; i++)
            w->mag[c][i] += 20.0 * log10(fy); /* NaN (a gap) stays NaN */
    return LHQ_OK;
}

/* One figure: pair j of configuration k, the load factors c0 .. c1-1. */
static lhq_status pair_figure(lhq_report_page *pg, int k, int j, int c0, int c1, pair_work *w,
                              lhq_error *err)
{
    const lhq_report_opts *o = pg->o;
    const char *fname = o->fnames[k];
    const lhq_point *p0 = &pg->pts[c0 * o->nf + k];
    lhq_output y;
    int in = -1;
    lhq_status st = lhq_input_for_surface(pg->ac, &p0->trim, o->cfg[k], pairs[j].surface, &in,
                                          err);
    if (st)
        return st;
    if (in < 0) { /* nothing to draw: one line (once, not for each group) */
        if (c0 > 0)
            return LHQ_OK;
        fputs("<p>Left out: ", pg->html);
        lhq_rep_esc(pg->html, pairs[j].out);
        fprintf(pg->html, "/%s of configuration ", surface_names[pairs[j].surface]);
        lhq_rep_esc(pg->html, fname);
        fputs(": no input of it moves the surface.</p>\n", pg->html);
        return LHQ_OK;
    }
    const char *ulab = "";
    for (int i = c0; i < c1; i++) {
        const lhq_point *p = &pg->pts[i * o->nf + k];
        int ini = in; /* the input that drives the surface at this trim (a schedule may move it) */
        if (i > c0 && (st = lhq_input_for_surface(pg->ac, &p->trim, o->cfg[k], pairs[j].surface,
                                                  &ini, err)))
            return st;
        if (ini < 0)
            return lhq_error_set(err, LHQ_EVALUE, "configuration %s: no input moves %s at n = "
                                 "%g g, one does at %g g", fname,
                                 surface_names[pairs[j].surface], p->trim.n, p0->trim.n);
        if ((st = lhq_output_row(pg->ac, p, pairs[j].out, &y, err)) ||
            (st = pair_curve(pg, p, &y, ini, w, i - c0, err)))
            return st;
        double *pd = &w->peak_db[j * o->ncases + i], *po = &w->peak_om[j * o->ncases + i];
        for (int q = 0; q < BODE_NPTS; q++)
            if (!isnan(w->mag[i - c0][q]) && (isnan(*pd) || w->mag[i - c0][q] > *pd)) {
                *pd = w->mag[i - c0][q];
                *po = w->om[q];
            }
        lhq_unit_signal(o->units, y.unit, &ulab);
        snprintf(w->labels[i - c0], sizeof w->labels[i - c0], "n = %g g", p->trim.n);
    }
    const char *in_name = p0->model.u[in].name;
    snprintf(w->in_names[j], sizeof w->in_names[j], "%s", in_name);
    char name[LHQ_FCS_NAME + 64], alt[LHQ_FCS_NAME + 2 * LHQ_NAME_MAX + 64], title[400];
    char path[LHQ_REPORT_PATH_MAX];
    if (c0 == 0 && c1 == o->ncases)
        snprintf(name, sizeof name, "bode_%s_%s_%s.svg", fname, pairs[j].out,
                 surface_names[pairs[j].surface]);
    else /* more load factors than the curves of one figure: a figure per group */
        snprintf(name, sizeof name, "bode_%s_%s_%s_%d.svg", fname, pairs[j].out,
                 surface_names[pairs[j].surface], c0 / LHQ_PLOT_MAX_SERIES + 1);
    int a = snprintf(alt, sizeof alt, "Bode: %s/%s, %s, n = ", pairs[j].out, in_name, fname);
    for (int i = c0; i < c1 && a > 0 && (size_t)a < sizeof alt; i++)
        a += snprintf(alt + a, sizeof alt - (size_t)a, "%s%g", i > c0 ? ", " : "",
                      pg->pts[i * o->nf + k].trim.n);
    if (a > 0 && (size_t)a < sizeof alt)
        snprintf(alt + a, sizeof alt - (size_t)a, " g");
    /* short enough for the figure's width: the page names the aircraft */
    snprintf(title, sizeof title, "Bode: %s/%.*s, %.*s, (%s)/(%s)", pairs[j].out,
             LHQ_UTF8_ARG(in_name, 30), LHQ_UTF8_ARG(fname, 30), ulab, p0->model.u[in].unit);
    lhq_utf8_clip(title);
    if ((st = lhq_rep_fig_path(pg, path, sizeof path, name, err)))
        return st;
    const char *lp[LHQ_PLOT_MAX_SERIES];
    const double *mp[LHQ_PLOT_MAX_SERIES], *pp[LHQ_PLOT_MAX_SERIES];
    for (int c = 0; c < c1 - c0; c++) {
        lp[c] = w->labels[c];
        mp[c] = w->mag[c];
        pp[c] = w->ph[c];
    }
    if ((st = lhq_plot_bode(path, title, c1 - c0, lp, BODE_NPTS, w->om, mp, pp, err)))
        return st;
    return lhq_rep_img(pg, name, alt, "48%", err);
}

/* The peaks of configuration k's responses: a row per pair and load factor
 * that was drawn (the grid's largest magnitude, in the figure's units). */
static void peaks_table(lhq_report_page *pg, int k, const pair_work *w)
{
    const lhq_report_opts *o = pg->o;
    FILE *h = pg->html;
    int any = 0;
    for (int i = 0; i < 4 * o->ncases; i++)
        any |= !isnan(w->peak_db[i]);
    if (!any)
        return;
    fputs("<table id=\"bode-peaks-", h);
    lhq_rep_esc(h, o->fnames[k]);
    fputs("\"><tr><th>response</th><th>n (g)</th><th>peak magnitude on the figure's grid (dB, its units)"
          "</th><th>at omega (rad/s)</th></tr>\n", h);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < o->ncases; i++) {
            const double db = w->peak_db[j * o->ncases + i];
            if (isnan(db))
                continue;
            fprintf(h, "<tr><td>%s/", pairs[j].out);
            lhq_rep_esc(h, w->in_names[j]);
            fprintf(h, "</td><td class=\"n\">%g</td><td class=\"n\">%.2f</td>"
                       "<td class=\"n\">%.4g</td></tr>\n", pg->pts[i * o->nf + k].trim.n,
                    db, w->peak_om[j * o->ncases + i]);
        }
    fputs("</table>\n", h);
}

/* Every configuration of the page: its four pairs at the page's load
 * factors, one curve per load factor (the points lhq_rep_sec_modes ran). */
static lhq_status pairs_section(lhq_report_page *pg, lhq_error *err)
{
    const lhq_report_opts *o = pg->o;
    FILE *h = pg->html;
    fprintf(h, "<p>Frequency responses of the linear model at each trim (compat: %s), "
               "0.01 to 100 rad/s: pitch rate q and normal load factor n_z to the elevator's "
               "input, roll rate p to the aileron's, sideslip beta to the rudder's; one curve "
               "per load factor.  The input is the surface itself on the basic aircraft and, "
               "with a control system, the pilot input that drives the surface.</p>\n",
            lhq_compat_name(o->compat));
    pair_work *w = malloc(sizeof *w);
    double *pk = malloc(sizeof *pk * 8 * (size_t)o->ncases);
    if (!w || !pk) {
        free(w);
        free(pk);
        return lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    }
    w->peak_db = pk;
    w->peak_om = pk + 4 * o->ncases;
    const double l0 = log10(0.01), l1 = log10(100.0);
    for (int i = 0; i < BODE_NPTS; i++)
        w->om[i] = pow(10.0, l0 + (l1 - l0) * i / (BODE_NPTS - 1));
    lhq_status st = LHQ_OK;
    for (int k = 0; !st && k < o->nf; k++) {
        for (int i = 0; i < 8 * o->ncases; i++)
            pk[i] = NAN;
        /* a fold per configuration (the page's height), the first open */
        char id[48], summary[LHQ_FCS_NAME + 96];
        snprintf(id, sizeof id, "bode-cfg-%d", k);
        snprintf(summary, sizeof summary, "Configuration %s: Bode plots of q, n_z, p and beta, "
                 "and their peaks", o->fnames[k]);
        lhq_rep_fold_begin(pg, id, summary, k == 0);
        fputs("<p>Configuration <b>", h);
        lhq_rep_esc(h, o->fnames[k]);
        fputs("</b>:</p>\n", h);
        lhq_rep_grid_begin(pg);
        for (int j = 0; !st && j < (int)(sizeof pairs / sizeof pairs[0]); j++)
            for (int c0 = 0; !st && c0 < o->ncases; c0 += LHQ_PLOT_MAX_SERIES)
                st = pair_figure(pg, k, j, c0,
                                 c0 + LHQ_PLOT_MAX_SERIES < o->ncases ? c0 + LHQ_PLOT_MAX_SERIES
                                                                       : o->ncases,
                                 w, err);
        lhq_rep_grid_end(pg);
        if (!st)
            peaks_table(pg, k, w);
        lhq_rep_fold_end(pg);
    }
    free(w);
    free(pk);
    return st;
}

lhq_status lhq_rep_sec_bode(lhq_report_page *pg, lhq_error *err)
{
    /* the seed's figures: on the thesis reproduction, when the package names
     * them and they can be computed (riemer1984 is of the linear trim);
     * otherwise the classic pairs, which any aircraft has */
    if (!pg->thesis || lhq_trim_is_nonlinear(pg->ac) || pg->ac->report.nseed_configs == 0 ||
        !pg->o->figure_list) {
        lhq_rep_section(pg, "frequency response", "bode", "Frequency response");
        lhq_error e;
        lhq_status st = pairs_section(pg, &e);
        if (st)
            lhq_error_set(err, st, "section 'bode' failed (no report written): %s", e.msg);
        return st;
    }
    lhq_rep_note(&pg->f, "frequency response (seed Figures F1-F46)");
    fputs("<h2 id=\"bode\">Frequency response: the seed's Figures F1-F46 "
          "(<code>riemer1984</code>)</h2>\n", pg->html);
    lhq_figure_list *fl = malloc(sizeof *fl);
    bode_work *w = malloc(sizeof *w);
    lhq_error e;
    lhq_status st = fl && w ? lhq_figure_list_load(pg->o->figure_list, fl, &e)
                            : lhq_error_set(&e, LHQ_ENOMEM, "out of memory");
    if (!st)
        st = bode_figures(pg, fl, w, &e);
    free(fl);
    free(w);
    if (st)
        lhq_error_set(err, st, "section 'bode' failed (no report written): %s", e.msg);
    return st;
}
