/* loadhq — coupled body-axis linear model (see include/loadhq/linmodel.h).
 *
 * The linearized equations B78 and B82-B88 are written as
 *     E xdot = F x + G u
 * (E couples Vdot, alphadot, betadot in the force equations, alphadot into
 * the pitching moment through M_alphadot, and pdot/rdot through Ixz) and
 * solved for A = E^-1 F, B = E^-1 G with LAPACK.  This is algebraically the
 * elimination of eqs B94-B117 that the program carries out by hand (lines
 * 2700-4260), without its intermediate groupings.
 */
#include "loadhq/linmodel.h"
#include "loadhq/aero.h"
#include "loadhq/augment.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static void set_signal(lhq_signal *s, const char *name, const char *unit)
{
    snprintf(s->name, sizeof s->name, "%s", name);
    snprintf(s->unit, sizeof s->unit, "%s", unit);
}

enum { NX = LHQ_NX_AIRCRAFT, NU = LHQ_NU_AIRCRAFT };

/* Dimensional derivatives at a trim (program lines 1150-1930). */
typedef struct {
    double Le, De, LV, DV, MV, La, Da, Ma, Lad, Mad, Lq, Mq, Lde, Dde, Mde;
    double XV, Xa, Xde, ZV, Za, Zde;
    double Yb, Ydr, Yda, Yp, Yr, Lb, Lp, Lr, Ldr, Lda, Nb, Np, Nr, Ndr, Nda;
    double YV, LlV, NV;   /* lateral speed derivatives (zero under riemer1984:partials) */
} dimderiv;

/* exact = 0: the derivatives of eqs B78-B86 as printed (riemer1984:partials) */
static void dimensional(const lhq_aircraft *ac, const lhq_trim *t, int exact, dimderiv *d)
{
    const double *c = t->coeffs.c;
    const double V = ac->V, qS = ac->qbar * ac->S;
    const double cb = ac->cbar, b = ac->b;
    const double al = t->alpha, ca = cos(al), sa = sin(al);

    /* longitudinal (lines 1440-1700) */
    const double CL = t->CL_e, CD = t->CD_e; /* L = n W (eq D19); CD see aero.h */
    d->Le = qS * CL;
    d->De = qS * CD;
    d->LV = qS / V * (2.0 * CL + c[LHQ_CL_V]);
    d->DV = qS / V * (2.0 * CD + c[LHQ_CD_V]);
    d->MV = qS * cb / V * c[LHQ_CM_V]; /* the seed: Cm_e = 0 at trim (exact terms below) */
    d->La = qS * c[LHQ_CL_ALPHA];
    d->Da = qS * c[LHQ_CD_ALPHA];
    d->Ma = qS * cb * c[LHQ_CM_ALPHA];
    d->Lad = qS * cb / (2.0 * V) * c[LHQ_CL_ALPHADOT];
    d->Mad = qS * cb * cb / (2.0 * V) * c[LHQ_CM_ALPHADOT];
    d->Lq = qS * cb / (2.0 * V) * c[LHQ_CL_Q];
    d->Mq = qS * cb * cb / (2.0 * V) * c[LHQ_CM_Q];
    d->Lde = qS * c[LHQ_CL_DE];
    d->Dde = qS * c[LHQ_CD_DE];
    d->Mde = qS * cb * c[LHQ_CM_DE];

    const double pe = t->p, qe = t->q, re = t->r;
    if (exact) {
        /* q c/2V at the instantaneous speed: d(qbar q c/2V)/dV = (qbar c/2V) q/V at
         * the trim pitch rate; the aerodynamic pitching moment at trim balances
         * the inertial one (eq B45), and qbar ~ V^2 gives it 2 M_e/V */
        const double Me = -(ac->Iz - ac->Ix) * pe * re - ac->Ixz * (re * re - pe * pe);
        d->LV -= d->Lq * qe / V;
        d->MV += 2.0 * Me / V - d->Mq * qe / V;
    }

    /* body-axis X and Z (lines 1770-1870; X_de per eq 2.13) */
    d->XV = -d->DV * ca + d->LV * sa;
    d->Xa = d->De * sa - d->Da * ca + d->Le * ca + d->La * sa;
    d->Xde = d->Lde * sa - d->Dde * ca;
    d->ZV = -d->DV * sa - d->LV * ca;
    d->Za = -d->De * ca + d->Le * sa - d->La * ca - d->Da * sa;
    d->Zde = -d->Lde * ca - d->Dde * sa;

    /* body-axis lateral (lines 1150-1370) */
    lhq_body_lateral bl;
    lhq_lateral_to_body(&t->coeffs, al, &bl);
    const double q1 = qS, q2 = qS * b, q3 = qS * b / (2.0 * V), q4 = q3 * b;
    d->Yb = q1 * bl.CY_beta;
    d->Ydr = q1 * bl.CY_dr;
    d->Yda = q1 * bl.CY_da;
    d->Yp = q3 * bl.CY_p;
    d->Yr = q3 * bl.CY_r;
    d->Lb = q2 * bl.Cl_beta;
    d->Lp = q4 * bl.Cl_p;
    d->Lr = q4 * bl.Cl_r;
    d->Ldr = q2 * bl.Cl_dr;
    d->Lda = q2 * bl.Cl_da;
    d->Nb = q2 * bl.Cn_beta;
    d->Np = q4 * bl.Cn_p;
    d->Nr = q4 * bl.Cn_r;
    d->Ndr = q2 * bl.Cn_dr;
    d->Nda = q2 * bl.Cn_da;

    d->YV = d->LlV = d->NV = 0.0;
    if (exact) {
        /* side force and lateral moments that hold the trim (eqs B42, B44, B46),
         * scaled by qbar ~ V^2, less the speed dependence of p b/2V, r b/2V */
        const double m = ac->mass, be = t->beta;
        const double ue = V * ca * cos(be), we = V * sa * cos(be);
        const double Ye = m * (re * ue - pe * we) - m * ac->g * cos(t->theta) * sin(t->phi);
        const double Le = (ac->Iz - ac->Iy) * qe * re - ac->Ixz * pe * qe;
        const double Ne = (ac->Iy - ac->Ix) * pe * qe + ac->Ixz * qe * re;
        d->YV = (2.0 * Ye - d->Yp * pe - d->Yr * re) / V;
        d->LlV = (2.0 * Le - d->Lp * pe - d->Lr * re) / V;
        d->NV = (2.0 * Ne - d->Np * pe - d->Nr * re) / V;
    }
}

