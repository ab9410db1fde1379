/* loadhq report — the non-linear model: its trim beside the linear trim at
 * every load factor of the page (lhq_nltrim_solve, as `loadhq nltrim`), and
 * the step rolls of the package's report: section (step_roll_preset on
 * step_roll_configurations at step_roll_load_factors, released at
 * step_roll_release_s) flown as `loadhq nlsim` flies them (report_nlsim.c),
 * each as a table and a figure. */
#include "report/report_nl.h"

#include "loadhq/simpreset.h"
#include "loadhq/inputs.h"
#include "loadhq/nlfcs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NL_DT 0.01 /* nlsim's default step */

static double d(double rad)
{
    double v = rad / LHQ_DEG;
    return (v < 1e-12 && v > -1e-12) ? 0.0 : v;
}

static double nz(double v)
{
    return (v < 1e-12 && v > -1e-12) ? 0.0 : v;
}

/* One case of the trim: its line, its table, what is beyond the data. */
static void trim_case(FILE *h, const lhq_aircraft *ac, const lhq_nltrim *t, const lhq_trim *l,
                      const lhq_trim *nb, lhq_units u)
{
    static const char *const lab[10] = {"alpha (deg)", "beta (deg)", "theta (deg)",
                                        "phi, body (deg)", "p (deg/s)", "q (deg/s)",
                                        "r (deg/s)", "delta_e (deg)", "delta_r (deg)",
                                        "delta_a (deg)"};
    const double a[10] = {t->alpha, t->beta, t->theta, t->phi, t->p, t->q, t->r, t->u.de,
                          t->u.dr, t->u.da};
    const double b[10] = {l->alpha, l->beta, l->theta, l->phi, l->p, l->q, l->r, l->de, l->dr,
                          l->da};
    fprintf(h, "<p>n = %g g, turn rate <span class=\"turn-rate\">%.3f</span> deg/s, thrust "
               "%.1f %s, n_z %.4f g, %d iterations</p>\n<table id=\"nltrim-%g\"><tr><th>quantity"
               "</th><th>non-linear</th><th>linear</th><th>difference</th></tr>\n",
            t->n, d(t->turn_rate),
            u == LHQ_UNITS_ENGLISH ? t->u.thrust : lhq_unit_to(u, LHQ_Q_FORCE, t->u.thrust),
            lhq_unit_label_in(u, LHQ_Q_FORCE), t->n_z, t->iterations, t->n);
    for (int k = 0; k < 10; k++)
        fprintf(h, "<tr><th>%s</th><td class=\"n\">%.4f</td><td class=\"n\">%.4f</td>"
                   "<td class=\"n\">%.4f</td></tr>\n", lab[k], d(a[k]), d(b[k]),
                nz(d(a[k]) - d(b[k])));
    fputs("</table>\n", h);
    char what[LHQ_ERRMSG_MAX];
    if (nb->beyond) {
        lhq_trim_beyond_text(ac, nb, nb->beyond, what, sizeof what);
        fputs("<p>BEYOND THE DATA (non-linear trim): ", h);
        lhq_rep_esc(h, what);
        fputs("</p>\n", h);
    }
    if (l->beyond) {
        lhq_trim_beyond_text(ac, l, l->beyond, what, sizeof what);
        fputs("<p>BEYOND THE DATA (linear trim): ", h);
        lhq_rep_esc(h, what);
        fputs("</p>\n", h);
    }
}

