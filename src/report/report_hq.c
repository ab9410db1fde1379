/* loadhq report — MIL-F-8785C: the level of every criterion at each case,
 * the short-period chart of Figures 1-3, and the handling-qualities
 * parameters (1/T_theta2, n/alpha, CAP, |phi/beta|, omega_phi/omega_d), from
 * the points the modal section analysed.  Class and category come from the
 * data file's report: section. */
#include "report/report_page.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "loadhq/hqinputs.h"
#include "loadhq/hqparams.h"
#include "loadhq/milspec.h"
#include "loadhq/plot.h"
#include "loadhq/text.h"

static lhq_status failed(const char *section, const lhq_error *e, lhq_error *err)
{
    return lhq_error_set(err, e->code, "section '%s' failed (no report written): %s", section,
                         e->msg);
}

static void levels_table(FILE *h, const lhq_hq_eval *ev, double n, const char *fname)
{
    fprintf(h, "<p>n = %g g, fcs ", n);
    lhq_rep_esc(h, fname);
    fprintf(h, ": overall Level %d%s</p>\n<table><tr><th>CRITERION</th><th>PARAGRAPH</th>"
               "<th>QUANTITY</th><th>VALUE</th><th>LEVEL</th><th>DECIDED BY</th></tr>\n",
            ev->overall, ev->overall == 4 ? " (worse than Level 3)" : "");
    for (int k = 0; k < ev->n; k++) {
        const lhq_hq_result *r = &ev->r[k];
        /* a criterion whose mode was not found has no value (NaN): '-', never
         * "nan"; a stable spiral's T2 stays "inf" (its label) */
        char val[32] = "-";
        if (!isnan(r->value))
            snprintf(val, sizeof val, "%.4g", r->value);
        fprintf(h, "<tr><td>%s</td><td>%s</td><td>", r->criterion, r->paragraph);
        lhq_rep_esc(h, r->quantity);
        fprintf(h, "</td><td class=\"n\">%s</td><td class=\"n\">%d</td><td>", val, r->level);
        lhq_rep_esc(h, r->boundary);
        fprintf(h, "%s</td></tr>\n", r->confirmed ? "" : " (unconfirmed)");
    }
    fputs("</table>\n", h);
}

static void pcell(FILE *h, double v, int prec)
{
    if (isnan(v))
        fputs("<td class=\"n\">-</td>", h);
    else
        fprintf(h, "<td class=\"n\">%.*f</td>", prec, v);
}

static void params_table(lhq_report_page *pg, const lhq_hqparams *hs)
{
    FILE *h = pg->html;
    const lhq_report_opts *o = pg->o;
    fputs("<p>", h);
    lhq_rep_esc(h, pg->ac->name);
    fprintf(h, " — handling-qualities parameters (compat: %s)</p>\n<table><tr><th>N (G)</th>"
               "<th>FCS</th><th>1/TTH2 (1/S)</th><th>N/A (G/RAD)</th><th>N/A TF (G/RAD)</th>"
               "<th>CAP (1/S2/G)</th><th>PHI/BETA EIGVEC</th><th>PHI/BETA BODE</th>"
               "<th>WPHI/WD</th></tr>\n", lhq_compat_name(o->compat));
    for (int i = 0; i < o->ncases * o->nf; i++) {
        const lhq_hqparams *p = &hs[i];
        fprintf(h, "<tr><td class=\"n\">%.3g</td><td>", pg->pts[i].trim.n);
        lhq_rep_esc(h, o->fnames[i % o->nf]);
        fputs("</td>", h);
        pcell(h, p->inv_t_theta2, 4);
        pcell(h, p->n_alpha, 2);
        pcell(h, p->n_alpha_tf, 2);
        pcell(h, p->cap, 4);
        pcell(h, p->phi_beta_eigvec, 3);
        pcell(h, p->phi_beta_bode, 3);
        pcell(h, p->omega_phi_over_omega_d, 3);
        fputs("</tr>\n", h);
    }
    fputs("</table>\n", h);
}

