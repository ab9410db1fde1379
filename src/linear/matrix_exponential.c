/* loadhq — matrix exponential (see include/loadhq/expm.h). */
#include "loadhq/expm.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <string.h>

static double norm1(int n, const double *a)
{
    double best = 0.0;
    for (int j = 0; j < n; j++) {
        double s = 0.0;
        for (int i = 0; i < n; i++)
            s += fabs(a[i * n + j]);
        if (s > best)
            best = s;
    }
    return best;
}

static void mul(int n, const double *a, const double *b, double *c)
{
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, a, n, b, n, 0.0, c, n);
}

/* Higham 2005, Table 2.3: theta_m, the largest 1-norm for degree m */
static const double theta[5] = {1.495585217958292e-2, 2.539398330063230e-1,
                                9.504178996162932e-1, 2.097847961257068e0,
                                5.371920351148152e0};
static const int degree[5] = {3, 5, 7, 9, 13};
static const double c3[4] = {120, 60, 12, 1};
static const double c5[6] = {30240, 15120, 3360, 420, 30, 1};
static const double c7[8] = {17297280, 8648640, 1995840, 277200, 25200, 1512, 56, 1};
static const double c9[10] = {17643225600., 8821612800., 2075673600., 302702400., 30270240.,
                              2162160., 110880., 3960., 90., 1.};
static const double c13[14] = {64764752532480000., 32382376266240000., 7771770303897600.,
                               1187353796428800., 129060195264000., 10559470521600.,
                               670442572800., 33522128640., 1323241920., 40840800., 960960.,
                               16380., 182., 1.};

/* Number of squarings s for a matrix of 1-norm nrm (Higham 2005, Algorithm 2.3). */
static int squarings(double nrm)
{
    return nrm > theta[4] ? (int)ceil(log2(nrm / theta[4])) : 0;
}

/* Diagonal balancing b = D^-1 a D, d[i] powers of 2 (so exact, and exactly
 * undone), by Osborne's iteration as LAPACK dgebal 'S' (Parlett & Reinsch
 * 1969): each d[i] makes the off-diagonal sums of row i (r) and column i (c)
 * of b about equal.  Unlike dgebal, an index whose row or column is zero
 * off the diagonal (a triangular part, e.g. [[a, 1e16], [0, b]]) still gets
 * its other sum brought down to the size of the diagonal, max |a_jj| or 1,
 * since that is what the squaring phase cannot recover from (Higham 2005,
 * sec. 2; Al-Mohy & Higham 2009, "overscaling").  The scale factors stay
 * within 2^-1000 .. 2^1000. */
static void balance(int n, const double *a, double *b, double *d)
{
    const int nn = n * n;
    memcpy(b, a, sizeof(double) * (size_t)nn);
    double dg = 1.0;
    for (int i = 0; i < n; i++) {
        d[i] = 1.0;
        dg = fmax(dg, fabs(a[i * n + i]));
    }
    for (int sweep = 0, changed = 1; changed && sweep < 100; sweep++) {
        changed = 0;
        for (int i = 0; i < n; i++) {
            double r = 0.0, c = 0.0;
            for (int j = 0; j < n; j++)
                if (j != i) {
                    r += fabs(b[i * n + j]);
                    c += fabs(b[j * n + i]);
                }
            if (r == 0.0 && c == 0.0)
                continue;
            /* f: the factor of d[i]; b_ij = a_ij d_j / d_i, so row i / f, column i * f */
            double want = c == 0.0 ? r / dg : r == 0.0 ? dg / c : sqrt(r / c);
            int e = (int)lround(log2(want));
            if (e == 0 || (c != 0.0 && r != 0.0 && r / ldexp(1.0, e) + c * ldexp(1.0, e) >
                                                       0.95 * (r + c)))
                continue;
            int de;
            frexp(d[i], &de);
            if (de + e > 1000 || de + e < -1000)
                continue;
            if ((c == 0.0 && r <= dg) || (r == 0.0 && c <= dg))
                continue; /* already at the diagonal's size */
            d[i] = ldexp(d[i], e);
            for (int j = 0; j < n; j++)
                if (j != i) {
                    b[i * n + j] = ldexp(b[i * n + j], -e);
                    b[j * n + i] = ldexp(b[j * n + i], e);
                }
            changed = 1;
        }
    }
}

static lhq_status expm_pade(int n, const double *a, double *out, lhq_expm_work *w,
                            lhq_error *err);

