/* loadhq — transfer functions and frequency response (see include/loadhq/tf.h). */
#include "loadhq/tf.h"
#include "loadhq/text.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lhq_input_index(const lhq_ss *ss, const char *name)
{
    for (int j = 0; j < ss->nu; j++)
        if (strcmp(ss->u[j].name, name) == 0)
            return j;
    return -1;
}

/* specific-force row along body z (k = 2) or y (k = 1) at station x ahead of the cg */
static void accel_row(const lhq_aircraft *ac, const lhq_point *p, int k, double x,
                      double *c, double *d)
{
    const lhq_ss *m = &p->model;
    const int n = m->nx, nu = m->nu;
    lhq_accel_rows acc;
    lhq_accel_rows_at(ac, &p->trim, &acc);
    const double *ax = k == 2 ? acc.az_x : acc.ay_x, *au = k == 2 ? acc.az_u : acc.ay_u;
    for (int j = 0; j < n; j++)
        c[j] = j < LHQ_NX_AIRCRAFT ? ax[j] : 0.0;
    for (int j = 0; j < nu; j++)
        d[j] = 0.0;
    /* surfaces as outputs of the model */
    for (int s = 0; s < LHQ_NU_AIRCRAFT; s++) {
        for (int j = 0; j < n; j++)
            c[j] += au[s] * p->surf.c[s][j];
        for (int j = 0; j < nu; j++)
            d[j] += au[s] * p->surf.d[s][j];
    }
    /* Z_alphadot alphadot, and the lever arm: z: -x qdot, y: +x rdot */
    const int rate[3] = {LHQ_X_ALPHA, LHQ_X_Q, LHQ_X_R};
    const double g[3] = {k == 2 ? acc.az_alphadot : 0.0, k == 2 ? -x : 0.0, k == 1 ? x : 0.0};
    for (int i = 0; i < 3; i++) {
        if (g[i] == 0.0)
            continue;
        for (int j = 0; j < n; j++)
            c[j] += g[i] * LHQ_A(m, rate[i], j);
        for (int j = 0; j < nu; j++)
            d[j] += g[i] * LHQ_B(m, rate[i], j);
    }
}

lhq_status lhq_output_row(const lhq_aircraft *ac, const lhq_point *p, const char *name,
                          lhq_output *o, lhq_error *err)
{
    const lhq_ss *m = &p->model;
    memset(o, 0, sizeof *o);
    /* the name is shown with the results: refused rather than cut */
    if (lhq_strlcpy_checked(o->name, sizeof o->name, name, strlen(name)))
        return lhq_error_set(err, LHQ_EVALUE, "output '%.*s': %zu bytes exceed the limit of "
                             "%d (LHQ_NAME_MAX)", LHQ_UTF8_ARG(name, 40), strlen(name),
                             LHQ_NAME_MAX - 1);
    for (int i = 0; i < m->nx; i++)
        if (strcmp(m->x[i].name, name) == 0) {
            o->c[i] = 1.0;
            snprintf(o->unit, sizeof o->unit, "%s", m->x[i].unit);
            return LHQ_OK;
        }
    static const char *const surf[3] = {"delta_e", "delta_r", "delta_a"};
    for (int s = 0; s < 3; s++)
        if (strcmp(name, surf[s]) == 0) {
            memcpy(o->c, p->surf.c[s], sizeof(double) * (size_t)m->nx);
            memcpy(o->d, p->surf.d[s], sizeof(double) * (size_t)m->nu);
            snprintf(o->unit, sizeof o->unit, "rad");
            return LHQ_OK;
        }
    if (strncmp(name, "n_z", 3) == 0 || strncmp(name, "a_y", 3) == 0) {
        double x = 0.0;
        if (name[3] == '@') {
            char *end;
            x = strtod(name + 4, &end);
            if (end == name + 4 || *end || !isfinite(x))
                return lhq_error_set(err, LHQ_EVALUE, "output '%s': expected %.3s@X with X the "
                                     "station in ft ahead of the cg", name, name);
            /* a station on the aircraft: beyond LHQ_STATION_SPANS spans the lever-arm
             * terms swamp the cg's and the result is a number but not an answer */
            if (fabs(x) > LHQ_STATION_SPANS * ac->b)
                return lhq_error_set(err, LHQ_EVALUE, "output '%s': the station X = %g ft is "
                                     "more than %d spans (%g ft) from the cg", name, x,
                                     LHQ_STATION_SPANS, LHQ_STATION_SPANS * ac->b);
        } else if (name[3]) {
            goto unknown;
        }
        int k = name[0] == 'n' ? 2 : 1;
        accel_row(ac, p, k, x, o->c, o->d);
        if (k == 2) { /* n_z = -a_z / g, positive for a pull-up */
            for (int j = 0; j < m->nx; j++)
                o->c[j] *= -1.0 / ac->g;
            for (int j = 0; j < m->nu; j++)
                o->d[j] *= -1.0 / ac->g;
            snprintf(o->unit, sizeof o->unit, "g");
        } else {
            snprintf(o->unit, sizeof o->unit, "ft/s^2");
        }
        return LHQ_OK;
    }
    if (strcmp(name, "gamma") == 0) {
        /* sin(gamma) = ca cb st - (sb sf + sa cb cf) ct, linearized at the trim (gamma_e = 0) */
        const lhq_trim *t = &p->trim;
        double ca = cos(t->alpha), sa = sin(t->alpha), cb = cos(t->beta), sb = sin(t->beta);
        double ct = cos(t->theta), st = sin(t->theta), cf = cos(t->phi), sf = sin(t->phi);
        o->c[LHQ_X_ALPHA] = -sa * cb * st - ca * cb * cf * ct;
        o->c[LHQ_X_BETA] = -ca * sb * st - (cb * sf - sa * sb * cf) * ct;
        o->c[LHQ_X_THETA] = ca * cb * ct + (sb * sf + sa * cb * cf) * st;
        o->c[LHQ_X_PHI] = -(sb * cf - sa * cb * sf) * ct;
        snprintf(o->unit, sizeof o->unit, "rad");
        return LHQ_OK;
    }
unknown:
    return lhq_error_set(err, LHQ_EVALUE,
                         "output '%s' is not a state, n_z, n_z@X, a_y, a_y@X, gamma, delta_e, "
                         "delta_r or delta_a", name);
}