static lhq_status cap_chart(lhq_report_page *pg, const lhq_hqparams *hs, lhq_ac_class cls,
                            lhq_category cat, const char *path, lhq_error *err)
{
    const lhq_report_opts *o = pg->o;
    int nf = o->nf;
    if (nf > LHQ_PLOT_MAX_SERIES || o->ncases > LHQ_PLOT_MAX_CASES)
        return lhq_error_set(err, LHQ_ERANGE, "the short-period chart holds at most %d "
                             "configurations and %d load factors", LHQ_PLOT_MAX_SERIES,
                             LHQ_PLOT_MAX_CASES);
    lhq_cap_chart *ch = calloc(1, sizeof *ch);
    if (!ch)
        return lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    for (int i = 0; i < o->ncases * nf; i++) {
        const lhq_mode *sp = lhq_modes_find(&pg->pts[i].modal, LHQ_MODE_SHORT_PERIOD);
        ch->n[i / nf] = pg->pts[i].trim.n;
        ch->n_alpha[i % nf][i / nf] = hs[i].n_alpha;
        ch->omega[i % nf][i / nf] = sp ? sp->omega_n : NAN;
    }
    ch->nseries = nf;
    ch->ncases = o->ncases;
    for (int k = 0; k < nf; k++)
        ch->labels[k] = o->fnames[k];
    lhq_status st = LHQ_OK;
    for (int L = 0; !st && L < 3; L++)
        st = lhq_hq_sp_region(cls, cat, L + 1, &ch->level[L], err);
    char title[160];
    snprintf(title, sizeof title, "%.*s: short period, Class %s, Cat %c%s%s",
             LHQ_UTF8_ARG(pg->ac->name, 40), lhq_class_name(cls), 'A' + cat, o->compat ? ", " : "",
             o->compat ? lhq_compat_name(o->compat) : "");
    if (!st)
        st = lhq_plot_cap(path, title, ch, err);
    free(ch);
    return st;
}

static lhq_status hq_body(lhq_report_page *pg, lhq_hqparams *hs, lhq_hq_eval *ev,
                          lhq_ac_class cls, lhq_category cat, lhq_error *err)
{
    const lhq_report_opts *o = pg->o;
    FILE *h = pg->html;
    lhq_error e;
    for (int i = 0; i < o->ncases * o->nf; i++) {
        lhq_hq_inputs in;
        if (lhq_hqparams_compute(pg->ac, &pg->pts[i], o->cfg[i % o->nf], &hs[i], &e))
            return failed("MIL-F-8785C", &e, err);
        lhq_hq_inputs_at(&pg->pts[i], &hs[i], &in);
        if (lhq_hq_evaluate(&in, cls, cat, &ev[i], &e))
            return failed("MIL-F-8785C", &e, err);
    }
    fputs("<p>", h);
    lhq_rep_esc(h, pg->ac->name);
    fprintf(h, " — MIL-F-8785C levels, Class %s, Category %c (compat: %s)</p>\n",
            lhq_class_name(cls), 'A' + cat, lhq_compat_name(o->compat));
    for (int i = 0; i < o->ncases * o->nf; i++)
        levels_table(h, &ev[i], pg->pts[i].trim.n, o->fnames[i % o->nf]);
    char path[LHQ_REPORT_PATH_MAX];
    if (lhq_rep_fig_path(pg, path, sizeof path, "short-period-cap.svg", &e) ||
        cap_chart(pg, hs, cls, cat, path, &e))
        return failed("short-period chart", &e, err);
    fputs("<p>Short period against the level regions of MIL-F-8785C Figure 1:</p>", h);
    lhq_status st = lhq_rep_img(pg, "short-period-cap.svg", "omega_sp against n/alpha", NULL, err);
    if (!st)
        params_table(pg, hs);
    return st;
}

lhq_status lhq_rep_sec_hq(lhq_report_page *pg, lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    lhq_ac_class cls;
    lhq_category cat;
    lhq_error e;
    lhq_rep_note(&pg->f, "MIL-F-8785C");
    /* the class and category are the package's (handling_qualities), as for `hq` */
    if (!ac->hq_class[0] || !ac->hq_category[0]) {
        fputs("<h2 id=\"hq\">MIL-F-8785C</h2>\n<p>Not rated: the data package gives no "
              "<code>handling_qualities</code> class and category (docs/data-format.md).</p>\n",
              pg->html);
        return LHQ_OK;
    }
    if (lhq_class_parse(ac->hq_class, &cls, &e) || lhq_category_parse(ac->hq_category, &cat, &e))
        return lhq_error_set(err, e.code, "section 'MIL-F-8785C' failed (no report written): "
                             "%s: handling_qualities: %s", ac->source, e.msg);
    fprintf(pg->html, "<h2 id=\"hq\">MIL-F-8785C (Class %s, Category %c)</h2>\n",
            lhq_class_name(cls), 'A' + cat);
    int nc = pg->o->ncases * pg->o->nf;
    lhq_hqparams *hs = malloc(sizeof *hs * (size_t)nc);
    lhq_hq_eval *ev = malloc(sizeof *ev * (size_t)nc);
    lhq_status st = (hs && ev) ? hq_body(pg, hs, ev, cls, cat, err)
                               : lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    free(hs);
    free(ev);
    return st;
}