/* |a e - e a|_1 / (2 |a|_1 |e|_1): zero for the true exponential e, which
 * commutes with a; a few units of rounding times the exponential's condition
 * for a computed one. */
static double commutator(int n, const double *a, const double *e, lhq_expm_work *w)
{
    const int nn = n * n;
    double na = norm1(n, a), ne = norm1(n, e);
    if (na == 0.0 || ne == 0.0)
        return 0.0;
    mul(n, a, e, w->a2);
    mul(n, e, a, w->a4);
    for (int i = 0; i < nn; i++)
        w->a2[i] -= w->a4[i];
    return norm1(n, w->a2) / (2.0 * na * ne);
}

/* exp(a) = D exp(D^-1 a D) D^-1: the balanced matrix is used when it needs
 * fewer squarings (a badly scaled matrix, e.g. a gain of 1e16 next to unit
 * entries); otherwise the matrix as given, so that well-scaled models keep
 * their results to the last digit.  The result is checked: finite, and
 * exp(a) commutes with a (|a E - E a| against |a| |E| + |E| |a|, entrywise,
 * which holds to rounding for a correct E whatever the scaling); a failure is
 * an error naming the check rather than a wrong matrix. */
lhq_status lhq_expm(int n, const double *a, double *out, lhq_expm_work *w, lhq_error *err)
{
    if (n < 1 || n > LHQ_EXPM_MAX)
        return lhq_error_set(err, LHQ_EINVAL, "expm: size %d outside 1..%d", n, LHQ_EXPM_MAX);
    const int nn = n * n;
    for (int i = 0; i < nn; i++)
        if (!isfinite(a[i]))
            return lhq_error_set(err, LHQ_EVALUE, "expm: the matrix has a non-finite element");
    double b[LHQ_EXPM_MAX * LHQ_EXPM_MAX], d[LHQ_EXPM_MAX];
    balance(n, a, b, d);
    const int sb = squarings(norm1(n, b)), sa = squarings(norm1(n, a)), use_b = sb < sa;
    /* after s squarings an entry below |A| 2^-s eps is lost (1 + tiny = 1): past
     * LHQ_EXPM_MAX_SQUARINGS a state of ordinary size next to a huge one that no
     * scaling removes (a diagonal of 1e300) would come out as 1 or 0 */
    if ((use_b ? sb : sa) > LHQ_EXPM_MAX_SQUARINGS)
        return lhq_error_set(err, LHQ_EVALUE, "expm: the matrix cannot be represented reliably "
                             "(1-norm %.3g after balancing needs %d squarings, more than %d)",
                             norm1(n, use_b ? b : a), use_b ? sb : sa, LHQ_EXPM_MAX_SQUARINGS);
    lhq_status st = expm_pade(n, use_b ? b : a, out, w, err);
    if (st)
        return st;
    for (int i = 0; i < nn; i++)
        if (!isfinite(out[i]))
            return lhq_error_set(err, LHQ_EVALUE, "expm: the exponential overflows");
    /* the check in the coordinates the exponential was computed in */
    double res = commutator(n, use_b ? b : a, out, w);
    if (!(res <= LHQ_EXPM_RESIDUAL_MAX))
        return lhq_error_set(err, LHQ_EVALUE, "expm: the matrix is too badly scaled for a "
                             "reliable exponential (|A E - E A| / (2 |A| |E|) = %.1e > %g, "
                             "1-norms)", res, LHQ_EXPM_RESIDUAL_MAX);
    if (use_b)
        for (int i = 0; i < n; i++) {
            int ei, ej;
            frexp(d[i], &ei);
            for (int j = 0; j < n; j++) {
                frexp(d[j], &ej);
                out[i * n + j] = ldexp(out[i * n + j], ei - ej);
            }
        }
    for (int i = 0; i < nn; i++)
        if (!isfinite(out[i]))
            return lhq_error_set(err, LHQ_EVALUE, "expm: the exponential overflows");
    return LHQ_OK;
}

