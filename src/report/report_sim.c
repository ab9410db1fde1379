/* loadhq report — the time histories: each of the package's
 * report.time_histories (a sim preset, its duration and load factors) for
 * every configuration of the page, flown by the linear time response
 * (eqs D66-D68) as `loadhq sim --preset` flies it, drawn as a strip chart. */
#include "report/report_page.h"

#include "loadhq/inputs.h"
#include "loadhq/plot.h"
#include "loadhq/sim.h"
#include "loadhq/simpreset.h"
#include "loadhq/text.h"
#include "loadhq/tf.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SIM_DT 0.1 /* the seed's step, sim's default */

typedef struct {
    lhq_point p, p2;        /* the model flown (the stand-in while the input is in), after */
    lhq_expm_work w;
    lhq_output outs[2][LHQ_MAX_X + 1]; /* every state, then n_z: phase 1, phase 2 */
    lhq_excitation ex;
    double x0[LHQ_MAX_X];
    int second;             /* the configuration after the input (-1: none) */
} sim_work;

/* An initial condition: the real part of the mode's eigenvector scaled so
 * that the state has the preset's value (sim_preset_initial). */
static lhq_status initial(const lhq_aircraft *ac, const lhq_preset *pr, sim_work *w,
                          lhq_error *err)
{
    return lhq_preset_x0(ac, &w->p, pr, pr->value_deg, w->x0, NULL, err);
}

/* A step, pulse or doublet of the preset (sim_preset). */
static lhq_status excitation(const lhq_aircraft *ac, const lhq_preset *pr, int cfg,
                             const lhq_turn_spec *spec, lhq_compat compat, sim_work *w,
                             lhq_error *err)
{
    static const char *const surf[3] = {"delta_e", "delta_r", "delta_a"};
    const int basic = cfg == LHQ_FCS_BASIC;
    lhq_excitation *ex = &w->ex;
    ex->kind = pr->kind == LHQ_PRESET_STEP ? LHQ_EXC_STEP
               : pr->kind == LHQ_PRESET_PULSE ? LHQ_EXC_PULSE : LHQ_EXC_DOUBLET;
    if (ex->kind != LHQ_EXC_STEP) {
        ex->period = pr->period;
        if (!(pr->period > 0)) {
            const lhq_mode *md = lhq_modes_find_named(&w->p.modal, pr->period_mode);
            if (!md)
                return lhq_error_set(err, LHQ_EVALUE, "%s: presets.%s: no %s mode at n = %g to "
                                     "take the period from", ac->source, pr->name,
                                     pr->period_mode, w->p.trim.n);
            ex->period = md->period;
        }
    }
    ex->magnitude = basic ? pr->surface_magnitude_deg : pr->magnitude;
    if (isnan(ex->magnitude))
        return lhq_error_set(err, LHQ_EMISSING, "%s: presets.%s: no %s", ac->source, pr->name,
                             basic ? "surface_magnitude_deg" : "magnitude");
    const char *pin = basic || !pr->input[0] ? surf[pr->surface] : pr->input;
    lhq_status st = LHQ_OK;
    if (!basic && !pr->input[0])
        st = lhq_input_for_surface(ac, &w->p.trim, cfg, pr->surface, &ex->input, err);
    else
        ex->input = lhq_input_index(&w->p.model, pin);
    if (!st && ex->input < 0)
        st = lhq_error_set(err, LHQ_EVALUE, "%s: presets.%s: the model has no input %s",
                           ac->source, pr->name, pin);
    const int si = st ? -1 : lhq_sim_stand_in(ac, &w->p.model, cfg, ex->input);
    if (si >= 0) {
        w->second = cfg; /* the switch closes again after the input */
        st = lhq_point_run(ac, spec, compat, si, &w->p, err);
    }
    return st;
}

/* The strip chart's columns: V, the angles and rates in deg, n_z. */
typedef struct {
    int npts;
    double *t, *cols;
    double vf; /* V in the output units: display per English */
} sim_plot;

static void keep(sim_plot *sp, int n, int k, const double *y)
{
    for (int j = 0; j <= LHQ_NX_AIRCRAFT; j++) {
        const int src = j < LHQ_NX_AIRCRAFT ? j : n;
        const double sc = j == LHQ_X_V ? sp->vf : j == LHQ_NX_AIRCRAFT ? 1.0 : 1.0 / LHQ_DEG;
        sp->cols[(size_t)j * sp->npts + k] = y[src] * sc;
    }
    sp->t[k] = k * SIM_DT;
}

