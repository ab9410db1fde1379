/* loadhq report — the sections written from library calls: the trim
 * tables (seed Tables 2-2, 2-4), the A and B matrices (Tables 2-6..2-8), the
 * modal characteristics (Table 3-1) and pole map (Figure 3-1), the
 * differences from the thesis.  HTML tables of the lhq_* results, at the
 * precision the verbs print them. */
#include "report/report_page.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "loadhq/modes.h"
#include "loadhq/plot.h"
#include "loadhq/text.h"
#include "loadhq/trim.h"

/* A value for display: rounding noise near zero prints as 0, not -0. */
static double nz(double x)
{
    return (x < 1e-12 && x > -1e-12) ? 0.0 : x;
}

static double deg(double rad)
{
    return nz(rad / LHQ_DEG);
}

/* A failure of a section: one line, the section named. */
static lhq_status failed(const char *section, const lhq_error *e, lhq_error *err)
{
    return lhq_error_set(err, e->code, "section '%s' failed (no report written): %s", section,
                         e->msg);
}

static void td(FILE *h, const char *fmt, double v)
{
    fputs("<td class=\"n\">", h);
    fprintf(h, fmt, v);
    fputs("</td>", h);
}

static void th_row(FILE *h, const char *const *cols)
{
    fputs("<tr>", h);
    for (; *cols; cols++)
        fprintf(h, "<th>%s</th>", *cols);
    fputs("</tr>\n", h);
}

/* The Delta alpha solver table (seed Table 2-2 layout; the thesis's
 * numbering only on a page of the thesis reproduction, issue 14). */
static void table22(FILE *h, const lhq_trim *tr, int nn, const char *tag, int thesis)
{
    /* the thesis's page keeps the thesis's headers; any other page reads as prose */
    fprintf(h, "<p>Delta alpha solver (%sdeltas from the 1 g trim)</p>\n"
          "<table id=\"trim22-%s\"><tr><th rowspan=\"2\">%s</th><th rowspan=\"2\">%s"
          "</th><th colspan=\"2\">%s</th><th colspan=\"2\">%s</th></tr>\n",
          thesis ? "seed Table 2-2 layout; " : "", tag,
          thesis ? "DELTA ALPHA (DEG)" : "&Delta;alpha (deg)",
          thesis ? "DELTA STAB (DEG)" : "&Delta;elevator (deg)",
          thesis ? "STABILITY AXIS" : "stability axes", thesis ? "BODY AXIS" : "body axes");
    static const char *const c22[] = {"LOAD (G)", "BANK (DEG)", "LOAD (G)", "BANK (DEG)", NULL};
    static const char *const c22p[] = {"n (g)", "bank (deg)", "n (g)", "bank (deg)", NULL};
    th_row(h, thesis ? c22 : c22p);
    for (int i = 0; i < nn; i++) {
        const lhq_trim *t = &tr[i];
        fputs("<tr>", h);
        td(h, "%.2f", deg(t->dalpha));
        td(h, "%.2f", deg(t->dde));
        td(h, "%.2f", t->n);
        td(h, "%.1f", deg(t->phi_s));
        td(h, "%.2f", nz(t->n_body));
        td(h, "%.1f", deg(t->phi));
        fputs("</tr>\n", h);
    }
    fputs("</table>\n", h);
}