/* The trims at the page's load factors (coordinated, alpha tables clamped). */
static lhq_status nl_trims(lhq_report_page *pg, lhq_error *e)
{
    const lhq_aircraft *ac = pg->ac;
    FILE *h = pg->html;
    lhq_nltrim *t = malloc(sizeof *t);
    lhq_trim *l = malloc(sizeof *l), *nb = malloc(sizeof *nb);
    lhq_status st = t && l && nb ? LHQ_OK : lhq_error_set(e, LHQ_ENOMEM, "out of memory");
    if (!st) {
        fputs("<p>", h);
        lhq_rep_esc(h, ac->name);
        fputs(" — non-linear steady level turn trim (coordinated, a_y = 0; alpha tables: "
              "clamp)</p>\n", h);
    }
    for (int i = 0; !st && i < pg->o->ncases; i++) {
        const lhq_turn_spec *spec = &pg->o->cases[i];
        if (!(st = lhq_nltrim_solve(ac, spec, LHQ_NLTRIM_COORDINATED, LHQ_TABLES_CLAMP, t, e)) &&
            !(st = lhq_trim_solve_linear(ac, spec, LHQ_COMPAT_NONE, l, e)) &&
            !(st = lhq_nltrim_as_trim(ac, t, LHQ_TABLES_CLAMP, nb, e)))
            trim_case(h, ac, t, l, nb, pg->o->units);
    }
    if (!st)
        fputs("<p>The linear trim (eqs D23-D55) balances lift against n W without thrust; the "
              "non-linear one carries the thrust and its effect on the trim sideslip "
              "(docs/nonlinear-model.md).</p>\n", h);
    free(t);
    free(l);
    free(nb);
    return st;
}

/* The models and work of one roll. */
typedef struct {
    lhq_nltrim t;
    lhq_point pt;
    lhq_expm_work w;
    lhq_nlfcs fc;
    lhq_rep_nlrun run;
    lhq_rep_nlsum sm;
} nl_work;

/* The preset's input, size and period into ex (nl_preset_input). */
static lhq_status preset_input(const lhq_aircraft *ac, const lhq_preset *pr, int cfg,
                               nl_work *w, lhq_excitation *ex, lhq_error *e)
{
    static const char *const surf[3] = {"delta_e", "delta_r", "delta_a"};
    const int basic = cfg == LHQ_FCS_BASIC;
    lhq_status st = LHQ_OK;
    if (basic || !pr->input[0])
        st = lhq_input_for_surface(ac, &w->pt.trim, cfg, pr->surface, &ex->input, e);
    else
        ex->input = lhq_input_index(&w->pt.model, pr->input);
    if (!st && ex->input < 0)
        st = lhq_error_set(e, LHQ_EVALUE, "%s: presets.%s: no input of the configuration moves "
                           "%s", ac->source, pr->name, surf[pr->surface]);
    if (st)
        return st;
    if (pr->travel_fraction > 0) /* a fraction of the aileron travel, rolling into the turn */
        return lhq_roll_step_size(ac, &w->pt.trim, cfg, ex->input, w->t.turn_rate, w->t.u.da,
                                  pr->travel_fraction, NAN, &ex->magnitude, e);
    ex->magnitude = basic ? pr->surface_magnitude_deg : pr->magnitude;
    if (isnan(ex->magnitude))
        return lhq_error_set(e, LHQ_EMISSING, "%s: presets.%s: no %s", ac->source, pr->name,
                             basic ? "surface_magnitude_deg" : "magnitude");
    ex->period = pr->period;
    if (!(ex->period > 0) && ex->kind != LHQ_EXC_STEP) {
        const lhq_mode *md = lhq_modes_find_named(&w->pt.modal, pr->period_mode);
        if (!md)
            return lhq_error_set(e, LHQ_EVALUE, "%s: presets.%s: no %s mode to take the period "
                                 "from", ac->source, pr->name, pr->period_mode);
        ex->period = md->period;
    }
    if (basic)
        ex->magnitude *= LHQ_DEG;
    return LHQ_OK;
}

