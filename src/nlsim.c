/* loadhq — non-linear time response (see include/loadhq/nlsim.h). */
#include "loadhq/nlsim.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

const char *lhq_nlsim_column(int col)
{
    static const char *const extra[] = {"n_z_g", "a_y_ft_s2", "delta_e_rad", "delta_r_rad",
                                        "delta_a_rad"};
    if (col == LHQ_NLSIM_T)
        return "t_s";
    if (col >= LHQ_NLSIM_X0 && col < LHQ_NLSIM_X0 + LHQ_NL_NX)
        return lhq_nl_state_name(col - LHQ_NLSIM_X0);
    if (col >= LHQ_NLSIM_NZ && col < LHQ_NLSIM_NCOL)
        return extra[col - LHQ_NLSIM_NZ];
    return "?";
}

typedef struct {
    const lhq_nl_model *m;
    lhq_nl_controls u;
    long nev;
    lhq_status st;
    lhq_error err;
} ode_ctx;

static int rhs(double t, const double y[], double f[], void *params)
{
    (void)t;
    ode_ctx *c = params;
    lhq_nl_eval e;
    c->nev++;
    c->st = lhq_nl_derivs(c->m, y, &c->u, &e, &c->err);
    if (c->st)
        return GSL_EBADFUNC;
    memcpy(f, e.xdot, sizeof e.xdot);
    return GSL_SUCCESS;
}

/* Controls over sample k: trim plus the excitation, saturated. */
static lhq_nl_controls controls_at(const lhq_nlsim_spec *s, int k, int *saturated)
{
    lhq_nl_controls u = s->u0;
    if (s->exc && s->exc->kind != LHQ_EXC_NONE &&
        !(s->release_at > 0.0 && k * s->dt >= s->release_at - 1e-9 * s->dt)) {
        double v = lhq_exc_value(s->exc, s->dt, k);
        if (s->exc->kind == LHQ_EXC_TABLE) {
            /* a table row holds every input */
            if (s->exc->table && k < s->exc->ntable) {
                u.de += s->exc->table[3 * k + 0];
                u.dr += s->exc->table[3 * k + 1];
                u.da += s->exc->table[3 * k + 2];
            }
        } else if (s->exc->input == 0) {
            u.de += v;
        } else if (s->exc->input == 1) {
            u.dr += v;
        } else {
            u.da += v;
        }
    }
    const lhq_aircraft *ac = s->model.ac;
    double *d[3] = {&u.de, &u.dr, &u.da};
    *saturated = 0;
    for (int i = 0; i < 3; i++)
        if (ac->limits.has[i]) {
            if (*d[i] < ac->limits.lo[i]) {
                *d[i] = ac->limits.lo[i];
                *saturated = 1;
            } else if (*d[i] > ac->limits.hi[i]) {
                *d[i] = ac->limits.hi[i];
                *saturated = 1;
            }
        }
    return u;
}

static void write_row(const lhq_nl_model *m, double t, const double *x, const lhq_nl_controls *u,
                      double *row)
{
    lhq_nl_eval e;
    lhq_error scratch;
    row[LHQ_NLSIM_T] = t;
    memcpy(row + LHQ_NLSIM_X0, x, sizeof(double) * LHQ_NL_NX);
    if (lhq_nl_derivs(m, x, u, &e, &scratch) == LHQ_OK) {
        row[LHQ_NLSIM_NZ] = e.n_z;
        row[LHQ_NLSIM_AY] = e.a_y;
    } else {
        row[LHQ_NLSIM_NZ] = row[LHQ_NLSIM_AY] = NAN;
    }
    row[LHQ_NLSIM_DE] = u->de;
    row[LHQ_NLSIM_DR] = u->dr;
    row[LHQ_NLSIM_DA] = u->da;
}

lhq_status lhq_nlsim_run(const lhq_nlsim_spec *s, const double x0[LHQ_NL_NX], double *out,
                         lhq_nlsim_stats *stats, lhq_error *err)
{
    const lhq_aircraft *ac = s->model.ac;
    if (!(s->dt > 0.0) || s->nsteps < 1)
        return lhq_error_set(err, LHQ_EINVAL, "nlsim: the step (%g s) and the number of steps "
                             "(%d) must be positive", s->dt, s->nsteps);
    if (s->exc && s->exc->kind == LHQ_EXC_IMPULSE)
        return lhq_error_set(err, LHQ_EINVAL, "nlsim: an impulse input has no meaning for the "
                             "non-linear model; use a pulse of one step");
    ode_ctx c;
    memset(&c, 0, sizeof c);
    c.m = &s->model;
    gsl_odeiv2_system sys = {rhs, NULL, LHQ_NL_NX, &c};
    double er = s->eps_rel > 0.0 ? s->eps_rel : 1e-10, ea = s->eps_abs > 0.0 ? s->eps_abs : 1e-12;
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd,
                                                         s->dt / 10.0, ea, er);
    if (!d)
        return lhq_error_set(err, LHQ_ENOMEM, "nlsim: cannot allocate the GSL integrator");
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    double y[LHQ_NL_NX], t = 0.0;
    memcpy(y, x0, sizeof y);
    lhq_nlsim_stats st = {0, y[LHQ_NL_ALPHA], y[LHQ_NL_ALPHA], 0};
    lhq_status rc = LHQ_OK;
    lhq_nl_controls uprev = {NAN, NAN, NAN, NAN};
    for (int k = 0; k <= s->nsteps; k++) {
        int sat;
        lhq_nl_controls u = controls_at(s, k, &sat);
        st.saturated_samples += sat;
        write_row(&s->model, k * s->dt, y, &u, out + (size_t)k * LHQ_NLSIM_NCOL);
        st.alpha_min = fmin(st.alpha_min, y[LHQ_NL_ALPHA]);
        st.alpha_max = fmax(st.alpha_max, y[LHQ_NL_ALPHA]);
        if (k == s->nsteps)
            break;
        if (memcmp(&u, &uprev, sizeof u) != 0) {
            gsl_odeiv2_driver_reset(d); /* an input discontinuity: restart here */
            uprev = u;
        }
        c.u = u;
        double t1 = (k + 1) * s->dt;
        int gs = gsl_odeiv2_driver_apply(d, &t, t1, y);
        if (gs != GSL_SUCCESS) {
            if (c.st)
                rc = lhq_error_set(err, c.st, "%s (nlsim at t = %.4g s)", c.err.msg, t);
            else
                rc = lhq_error_set(err, LHQ_ENOCONV, "%s: nlsim: the integrator failed at t = "
                                   "%.4g s (%s)", ac->source, t, gsl_strerror(gs));
            break;
        }
    }
    gsl_set_error_handler(old);
    gsl_odeiv2_driver_free(d);
    st.evaluations = c.nev;
    if (stats)
        *stats = st;
    return rc;
}
