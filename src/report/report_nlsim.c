/* loadhq report — one non-linear step roll as `loadhq nlsim --preset
 * --release-at --overlay-linear` flies it: the non-linear model from its
 * trim (lhq_nlsim_each) and the linear model at the linear trim, fed the
 * same input history sample by sample; the roll measurements
 * (lhq_roll_acc_*) of both, and the strip chart with the linear prediction
 * dashed.  Nothing of the run is stored beyond the figure's curves: a first
 * pass for the peaks and the figure, a second for the roll time constant
 * (its 63 % level needs the peak first). */
#include "report/report_nl.h"

#include "loadhq/plot.h"
#include "loadhq/text.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Row k of the input history both models fly (basic: surfaces saturated here). */
void lhq_rep_nl_input(void *arg, int k, double *u)
{
    const lhq_rep_nlrun *r = arg;
    const lhq_aircraft *ac = r->ac;
    double v = (r->release_at > 0 && k * r->dt >= r->release_at - 1e-9 * r->dt)
                   ? 0.0 : lhq_exc_value(&r->ex, r->dt, k);
    for (int j = 0; j < r->nu; j++) {
        double uj = j == r->ex.input ? v : 0.0;
        if (r->basic && ac->limits.has[j])
            uj = fmin(fmax(r->trim_u[j] + uj, ac->limits.lo[j]), ac->limits.hi[j]) - r->trim_u[j];
        u[j] = uj;
    }
}

typedef int (*nl_sample_fn)(void *arg, int k, const double *row, const double *lx,
                            const double *lu);

typedef struct {
    const lhq_rep_nlrun *r;
    nl_sample_fn fn;
    void *arg;
    lhq_sim_stepper ls;
    double urow[LHQ_MAX_U];
    lhq_excitation lex;
    lhq_status lst;
    lhq_error lerr;
} nl_pass_ctx;

static int nl_pass_row(void *ctx, int k, const double *row)
{
    nl_pass_ctx *c = ctx;
    if (c->lst) /* the linear model failed: a non-linear error still comes first */
        return 0;
    if (c->fn(c->arg, k, row, c->ls.x, c->ls.u))
        return 1;
    if (k < c->r->nsteps) {
        lhq_rep_nl_input((void *)c->r, k + 1, c->urow);
        c->lst = lhq_sim_step(&c->ls, &c->lerr);
    }
    return 0;
}

static lhq_status nl_pass(const lhq_rep_nlrun *r, nl_sample_fn fn, void *arg,
                          lhq_nlsim_stats *st, lhq_error *e)
{
    nl_pass_ctx *c = malloc(sizeof *c);
    if (!c)
        return lhq_error_set(e, LHQ_ENOMEM, "out of memory");
    c->r = r;
    c->fn = fn;
    c->arg = arg;
    lhq_rep_nl_input((void *)r, 0, c->urow);
    c->lex = (lhq_excitation){LHQ_EXC_TABLE, 0, 0.0, 0.0, c->urow, 1};
    c->lst = lhq_sim_begin(&c->ls, &r->pt->model, &c->lex, NULL, r->dt, r->nsteps, r->w,
                           &c->lerr);
    lhq_status s = lhq_nlsim_each(&r->s, r->x0, nl_pass_row, c, st, e);
    if (!s && c->lst) {
        *e = c->lerr;
        s = c->lst;
    }
    free(c);
    return s;
}

/* Surface j of the linear model (absolute, rad): trim + C x + D u. */
static double lin_surface(const lhq_point *pt, const double *xk, const double *uk, int j,
                          double trim)
{
    const lhq_ss *ss = &pt->model;
    double v = trim;
    for (int i = 0; i < ss->nx; i++)
        v += pt->surf.c[j][i] * xk[i];
    for (int m = 0; m < ss->nu; m++)
        v += pt->surf.d[j][m] * uk[m];
    return v;
}

/* The figure keeps at most NL_PLOT_MAX samples of its curves (every
 * stride-th, as nlsim: at most 12 MB however long the run). */
#define NL_PLOT_MAX 100001
typedef struct {
    int stride, npts;
    double *t, *y[7], *y2[7];
} nl_plot;

typedef struct {
    lhq_rep_nlsum *sm;
    nl_plot *plot;
} nl_scan;