static double complex g_at(const lhq_ss *ss, const lhq_output *y, int in, double complex s,
                           int *ok)
{
    /* direct complex solve (s I - A) x = b; for gains at one point only */
    const int n = ss->nx;
    lapack_complex_double M[LHQ_MAX_X * LHQ_MAX_X], r[LHQ_MAX_X];
    lapack_int ip[LHQ_MAX_X];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            M[j * n + i] = (i == j ? s : 0.0) - LHQ_A(ss, i, j);
        r[i] = LHQ_B(ss, i, in);
    }
    *ok = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, n, 1, M, n, ip, r, n) == 0;
    double complex g = y->d[in];
    for (int i = 0; *ok && i < n; i++)
        g += y->c[i] * r[i];
    return g;
}

/* Every root and gain finite (the static gain is NaN only for a pole at the
 * origin, by definition): an overflow upstream (a model entry near 1e308) is an
 * error naming the quantity, never a NaN zero printed as a result. */
static lhq_status tf_finite(const lhq_tf *t, lhq_error *err)
{
    const char *bad = NULL;
    for (int i = 0; i < t->npoles && !bad; i++)
        if (!isfinite(t->pole_re[i]) || !isfinite(t->pole_im[i]))
            bad = "a pole";
    for (int i = 0; i < t->nzeros && !bad; i++)
        if (!isfinite(t->zero_re[i]) || !isfinite(t->zero_im[i]))
            bad = "a zero";
    if (!bad && !isfinite(t->gain))
        bad = "the root-locus gain";
    if (!bad && !isfinite(t->bode_gain))
        bad = "the Bode-form gain";
    if (bad)
        return lhq_error_set(err, LHQ_EVALUE, "tf: %s is not finite (the model overflows "
                             "double precision)", bad);
    return LHQ_OK;
}

/* The poles: eigenvalues of A (dgeev); *anorm the largest |A(i,j)|. */
static lhq_status tf_poles(const lhq_ss *ss, lhq_tf *t, double *anorm, lhq_error *err)
{
    const int n = ss->nx;
    double a[LHQ_MAX_X * LHQ_MAX_X], work[64 * (LHQ_MAX_X + 1)];
    *anorm = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            a[j * n + i] = LHQ_A(ss, i, j);
            *anorm = fmax(*anorm, fabs(LHQ_A(ss, i, j)));
        }
    lapack_int lw = (lapack_int)(sizeof work / sizeof work[0]);
    if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, a, n, t->pole_re, t->pole_im, NULL, 1,
                           NULL, 1, work, lw) != 0)
        return lhq_error_set(err, LHQ_ELAPACK, "tf: dgeev failed");
    t->npoles = n;
    return LHQ_OK;
}