/* Trim both models, the control system, the input: the run ready to fly. */
static lhq_status roll_setup(lhq_report_page *pg, const lhq_preset *pr, int cfg,
                             const lhq_turn_spec *spec, nl_work *w, lhq_error *e)
{
    const lhq_aircraft *ac = pg->ac;
    const lhq_tables_mode tm = LHQ_TABLES_CLAMP;
    lhq_status st;
    if ((st = lhq_nltrim_solve(ac, spec, LHQ_NLTRIM_COORDINATED, tm, &w->t, e)) ||
        (st = lhq_nltrim_as_trim(ac, &w->t, tm, &w->pt.trim, e)) ||
        (st = lhq_trim_check_data(ac, &w->pt.trim, LHQ_BEYOND_TABLES, e)) ||
        (st = lhq_point_run(ac, spec, LHQ_COMPAT_NONE, cfg, &w->pt, e)))
        return st;
    const lhq_nl_model m = {ac, tm, w->t.alpha, 0, 0};
    if (cfg != LHQ_FCS_BASIC && (st = lhq_nlfcs_init(&m, &w->t, cfg, &w->fc, e)))
        return st;
    lhq_rep_nlrun *r = &w->run;
    memset(r, 0, sizeof *r);
    lhq_excitation ex = {pr->kind == LHQ_PRESET_STEP    ? LHQ_EXC_STEP
                         : pr->kind == LHQ_PRESET_PULSE ? LHQ_EXC_PULSE
                                                        : LHQ_EXC_DOUBLET,
                         -1, 0.0, 0.0, NULL, 0};
    if ((st = preset_input(ac, pr, cfg, w, &ex, e)))
        return st;
    lhq_nlroll_init(&r->run, ac, tm, &w->t, &w->pt, cfg != LHQ_FCS_BASIC ? &w->fc : NULL, &w->w,
                    &ex, pr->surface, NL_DT, ac->report.roll_duration, ac->report.roll_release);
    r->n = w->t.n;
    r->preset = pr->name;
    return LHQ_OK;
}

/* "%.3f", or "-" for a quantity that does not exist */
static void cell(FILE *h, double v)
{
    if (isnan(v))
        fputs("<td class=\"n\">-</td>", h);
    else
        fprintf(h, "<td class=\"n\">%.3f</td>", v);
}

static void row2(FILE *h, const char *label, double a, double b)
{
    fputs("<tr><th>", h);
    lhq_rep_esc(h, label);
    fputs("</th>", h);
    cell(h, a);
    cell(h, b);
    fputs("</tr>\n", h);
}