/* The trim tables at the report's trim load factors under one profile. */
static lhq_status trim_tables(lhq_report_page *pg, lhq_compat compat, const char *tag,
                              lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    FILE *h = pg->html;
    int nn = ac->report.ntrim_n;
    lhq_trim *tr = malloc(sizeof *tr * (size_t)nn);
    if (!tr)
        return lhq_error_set(err, LHQ_ENOMEM, "section 'trim' failed (no report written): "
                                              "out of memory");
    for (int i = 0; i < nn; i++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, ac->report.trim_n[i]};
        lhq_error e;
        if (lhq_trim_solve(ac, &s, compat, &tr[i], &e) != LHQ_OK) {
            free(tr);
            return failed("trim", &e, err);
        }
    }
    fputs("<p>", h);
    lhq_rep_esc(h, ac->name);
    fprintf(h, " — steady level turn trim (compat: %s)</p>\n", lhq_compat_name(compat));
    if (ac->aero_kind == LHQ_AERO_TABLES)
        lhq_rep_left_out(pg, pg->thesis ? "the Delta alpha solver table (Table 2-2): table "
                                          "aerodynamics have no 1 g reference trim to take "
                                          "deltas from"
                                        : "the Delta alpha solver table: table aerodynamics "
                                          "have no 1 g reference trim to take deltas from");
    else
        table22(h, tr, nn, tag, pg->thesis);
    fprintf(h, "<p>Body axes equilibrium values (%sload factor "
               "in stability axes; the trim lift and drag coefficients, eq D19)</p>\n"
               "<table id=\"trim24-%s\">", pg->thesis ? "seed Table 2-4 layout; " : "", tag);
    static const char *const c24[] = {
        "LOAD (G)", "ALPHA (DEG)", "BETA (DEG)", "BANK (DEG)", "P (DEG/S)", "Q (DEG/S)",
        "R (DEG/S)", "ELEV (DEG)", "RUDDER (DEG)", "AILERON (DEG)", "THETA (DEG)",
        "TURN RATE (DEG/S)", "CL", "CD", "ITER", NULL};
    static const char *const c24p[] = {
        "n (g)", "alpha (deg)", "beta (deg)", "bank (deg)", "p (deg/s)", "q (deg/s)",
        "r (deg/s)", "elevator (deg)", "rudder (deg)", "aileron (deg)", "theta (deg)",
        "turn rate (deg/s)", "CL", "CD", "iterations", NULL};
    th_row(h, pg->thesis ? c24 : c24p);
    for (int i = 0; i < nn; i++) {
        const lhq_trim *t = &tr[i];
        fputs("<tr>", h);
        td(h, "%.3g", t->n);
        const double v[11] = {deg(t->alpha), deg(t->beta), deg(t->phi), deg(t->p), deg(t->q),
                              deg(t->r),     deg(t->de),   deg(t->dr),  deg(t->da),
                              deg(t->theta), deg(t->turn_rate)};
        for (int k = 0; k < 11; k++)
            td(h, "%.3f", v[k]);
        td(h, "%.4f", t->CL_e);
        td(h, "%.4f", t->CD_e);
        fprintf(h, "<td class=\"n\">%d</td></tr>\n", t->iterations);
    }
    fputs("</table>\n", h);
    for (int i = 0; i < nn; i++) {
        /* analyses refuse these points unless allowed to extrapolate */
        char what[LHQ_ERRMSG_MAX];
        if (!tr[i].beyond)
            continue;
        lhq_trim_beyond_text(ac, &tr[i], tr[i].beyond, what, sizeof what);
        fprintf(h, "<p>BEYOND THE DATA at n = %g: ", tr[i].n);
        lhq_rep_esc(h, what);
        fputs("</p>\n", h);
    }
    free(tr);
    return LHQ_OK;
}

lhq_status lhq_rep_sec_trim(lhq_report_page *pg, lhq_error *err)
{
    lhq_rep_section(pg, "trim", "trim",
                    pg->thesis ? "Steady-turn trim (Tables 2-2, 2-4)" : "Steady-turn trim");
    lhq_status st = trim_tables(pg, pg->o->compat, "default", err);
    if (st || !pg->thesis) /* the thesis's own trim only for its reproduction (issue 14) */
        return st;
    if (lhq_trim_is_nonlinear(pg->ac)) {
        lhq_rep_left_out(pg, "the trim as the thesis computed it (riemer1984): the profile is "
                         "of the linear trim, and this one is the non-linear trim");
        return LHQ_OK;
    }
    fputs("<p>As the thesis computed it (<code>riemer1984</code>):</p>\n", pg->html);
    return trim_tables(pg, LHQ_COMPAT_RIEMER1984, "riemer1984", err);
}

static void matrix(FILE *h, const char *title, const double *M, int rows, int cols,
                   const lhq_signal *rn, const lhq_signal *cn)
{
    fprintf(h, "<p>%s</p>\n<table><tr><th></th>", title);
    for (int j = 0; j < cols; j++) {
        fputs("<th>", h);
        lhq_rep_esc(h, cn[j].name);
        fputs(" (", h);
        lhq_rep_esc(h, cn[j].unit);
        fputs(")</th>", h);
    }
    fputs("</tr>\n", h);
    for (int i = 0; i < rows; i++) {
        fputs("<tr><th>d", h);
        lhq_rep_esc(h, rn[i].name);
        fputs("/dt</th>", h);
        for (int j = 0; j < cols; j++)
            td(h, "%.5f", nz(M[i * cols + j])); /* 5 decimals, as Tables 2-6..2-8 */
        fputs("</tr>\n", h);
    }
    fputs("</table>\n", h);
}

