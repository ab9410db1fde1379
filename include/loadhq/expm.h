/* loadhq — matrix exponential and zero-order-hold discretization.
 *
 * exp(A) by scaling and squaring with Pade approximants (Higham 2005, "The
 * scaling and squaring method for the matrix exponential revisited", SIAM
 * J. Matrix Anal. Appl. 26(4)): degree 3, 5, 7, 9 or 13 chosen from the
 * 1-norm, products with BLAS, the Pade solve with LAPACK.  Written once and
 * used for the seed's state transition matrix (eqs D66-D68) in place of its
 * truncated series. */
#ifndef LOADHQ_EXPM_H
#define LOADHQ_EXPM_H

#include "loadhq/linmodel.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

#define LHQ_EXPM_MAX (LHQ_MAX_X + LHQ_MAX_U)

/* Caller-owned workspace (no allocation per call). */
typedef struct {
    double a2[LHQ_EXPM_MAX * LHQ_EXPM_MAX], a4[LHQ_EXPM_MAX * LHQ_EXPM_MAX];
    double a6[LHQ_EXPM_MAX * LHQ_EXPM_MAX], u[LHQ_EXPM_MAX * LHQ_EXPM_MAX];
    double v[LHQ_EXPM_MAX * LHQ_EXPM_MAX], t[LHQ_EXPM_MAX * LHQ_EXPM_MAX];
    double p[LHQ_EXPM_MAX * LHQ_EXPM_MAX], q[LHQ_EXPM_MAX * LHQ_EXPM_MAX];
    int ipiv[LHQ_EXPM_MAX];
} lhq_expm_work;

/* Largest accepted commutator residual |A E - E A| / (2 |A| |E|) (1-norms) of
 * a computed E = exp(A): the true exponential commutes with A, a computed one
 * to rounding times the exponential's condition number. */
#define LHQ_EXPM_RESIDUAL_MAX 1e-8

/* Most squarings accepted (a balanced 1-norm up to 2^60 theta_13 = 6e18): beyond,
 * entries of ordinary size are below the rounding of the huge ones and are
 * lost, so the matrix is refused rather than exponentiated. */
#define LHQ_EXPM_MAX_SQUARINGS 60

/* out = exp(a) for the n x n row-major matrix a (n <= LHQ_EXPM_MAX); out
 * may not alias a.  A badly scaled a is balanced first (a diagonal scaling by
 * powers of 2, undone exactly) when that lowers the number of squarings.
 * LHQ_EVALUE for a non-finite input, a matrix needing more than
 * LHQ_EXPM_MAX_SQUARINGS squarings, an exponential that overflows, or one
 * that fails the commutator check (LHQ_EXPM_RESIDUAL_MAX): never a
 * non-finite or unchecked matrix. */
lhq_status lhq_expm(int n, const double *a, double *out, lhq_expm_work *w, lhq_error *err);

/* Phi = exp(A T), Gamma = int_0^T exp(A s) ds B, from one exponential of
 * [[A, B], [0, 0]] T (exact for inputs held over each step). */
lhq_status lhq_zoh(const lhq_ss *ss, double T, double *phi, double *gamma, lhq_expm_work *w,
                   lhq_error *err);

LHQ_END_DECLS
#endif