void lhq_accel_rows_at(const lhq_aircraft *ac, const lhq_trim *t, lhq_accel_rows *o)
{
    dimderiv d;
    dimensional(ac, t, !(t->compat & LHQ_COMPAT_PARTIALS), &d);
    const double m = ac->mass, ca = cos(t->alpha);
    memset(o, 0, sizeof *o);
    /* eq C13: body-z aerodynamic force over mass */
    o->az_x[LHQ_X_V] = d.ZV / m;
    o->az_x[LHQ_X_ALPHA] = d.Za / m;
    o->az_x[LHQ_X_Q] = -d.Lq * ca / m;
    o->az_alphadot = -d.Lad * ca / m;
    o->az_u[LHQ_U_DE] = d.Zde / m;
    /* eq C46: side force over mass (its speed term only in the exact default) */
    o->ay_x[LHQ_X_V] = d.YV / m;
    o->ay_x[LHQ_X_BETA] = d.Yb / m;
    o->ay_x[LHQ_X_P] = d.Yp / m;
    o->ay_x[LHQ_X_R] = d.Yr / m;
    o->ay_u[LHQ_U_DR] = d.Ydr / m;
    o->ay_u[LHQ_U_DA] = d.Yda / m;
}

/* The steady-turn point the equations are written about: trig of the trim
 * angles, the trim rates and the dimensional derivatives. */
typedef struct {
    const lhq_aircraft *ac;
    int exact;
    dimderiv d;
    double ca, sa, cB, sB, cth, sth, tth, cf, sf;
    double pe, qe, re;
} turn_point;

/* E xdot = F x + G u; equation rows in state order (V, alpha, q,
 * theta, beta, p, r, phi).  Column-major for LAPACK. */
typedef struct {
    double E[NX * NX], FG[NX * (NX + NU)];
} lin_equations;

