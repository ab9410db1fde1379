/* loadhq — the flight control system in the non-linear loop (see
 * include/loadhq/nlfcs.h). */
#include "loadhq/nlfcs.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { NX = LHQ_NX_AIRCRAFT, NU = LHQ_NU_AIRCRAFT };

#define MW(w, i, j) ((w)->Mw[(i) * LHQ_FCS_MAXW + (j)])
#define MM(w, i, j) ((w)->M[(i) * (w)->ncol + (j)])
#define FF(w, i, j) ((w)->F[(i) * (w)->ncol + (j)])
#define FW(w, i, j) ((w)->Fw[(i) * LHQ_FCS_MAXW + (j)])

int lhq_nlfcs_mode_equal(const lhq_nlfcs_mode *a, const lhq_nlfcs_mode *b)
{
    return a->opened == b->opened && memcmp(a->s, b->s, sizeof a->s) == 0;
}

lhq_status lhq_nlfcs_init(const lhq_nl_model *m, const lhq_nltrim *t, int config, lhq_nlfcs *c,
                          lhq_error *err)
{
    const lhq_aircraft *ac = m->ac;
    const lhq_fcs *f = &ac->fcs;
    memset(c, 0, sizeof *c);
    c->ac = ac;
    c->model = *m;
    c->model.alpha_ref = t->alpha;
    c->config = config;
    if (!f->present || config < 0 || config >= f->nconfigs)
        return lhq_error_set(err, LHQ_EINVAL, "%s: flight_control: no configuration %d",
                             ac->source, config);
    lhq_status st = lhq_nltrim_as_trim(ac, t, m->tables, &c->trim, err);
    if (st)
        return st;
    const unsigned on = f->configs[config].switches;
    for (int i = 0; i < f->nswitches; i++)
        if (f->open_while[i].active && (on & (1u << i))) {
            if (c->ncond >= 2)
                return lhq_error_set(err, LHQ_EINVAL, "%s: flight_control: at most 2 switches "
                                     "with open_while in one configuration", ac->source);
            c->condsw[c->ncond++] = (unsigned)i;
        }
    c->nvar = 1 << c->ncond;
    for (int v = 0; v < c->nvar; v++) {
        unsigned mask = on;
        for (int k = 0; k < c->ncond; k++)
            if (v & (1 << k))
                mask &= ~(1u << c->condsw[k]);
        c->varmask[v] = mask;
        if ((st = lhq_fcs_network(ac, &c->trim, mask, &c->net[v], c->surf, err)))
            return st;
    }
    c->nxi = c->net[0].nxi;
    c->nu = c->net[0].nu;
    c->nw = c->net[0].nw;
    lhq_nltrim_state(ac, t, c->x_e);
    c->u_e[LHQ_U_DE] = t->u.de;
    c->u_e[LHQ_U_DR] = t->u.dr;
    c->u_e[LHQ_U_DA] = t->u.da;
    c->thrust = t->u.thrust;
    lhq_nl_eval e;
    lhq_nl_controls u0 = t->u;
    if ((st = lhq_nl_derivs(&c->model, c->x_e, &u0, &e, err)))
        return st;
    c->a_y_e = e.a_y;
    c->a_z_e = e.a_z;
    return LHQ_OK;
}

/* Dual-gradient spring force of a spring_lag block in a region. */
static double spring_force(const lhq_fcs_block *b, double y, int region)
{
    if (region == 0)
        return b->k1 * y;
    double sg = region > 0 ? 1.0 : -1.0;
    return b->k2 * y + sg * b->breakout * (b->k1 - b->k2);
}