/* The run as sim_pass steps it: phase 1 to k1 (with a second phase, its
 * sample k1 is phase 2's first), then phase 2 free from the state there. */
static lhq_status fly(sim_work *w, int nsteps, int k1, const lhq_ss *ss2, sim_plot *sp,
                      lhq_error *err)
{
    lhq_sim_stepper *s = malloc(sizeof *s);
    if (!s)
        return lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    const int n = w->p.model.nx, nout = n + 1, last1 = ss2 ? k1 - 1 : k1;
    double y[LHQ_MAX_X + 1];
    lhq_status st = lhq_sim_begin(s, &w->p.model, &w->ex, w->x0, SIM_DT, k1, &w->w, err);
    for (int k = 0; !st && k <= k1; k++) {
        if (k <= last1) {
            lhq_sim_outputs(s, w->outs[0], nout, y);
            keep(sp, n, k, y);
        }
        if (k < k1)
            st = lhq_sim_step(s, err);
    }
    if (!st && ss2) {
        const lhq_excitation none = {LHQ_EXC_NONE, -1, 0.0, 0.0, NULL, 0};
        double xk[LHQ_MAX_X];
        memcpy(xk, s->x, sizeof xk);
        const int n2 = nsteps - k1;
        st = lhq_sim_begin(s, ss2, &none, xk, SIM_DT, n2, &w->w, err);
        for (int k = 0; !st && k <= n2; k++) {
            lhq_sim_outputs(s, w->outs[1], nout, y);
            keep(sp, n, k1 + k, y);
            if (k < n2)
                st = lhq_sim_step(s, err);
        }
    }
    free(s);
    return st;
}

static lhq_status output_rows(const lhq_aircraft *ac, const lhq_point *p, lhq_output *outs,
                              lhq_error *err)
{
    lhq_status st = LHQ_OK;
    for (int i = 0; !st && i <= p->model.nx; i++)
        st = lhq_output_row(ac, p, i < p->model.nx ? p->model.x[i].name : "n_z", &outs[i], err);
    return st;
}

/* The model, its input and the second phase of one run: configuration fi at
 * load factor n, duration s in *nsteps_out steps of SIM_DT. */
static lhq_status prepare(lhq_report_page *pg, const lhq_preset *pr, int fi, double n,
                          double duration, int *nsteps_out, int *k1, sim_work *w,
                          lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    const int cfg = pg->o->cfg[fi];
    const lhq_turn_spec sp = {LHQ_TURN_LOAD_FACTOR, n}, *spec = &sp;
    const int nsteps = *nsteps_out = (int)floor(duration / SIM_DT + 1e-9);
    w->ex = (lhq_excitation){LHQ_EXC_NONE, -1, 0.0, 0.0, NULL, 0};
    memset(w->x0, 0, sizeof w->x0);
    w->second = -1;
    lhq_status st = lhq_point_run(ac, spec, pg->o->compat, cfg, &w->p, err);
    if (!st)
        st = pr->kind == LHQ_PRESET_INITIAL ? initial(ac, pr, w, err)
             : pr->travel_fraction > 0
                 ? lhq_error_set(err, LHQ_EVALUE, "%s: presets.%s: a step of a fraction of the "
                                 "travel is an nlsim preset", ac->source, pr->name)
                 : excitation(ac, pr, cfg, spec, pg->o->compat, w, err);
    if (!st && w->ex.input >= 0) /* surfaces in deg, pilot inputs in their unit */
        w->ex.magnitude *= lhq_input_user_scale(&w->p.model, w->ex.input);
    if (!st)
        st = output_rows(ac, &w->p, w->outs[0], err);
    *k1 = nsteps;
    if (!st && w->second >= 0) /* first phase: while the input is in */
        *k1 = lhq_sim_first_phase(w->ex.period, SIM_DT, nsteps);
    if (!st && w->second >= 0 && *k1 < nsteps) {
        st = lhq_point_run(ac, spec, pg->o->compat, w->second, &w->p2, err);
        if (!st)
            st = output_rows(ac, &w->p2, w->outs[1], err);
    } else {
        w->second = -1;
    }
    return st;
}