static void plot_sample(const lhq_rep_nlrun *run, nl_plot *pl, int k, const double *r,
                        const double *xk, double lsurf, double ldr)
{
    static const int cols[5] = {LHQ_NL_PHI, LHQ_NL_P, LHQ_NL_R, LHQ_NL_BETA, LHQ_NL_ALPHA};
    static const int lcols[5] = {LHQ_X_PHI, LHQ_X_P, LHQ_X_R, LHQ_X_BETA, LHQ_X_ALPHA};
    if (k % pl->stride)
        return;
    k /= pl->stride;
    const lhq_trim *lt = &run->pt->trim;
    const double ltrim[5] = {lt->phi, lt->p, lt->r, lt->beta, lt->alpha};
    pl->t[k] = r[LHQ_NLSIM_T];
    for (int pnl = 0; pnl < 5; pnl++) {
        pl->y[pnl][k] = r[LHQ_NLSIM_X0 + cols[pnl]] / LHQ_DEG;
        pl->y2[pnl][k] = (ltrim[pnl] + xk[lcols[pnl]]) / LHQ_DEG;
    }
    pl->y[5][k] = r[LHQ_NLSIM_DE + run->sj] / LHQ_DEG;
    pl->y2[5][k] = lsurf / LHQ_DEG;
    pl->y[6][k] = r[LHQ_NLSIM_DR] / LHQ_DEG;
    pl->y2[6][k] = ldr / LHQ_DEG;
}

/* First pass: peaks, times to bank, surfaces at their limits, the figure. */
static int scan_sample(void *arg, int k, const double *r, const double *xk, const double *uk)
{
    nl_scan *sc = arg;
    lhq_rep_nlsum *sm = sc->sm;
    const lhq_rep_nlrun *run = sm->r;
    const lhq_aircraft *ac = run->ac;
    const double *x0 = run->x0;
    lhq_roll_acc_rates(&sm->n, r[LHQ_NLSIM_X0 + LHQ_NL_P] - x0[LHQ_NL_P],
                       r[LHQ_NLSIM_X0 + LHQ_NL_Q] - x0[LHQ_NL_Q],
                       r[LHQ_NLSIM_X0 + LHQ_NL_R] - x0[LHQ_NL_R]);
    lhq_roll_acc_rates(&sm->l, xk[LHQ_X_P], xk[LHQ_X_Q], xk[LHQ_X_R]);
    const double t = r[LHQ_NLSIM_T], dt = run->dt;
    lhq_roll_acc_add(&sm->n, k, t, run->t_end, dt, r[LHQ_NLSIM_X0 + LHQ_NL_PHI] - x0[LHQ_NL_PHI],
                     r[LHQ_NLSIM_X0 + LHQ_NL_P] - x0[LHQ_NL_P],
                     r[LHQ_NLSIM_X0 + LHQ_NL_BETA] - x0[LHQ_NL_BETA]);
    lhq_roll_acc_add(&sm->l, k, t, run->t_end, dt, xk[LHQ_X_PHI], xk[LHQ_X_P], xk[LHQ_X_BETA]);
    int at = 0;
    for (int j = 0; j < 3; j++)
        if (ac->limits.has[j]) {
            double a = r[LHQ_NLSIM_DE + j];
            if (a < ac->limits.lo[j] - 1e-12 || a > ac->limits.hi[j] + 1e-12)
                sm->over++;
            if (a <= ac->limits.lo[j] + 1e-12 || a >= ac->limits.hi[j] - 1e-12)
                at = 1;
        }
    sm->saturated += at;
    const double lsurf = lin_surface(run->pt, xk, uk, run->sj, run->trim_u[run->sj]);
    /* the rudder the linear model commands: no limit */
    const double ldr = lin_surface(run->pt, xk, uk, LHQ_U_DR, run->trim_u[LHQ_U_DR]);
    sm->lin_peak_surf = fmax(sm->lin_peak_surf, fabs(lsurf));
    sm->lin_peak_dr = fmax(sm->lin_peak_dr, fabs(ldr));
    sm->nl_peak_dr = fmax(sm->nl_peak_dr, fabs(r[LHQ_NLSIM_DR]));
    sm->peak_nl = fmax(sm->peak_nl, fabs(r[LHQ_NLSIM_DE + run->sj]));
    if (k / sc->plot->stride < sc->plot->npts)
        plot_sample(run, sc->plot, k, r, xk, lsurf, ldr);
    return 0;
}