#define EE(i, j) q->E[(j) * NX + (i)]
#define FF(i, j) q->FG[(j) * NX + (i)]
#define GG(i, j) q->FG[(NX + (j)) * NX + (i)]
enum { V_ = LHQ_X_V, A_ = LHQ_X_ALPHA, Q_ = LHQ_X_Q, T_ = LHQ_X_THETA, B_ = LHQ_X_BETA,
       P_ = LHQ_X_P, R_ = LHQ_X_R, F_ = LHQ_X_PHI };

/* The force equations: X, Z and Y. */
static void force_equations(const turn_point *pt, lin_equations *q)
{
    const lhq_aircraft *ac = pt->ac;
    const dimderiv *dd = &pt->d;
    const double m = ac->mass, V = ac->V, mg = m * ac->g;
    const double ca = pt->ca, sa = pt->sa, cB = pt->cB, sB = pt->sB;
    const double cth = pt->cth, sth = pt->sth, cf = pt->cf, sf = pt->sf;
    const double pe = pt->pe, qe = pt->qe, re = pt->re;
    const double XV = dd->XV, Xa = dd->Xa, Xde = dd->Xde, ZV = dd->ZV, Za = dd->Za;
    const double Zde = dd->Zde, Lad = dd->Lad, Lq = dd->Lq;
    const double Yb = dd->Yb, Ydr = dd->Ydr, Yda = dd->Yda, Yp = dd->Yp, Yr = dd->Yr;

    /* X force, eq 2.13 / B78 (lines 2700-2790) */
    EE(V_, V_) = m * ca * cB;
    EE(V_, A_) = -Lad * sa - m * V * sa * cB;
    /* B78 prints +m V cos a sin b; d(V cos a cos b)/dt gives the minus */
    EE(V_, B_) = (pt->exact ? -1.0 : 1.0) * m * V * ca * sB;
    FF(V_, V_) = XV - m * qe * sa * cB + m * re * sB;
    FF(V_, A_) = Xa - m * qe * V * ca * cB;
    FF(V_, Q_) = Lq * sa - m * V * sa * cB;
    FF(V_, T_) = -mg * cth;
    FF(V_, B_) = m * V * (qe * sa * sB + re * cB);
    FF(V_, R_) = m * V * sB;
    GG(V_, LHQ_U_DE) = Xde;

    /* Z force, eq 2.15 / B83 (lines 2910-3010) */
    EE(A_, V_) = m * sa * cB;
    EE(A_, A_) = Lad * ca + m * V * ca * cB;
    EE(A_, B_) = -m * V * sa * sB;
    FF(A_, V_) = ZV - m * pe * sB + m * qe * ca * cB;
    FF(A_, A_) = Za - m * qe * V * sa * cB;
    FF(A_, Q_) = -Lq * ca + m * V * ca * cB;
    FF(A_, T_) = -mg * cf * sth;
    FF(A_, B_) = -m * V * (pe * cB + qe * ca * sB);
    FF(A_, P_) = -m * V * sB;
    FF(A_, F_) = -mg * sf * cth;
    GG(A_, LHQ_U_DE) = Zde;

    /* Y force, eq 2.14 / B82 (lines 2800-2900) */
    EE(B_, V_) = m * sB;
    EE(B_, B_) = m * V * cB;
    FF(B_, V_) = dd->YV + m * cB * (pe * sa - re * ca);
    FF(B_, A_) = m * V * cB * (re * sa + pe * ca);
    FF(B_, T_) = -mg * sf * sth;
    FF(B_, B_) = Yb + m * V * sB * (re * ca - pe * sa);
    FF(B_, P_) = Yp + m * V * sa * cB;
    FF(B_, R_) = Yr - m * V * ca * cB;
    FF(B_, F_) = mg * cf * cth;
    GG(B_, LHQ_U_DR) = Ydr;
    GG(B_, LHQ_U_DA) = Yda;
}