static lhq_status one_run(lhq_report_page *pg, const lhq_preset *pr, int fi, double n,
                          double duration, sim_work *w, lhq_error *err)
{
    const char *const du[LHQ_NX_AIRCRAFT] = {lhq_unit_label_in(pg->o->units, LHQ_Q_SPEED),
                                             "deg", "deg/s", "deg", "deg", "deg/s", "deg/s",
                                             "deg"};
    const char *fname = pg->o->fnames[fi];
    int nsteps, k1;
    lhq_status st = prepare(pg, pr, fi, n, duration, &nsteps, &k1, w, err);
    if (st)
        return st;
    sim_plot sp = {nsteps + 1, malloc(sizeof(double) * (size_t)(nsteps + 1)),
                   malloc(sizeof(double) * (size_t)(nsteps + 1) * (LHQ_NX_AIRCRAFT + 1)),
                   lhq_unit_to(pg->o->units, LHQ_Q_SPEED, 1.0)};
    if (!sp.t || !sp.cols)
        st = lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    if (!st)
        st = fly(w, nsteps, k1, w->second >= 0 ? &w->p2.model : NULL, &sp, err);
    char title[200], name[LHQ_NAME_MAX + LHQ_FCS_NAME + 48], path[LHQ_REPORT_PATH_MAX];
    snprintf(name, sizeof name, "sim_%s_%s_%gg.svg", pr->name, fname, n);
    if (!st)
        st = lhq_rep_fig_path(pg, path, sizeof path, name, err);
    if (!st) {
        const char *names[LHQ_NX_AIRCRAFT + 1], *units[LHQ_NX_AIRCRAFT + 1];
        const double *ptr[LHQ_NX_AIRCRAFT + 1];
        for (int j = 0; j <= LHQ_NX_AIRCRAFT; j++) {
            names[j] = j < LHQ_NX_AIRCRAFT ? w->p.model.x[j].name : "n_z";
            units[j] = j < LHQ_NX_AIRCRAFT ? du[j] : "g";
            ptr[j] = sp.cols + (size_t)j * sp.npts;
        }
        snprintf(title, sizeof title, "%.*s, n = %g g, fcs %s: %s",
                 LHQ_UTF8_ARG(pg->ac->name, 60), w->p.trim.n, fname, pr->name);
        lhq_utf8_clip(title);
        st = lhq_plot_strip(path, title, LHQ_NX_AIRCRAFT + 1, names, units, sp.npts, sp.t, ptr,
                            err);
    }
    free(sp.t);
    free(sp.cols);
    return st ? st : lhq_rep_img(pg, name, pr->name, "32%", err);
}

/* t (s) of the first sample from k0 on where the input's sign differs from
 * its value at k0 (stops: the end of the run); NaN when it never does. */
static double input_change(const lhq_excitation *ex, int k0, int nsteps)
{
    const double v0 = lhq_exc_value(ex, SIM_DT, k0);
    for (int k = k0 + 1; k <= nsteps; k++) {
        const double v = lhq_exc_value(ex, SIM_DT, k);
        if ((v > 0) != (v0 > 0) || (v < 0) != (v0 < 0))
            return k * SIM_DT;
    }
    return NAN;
}

static void cell(FILE *h, const char *fmt, double v)
{
    fputs("<td class=\"n\">", h);
    if (isnan(v))
        fputs("-", h);
    else
        fprintf(h, fmt, v);
    fputs("</td>", h);
}

/* The row of one run: what it flies (the input as sampled, the start). */
static lhq_status input_row(lhq_report_page *pg, const lhq_preset *pr, int fi, double n,
                            double duration, sim_work *w, lhq_error *err)
{
    int nsteps, k1;
    lhq_status st = prepare(pg, pr, fi, n, duration, &nsteps, &k1, w, err);
    if (st)
        return st;
    FILE *h = pg->html;
    const lhq_excitation *ex = &w->ex;
    fputs("<tr><td>", h);
    lhq_rep_esc(h, pr->name);
    fputs("</td><td>", h);
    lhq_rep_esc(h, pg->o->fnames[fi]);
    fprintf(h, "</td><td class=\"n\">%g</td><td>", n);
    lhq_rep_esc(h, ex->input >= 0 ? w->p.model.u[ex->input].name : "-");
    fputs("</td>", h);
    const int in = ex->input >= 0 && ex->kind != LHQ_EXC_NONE;
    const double mag = in ? ex->magnitude / lhq_input_user_scale(&w->p.model, ex->input) : NAN;
    const int periodic = in && (ex->kind == LHQ_EXC_PULSE || ex->kind == LHQ_EXC_DOUBLET);
    const double rev = periodic ? input_change(ex, 0, nsteps) : NAN;
    cell(h, "%.4g", mag);
    cell(h, "%.3f", periodic ? ex->period : NAN);
    cell(h, "%.2f", ex->kind == LHQ_EXC_DOUBLET ? rev : NAN);
    cell(h, "%.2f", ex->kind == LHQ_EXC_DOUBLET && !isnan(rev) ? input_change(ex, (int)lround(rev / SIM_DT), nsteps)
                    : periodic ? rev : NAN);
    cell(h, "%.3f", w->x0[LHQ_X_PHI] / LHQ_DEG);
    cell(h, "%g", duration);
    fputs("</tr>\n", h);
    return LHQ_OK;
}

