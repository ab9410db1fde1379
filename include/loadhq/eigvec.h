/* loadhq — eigenvectors as the seed presents them (Tables 3-2..3-6).
 *
 * The right eigenvector of a mode, for the eigenvalue with positive
 * imaginary part, in dimensional states and in the non-dimensional states
 * of eqs 3.1-3.4 (V/Ve, q c/2Ve, p b/2Ve, r b/2Ve, angles in rad).
 * Magnitudes are normalized by the reference state: theta for the
 * phugoid, alpha for the short period, phi for the lateral modes.  Phases
 * are degrees counter-clockwise from the positive real axis, measured from
 * the reference component (which is at 0 deg): an eigenvector's absolute
 * phase is arbitrary, the seed's tables carry its solver's. */
#ifndef LOADHQ_EIGVEC_H
#define LOADHQ_EIGVEC_H

#include "loadhq/modes.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

typedef struct {
    int n;
    int ref;                          /* reference state index */
    double re[LHQ_MAX_X], im[LHQ_MAX_X];  /* dimensional, reference component = 1 */
    double mag[LHQ_MAX_X];            /* non-dimensional magnitude / reference's */
    double phase_deg[LHQ_MAX_X];      /* in [0, 360), reference at 0 */
} lhq_eigvec;

/* Reference state of a mode kind (theta, alpha or phi). */
int lhq_eigvec_reference(lhq_mode_kind k);

lhq_status lhq_eigvec_of(const lhq_ss *ss, const lhq_modal *m, const lhq_mode *md,
                         lhq_eigvec *out, lhq_error *err);

LHQ_END_DECLS
#endif