lhq_status lhq_rep_sec_matrices(lhq_report_page *pg, lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    FILE *h = pg->html;
    lhq_rep_section(pg, "matrices", "matrices",
                    pg->thesis ? "A and B (Tables 2-6..2-8)" : "A and B matrices");
    if (lhq_trim_is_nonlinear(ac)) /* issue 12: no analytic model of the linear trim */
        fputs("<p>The matrices of the numerical linearization of the non-linear equations "
              "at each trim (as <code>loadhq nllinearize</code>).</p>\n", h);
    lhq_point *p = &pg->work[0];
    for (int i = 0; i < ac->report.nmatrices_n; i++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, ac->report.matrices_n[i]};
        lhq_error e;
        if (lhq_point_model(ac, &s, pg->o->compat, LHQ_FCS_BASIC, p, &e) != LHQ_OK)
            return failed("matrices", &e, err);
        const lhq_trim *t = &p->trim;
        /* in the output units: the similarity transform (linmodel.h lhq_ss_units), in the
         * page's second work point (its model is rebuilt by the next section that uses it) */
        lhq_ss_units(&p->model, pg->o->units, &pg->work[1].model);
        const lhq_ss *ss = &pg->work[1].model;
        /* a fold per load factor (the page's height), the first open */
        char id[48], summary[64];
        snprintf(id, sizeof id, "matrices-%d", i);
        snprintf(summary, sizeof summary, "A and B at n = %g g", t->n);
        lhq_rep_fold_begin(pg, id, summary, i == 0);
        fputs("<p>", h);
        lhq_rep_esc(h, ac->name);
        fprintf(h, " — A and B matrices at n = %g g, fcs basic (compat: %s)<br>\n"
                   "trim: alpha %.3f deg, theta %.3f deg, phi %.3f deg, beta %.3f deg</p>\n",
                t->n, lhq_compat_name(pg->o->compat), t->alpha / LHQ_DEG, t->theta / LHQ_DEG,
                t->phi / LHQ_DEG, t->beta / LHQ_DEG);
        matrix(h, "A-MATRIX (row: state derivative; column: state, unit)", ss->A, ss->nx, ss->nx,
               ss->x, ss->x);
        matrix(h, "B-MATRIX (row: state derivative; column: input, unit)", ss->B, ss->nx, ss->nu,
               ss->x, ss->u);
        lhq_rep_fold_end(pg);
    }
    return LHQ_OK;
}

/* the nth mode of a kind in a case, or NULL */
static const lhq_mode *find_nth(const lhq_modal *m, lhq_mode_kind kind, int nth)
{
    for (int j = 0; j < m->nmodes; j++)
        if (m->modes[j].kind == kind && nth-- == 0)
            return &m->modes[j];
    return NULL;
}

enum { C_EIG, C_WN, C_ZETA, C_PERIOD, C_TC, C_T2, C_OTHER };

static void cell(char *b, size_t n, const lhq_mode *md, const lhq_ss *ss, int what)
{
    double v = NAN;
    const char *f = "%.3f";
    switch (what) {
    case C_EIG:
    case C_OTHER:
        if (md->oscillatory)
            snprintf(b, n, "%.4f &plusmn; %.4fi", nz(md->re), md->im);
        else
            snprintf(b, n, "%.4f", nz(md->re));
        if (what == C_OTHER) {
            size_t k = strlen(b);
            snprintf(b + k, n - k, " %s", ss->x[md->dominant_state].name);
        }
        return;
    case C_WN: snprintf(b, n, "%.4f", md->omega_n); return;
    case C_ZETA: snprintf(b, n, "%.4f", md->zeta); return;
    case C_PERIOD: v = md->period; break;
    case C_TC: v = md->time_constant; break;
    case C_T2:
        if (isfinite(md->t_half))
            snprintf(b, n, "%.2f (half)", md->t_half);
        else if (isfinite(md->t_double))
            snprintf(b, n, "%.2f (double)", md->t_double);
        else
            snprintf(b, n, "-");
        return;
    }
    if (isfinite(v))
        snprintf(b, n, f, v);
    else
        snprintf(b, n, "-");
}