static lhq_status expm_pade(int n, const double *a, double *out, lhq_expm_work *w,
                            lhq_error *err)
{
    const int nn = n * n;
    const double nrm = norm1(n, a);
    int m = -1, s = 0;
    for (int k = 0; k < 4; k++)
        if (nrm <= theta[k]) {
            m = k;
            break;
        }
    double scale = 1.0;
    if (m < 0) {
        m = 4;
        if (nrm > theta[4])
            s = (int)ceil(log2(nrm / theta[4]));
        scale = ldexp(1.0, -s);
    }
    double *A = w->t; /* the scaled matrix */
    for (int i = 0; i < nn; i++)
        A[i] = a[i] * scale;
    double *Id = w->p;
    memset(Id, 0, sizeof(double) * (size_t)nn);
    for (int i = 0; i < n; i++)
        Id[i * n + i] = 1.0;
    mul(n, A, A, w->a2);
    double *U = w->u, *V = w->v;
    if (degree[m] <= 9) {
        const double *c = m == 0 ? c3 : m == 1 ? c5 : m == 2 ? c7 : c9;
        const int d = degree[m];
        /* U = A (sum c_odd A^(2k)), V = sum c_even A^(2k), powers built up */
        double *pk = w->a4, *tmp = w->a6;
        memcpy(pk, Id, sizeof(double) * (size_t)nn);
        double *Uo = w->q;
        for (int i = 0; i < nn; i++) {
            Uo[i] = c[1] * pk[i];
            V[i] = c[0] * pk[i];
        }
        for (int k = 2; k <= d; k += 2) {
            mul(n, pk, w->a2, tmp);
            memcpy(pk, tmp, sizeof(double) * (size_t)nn);
            for (int i = 0; i < nn; i++) {
                V[i] += c[k] * pk[i];
                if (k + 1 <= d)
                    Uo[i] += c[k + 1] * pk[i];
            }
        }
        mul(n, A, Uo, U);
    } else {
        const double *c = c13;
        mul(n, w->a2, w->a2, w->a4);
        mul(n, w->a4, w->a2, w->a6);
        double *T = w->q;
        for (int i = 0; i < nn; i++)
            T[i] = c[13] * w->a6[i] + c[11] * w->a4[i] + c[9] * w->a2[i];
        mul(n, w->a6, T, U); /* U = A6 (c13 A6 + c11 A4 + c9 A2) */
        for (int i = 0; i < nn; i++)
            T[i] = U[i] + c[7] * w->a6[i] + c[5] * w->a4[i] + c[3] * w->a2[i] + c[1] * Id[i];
        mul(n, A, T, U);
        for (int i = 0; i < nn; i++)
            T[i] = c[12] * w->a6[i] + c[10] * w->a4[i] + c[8] * w->a2[i];
        mul(n, w->a6, T, V);
        for (int i = 0; i < nn; i++)
            V[i] += c[6] * w->a6[i] + c[4] * w->a4[i] + c[2] * w->a2[i] + c[0] * Id[i];
    }
    /* r = (V - U)^-1 (V + U), column-major copies for LAPACK */
    double *P = w->a4, *Q = w->a6;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            Q[j * n + i] = V[i * n + j] - U[i * n + j];
            P[j * n + i] = V[i * n + j] + U[i * n + j];
        }
    if (LAPACKE_dgesv_work(LAPACK_COL_MAJOR, n, n, Q, n, (lapack_int *)w->ipiv, P, n) != 0)
        return lhq_error_set(err, LHQ_ESINGULAR, "expm: the Pade denominator is singular");
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            out[i * n + j] = P[j * n + i];
    for (int k = 0; k < s; k++) { /* undo the scaling by squaring */
        mul(n, out, out, w->t);
        memcpy(out, w->t, sizeof(double) * (size_t)nn);
    }
    return LHQ_OK;
}

lhq_status lhq_zoh(const lhq_ss *ss, double T, double *phi, double *gamma, lhq_expm_work *w,
                   lhq_error *err)
{
    const int n = ss->nx, m = ss->nu, N = n + m;
    if (!(T > 0.0) || !isfinite(T))
        return lhq_error_set(err, LHQ_EVALUE, "zoh: the time step must be positive (got %g)", T);
    double M[LHQ_EXPM_MAX * LHQ_EXPM_MAX], E[LHQ_EXPM_MAX * LHQ_EXPM_MAX];
    memset(M, 0, sizeof(double) * (size_t)(N * N));
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            M[i * N + j] = LHQ_A(ss, i, j) * T;
        for (int j = 0; j < m; j++)
            M[i * N + n + j] = LHQ_B(ss, i, j) * T;
    }
    lhq_status st = lhq_expm(N, M, E, w, err);
    if (st)
        return st;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            phi[i * n + j] = E[i * N + j];
        for (int j = 0; j < m; j++)
            gamma[i * m + j] = E[i * N + n + j];
    }
    return LHQ_OK;
}
