/* loadhq — linear time response (see include/loadhq/sim.h). */
#include "loadhq/sim.h"

#include <stdlib.h>

#include <math.h>
#include <string.h>

const double lhq_bank_angles[LHQ_N_BANK] = {30, 45, 50, 60, 90, 25};

double lhq_input_user_scale(const lhq_ss *ss, int j)
{
    /* the surface names are reserved for the surfaces (model/fcs_reader.c refuses them as
     * pilot inputs), the basic aircraft's inputs in rad (linear/linear_model.c) */
    if (j < 0 || j >= ss->nu || strcmp(ss->u[j].unit, "rad") != 0)
        return 1.0;
    const char *s = ss->u[j].name;
    return !strcmp(s, "delta_e") || !strcmp(s, "delta_r") || !strcmp(s, "delta_a") ? LHQ_DEG
                                                                                    : 1.0;
}

int lhq_exc_samples(double period, double T)
{
    return (int)floor(period / (2.0 * T) + 1e-9);
}

double lhq_exc_value(const lhq_excitation *x, double T, int k)
{
    switch (x->kind) {
    case LHQ_EXC_STEP:
        return x->magnitude;
    case LHQ_EXC_PULSE:
        return k < lhq_exc_samples(x->period, T) ? x->magnitude : 0.0;
    case LHQ_EXC_DOUBLET: {
        int ni = lhq_exc_samples(x->period, T);
        return k < ni ? x->magnitude : k < 2 * ni ? -x->magnitude : 0.0;
    }
    default:
        return 0.0;
    }
}

/* The input vector held over [kT, (k+1)T). */
static void sim_input(const lhq_sim_stepper *s, int k, double *u)
{
    const lhq_excitation *ex = s->ex;
    const int m = s->ss->nu;
    for (int j = 0; j < m; j++)
        u[j] = 0.0;
    if (ex->kind == LHQ_EXC_TABLE) {
        const double *row = ex->table + (size_t)(k < ex->ntable ? k : ex->ntable - 1) * m;
        memcpy(u, row, sizeof(double) * (size_t)m);
    } else if (ex->kind != LHQ_EXC_NONE) {
        u[ex->input] = lhq_exc_value(ex, s->dt, k);
    }
}

lhq_status lhq_sim_begin(lhq_sim_stepper *s, const lhq_ss *ss, const lhq_excitation *ex,
                         const double *x0, double dt, int nsteps, lhq_expm_work *w,
                         lhq_error *err)
{
    const int n = ss->nx, m = ss->nu;
    if (nsteps < 0 || nsteps > 10000000)
        return lhq_error_set(err, LHQ_EVALUE, "sim: %d steps", nsteps);
    if (ex->kind != LHQ_EXC_NONE && ex->kind != LHQ_EXC_TABLE && (ex->input < 0 || ex->input >= m))
        return lhq_error_set(err, LHQ_EINVAL, "sim: no input %d", ex->input);
    if ((ex->kind == LHQ_EXC_PULSE || ex->kind == LHQ_EXC_DOUBLET) &&
        lhq_exc_samples(ex->period, dt) < 1)
        return lhq_error_set(err, LHQ_EVALUE,
                             "sim: a %s of period %g s needs at least one sample of %g s at "
                             "each sign (period >= 2 dt)",
                             ex->kind == LHQ_EXC_PULSE ? "pulse" : "doublet", ex->period, dt);
    if (ex->kind == LHQ_EXC_TABLE && (!ex->table || ex->ntable < 1))
        return lhq_error_set(err, LHQ_EINVAL, "sim: empty input table");
    lhq_status st = lhq_zoh(ss, dt, s->phi, s->gam, w, err);
    if (st)
        return st;
    s->ss = ss;
    s->ex = ex;
    s->dt = dt;
    s->nsteps = nsteps;
    s->k = 0;
    for (int i = 0; i < n; i++)
        s->x[i] = x0 ? x0[i] : 0.0;
    if (ex->kind == LHQ_EXC_IMPULSE)
        for (int i = 0; i < n; i++)
            s->x[i] += LHQ_B(ss, i, ex->input) * ex->magnitude;
    sim_input(s, 0, s->u);
    return LHQ_OK;
}

void lhq_sim_outputs(const lhq_sim_stepper *s, const lhq_output *outs, int nout, double *y)
{
    const int n = s->ss->nx, m = s->ss->nu;
    for (int o = 0; o < nout; o++) {
        double v = 0.0;
        for (int j = 0; j < m; j++)
            v += outs[o].d[j] * s->u[j];
        for (int i = 0; i < n; i++)
            v += outs[o].c[i] * s->x[i];
        y[o] = v;
    }
}

lhq_status lhq_sim_step(lhq_sim_stepper *s, lhq_error *err)
{
    const int n = s->ss->nx, m = s->ss->nu;
    if (s->k >= s->nsteps)
        return lhq_error_set(err, LHQ_EINVAL, "sim: stepped past the last of %d steps",
                             s->nsteps);
    double xn[LHQ_MAX_X];
    for (int i = 0; i < n; i++) {
        double v = 0.0;
        for (int j = 0; j < m; j++)
            v += s->gam[i * m + j] * s->u[j];
        for (int j = 0; j < n; j++)
            v += s->phi[i * n + j] * s->x[j];
        xn[i] = v;
    }
    memcpy(s->x, xn, sizeof(double) * (size_t)n);
    s->k++;
    for (int i = 0; i < n; i++)
        if (!isfinite(s->x[i]))
            return lhq_error_set(err, LHQ_EVALUE, "sim: the response overflows at t = %g s",
                                 s->k * s->dt);
    sim_input(s, s->k, s->u);
    return LHQ_OK;
}