/* Every run's input, before the figures. */
static lhq_status inputs_table(lhq_report_page *pg, sim_work *w, lhq_error *e)
{
    const lhq_aircraft *ac = pg->ac;
    fputs("<table id=\"sim-inputs\"><tr><th>preset</th><th>configuration</th><th>n (g)</th>"
          "<th>input</th><th>magnitude (input's unit; deg for a surface)</th>"
          "<th>period (s)</th><th>input reverses at (s)</th><th>input ends at (s)</th>"
          "<th>phi at t = 0 (deg)</th><th>duration (s)</th></tr>\n", pg->html);
    lhq_status st = LHQ_OK;
    for (int fi = 0; !st && fi < pg->o->nf; fi++)
        for (int h = 0; !st && h < ac->report.nhist; h++) {
            const lhq_preset *pr;
            st = lhq_preset_find(&ac->presets, ac->source, LHQ_PRESET_FOR_SIM,
                                 ac->report.hist[h].preset, &pr, e);
            for (int i = 0; !st && i < ac->report.hist[h].nn; i++)
                st = input_row(pg, pr, fi, ac->report.hist[h].n[i],
                               ac->report.hist[h].duration, w, e);
        }
    fputs("</table>\n", pg->html);
    return st;
}

lhq_status lhq_rep_sec_sim(lhq_report_page *pg, lhq_error *err)
{
    const lhq_aircraft *ac = pg->ac;
    lhq_rep_note(&pg->f, pg->thesis ? "time histories (Table 3-7)" : "time histories");
    fputs(pg->thesis ? "<h2 id=\"sim\">Time histories (Table 3-7 inputs)</h2>\n"
                     : "<h2 id=\"sim\">Time histories</h2>\n", pg->html);
    if (ac->report.nhist == 0) {
        int nsim = 0; /* an empty report.time_histories, or no sim preset to default to */
        for (int i = 0; i < ac->presets.n; i++)
            nsim += ac->presets.p[i].verb == LHQ_PRESET_FOR_SIM;
        lhq_rep_left_out(pg, nsim ? "the data package's report.time_histories names none"
                                  : "the data package names no time histories "
                                    "(report.time_histories) and has no presets for sim to fly");
        return LHQ_OK;
    }
    sim_work *w = malloc(sizeof *w);
    lhq_error e;
    lhq_status st = w ? inputs_table(pg, w, &e) : lhq_error_set(&e, LHQ_ENOMEM, "out of memory");
    /* a fold per preset and configuration (the page's height: a figure a
     * run), closed */
    for (int fi = 0; !st && fi < pg->o->nf; fi++)
        for (int h = 0; !st && h < ac->report.nhist; h++) {
            const lhq_preset *pr;
            st = lhq_preset_find(&ac->presets, ac->source, LHQ_PRESET_FOR_SIM,
                                 ac->report.hist[h].preset, &pr, &e);
            if (st)
                break;
            const int nn = ac->report.hist[h].nn;
            char id[48], summary[LHQ_NAME_MAX + LHQ_FCS_NAME + 200];
            int a = snprintf(summary, sizeof summary, "Time histories: %s, configuration %s, "
                             "n = ", pr->name, pg->o->fnames[fi]);
            for (int i = 0; i < nn && a > 0 && (size_t)a < sizeof summary; i++)
                a += snprintf(summary + a, sizeof summary - (size_t)a, "%s%g", i ? ", " : "",
                              ac->report.hist[h].n[i]);
            if (a > 0 && (size_t)a < sizeof summary)
                snprintf(summary + a, sizeof summary - (size_t)a, " g (%d figure%s)", nn,
                         nn == 1 ? "" : "s");
            snprintf(id, sizeof id, "sim-%d-%d", fi, h);
            lhq_rep_fold_begin(pg, id, summary, 0);
            for (int i = 0; !st && i < nn; i++)
                st = one_run(pg, pr, fi, ac->report.hist[h].n[i], ac->report.hist[h].duration,
                             w, &e);
            lhq_rep_fold_end(pg);
        }
    free(w);
    if (st)
        lhq_error_set(err, st, "section 'sim' failed (no report written): %s", e.msg);
    return st;
}