/* The finite zeros: generalized eigenvalues of the system pencil
 * [A b; c d] - s [I 0; 0 0] (dggev); an input or output that touches no
 * state and no feedthrough makes the transfer function identically zero. */
static lhq_status tf_zeros(const lhq_ss *ss, const lhq_output *y, int in, double anorm,
                           lhq_tf *t, lhq_error *err)
{
    const int n = ss->nx, N = n + 1;
    double P[(LHQ_MAX_X + 1) * (LHQ_MAX_X + 1)] = {0}, Q[(LHQ_MAX_X + 1) * (LHQ_MAX_X + 1)] = {0};
    double ar[LHQ_MAX_X + 1], ai[LHQ_MAX_X + 1], be[LHQ_MAX_X + 1], work[64 * (LHQ_MAX_X + 1)];
    double bmax = 0.0, cmax = fabs(y->d[in]);
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            P[j * N + i] = LHQ_A(ss, i, j);
        P[n * N + i] = LHQ_B(ss, i, in);
        P[i * N + n] = y->c[i];
        Q[i * N + i] = 1.0;
        bmax = fmax(bmax, fabs(LHQ_B(ss, i, in)));
        cmax = fmax(cmax, fabs(y->c[i]));
    }
    P[n * N + n] = y->d[in];
    if (bmax == 0.0 || cmax == 0.0) {
        t->identically_zero = 1;
        return LHQ_OK;
    }
    lapack_int lw = (lapack_int)(sizeof work / sizeof work[0]);
    if (LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', N, P, N, Q, N, ar, ai, be, NULL, 1, NULL,
                           1, work, lw) != 0)
        return lhq_error_set(err, LHQ_ELAPACK, "tf: dggev failed on the system pencil");
    const double big = 1e8 * (1.0 + anorm);
    for (int i = 0; i < N; i++) {
        if (be[i] == 0.0 || hypot(ar[i], ai[i]) > big * fabs(be[i]))
            continue; /* an infinite zero */
        t->zero_re[t->nzeros] = ar[i] / be[i];
        t->zero_im[t->nzeros] = ai[i] / be[i];
        t->nzeros++;
    }
    return LHQ_OK;
}

/* Zeros that cancel a pole: within LHQ_TF_CANCEL_REL (relative, tf.h) of one, each pole once. */
static void tf_cancellations(lhq_tf *t)
{
    int used[LHQ_MAX_X] = {0};
    for (int z = 0; z < t->nzeros; z++) {
        double zr = t->zero_re[z], zi = t->zero_im[z];
        for (int p = 0; p < t->npoles; p++) {
            double d = hypot(zr - t->pole_re[p], zi - t->pole_im[p]);
            if (!used[p] && d <= LHQ_TF_CANCEL_REL * (1.0 + hypot(t->pole_re[p], t->pole_im[p]))) {
                used[p] = 1;
                t->zero_cancels[z] = 1;
                t->ncancel++;
                break;
            }
        }
    }
}

/* The root-locus gain from G at a point away from every root. */
static lhq_status tf_gain(const lhq_ss *ss, const lhq_output *y, int in, lhq_tf *t,
                          lhq_error *err)
{
    double rho = 1.0;
    for (int i = 0; i < t->npoles; i++)
        rho = fmax(rho, hypot(t->pole_re[i], t->pole_im[i]));
    for (int i = 0; i < t->nzeros; i++)
        rho = fmax(rho, hypot(t->zero_re[i], t->zero_im[i]));
    double complex s0 = 1.7 * rho * cexp(I * 1.1), ratio = 1.0;
    int ok;
    double complex g0 = g_at(ss, y, in, s0, &ok);
    if (!ok)
        return lhq_error_set(err, LHQ_ESINGULAR, "tf: singular at the gain test point");
    for (int i = 0; i < t->npoles; i++)
        ratio *= (s0 - (t->pole_re[i] + I * t->pole_im[i]));
    for (int i = 0; i < t->nzeros; i++)
        ratio /= (s0 - (t->zero_re[i] + I * t->zero_im[i]));
    t->gain = creal(g0 * ratio);
    t->identically_zero = cabs(g0) == 0.0;
    return LHQ_OK;
}