/* Second pass: stops once both roll time constants are found. */
static int tau_sample(void *arg, int k, const double *r, const double *xk, const double *uk)
{
    (void)uk;
    lhq_rep_nlsum *sm = arg;
    const double t = r[LHQ_NLSIM_T];
    lhq_roll_acc_tau(&sm->n, k, t, sm->r->t_end, r[LHQ_NLSIM_X0 + LHQ_NL_P] - sm->r->x0[LHQ_NL_P]);
    lhq_roll_acc_tau(&sm->l, k, t, sm->r->t_end, xk[LHQ_X_P]);
    return sm->n.tau_done && sm->l.tau_done;
}

static void plot_free(nl_plot *pl)
{
    if (!pl)
        return;
    free(pl->t);
    for (int pnl = 0; pnl < 7; pnl++) {
        free(pl->y[pnl]);
        free(pl->y2[pnl]);
    }
    free(pl);
}

static nl_plot *plot_alloc(int nsteps)
{
    nl_plot *pl = calloc(1, sizeof *pl);
    if (!pl)
        return NULL;
    pl->stride = 1 + (nsteps - 1) / (NL_PLOT_MAX - 1);
    pl->npts = nsteps / pl->stride + 1;
    const size_t sz = sizeof(double) * (size_t)pl->npts;
    int ok = (pl->t = malloc(sz)) != NULL;
    for (int pnl = 0; pnl < 7; pnl++)
        ok = (pl->y[pnl] = malloc(sz)) && (pl->y2[pnl] = malloc(sz)) && ok;
    if (!ok) {
        plot_free(pl);
        return NULL;
    }
    return pl;
}

/* panels: phi, p, r, beta, alpha (deg, deg/s), the preset's surface, and delta_r */
static lhq_status plot_write(const lhq_rep_nlrun *r, const nl_plot *pl, const char *path,
                             lhq_error *e)
{
    static const char *const names[7] = {"phi", "p", "r", "beta", "alpha", "surface",
                                         "delta_r"};
    static const char *const units[7] = {"deg", "deg/s", "deg/s", "deg", "deg", "deg", "deg"};
    static const char *const snames[3] = {"delta_e", "delta_r", "delta_a"};
    const int npan = r->sj == LHQ_U_DR ? 6 : 7;
    const char *pn[7];
    for (int pnl = 0; pnl < 7; pnl++)
        pn[pnl] = pnl == 5 ? snames[r->sj] : names[pnl];
    char title[320];
    snprintf(title, sizeof title, "non-linear response, n = %g g, fcs %s, %s on %s", r->n,
             r->fname, r->preset, r->pt->model.u[r->ex.input].name);
    lhq_utf8_clip(title);
    return lhq_plot_strip_overlay(path, title, npan, pn, units, pl->npts, pl->t,
                                  (const double *const *)pl->y, (const double *const *)pl->y2,
                                  "non-linear", "linear model", e);
}

lhq_status lhq_rep_nl_summarize(const lhq_rep_nlrun *r, const char *path, lhq_rep_nlsum *sm,
                                lhq_error *e)
{
    memset(sm, 0, sizeof *sm);
    sm->r = r;
    lhq_roll_acc_init(&sm->n);
    lhq_roll_acc_init(&sm->l);
    nl_scan sc = {sm, plot_alloc(r->nsteps)};
    if (!sc.plot)
        return lhq_error_set(e, LHQ_ENOMEM, "out of memory");
    lhq_status s = nl_pass(r, scan_sample, &sc, &sm->st, e);
    if (!s && sm->over)
        s = lhq_error_set(e, LHQ_EVALUE, "nlsim: internal error: a surface exceeded its travel "
                          "in %d samples", sm->over);
    if (!s) {
        lhq_roll_acc_settle(&sm->n);
        lhq_roll_acc_settle(&sm->l);
        if (!(sm->n.tau_done && sm->l.tau_done))
            s = nl_pass(r, tau_sample, sm, NULL, e);
    }
    if (!s)
        s = plot_write(r, sc.plot, path, e);
    plot_free(sc.plot);
    return s;
}
