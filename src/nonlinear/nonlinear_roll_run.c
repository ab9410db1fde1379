/* loadhq — a non-linear step roll beside the linear prediction
 * (include/loadhq/nlroll.h): the passes `loadhq nlsim` and the report's
 * step rolls both fly. */
#include "loadhq/nlroll.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lhq_nlroll_init(lhq_nlroll_run *r, const lhq_aircraft *ac, lhq_tables_mode tm,
                     const lhq_nltrim *t, const lhq_point *pt, const lhq_nlfcs *fc,
                     lhq_expm_work *w, const lhq_excitation *ex, int sj, double dt,
                     double duration, double release_at)
{
    memset(r, 0, sizeof *r);
    const int nsteps = (int)floor(duration / dt + 0.5);
    r->ac = ac;
    r->pt = pt;
    r->ex = *ex;
    r->w = w;
    r->dt = dt;
    r->release_at = release_at;
    r->t_end = release_at > 0 ? release_at : duration;
    r->trim_u[0] = t->u.de;
    r->trim_u[1] = t->u.dr;
    r->trim_u[2] = t->u.da;
    r->nsteps = nsteps;
    r->nu = pt->model.nu;
    r->basic = fc == NULL;
    r->sj = sj;
    r->s.model = (lhq_nl_model){ac, tm, t->alpha, 0, 0};
    r->s.u0 = t->u;
    r->s.input = lhq_nlroll_input;
    r->s.input_ctx = r;
    r->s.dt = dt;
    r->s.nsteps = nsteps;
    r->s.fcs = fc;
    lhq_nltrim_state(ac, t, r->x0);
}

void lhq_nlroll_input(void *arg, int k, double *u)
{
    const lhq_nlroll_run *r = arg;
    const lhq_aircraft *ac = r->ac;
    /* the input ends at release_at (an abrupt roll termination) */
    double v = (r->release_at > 0 && k * r->dt >= r->release_at - 1e-9 * r->dt)
                   ? 0.0 : lhq_exc_value(&r->ex, r->dt, k);
    for (int j = 0; j < r->nu; j++) {
        double uj = j == r->ex.input ? v : 0.0;
        if (r->basic && ac->limits.has[j])
            uj = fmin(fmax(r->trim_u[j] + uj, ac->limits.lo[j]), ac->limits.hi[j]) - r->trim_u[j];
        u[j] = uj;
    }
}

typedef struct {
    const lhq_nlroll_run *r;
    lhq_nlroll_sample_fn fn;
    void *arg;
    lhq_sim_stepper ls;
    double urow[LHQ_MAX_U];   /* the linear model's one-row input table, refilled */
    lhq_excitation lex;
    lhq_status lst;
    lhq_error lerr;
} pass_ctx;

static int pass_row(void *ctx, int k, const double *row)
{
    pass_ctx *c = ctx;
    if (c->lst) /* the linear model failed: a non-linear error still comes first */
        return 0;
    if (c->fn(c->arg, k, row, c->ls.x, c->ls.u))
        return 1;
    if (k < c->r->nsteps) {
        lhq_nlroll_input((void *)c->r, k + 1, c->urow);
        c->lst = lhq_sim_step(&c->ls, &c->lerr);
    }
    return 0;
}