/* The Bode form K s^k prod(1 - s/z)/prod(1 - s/p), and the static gain
 * (0 for a zero at the origin, NaN for a pole there). */
static void tf_bode_form(lhq_tf *t, double anorm)
{
    const double tiny = 1e-9 * (1.0 + anorm);
    double complex kb = t->gain;
    int k = 0;
    for (int i = 0; i < t->nzeros; i++) {
        double complex z = t->zero_re[i] + I * t->zero_im[i];
        if (cabs(z) <= tiny)
            k++;
        else
            kb *= -z;
    }
    for (int i = 0; i < t->npoles; i++) {
        double complex p = t->pole_re[i] + I * t->pole_im[i];
        if (cabs(p) <= tiny)
            k--;
        else
            kb /= -p;
    }
    t->bode_gain = creal(kb);
    t->origin_order = k;
    t->static_gain = k > 0 ? 0.0 : k < 0 ? NAN : t->bode_gain;
}

lhq_status lhq_tf_compute(const lhq_ss *ss, const lhq_output *y, int in, lhq_tf *t,
                          lhq_error *err)
{
    memset(t, 0, sizeof *t);
    if (in < 0 || in >= ss->nu)
        return lhq_error_set(err, LHQ_EINVAL, "tf: no input %d", in);
    double anorm;
    lhq_status st = tf_poles(ss, t, &anorm, err);
    if (!st)
        st = tf_zeros(ss, y, in, anorm, t, err);
    if (st || t->identically_zero)
        return st; /* identically zero: static gain 0, no zeros */
    tf_cancellations(t);
    if ((st = tf_gain(ss, y, in, t, err)))
        return st;
    tf_bode_form(t, anorm);
    return tf_finite(t, err);
}

lhq_status lhq_tf_zeros(const lhq_ss *ss, const lhq_output *y, int in, const double *pole_re,
                        const double *pole_im, lhq_tf *t, lhq_error *err)
{
    memset(t, 0, sizeof *t);
    if (in < 0 || in >= ss->nu)
        return lhq_error_set(err, LHQ_EINVAL, "tf: no input %d", in);
    const int n = ss->nx;
    double anorm = 0.0; /* as tf_poles */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            anorm = fmax(anorm, fabs(LHQ_A(ss, i, j)));
    memcpy(t->pole_re, pole_re, sizeof pole_re[0] * (size_t)n);
    memcpy(t->pole_im, pole_im, sizeof pole_im[0] * (size_t)n);
    t->npoles = n;
    t->gain = t->bode_gain = t->static_gain = NAN;
    lhq_status st = tf_zeros(ss, y, in, anorm, t, err);
    if (st || t->identically_zero)
        return st;
    tf_cancellations(t);
    t->gain = t->bode_gain = 0.0; /* tf_finite on the roots alone */
    st = tf_finite(t, err);
    t->gain = t->bode_gain = NAN;
    return st;
}

lhq_status lhq_freq_prepare(const lhq_ss *ss, const lhq_output *y, int in, lhq_freq_work *w,
                            lhq_error *err)
{
    const int n = ss->nx;
    if (in < 0 || in >= ss->nu)
        return lhq_error_set(err, LHQ_EINVAL, "bode: no input %d", in);
    w->n = n;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            w->h[j * n + i] = LHQ_A(ss, i, j);
        w->b[i] = LHQ_B(ss, i, in);
    }
    w->d = y->d[in];
    lapack_int lw = (lapack_int)(sizeof w->work / sizeof w->work[0]);
    /* H = Q^T A Q; b~ = Q^T b, c~ = c Q */
    if (LAPACKE_dgehrd_work(LAPACK_COL_MAJOR, n, 1, n, w->h, n, w->tau, w->work, lw) != 0)
        return lhq_error_set(err, LHQ_ELAPACK, "bode: dgehrd failed");
    double q[LHQ_MAX_X * LHQ_MAX_X];
    memcpy(q, w->h, sizeof(double) * (size_t)(n * n));
    if (LAPACKE_dorghr_work(LAPACK_COL_MAJOR, n, 1, n, q, n, w->tau, w->work, lw) != 0)
        return lhq_error_set(err, LHQ_ELAPACK, "bode: dorghr failed");
    for (int j = 0; j < n; j++)
        for (int i = j + 2; i < n; i++)
            w->h[j * n + i] = 0.0; /* below the subdiagonal: reflectors, not H */
    double bt[LHQ_MAX_X], ct[LHQ_MAX_X];
    for (int i = 0; i < n; i++) {
        bt[i] = 0.0;
        ct[i] = 0.0;
        for (int k = 0; k < n; k++) {
            bt[i] += q[i * n + k] * w->b[k]; /* (Q^T b)_i = sum_k Q_ki b_k */
            ct[i] += y->c[k] * q[i * n + k]; /* (c Q)_i = sum_k c_k Q_ki */
        }
    }
    memcpy(w->b, bt, sizeof(double) * (size_t)n);
    memcpy(w->c, ct, sizeof(double) * (size_t)n);
    return LHQ_OK;
}