lhq_status lhq_nlfcs_derivs(const lhq_nlfcs *c, const double *y, const double *u,
                            const lhq_nlfcs_mode *frozen, double *ydot, lhq_nlfcs_mode *mode,
                            double applied[NU], lhq_nl_eval *ev, lhq_error *err)
{
    const lhq_aircraft *ac = c->ac;
    const lhq_fcs *f = &ac->fcs;
    const int nxi = c->nxi, nu = c->nu, nw = c->nw, nb = f->nblocks;
    const int brow0 = LHQ_FCSW_SENSORS + f->nsensors;

    /* the network variant: open_while switches by the pilot inputs */
    int var = 0;
    for (int k = 0; k < c->ncond; k++) {
        const lhq_fcs_open_while *o = &f->open_while[c->condsw[k]];
        if (fabs(o->gain * u[o->input]) > o->above)
            var |= 1 << k;
    }
    const lhq_fcs_work *w = &c->net[var];

    /* the aircraft, affine in the surfaces: g0 at the trim surfaces, G per unit */
    lhq_status st;
    lhq_nl_eval e0, ej;
    lhq_nl_controls uc = {c->u_e[0], c->u_e[1], c->u_e[2], c->thrust};
    if ((st = lhq_nl_derivs(&c->model, y, &uc, &e0, err)))
        return st;
    double g0[NX + 2], G[NX + 2][NU];
    for (int i = 0; i < NX; i++)
        g0[i] = e0.xdot[i];
    g0[NX] = e0.a_z - c->a_z_e;
    g0[NX + 1] = e0.a_y - c->a_y_e;
    const double h = 0.01; /* rad; exact for an affine map */
    for (int j = 0; j < NU; j++) {
        lhq_nl_controls uj = uc;
        double *d = j == 0 ? &uj.de : j == 1 ? &uj.dr : &uj.da;
        *d += h;
        if ((st = lhq_nl_derivs(&c->model, y, &uj, &ej, err)))
            return st;
        for (int i = 0; i < NX; i++)
            G[i][j] = (ej.xdot[i] - e0.xdot[i]) / h;
        G[NX][j] = (ej.a_z - e0.a_z) / h;
        G[NX + 1][j] = (ej.a_y - e0.a_y) / h;
    }

    /* signal columns [dx xi u] */
    double col[LHQ_FCS_MAXCOL];
    for (int i = 0; i < NX; i++)
        col[i] = y[i] - c->x_e[i];
    for (int i = 0; i < nxi; i++)
        col[NX + i] = y[LHQ_NL_NX + i];
    for (int i = 0; i < nu; i++)
        col[NX + nxi + i] = u[i];

    /* sensors: the full omega x (omega x r), less its trim value */
    const double om[3] = {y[LHQ_NL_P], y[LHQ_NL_Q], y[LHQ_NL_R]};
    const double oe[3] = {c->x_e[LHQ_NL_P], c->x_e[LHQ_NL_Q], c->x_e[LHQ_NL_R]};
    static const int wst[3] = {LHQ_X_P, LHQ_X_Q, LHQ_X_R};

    lhq_nlfcs_mode md;
    memset(&md, 0, sizeof md);
    md.opened = (unsigned char)var;
    if (frozen)
        memcpy(md.s, frozen->s, sizeof md.s);
    /* springs: the region is the state's */
    for (int b = 0; b < nb; b++) {
        const lhq_fcs_block *bl = &f->blocks[b];
        if (bl->spring && !frozen) {
            double v = y[LHQ_NL_NX + w->xi0[b]];
            md.s[b] = fabs(v) <= bl->breakout ? 0 : (v > 0 ? 1 : -1);
        }
    }

    double W[LHQ_FCS_MAXW];
    double Aw[LHQ_FCS_MAXW * LHQ_FCS_MAXW];
    lapack_int ipiv[LHQ_FCS_MAXW];
    int settled = 0;
    for (int iter = 0; iter < 4 * LHQ_NLFCS_NELEM && !settled; iter++) {
        memset(Aw, 0, sizeof(double) * (size_t)nw * (size_t)nw);
#define AW(i, j) Aw[(j) * nw + (i)]
        for (int i = 0; i < nw; i++)
            AW(i, i) = 1.0;
        /* aircraft rows */
        for (int i = 0; i < NX + 2; i++) {
            W[i] = g0[i];
            for (int j = 0; j < NU; j++) {
                if (c->surf[j] < 0)
                    continue;
                int sj = md.s[nb + j];
                if (sj == 0)
                    AW(i, c->surf[j]) -= G[i][j];
                else
                    W[i] += G[i][j] * ((sj < 0 ? ac->limits.lo[j] : ac->limits.hi[j]) -
                                       c->u_e[j]);
            }
        }
        /* sensors */
        for (int s = 0; s < f->nsensors; s++) {
            const lhq_fcs_sensor *se = &f->sensors[s];
            const int row = LHQ_FCSW_SENSORS + s, k = se->kind == LHQ_SENSOR_AY ? 1 : 2;
            const double *r = se->r;
            double cr[3][3] = {{0, r[2], -r[1]}, {-r[2], 0, r[0]}, {r[1], -r[0], 0}};
            AW(row, k == 1 ? LHQ_FCSW_AY : LHQ_FCSW_AZ) -= 1.0;
            for (int mm = 0; mm < 3; mm++)
                AW(row, LHQ_FCSW_RATES + wst[mm]) -= cr[k][mm];
            double wr = om[0] * r[0] + om[1] * r[1] + om[2] * r[2];
            double er = oe[0] * r[0] + oe[1] * r[1] + oe[2] * r[2];
            /* [omega x (omega x r)]_k = omega_k (omega . r) - r_k |omega|^2 */
            double now = om[k] * wr - r[k] * (om[0] * om[0] + om[1] * om[1] + om[2] * om[2]);
            double tr = oe[k] * er - r[k] * (oe[0] * oe[0] + oe[1] * oe[1] + oe[2] * oe[2]);
            W[row] = now - tr;
        }
        /* blocks */
        for (int b = 0; b < nb; b++) {
            const int row = brow0 + b;
            const lhq_fcs_block *bl = &f->blocks[b];
            if (bl->has_limits && md.s[b] != 0) {
                W[row] = md.s[b] < 0 ? bl->lo : bl->hi;
                continue;
            }
            double v = 0.0;
            for (int k = 0; k < w->ncol; k++)
                v += MM(w, row, k) * col[k];
            W[row] = v;
            for (int k = 0; k < nw; k++)
                if (MW(w, row, k) != 0.0)
                    AW(row, k) -= MW(w, row, k);
        }
#undef AW
        lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, nw, 1, Aw, nw, ipiv, W, nw);
        if (info != 0)
            return lhq_error_set(err, LHQ_ESINGULAR, "%s: flight_control: the non-linear loop "
                                 "is singular in this mode (LAPACK dgesv info %d)", ac->source,
                                 (int)info);
        if (frozen)
            break;
        /* the active set: limits entered, limits left */
        int changed = 0;
        for (int b = 0; b < nb; b++) {
            const lhq_fcs_block *bl = &f->blocks[b];
            if (!bl->has_limits)
                continue;
            const int row = brow0 + b;
            double arg = 0.0; /* the sum before its limiter */
            for (int k = 0; k < w->ncol; k++)
                arg += MM(w, row, k) * col[k];
            for (int k = 0; k < nw; k++)
                arg += MW(w, row, k) * W[k];
            int want = arg < bl->lo ? -1 : arg > bl->hi ? 1 : 0;
            if (want != md.s[b]) {
                md.s[b] = (signed char)want;
                changed = 1;
            }
        }
        for (int j = 0; j < NU; j++) {
            if (c->surf[j] < 0 || !ac->limits.has[j])
                continue;
            double cmd = c->u_e[j] + W[c->surf[j]];
            int want = cmd < ac->limits.lo[j] ? -1 : cmd > ac->limits.hi[j] ? 1 : 0;
            if (want != md.s[nb + j]) {
                md.s[nb + j] = (signed char)want;
                changed = 1;
            }
        }
        settled = !changed;
    }
    if (!frozen && !settled)
        return lhq_error_set(err, LHQ_ENOCONV, "%s: flight_control: the limits of the non-linear "
                             "loop do not settle (an active-set cycle)", ac->source);
    if (mode)
        *mode = md;

    /* surfaces applied */
    double dp[NU];
    for (int j = 0; j < NU; j++) {
        int sj = md.s[nb + j];
        dp[j] = c->surf[j] < 0 ? 0.0
                : sj == 0 ? W[c->surf[j]]
                : (sj < 0 ? ac->limits.lo[j] : ac->limits.hi[j]) - c->u_e[j];
        applied[j] = c->u_e[j] + dp[j];
    }
    /* aircraft derivative: affine in the surfaces */
    for (int i = 0; i < LHQ_NL_NX; i++) {
        double v = e0.xdot[i];
        if (i < NX)
            for (int j = 0; j < NU; j++)
                v += G[i][j] * dp[j];
        ydot[i] = v;
    }
    if (ev) {
        *ev = e0;
        for (int i = 0; i < NX; i++)
            ev->xdot[i] = ydot[i];
        ev->a_z = e0.a_z;
        ev->a_y = e0.a_y;
        for (int j = 0; j < NU; j++) {
            ev->a_z += G[NX][j] * dp[j];
            ev->a_y += G[NX + 1][j] * dp[j];
        }
        ev->n_z = ac->g > 0 ? -ev->a_z / ac->g : NAN;
    }
    /* control-system states: F [dx xi u] + Fw W, springs with their own force */
    for (int i = 0; i < nxi; i++) {
        double v = 0.0;
        for (int k = 0; k < w->ncol; k++)
            v += FF(w, i, k) * col[k];
        for (int k = 0; k < nw; k++)
            if (FW(w, i, k) != 0.0)
                v += FW(w, i, k) * W[k];
        ydot[LHQ_NL_NX + i] = v;
    }
    for (int b = 0; b < nb; b++) {
        const lhq_fcs_block *bl = &f->blocks[b];
        if (!bl->spring || w->xi0[b] < 0)
            continue;
        double yb = y[LHQ_NL_NX + w->xi0[b]];
        ydot[LHQ_NL_NX + w->xi0[b]] += bl->k * (bl->k1 * yb - spring_force(bl, yb, md.s[b]));
    }
    for (int i = 0; i < LHQ_NL_NX + nxi; i++)
        if (!isfinite(ydot[i]))
            return lhq_error_set(err, LHQ_EVALUE, "%s: non-linear loop: a state derivative is "
                                 "not finite", ac->source);
    return LHQ_OK;
}