lhq_status lhq_sim_run(const lhq_ss *ss, const lhq_excitation *ex, const double *x0, double dt,
                       int nsteps, const lhq_output *outs, int nout, double *xs, double *ys,
                       lhq_expm_work *w, lhq_error *err)
{
    const int n = ss->nx;
    lhq_sim_stepper sv, *s = &sv;
    lhq_status st = lhq_sim_begin(s, ss, ex, x0, dt, nsteps, w, err);
    for (int k = 0; st == LHQ_OK && k <= nsteps; k++) {
        if (xs)
            memcpy(xs + (size_t)k * n, s->x, sizeof(double) * (size_t)n);
        if (ys)
            lhq_sim_outputs(s, outs, nout, ys + (size_t)k * nout);
        if (k < nsteps)
            st = lhq_sim_step(s, err);
    }
    return st;
}

lhq_status lhq_mode_ic(const lhq_ss *ss, const lhq_modal *modal, lhq_mode_kind kind, int state,
                       double value, double *x0, lhq_error *err)
{
    if (state < 0 || state >= ss->nx || !isfinite(value))
        return lhq_error_set(err, LHQ_EINVAL, "mode initial condition: bad state %d or value %g",
                             state, value);
    const lhq_mode *md = lhq_modes_find(modal, kind);
    if (!md)
        return lhq_error_set(err, LHQ_EVALUE, "the model has no %s mode", lhq_mode_name(kind));
    lhq_eigvec ev;
    lhq_status st = lhq_eigvec_of(ss, modal, md, &ev, err);
    if (st)
        return st;
    double ar = ev.re[state], ai = ev.im[state], d = ar * ar + ai * ai, big = 0.0;
    for (int i = 0; i < ss->nx; i++)
        big = fmax(big, hypot(ev.re[i], ev.im[i]));
    if (!(d > 1e-20 * big * big))
        return lhq_error_set(err, LHQ_EVALUE, "the %s mode does not move %s",
                             lhq_mode_name(kind), ss->x[state].name);
    for (int i = 0; i < ss->nx; i++) /* Re(v_i / v_state) */
        x0[i] += (ev.re[i] * ar + ev.im[i] * ai) / d * value;
    return LHQ_OK;
}

void lhq_roll_metrics(const double *phi, const double *p, size_t stride, int ns, double dt,
                      double phi0, double p0, double t_bank[LHQ_N_BANK], double *p_ratio)
{
#define PHI(k) (phi[(size_t)(k) * stride] - phi0)
#define PR(k) (p[(size_t)(k) * stride] - p0)
    for (int a = 0; a < LHQ_N_BANK; a++) {
        t_bank[a] = NAN;
        double target = lhq_bank_angles[a] * LHQ_DEG;
        for (int k = 1; k <= ns; k++) {
            double f0 = fabs(PHI(k - 1)), f1 = fabs(PHI(k));
            if (f1 >= target && f0 < target) {
                t_bank[a] = dt * (k - 1 + (target - f0) / (f1 - f0));
                break;
            }
        }
    }
    /* roll-rate oscillation: sign of the response, first peak, first minimum after it */
    double sgn = 0.0;
    for (int k = 0; k <= ns && sgn == 0.0; k++)
        if (fabs(PR(k)) > 1e-12)
            sgn = PR(k) > 0 ? 1.0 : -1.0;
    *p_ratio = NAN;
    if (sgn != 0.0) {
        int peak = -1;
        for (int k = 1; k < ns && peak < 0; k++) {
            double a = sgn * PR(k - 1), b = sgn * PR(k), c = sgn * PR(k + 1);
            if (b >= a && b > c)
                peak = k;
        }
        if (peak < 0) {
            *p_ratio = 1.0; /* monotonic: a first-order roll response */
        } else {
            double pk = sgn * PR(peak), mn = pk;
            for (int k = peak + 1; k < ns; k++) {
                double b = sgn * PR(k), c = sgn * PR(k + 1);
                if (b < mn)
                    mn = b;
                if (c > b) /* the first minimum */
                    break;
            }
            *p_ratio = mn / pk;
        }
    }
#undef PHI
#undef PR
}

lhq_status lhq_roll_step(const lhq_ss *ss, int input, double magnitude, double dt,
                         double duration, double t_bank[LHQ_N_BANK], double *p_ratio, lhq_expm_work *w,
                         lhq_error *err)
{
    const int n = ss->nx, ns = (int)floor(duration / dt + 1e-9);
    if (ss->n_aircraft < LHQ_NX_AIRCRAFT || ns < 2)
        return lhq_error_set(err, LHQ_EINVAL, "roll step: needs the aircraft states and 2 steps");
    double *xs = malloc(sizeof(double) * (size_t)(ns + 1) * (size_t)n);
    if (!xs)
        return lhq_error_set(err, LHQ_ENOMEM, "roll step: out of memory");
    lhq_excitation ex = {LHQ_EXC_STEP, input, magnitude, 0.0, NULL, 0};
    lhq_status st = lhq_sim_run(ss, &ex, NULL, dt, ns, NULL, 0, xs, NULL, w, err);
    if (st) {
        free(xs);
        return st;
    }
    lhq_roll_metrics(xs + LHQ_X_PHI, xs + LHQ_X_P, (size_t)n, ns, dt, 0.0, 0.0, t_bank, p_ratio);
    free(xs);
    return LHQ_OK;
}