/* The moment equations: pitch, roll and yaw. */
static void moment_equations(const turn_point *pt, lin_equations *q)
{
    const lhq_aircraft *ac = pt->ac;
    const dimderiv *dd = &pt->d;
    const double Ix = ac->Ix, Iy = ac->Iy, Iz = ac->Iz, Ixz = ac->Ixz;
    const double pe = pt->pe, qe = pt->qe, re = pt->re;
    const double MV = dd->MV, Ma = dd->Ma, Mad = dd->Mad, Mq = dd->Mq, Mde = dd->Mde;
    const double Lb = dd->Lb, Lp = dd->Lp, Lr = dd->Lr, Ldr = dd->Ldr, Lda = dd->Lda;
    const double Nb = dd->Nb, Np = dd->Np, Nr = dd->Nr, Ndr = dd->Ndr, Nda = dd->Nda;

    /* pitching moment, eq 2.17 / B85 */
    EE(Q_, Q_) = Iy;
    EE(Q_, A_) = -Mad;
    FF(Q_, V_) = MV;
    FF(Q_, A_) = Ma;
    FF(Q_, Q_) = Mq;
    FF(Q_, P_) = re * (Iz - Ix) - 2.0 * pe * Ixz;
    FF(Q_, R_) = pe * (Iz - Ix) + 2.0 * re * Ixz;
    GG(Q_, LHQ_U_DE) = Mde;

    /* rolling moment, eq 2.16 / B84 */
    EE(P_, P_) = Ix;
    EE(P_, R_) = -Ixz;
    FF(P_, Q_) = re * (Iy - Iz) + pe * Ixz;
    FF(P_, V_) = dd->LlV;
    FF(P_, B_) = Lb;
    FF(P_, P_) = Lp + qe * Ixz;
    FF(P_, R_) = Lr + qe * (Iy - Iz);
    GG(P_, LHQ_U_DR) = Ldr;
    GG(P_, LHQ_U_DA) = Lda;

    /* yawing moment, eq 2.18 / B86 */
    EE(R_, R_) = Iz;
    EE(R_, P_) = -Ixz;
    FF(R_, Q_) = pe * (Ix - Iy) - re * Ixz;
    FF(R_, V_) = dd->NV;
    FF(R_, B_) = Nb;
    FF(R_, P_) = qe * (Ix - Iy) + Np;
    FF(R_, R_) = -qe * Ixz + Nr;
    GG(R_, LHQ_U_DR) = Ndr;
    GG(R_, LHQ_U_DA) = Nda;
}

/* The Euler-angle kinematics: theta and phi. */
static void kinematic_equations(const turn_point *pt, lin_equations *q)
{
    const double cth = pt->cth, tth = pt->tth, cf = pt->cf, sf = pt->sf;
    const double qe = pt->qe, re = pt->re;

    /* theta kinematics, eq 2.20 / B88 */
    EE(T_, T_) = 1.0;
    FF(T_, Q_) = cf;
    FF(T_, R_) = -sf;
    FF(T_, F_) = -(qe * sf + re * cf);

    /* phi kinematics, eq 2.19 / B87 */
    EE(F_, F_) = 1.0;
    FF(F_, T_) = (re * cf + qe * sf) / (cth * cth);
    FF(F_, Q_) = sf * tth;
    FF(F_, P_) = 1.0;
    FF(F_, R_) = cf * tth;
    FF(F_, F_) = (qe * cf - re * sf) * tth;
}
#undef EE
#undef FF
#undef GG

/* A = E^-1 F, B = E^-1 G in out (row-major), with the trim it is about. */
static void state_space_matrices(const lhq_trim *t, const double *FG, lhq_ss *out)
{
    memset(out, 0, sizeof *out);
    out->nx = NX;
    out->nu = NU;
    out->n_aircraft = NX;
    out->has_trim = 1;
    out->trim_alpha = t->alpha;
    out->trim_theta = t->theta;
    out->trim_phi = t->phi;
    for (int i = 0; i < NX; i++) {
        for (int j = 0; j < NX; j++)
            out->A[i * NX + j] = FG[j * NX + i];
        for (int j = 0; j < NU; j++)
            out->B[i * NU + j] = FG[(NX + j) * NX + i];
    }
}

