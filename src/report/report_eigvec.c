/* loadhq report — the eigenvectors of every mode (seed Tables 3-2..3-6) and
 * the Argand diagrams of the phugoid, short period and Dutch roll, from the
 * points the modal section analysed. */
#include "report/report_page.h"

#include <stdlib.h>
#include <string.h>

#include "loadhq/eigvec.h"
#include "loadhq/plot.h"
#include "loadhq/text.h"

static double nz(double x)
{
    return (x < 1e-12 && x > -1e-12) ? 0.0 : x;
}

static lhq_status failed(const char *section, const lhq_error *e, lhq_error *err)
{
    return lhq_error_set(err, e->code, "section '%s' failed (no report written): %s", section,
                         e->msg);
}

static void ev_table(FILE *h, const lhq_point *p, const char *fname, const lhq_mode *md,
                     const lhq_eigvec *ev)
{
    fprintf(h, "<div><p>%s, n = %g g, fcs ", lhq_mode_name(md->kind), p->trim.n);
    lhq_rep_esc(h, fname);
    fprintf(h, ": lambda = %.4f %+.4fi, normalized by ", md->re, md->im);
    lhq_rep_esc(h, p->model.x[ev->ref].name);
    fputs("</p>\n<table><tr><th>STATE</th><th>DIMENSIONAL (UNIT/REF UNIT)</th>"
          "<th>MAGNITUDE</th><th>PHASE (DEG)</th></tr>\n", h);
    for (int s = 0; s < LHQ_NX_AIRCRAFT; s++) {
        fputs("<tr><td>", h);
        lhq_rep_esc(h, p->model.x[s].name);
        fprintf(h, "</td><td class=\"n\">%.4g %+.4gi</td><td class=\"n\">%.4f</td>"
                   "<td class=\"n\">%05.1f</td></tr>\n",
                nz(ev->re[s]), nz(ev->im[s]), ev->mag[s], ev->phase_deg[s]);
    }
    fputs("</table></div>\n", h);
}

/* The Argand figure of one mode: a panel per case, configurations down. */
static lhq_status argand(lhq_report_page *pg, lhq_mode_kind want, const char *path,
                         lhq_error *err)
{
    const lhq_report_opts *o = pg->o;
    int nf = o->nf;
    if (o->ncases * nf > LHQ_PLOT_MAX_PANELS)
        return lhq_error_set(err, LHQ_ERANGE, "an Argand figure holds at most %d panels (load "
                             "factors x configurations)", LHQ_PLOT_MAX_PANELS);
    lhq_argand *ag = calloc(1, sizeof *ag);
    if (!ag)
        return lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    ag->rows = nf;
    ag->cols = o->ncases;
    for (int i = 0; i < o->ncases; i++)
        for (int k = 0; k < nf; k++) {
            const lhq_point *p = &pg->pts[i * nf + k];
            int panel = k * o->ncases + i;
            const lhq_mode *md = lhq_modes_find(&p->modal, want);
            snprintf(ag->title[panel], sizeof ag->title[panel], "%.*s, n = %g g",
                     LHQ_UTF8_ARG(o->fnames[k], 23), p->trim.n);
            lhq_utf8_clip(ag->title[panel]);
            lhq_eigvec ev;
            lhq_error e;
            if (!md || lhq_eigvec_of(&p->model, &p->modal, md, &ev, &e) != LHQ_OK)
                continue;
            ag->ncomp[panel] = LHQ_NX_AIRCRAFT;
            for (int s = 0; s < LHQ_NX_AIRCRAFT; s++) {
                lhq_utf8_fit(ag->names[panel][s], sizeof ag->names[panel][s],
                             p->model.x[s].name);
                ag->mag[panel][s] = ev.mag[s];
                ag->phase_deg[panel][s] = ev.phase_deg[s];
            }
        }
    int ref = lhq_eigvec_reference(want);
    char title[220];
    snprintf(title, sizeof title, "%.*s: %s eigenvectors, non-dimensional, magnitude / |%s|",
             LHQ_UTF8_ARG(pg->ac->name, 60), lhq_mode_name(want),
             ref == LHQ_X_ALPHA ? "alpha" : ref == LHQ_X_THETA ? "theta" : "phi");
    lhq_status st = lhq_plot_argand(path, title, ag, err);
    free(ag);
    return st;
}

lhq_status lhq_rep_sec_eigvec(lhq_report_page *pg, lhq_error *err)
{
    lhq_rep_section(pg, "eigenvectors", "eigvec",
                    pg->thesis ? "Eigenvectors (Tables 3-2..3-6) and Argand diagrams"
                               : "Eigenvectors and Argand diagrams");
    static const lhq_mode_kind kinds[] = {LHQ_MODE_PHUGOID, LHQ_MODE_SHORT_PERIOD,
                                          LHQ_MODE_DUTCH_ROLL, LHQ_MODE_SPIRAL,
                                          LHQ_MODE_SPIRAL_FCS, LHQ_MODE_ROLL};
    const lhq_report_opts *o = pg->o;
    FILE *h = pg->html;
    fputs("<p>", h);
    lhq_rep_esc(h, pg->ac->name);
    fprintf(h, " — mode eigenvectors (compat: %s)</p>\n", lhq_compat_name(o->compat));
    /* a fold per case (the page's height: five or six tables a case), closed,
     * its four-column tables side by side */
    for (int i = 0; i < o->ncases * o->nf; i++) {
        const lhq_point *p = &pg->pts[i];
        int nm = 0;
        for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
            nm += lhq_modes_find(&p->modal, kinds[k]) != NULL;
        if (!nm)
            continue;
        char id[48], summary[LHQ_FCS_NAME + 80];
        snprintf(id, sizeof id, "eigvec-%d", i);
        snprintf(summary, sizeof summary, "Eigenvectors at n = %g g, %s (%d mode%s)", p->trim.n,
                 o->fnames[i % o->nf], nm, nm == 1 ? "" : "s");
        lhq_rep_fold_begin(pg, id, summary, 0);
        lhq_rep_tgrid_begin(pg);
        for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
            const lhq_mode *md = lhq_modes_find(&p->modal, kinds[k]);
            lhq_eigvec ev;
            lhq_error e;
            if (!md)
                continue;
            if (lhq_eigvec_of(&p->model, &p->modal, md, &ev, &e) != LHQ_OK)
                return failed("eigenvectors", &e, err);
            ev_table(h, p, o->fnames[i % o->nf], md, &ev);
        }
        lhq_rep_grid_end(pg);
        lhq_rep_fold_end(pg);
    }
    /* the oscillatory modes of the seed's Argand diagrams */
    static const lhq_mode_kind ag[3] = {LHQ_MODE_PHUGOID, LHQ_MODE_SHORT_PERIOD,
                                        LHQ_MODE_DUTCH_ROLL};
    for (int k = 0; k < 3; k++) {
        char name[64], alt[64], path[LHQ_REPORT_PATH_MAX];
        snprintf(name, sizeof name, "argand_%s.svg", lhq_mode_name(ag[k]));
        snprintf(alt, sizeof alt, "Argand %s", lhq_mode_name(ag[k]));
        lhq_error e;
        if (lhq_rep_fig_path(pg, path, sizeof path, name, &e) || argand(pg, ag[k], path, &e))
            return failed("Argand diagrams", &e, err);
        lhq_status st = lhq_rep_img(pg, name, alt, NULL, err);
        if (st)
            return st;
    }
    return LHQ_OK;
}