lhq_status lhq_nlroll_pass(const lhq_nlroll_run *r, lhq_nlroll_sample_fn fn, void *arg,
                           lhq_nlsim_stats *st, lhq_error *e)
{
    pass_ctx *c = malloc(sizeof *c);
    if (!c)
        return lhq_error_set(e, LHQ_ENOMEM, "nlsim: out of memory");
    c->r = r;
    c->fn = fn;
    c->arg = arg;
    lhq_nlroll_input((void *)r, 0, c->urow);
    c->lex = (lhq_excitation){LHQ_EXC_TABLE, 0, 0.0, 0.0, c->urow, 1};
    c->lst = lhq_sim_begin(&c->ls, &r->pt->model, &c->lex, NULL, r->dt, r->nsteps, r->w,
                           &c->lerr);
    lhq_status s = lhq_nlsim_each(&r->s, r->x0, pass_row, c, st, e);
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

void lhq_nlroll_curves_free(lhq_nlroll_curves *pl)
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

lhq_nlroll_curves *lhq_nlroll_curves_alloc(int nsteps)
{
    lhq_nlroll_curves *pl = calloc(1, sizeof *pl);
    if (!pl)
        return NULL;
    pl->stride = 1 + (nsteps - 1) / (LHQ_NLROLL_PLOT_MAX - 1);
    pl->npts = nsteps / pl->stride + 1;
    const size_t sz = sizeof(double) * (size_t)pl->npts;
    int ok = (pl->t = malloc(sz)) != NULL;
    for (int pnl = 0; pnl < 7; pnl++)
        ok = (pl->y[pnl] = malloc(sz)) && (pl->y2[pnl] = malloc(sz)) && ok;
    if (!ok) {
        lhq_nlroll_curves_free(pl);
        return NULL;
    }
    return pl;
}

typedef struct {
    lhq_nlroll_summary *sm;
    lhq_nlroll_curves *cv;    /* NULL: no figure */
} scan_ctx;

static void curve_sample(const lhq_nlroll_run *run, lhq_nlroll_curves *pl, int k,
                         const double *r, const double *xk, double lsurf, double ldr)
{
    static const int cols[5] = {LHQ_NL_PHI, LHQ_NL_P, LHQ_NL_R, LHQ_NL_BETA, LHQ_NL_ALPHA};
    static const int lcols[5] = {LHQ_X_PHI, LHQ_X_P, LHQ_X_R, LHQ_X_BETA, LHQ_X_ALPHA};
    if (k % pl->stride)
        return;
    const int i = k / pl->stride;
    const lhq_trim *lt = &run->pt->trim;
    const double ltrim[5] = {lt->phi, lt->p, lt->r, lt->beta, lt->alpha};
    pl->t[i] = r[LHQ_NLSIM_T];
    for (int pnl = 0; pnl < 5; pnl++) {
        pl->y[pnl][i] = r[LHQ_NLSIM_X0 + cols[pnl]] / LHQ_DEG;
        pl->y2[pnl][i] = (ltrim[pnl] + xk[lcols[pnl]]) / LHQ_DEG;
    }
    pl->y[5][i] = r[LHQ_NLSIM_DE + run->sj] / LHQ_DEG;
    pl->y2[5][i] = lsurf / LHQ_DEG;
    pl->y[6][i] = r[LHQ_NLSIM_DR] / LHQ_DEG;
    pl->y2[6][i] = ldr / LHQ_DEG;
}

/* First pass: peaks, times to bank, surfaces at their limits, the curves. */
static int scan_sample(void *arg, int k, const double *r, const double *xk, const double *uk)
{
    scan_ctx *sc = arg;
    lhq_nlroll_summary *sm = sc->sm;
    const lhq_nlroll_run *run = sm->r;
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
    if (sc->cv)
        curve_sample(run, sc->cv, k, r, xk, lsurf, ldr);
    return 0;
}

/* Second pass: stops once both roll time constants are found. */
static int tau_sample(void *arg, int k, const double *r, const double *xk, const double *uk)
{
    (void)uk;
    lhq_nlroll_summary *sm = arg;
    const double t = r[LHQ_NLSIM_T];
    lhq_roll_acc_tau(&sm->n, k, t, sm->r->t_end, r[LHQ_NLSIM_X0 + LHQ_NL_P] - sm->r->x0[LHQ_NL_P]);
    lhq_roll_acc_tau(&sm->l, k, t, sm->r->t_end, xk[LHQ_X_P]);
    return sm->n.tau_done && sm->l.tau_done;
}

lhq_status lhq_nlroll_summarize(const lhq_nlroll_run *r, int need_tau, lhq_nlroll_curves *cv,
                                lhq_nlroll_summary *sm, lhq_error *e)
{
    memset(sm, 0, sizeof *sm);
    sm->r = r;
    lhq_roll_acc_init(&sm->n);
    lhq_roll_acc_init(&sm->l);
    scan_ctx sc = {sm, cv};
    lhq_status s = lhq_nlroll_pass(r, scan_sample, &sc, &sm->st, e);
    if (!s && sm->over)
        s = lhq_error_set(e, LHQ_EVALUE, "nlsim: internal error: a surface exceeded its travel "
                          "in %d samples", sm->over);
    if (!s) {
        lhq_roll_acc_settle(&sm->n);
        lhq_roll_acc_settle(&sm->l);
        if (need_tau && !(sm->n.tau_done && sm->l.tau_done))
            s = lhq_nlroll_pass(r, tau_sample, sm, NULL, e);
    }
    return s;
}