/* (j omega I - H) x = b~ for H upper Hessenberg, O(n^2) per frequency (Laub
 * 1981, "Efficient multivariable frequency response computations", IEEE TAC
 * 26(2)): Gaussian elimination with partial pivoting, where column k has one
 * entry below the diagonal, so each step chooses between rows k and k+1 (by
 * |re| + |im|, as LAPACK's zgbtf2 does) and updates row k+1 alone; then back
 * substitution.  The arithmetic is LAPACK's banded LU (zgbsv, kl = 1) without
 * its band storage and calls; real and imaginary parts in separate row-major
 * arrays (w->ab), so the row updates are plain real loops the compiler
 * vectorizes and no complex multiplication goes through __muldc3. */
lhq_status lhq_freq_eval(lhq_freq_work *w, double omega, double *re, double *im)
{
    const int n = w->n;
    if (n == 0) {
        *re = w->d;
        *im = 0.0;
        return LHQ_OK;
    }
    double *mr = w->ab, *mi = w->ab + n * n; /* M(i, j) at [i * n + j], j >= i - 1 */
    double *xr = w->rhs, *xi = w->rhs + n;
    for (int i = 0; i < n; i++) {
        for (int j = i > 0 ? i - 1 : 0; j < n; j++) {
            mr[i * n + j] = -w->h[j * n + i];
            mi[i * n + j] = 0.0;
        }
        mi[i * n + i] = omega;
        xr[i] = w->b[i];
        xi[i] = 0.0;
    }
    for (int k = 0; k + 1 < n; k++) {
        double *pr = mr + k * n, *pi = mi + k * n, *qr = pr + n, *qi = pi + n;
        if (fabs(qr[k]) + fabs(qi[k]) > fabs(pr[k]) + fabs(pi[k])) {
            for (int j = k; j < n; j++) { /* swap rows k, k+1 (columns < k are done) */
                double t = pr[j];
                pr[j] = qr[j];
                qr[j] = t;
                t = pi[j];
                pi[j] = qi[j];
                qi[j] = t;
            }
            double t = xr[k];
            xr[k] = xr[k + 1];
            xr[k + 1] = t;
            t = xi[k];
            xi[k] = xi[k + 1];
            xi[k + 1] = t;
        }
        if (pr[k] == 0.0 && pi[k] == 0.0)
            continue; /* both zero: nothing to eliminate; U(k, k) = 0 is caught below */
        /* l = q_k / p_k: (a + ib)(c - id) / (c^2 + d^2), c, d the pivot */
        const double c = pr[k], d = pi[k], s = 1.0 / (c * c + d * d);
        const double lr = (qr[k] * c + qi[k] * d) * s, li = (qi[k] * c - qr[k] * d) * s;
        for (int j = k + 1; j < n; j++) {
            qr[j] -= lr * pr[j] - li * pi[j];
            qi[j] -= lr * pi[j] + li * pr[j];
        }
        xr[k + 1] -= lr * xr[k] - li * xi[k];
        xi[k + 1] -= lr * xi[k] + li * xr[k];
    }
    for (int k = n - 1; k >= 0; k--) { /* U x = y, row k */
        double ar = xr[k], ai = xi[k];
        const double *ur = mr + k * n, *ui = mi + k * n;
        for (int j = k + 1; j < n; j++) {
            ar -= ur[j] * xr[j] - ui[j] * xi[j];
            ai -= ur[j] * xi[j] + ui[j] * xr[j];
        }
        const double c = ur[k], d = ui[k];
        if (c == 0.0 && d == 0.0)
            return LHQ_ESINGULAR; /* omega is a pole on the j omega axis */
        const double s = 1.0 / (c * c + d * d);
        xr[k] = (ar * c + ai * d) * s;
        xi[k] = (ai * c - ar * d) * s;
    }
    double gr = w->d, gi = 0.0;
    for (int i = 0; i < n; i++) {
        gr += w->c[i] * xr[i];
        gi += w->c[i] * xi[i];
    }
    *re = gr;
    *im = gi;
    return isfinite(*re) && isfinite(*im) ? LHQ_OK : LHQ_EVALUE;
}