/* one row: label, then one cell per load factor for configuration k */
static void mode_row(lhq_report_page *pg, const char *label, int k, lhq_mode_kind kind, int nth,
                     int what)
{
    FILE *h = pg->html;
    int nn = pg->o->ncases, nf = pg->o->nf;
    fprintf(h, "<tr><td>%s</td>", label);
    for (int i = 0; i < nn; i++) {
        const lhq_point *p = &pg->pts[i * nf + k];
        const lhq_mode *md = find_nth(&p->modal, kind, nth);
        char b[96];
        if (md)
            cell(b, sizeof b, md, &p->model, what); /* state names are the model's: plain */
        else
            /* a root another load factor has: "-", never an empty cell */
            snprintf(b, sizeof b, "%s", kind == LHQ_MODE_OTHER ? "-" : "(not found)");
        fprintf(h, "<td class=\"n\">%s</td>", b);
    }
    fputs("</tr>\n", h);
}

static void mode_title(FILE *h, int ncol, const char *title)
{
    fprintf(h, "<tr><th colspan=\"%d\" style=\"text-align:left\">", ncol);
    lhq_rep_esc(h, title);
    fputs("</th></tr>\n", h);
}

static void modes_table(lhq_report_page *pg)
{
    FILE *h = pg->html;
    const lhq_report_opts *o = pg->o;
    int nn = o->ncases, nf = o->nf;
    fputs("<p>", h);
    lhq_rep_esc(h, pg->ac->name);
    fprintf(h, " — modal characteristics (compat: %s)<br>\n(%smodes down, "
               "load factors across; roots named from participation factors)</p>\n<table><tr>"
               "<th></th>", lhq_compat_name(o->compat), pg->thesis ? "seed Table 3-1 layout: " : "");
    for (int i = 0; i < nn; i++)
        fprintf(h, "<th>n = %.4g g</th>", pg->pts[i * nf].trim.n);
    fputs("</tr>\n", h);
    static const struct {
        lhq_mode_kind k;
        const char *title;
        int osc;
    } mk[] = {{LHQ_MODE_PHUGOID, "PHUGOID", 1},      {LHQ_MODE_SHORT_PERIOD, "SHORT PERIOD", 1},
              {LHQ_MODE_DUTCH_ROLL, "DUTCH ROLL", 1}, {LHQ_MODE_SPIRAL, "SPIRAL", 0},
              {LHQ_MODE_SPIRAL_FCS, "SPIRAL (FCS-COUPLED ROOT)", 0}, {LHQ_MODE_ROLL, "ROLL", 0}};
    for (size_t m = 0; m < sizeof mk / sizeof mk[0]; m++) {
        int any = 0;
        for (int i = 0; i < nn * nf; i++)
            any |= lhq_modes_find(&pg->pts[i].modal, mk[m].k) != NULL;
        if (!any && mk[m].k == LHQ_MODE_SPIRAL_FCS)
            continue;
        mode_title(h, nn + 1, mk[m].title);
        for (int k = 0; k < nf; k++) {
            if (nf > 1)
                mode_title(h, nn + 1, o->fnames[k]);
            mode_row(pg, "eigenvalue (1/s)", k, mk[m].k, 0, C_EIG);
            if (mk[m].osc) {
                mode_row(pg, "omega_n (rad/s)", k, mk[m].k, 0, C_WN);
                mode_row(pg, "zeta", k, mk[m].k, 0, C_ZETA);
                mode_row(pg, "period 2pi/wd (s)", k, mk[m].k, 0, C_PERIOD);
            } else {
                mode_row(pg, "time constant (s)", k, mk[m].k, 0, C_TC);
            }
            mode_row(pg, "time to half/double (s)", k, mk[m].k, 0, C_T2);
        }
    }
    for (int k = 0; k < nf; k++) {
        const int nother = lhq_points_max_kind(pg->pts, nn, nf, k, LHQ_MODE_OTHER);
        if (!nother)
            continue;
        char t[96];
        snprintf(t, sizeof t, "OTHER ROOTS%s%s (not aircraft modes; dominant state)",
                 nf > 1 ? ", " : "", nf > 1 ? o->fnames[k] : "");
        mode_title(h, nn + 1, t);
        for (int r = 0; r < nother; r++)
            mode_row(pg, "eigenvalue (1/s), state", k, LHQ_MODE_OTHER, r, C_OTHER);
    }
    fputs("</table>\n", h);
}