/* The summary of one roll (nl_text). */
static void roll_table(FILE *h, const lhq_rep_nlsum *sm, int k, int i)
{
    static const char *const snames[3] = {"delta_e", "delta_r", "delta_a"};
    static const int bank_idx[3] = {0, 2, 4}; /* the 30, 50 and 90 deg of lhq_bank_angles */
    static const char *const bl[3] = {"time to bank 30 deg (s)", "time to bank 50 deg (s)",
                                      "time to bank 90 deg (s)"};
    const lhq_rep_nlrun *rr = sm->r;
    const lhq_nlroll_run *r = &rr->run;
    const lhq_aircraft *ac = r->ac;
    const lhq_signal *in = &r->pt->model.u[r->ex.input];
    fputs("<p>", h);
    lhq_rep_esc(h, ac->name);
    fprintf(h, " — non-linear time response at n = %g g, fcs ", rr->n);
    lhq_rep_esc(h, rr->fname);
    fputs(" (surfaces within surface_limits)<br>\ninput: ", h);
    lhq_rep_esc(h, rr->preset);
    fputs(" on ", h);
    lhq_rep_esc(h, in->name);
    fprintf(h, ", %.4g ", r->basic ? r->ex.magnitude / LHQ_DEG : r->ex.magnitude);
    lhq_rep_esc(h, r->basic ? "deg" : in->unit);
    fprintf(h, "%s; dt %g s, %g s; %d samples at a surface limit, %d limit events; %ld "
               "right-hand-side evaluations<br>\nalpha visited %.2f to %.2f deg</p>\n",
            r->release_at > 0 ? " (released)" : "", r->dt, ac->report.roll_duration,
            sm->s.saturated, sm->s.st.events, sm->s.st.evaluations, sm->s.st.alpha_min / LHQ_DEG,
            sm->s.st.alpha_max / LHQ_DEG);
    fprintf(h, "<table id=\"nlroll-%d-%d\"><tr><th>quantity (from the trim)</th>"
               "<th>non-linear</th><th>linear</th></tr>\n", k, i);
    const lhq_roll_acc *sn = &sm->s.n, *sl = &sm->s.l;
    row2(h, "peak |beta| (deg)", sn->peak_beta / LHQ_DEG, sl->peak_beta / LHQ_DEG);
    row2(h, "peak |p| (deg/s)", sn->peak_p / LHQ_DEG, sl->peak_p / LHQ_DEG);
    row2(h, "roll time constant, 63 % of p (s)", sn->tau, sl->tau);
    for (int m = 0; m < 3; m++)
        row2(h, bl[m], sn->t_bank[bank_idx[m]], sl->t_bank[bank_idx[m]]);
    char lab[64];
    snprintf(lab, sizeof lab, "peak |%s| (deg)", snames[r->sj]);
    row2(h, lab, sm->s.peak_nl / LHQ_DEG, sm->s.lin_peak_surf / LHQ_DEG);
    if (r->sj != LHQ_U_DR)
        row2(h, "peak |delta_r| (deg)", sm->s.nl_peak_dr / LHQ_DEG, sm->s.lin_peak_dr / LHQ_DEG);
    fputs("</table>\n", h);
    if (ac->limits.has[LHQ_U_DR])
        fprintf(h, "<p>(rudder travel %.3g to %.3g deg.  -: not reached or no roll.  The linear "
                   "model is the analytic model at the linear trim, flown with the same input "
                   "history; it has no limits.)</p>\n",
                ac->limits.lo[LHQ_U_DR] / LHQ_DEG, ac->limits.hi[LHQ_U_DR] / LHQ_DEG);
    else
        fputs("<p>(rudder travel not limited in this run.  -: not reached or no roll.  The "
              "linear model is the analytic model at the linear trim, flown with the same "
              "input history; it has no limits.)</p>\n", h);
}

static lhq_status one_roll(lhq_report_page *pg, const lhq_preset *pr, int k, int i, nl_work *w,
                           lhq_error *e)
{
    const lhq_aircraft *ac = pg->ac;
    const char *fcn = ac->report.roll_configs[k];
    const double g = ac->report.roll_n[i];
    const lhq_turn_spec spec = {LHQ_TURN_LOAD_FACTOR, g};
    char name[LHQ_NAME_MAX + 48], alt[LHQ_NAME_MAX + 64], path[LHQ_REPORT_PATH_MAX];
    snprintf(name, sizeof name, "nl_roll_%s_%gg.svg", fcn, g);
    snprintf(alt, sizeof alt, "non-linear step roll, %s, %g g", fcn, g);
    lhq_status st = roll_setup(pg, pr, lhq_rep_config_of(ac, fcn), &spec, w, e);
    w->run.fname = fcn;
    if (!st)
        st = lhq_rep_fig_path(pg, path, sizeof path, name, e);
    if (!st)
        st = lhq_rep_nl_summarize(&w->run, path, &w->sm, e);
    if (st)
        return st;
    /* a fold per roll (the page's height), the first open */
    char id[48], summary[LHQ_NAME_MAX + 96];
    snprintf(id, sizeof id, "nlroll-fold-%d-%d", k, i);
    snprintf(summary, sizeof summary, "Step roll: configuration %s, n = %g g (table and figure)",
             fcn, g);
    lhq_rep_fold_begin(pg, id, summary, k == 0 && i == 0);
    roll_table(pg->html, &w->sm, k, i);
    st = lhq_rep_img(pg, name, alt, "49%", e);
    lhq_rep_fold_end(pg);
    return st;
}