/* The phase of the factors at omega (rad): arg K + sum arg(j omega - z) -
 * sum arg(j omega - p).  seed: each argument atan2's, in (-pi, pi], as
 * lhq_bode_point has always drawn it (the seed's figures), which jumps by
 * 2 pi where omega passes the imaginary part of a root right of the axis;
 * continuous: the argument of such a root (-re < 0) taken in (pi/2, 3 pi/2)
 * instead, where j omega - r moves on a vertical line left of the origin
 * and never meets the cut, so every factor is continuous in omega (a root
 * on the axis keeps its genuine 180-degree step). */
static double factor_phase(const lhq_tf *tf, double omega, int continuous)
{
    double ph = tf->gain < 0 ? LHQ_PI : 0.0;
    for (int i = 0; i < tf->nzeros; i++) {
        double a = atan2(omega - tf->zero_im[i], -tf->zero_re[i]);
        ph += continuous && -tf->zero_re[i] < 0 && a < 0 ? a + 2.0 * LHQ_PI : a;
    }
    for (int i = 0; i < tf->npoles; i++) {
        double a = atan2(omega - tf->pole_im[i], -tf->pole_re[i]);
        ph -= continuous && -tf->pole_re[i] < 0 && a < 0 ? a + 2.0 * LHQ_PI : a;
    }
    return ph;
}

static lhq_status bode_point_on(lhq_freq_work *w, const lhq_tf *tf, double omega,
                                int continuous, double *mag_db, double *phase_deg)
{
    double re, im;
    lhq_status st = lhq_freq_eval(w, omega, &re, &im);
    if (st)
        return st;
    *mag_db = 20.0 * log10(hypot(re, im));
    /* the branch from the factors, the value from G itself */
    double ph = factor_phase(tf, omega, continuous);
    double meas = atan2(im, re), dlt = remainder(meas - ph, 2.0 * LHQ_PI);
    *phase_deg = (ph + dlt) / LHQ_DEG;
    /* |G| = 0 exactly (-inf dB) or a non-finite phase: no point to report */
    return isfinite(*mag_db) && isfinite(*phase_deg) ? LHQ_OK : LHQ_EVALUE;
}

lhq_status lhq_bode_point(lhq_freq_work *w, const lhq_tf *tf, double omega, double *mag_db,
                          double *phase_deg)
{
    return bode_point_on(w, tf, omega, 0, mag_db, phase_deg);
}

lhq_status lhq_bode_curve(lhq_freq_work *w, const lhq_tf *tf, lhq_phase_branch branch, int n,
                          const double *omega, double *mag_db, double *phase_deg, int *bad)
{
    const int cont = branch == LHQ_PHASE_CONVENTIONAL;
    int lowest = -1;
    *bad = -1;
    for (int i = 0; i < n; i++) {
        lhq_status st = bode_point_on(w, tf, omega[i], cont, &mag_db[i], &phase_deg[i]);
        if (st == LHQ_ESINGULAR) {
            mag_db[i] = phase_deg[i] = NAN; /* a pole on the j omega axis: a gap */
            continue;
        }
        if (st) {
            *bad = i;
            return st;
        }
        if (lowest < 0 || omega[i] < omega[lowest])
            lowest = i;
    }
    if (!cont || lowest < 0)
        return LHQ_OK;
    /* the multiple of 360 deg that puts the lowest frequency's phase in
     * (-180, 180]; a phase within 1e-9 deg of +180 (a negative gain alone,
     * rounding) counts as 180, not as -180 */
    const double shift = 360.0 * floor((180.0 + 1e-9 - phase_deg[lowest]) / 360.0);
    for (int i = 0; shift != 0.0 && i < n; i++)
        phase_deg[i] += shift; /* NaN gaps stay NaN */
    return LHQ_OK;
}