/* The aircraft modes of every case, joined in order of load factor (Figure 3-1). */
static lhq_status polemap(lhq_report_page *pg, const char *path, lhq_error *err)
{
    const lhq_report_opts *o = pg->o;
    int nf = o->nf;
    if (o->ncases > LHQ_PLOT_MAX_CASES) /* a pole map holds that many, no more */
        return lhq_error_set(err, LHQ_ERANGE, "%d load factors exceed the limit of %d of a pole "
                             "map (LHQ_PLOT_MAX_CASES)", o->ncases, LHQ_PLOT_MAX_CASES);
    lhq_polemap *pm = calloc(1, sizeof *pm);
    if (!pm)
        return lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    pm->nseries = nf;
    pm->ncases = o->ncases;
    for (int k = 0; k < nf && k < LHQ_PLOT_MAX_SERIES; k++)
        pm->labels[k] = o->fnames[k];
    for (int i = 0; i < pm->ncases; i++) {
        pm->n[i] = pg->pts[i * nf].trim.n;
        for (int k = 0; k < nf && k < LHQ_PLOT_MAX_SERIES; k++) {
            const lhq_modal *md = &pg->pts[i * nf + k].modal;
            int c = 0;
            for (int j = 0; j < md->nmodes && c < LHQ_PLOT_MAX_ROOTS - 1; j++) {
                if (md->modes[j].kind == LHQ_MODE_OTHER)
                    continue; /* the aircraft modes, as Figure 3-1 */
                pm->re[k][i][c] = md->modes[j].re;
                pm->im[k][i][c++] = md->modes[j].im;
                if (md->modes[j].oscillatory) {
                    pm->re[k][i][c] = md->modes[j].re;
                    pm->im[k][i][c++] = -md->modes[j].im;
                }
            }
            pm->nroots[k][i] = c;
        }
    }
    char title[200];
    snprintf(title, sizeof title, "%.*s: aircraft modes, n = %g to %g g",
             LHQ_UTF8_ARG(pg->ac->name, 120), pm->n[0], pm->n[pm->ncases - 1]);
    lhq_utf8_clip(title);
    lhq_status st = lhq_plot_polemap(path, title, pm, -1e300, err);
    free(pm);
    return st;
}

lhq_status lhq_rep_sec_modes(lhq_report_page *pg, lhq_error *err)
{
    lhq_rep_section(pg, "modes", "modes",
                    pg->thesis ? "Modal characteristics (Table 3-1)" : "Modal characteristics");
    const lhq_report_opts *o = pg->o;
    for (int i = 0; i < o->ncases * o->nf; i++) {
        lhq_error e;
        if (lhq_point_run(pg->ac, &o->cases[i / o->nf], o->compat, o->cfg[i % o->nf],
                          &pg->pts[i], &e) != LHQ_OK)
            return failed("modes", &e, err);
    }
    if (pg->ac->fcs.nconfigs == 0) /* issue 14: say why the page holds basic only */
        lhq_rep_left_out(pg, "the configurations with a control system: the data package "
                         "defines none (no flight_control), so every section is of the bare "
                         "aircraft");
    modes_table(pg);
    char pm[LHQ_REPORT_PATH_MAX];
    lhq_error e;
    if (lhq_rep_fig_path(pg, pm, sizeof pm, "polemap.svg", &e) || polemap(pg, pm, &e))
        return failed("pole map", &e, err);
    fputs(pg->thesis ? "<p>Pole map (Figure 3-1):</p>" : "<p>Pole map:</p>", pg->html);
    return lhq_rep_img(pg, "polemap.svg", "pole map", NULL, err);
}