static lhq_status nl_rolls(lhq_report_page *pg, lhq_error *e)
{
    const lhq_aircraft *ac = pg->ac;
    if (ac->report.nroll_configs == 0 || !ac->report.roll_preset[0]) {
        lhq_rep_left_out(pg, !ac->report.roll_preset[0]
                                 ? "the step rolls: the data package names no preset for them "
                                   "(report.step_roll_preset)"
                                 : "the step rolls: the data package names no configuration "
                                   "for them (report.step_roll_configurations)");
        return LHQ_OK;
    }
    const lhq_preset *pr;
    lhq_status st = lhq_preset_find(&ac->presets, ac->source, LHQ_PRESET_FOR_NLSIM,
                                    ac->report.roll_preset, &pr, e);
    if (!st && pr->kind == LHQ_PRESET_INITIAL)
        st = lhq_error_set(e, LHQ_EVALUE, "%s: report.step_roll_preset: '%s' is an initial "
                           "condition", ac->source, pr->name);
    nl_work *w = st ? NULL : malloc(sizeof *w);
    if (!st && !w)
        st = lhq_error_set(e, LHQ_ENOMEM, "out of memory");
    for (int k = 0; !st && k < ac->report.nroll_configs; k++)
        for (int i = 0; !st && i < ac->report.nroll_n; i++)
            st = one_roll(pg, pr, k, i, w, e);
    free(w);
    return st;
}

lhq_status lhq_rep_sec_nl(lhq_report_page *pg, lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    lhq_rep_note(&pg->f, "non-linear model (trim, step rolls)");
    if (ac->aero_kind == LHQ_AERO_TABLES) {
        fputs(pg->thesis ? "<h2 id=\"nl\">Non-linear model: trim and the Table 4-1 step rolls"
                           "</h2>\n"
                         : "<h2 id=\"nl\">Non-linear model: trim and step rolls</h2>\n",
              pg->html);
        lhq_rep_left_out(pg, "this section sets the non-linear model against the linear trim of "
                         "a derivatives: package; with aerodynamics: tables every section above "
                         "is already of the non-linear model (loadhq nltrim, nlsim)");
        return LHQ_OK;
    }
    FILE *h = pg->html;
    fputs(pg->thesis ? "<h2 id=\"nl\">Non-linear model: trim and the Table 4-1 step rolls "
                       "(recommendation R1)</h2>\n"
                     : "<h2 id=\"nl\">Non-linear model: trim and step rolls</h2>\n", h);
    /* what the model holds: the control system's parts only when there is one */
    const int travel = ac->limits.has[LHQ_U_DE] || ac->limits.has[LHQ_U_DR] ||
                       ac->limits.has[LHQ_U_DA];
    if (ac->fcs.nconfigs > 0)
        fputs("<p>The same data package on the non-linear 6-DOF model with surface travel, the "
              "control system's limiters, feel spring and a_y switch in the loop "
              "(docs/nonlinear-model.md).", h);
    else
        fprintf(h, "<p>The same data package on the non-linear 6-DOF model%s "
                   "(docs/nonlinear-model.md).", travel ? " with surface travel" : "");
    if (ac->report.nroll_configs > 0 && ac->report.roll_preset[0]) {
        fputs("  Step rolls: the preset <code>", h);
        lhq_rep_esc(h, ac->report.roll_preset);
        fprintf(h, "</code> (into the turn), released at %g s; the linear prediction "
                   "dashed.", ac->report.roll_release);
    }
    fputs("</p>\n", h);
    lhq_error e;
    lhq_status st = nl_trims(pg, &e);
    if (!st)
        st = nl_rolls(pg, &e);
    if (st)
        lhq_error_set(err, st, "section 'non-linear model' failed (no report written): %s",
                      e.msg);
    return st;
}