/* Names, units and the non-dimensional scales of the states and inputs. */
static void name_signals(const lhq_aircraft *ac, lhq_ss *out)
{
    const double V = ac->V, cb = ac->cbar, b = ac->b;
    set_signal(&out->x[LHQ_X_V], "V", "ft/s");
    set_signal(&out->x[LHQ_X_ALPHA], "alpha", "rad");
    set_signal(&out->x[LHQ_X_Q], "q", "rad/s");
    set_signal(&out->x[LHQ_X_THETA], "theta", "rad");
    set_signal(&out->x[LHQ_X_BETA], "beta", "rad");
    set_signal(&out->x[LHQ_X_P], "p", "rad/s");
    set_signal(&out->x[LHQ_X_R], "r", "rad/s");
    set_signal(&out->x[LHQ_X_PHI], "phi", "rad");
    set_signal(&out->u[LHQ_U_DE], "delta_e", "rad");
    set_signal(&out->u[LHQ_U_DR], "delta_r", "rad");
    set_signal(&out->u[LHQ_U_DA], "delta_a", "rad");
    for (int i = 0; i < NX; i++)
        out->xscale[i] = 1.0;
    out->xscale[LHQ_X_V] = 1.0 / V;            /* eq 3.1 */
    out->xscale[LHQ_X_Q] = cb / (2.0 * V);     /* eq 3.2 */
    out->xscale[LHQ_X_P] = b / (2.0 * V);      /* eq 3.3 */
    out->xscale[LHQ_X_R] = b / (2.0 * V);      /* eq 3.4 */
}

static lhq_status check_finite(const lhq_aircraft *ac, const lhq_trim *t, const lhq_ss *out,
                               lhq_error *err)
{
    for (int i = 0; i < NX * NX; i++)
        if (!isfinite(out->A[i]))
            return lhq_error_set(err, LHQ_EVALUE, "%s: linearize: A has a non-finite element at "
                                 "n = %g", ac->source, t->n);
    for (int i = 0; i < NX * NU; i++)
        if (!isfinite(out->B[i]))
            return lhq_error_set(err, LHQ_EVALUE, "%s: linearize: B has a non-finite element at "
                                 "n = %g", ac->source, t->n);
    return LHQ_OK;
}

lhq_status lhq_linearize(const lhq_aircraft *ac, const lhq_trim *t, lhq_compat compat,
                         lhq_ss *out, lhq_error *err)
{
    const double al = t->alpha, be = t->beta, th = t->theta;
    turn_point pt = {.ac = ac,
                     .ca = cos(al), .sa = sin(al),
                     .cB = cos(be), .sB = sin(be),
                     .cth = cos(th), .sth = sin(th), .tth = tan(th),
                     .cf = cos(t->phi), .sf = sin(t->phi),
                     .pe = t->p, .qe = t->q, .re = t->r};
    /* riemer1984:partials holds when the trim or this call asks for it */
    pt.exact = !((compat | t->compat) & LHQ_COMPAT_PARTIALS);
    dimensional(ac, t, pt.exact, &pt.d);

    lin_equations q = {{0}, {0}};
    force_equations(&pt, &q);
    moment_equations(&pt, &q);
    kinematic_equations(&pt, &q);

    lapack_int ipiv[NX];
    lapack_int info = LAPACKE_dgesv_work(LAPACK_COL_MAJOR, NX, NX + NU, q.E, NX, ipiv, q.FG, NX);
    if (info != 0)
        return lhq_error_set(err, LHQ_ESINGULAR,
                             "%s: linearize: the mass matrix of eqs B78-B88 is singular "
                             "(LAPACK dgesv info %d) at n = %g", ac->source, (int)info, t->n);

    state_space_matrices(t, q.FG, out);
    if (compat & LHQ_COMPAT_LR_IN_NDA) {
        /* line 4150: B(7,3) = (N_da Ix + L_r Ixz)/I1, where eq B115 has L_da */
        const double Ix = ac->Ix, Iz = ac->Iz, Ixz = ac->Ixz;
        double I1 = Ix * Iz - Ixz * Ixz;
        out->B[LHQ_X_R * NU + LHQ_U_DA] = (pt.d.Nda * Ix + pt.d.Lr * Ixz) / I1;
    }
    name_signals(ac, out);
    return check_finite(ac, t, out, err);
}

void lhq_ss_round(lhq_ss *ss, int decimals)
{
    for (int i = 0; i < ss->nx * ss->nx; i++)
        ss->A[i] = lhq_round_half_up(ss->A[i], decimals) + 0.0; /* +0.0: no -0 */
    for (int i = 0; i < ss->nx * ss->nu; i++)
        ss->B[i] = lhq_round_half_up(ss->B[i], decimals) + 0.0;
}