/* One row per mode: the roots under both profiles and each element's move. */
static lhq_status diff_rows(lhq_report_page *pg, int k, double g, lhq_error *err)
{
    static const lhq_mode_kind kinds[5] = {LHQ_MODE_PHUGOID, LHQ_MODE_SHORT_PERIOD,
                                           LHQ_MODE_DUTCH_ROLL, LHQ_MODE_SPIRAL, LHQ_MODE_ROLL};
    static const lhq_compat el[5] = {LHQ_COMPAT_LR_IN_NDA, LHQ_COMPAT_ROUND5,
                                     LHQ_COMPAT_THETA_ALPHA, LHQ_COMPAT_SENSOR,
                                     LHQ_COMPAT_PARTIALS};
    const lhq_report_opts *o = pg->o;
    lhq_point *a = &pg->work[0], *b = &pg->work[1], *c = &pg->work[2];
    FILE *h = pg->html;
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, g};
    lhq_error e;
    if (lhq_point_run(pg->ac, &s, LHQ_COMPAT_RIEMER1984, o->cfg[k], a, &e) ||
        lhq_point_run(pg->ac, &s, LHQ_COMPAT_NONE, o->cfg[k], b, &e))
        return lhq_error_set(err, e.code, "differences from the thesis: %s at %g g: %s",
                             o->fnames[k], g, e.msg);
    for (int m = 0; m < 5; m++) {
        const lhq_mode *ma = lhq_modes_find(&a->modal, kinds[m]);
        const lhq_mode *mb = lhq_modes_find(&b->modal, kinds[m]);
        if (!ma || !mb)
            continue;
        fputs("<tr><td>", h);
        lhq_rep_esc(h, o->fnames[k]);
        fprintf(h, "</td><td>%g</td><td>%s</td><td>%.4f%+.4fi</td><td>%.4f%+.4fi</td><td>%.2f</td>",
                g, lhq_mode_name(kinds[m]), ma->re, ma->im, mb->re, mb->im,
                100 * hypot(ma->re - mb->re, ma->im - mb->im) / mb->omega_n);
        for (int q = 0; q < 5; q++) {
            double mv = NAN; /* c: one element of the profile at a time */
            if (lhq_point_run(pg->ac, &s, el[q], o->cfg[k], c, &e) == LHQ_OK) {
                const lhq_mode *mc = lhq_modes_find(&c->modal, kinds[m]);
                if (mc)
                    mv = 100 * hypot(mc->re - mb->re, mc->im - mb->im) / mb->omega_n;
            }
            fprintf(h, "<td>%.2f</td>", mv);
        }
        fputs("</tr>\n", h);
    }
    return LHQ_OK;
}

lhq_status lhq_rep_sec_diff(lhq_report_page *pg, lhq_error *err)
{
    if (!pg->thesis) { /* issue 14: only the thesis reproduction is compared with the thesis */
        fputs("<p>Generated by loadhq; see docs/validation.md for the evidence behind its "
              "numbers.</p>\n</body></html>\n", pg->html);
        return LHQ_OK;
    }
    lhq_rep_section(pg, "differences from the thesis", "diff", "Differences from the thesis");
    if (lhq_trim_is_nonlinear(pg->ac)) {
        lhq_rep_left_out(pg, "the riemer1984 profile is of the linear trim of a derivatives: "
                         "package, and this report's trim is the non-linear one");
        fputs("<p>Generated by loadhq; see docs/validation.md and docs/compat.md.</p>\n"
              "</body></html>\n", pg->html);
        return LHQ_OK;
    }
    fputs("<p>Each root under the default "
          "profile against <code>riemer1984</code>, and what each element of the profile "
          "moves (relative move, % of |&lambda;|).</p>\n<table><tr><th>fcs</th><th>n</th>"
          "<th>mode</th><th>riemer1984</th><th>default</th><th>move (%)</th>"
          "<th>lr</th><th>round</th><th>kinematics</th><th>sensor</th><th>partials</th></tr>\n",
          pg->html);
    /* at the seed's load factors of Table 3-1 (the report's load factors) */
    for (int k = 0; k < pg->o->nf && !lhq_trim_is_nonlinear(pg->ac); k++)
        for (int i = 0; i < pg->ac->report.nn; i++) {
            lhq_status st = diff_rows(pg, k, pg->ac->report.n[i], err);
            if (st)
                return st;
        }
    fputs("</table>\n<p>Generated by loadhq; see docs/validation.md and docs/compat.md for "
          "the evidence behind each difference.</p>\n</body></html>\n", pg->html);
    return LHQ_OK;
}
