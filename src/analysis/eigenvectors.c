/* loadhq — eigenvectors as the seed presents them (see include/loadhq/eigvec.h). */
#include "loadhq/eigvec.h"

#include <math.h>

int lhq_eigvec_reference(lhq_mode_kind k)
{
    switch (k) {
    case LHQ_MODE_PHUGOID: return LHQ_X_THETA;
    case LHQ_MODE_SHORT_PERIOD: return LHQ_X_ALPHA;
    default: return LHQ_X_PHI; /* dutch roll, roll, spiral (Tables 3-4..3-6) */
    }
}

lhq_status lhq_eigvec_of(const lhq_ss *ss, const lhq_modal *m, const lhq_mode *md,
                         lhq_eigvec *out, lhq_error *err)
{
    const int n = m->n, j = md->index;
    if (ss->nx != n || j < 0 || j >= n || ss->n_aircraft < LHQ_NX_AIRCRAFT)
        return lhq_error_set(err, LHQ_EINVAL, "eigvec: mode and model do not match");
    const int pair = md->oscillatory;
    out->n = n;
    out->ref = lhq_eigvec_reference(md->kind);
    double vr[LHQ_MAX_X] = {0}, vi[LHQ_MAX_X] = {0};
    for (int k = 0; k < n; k++) {
        vr[k] = m->vr[j * n + k];
        vi[k] = pair ? m->vr[(j + 1) * n + k] : 0.0;
    }
    /* dimensional: divide by the reference component */
    double rr = vr[out->ref], ri = vi[out->ref], d = rr * rr + ri * ri;
    if (!(d > 0.0)) {
        /* the mode does not move its reference state (e.g. a lateral mode
         * wings level in a longitudinal model): fall back to the largest */
        int big = 0;
        for (int k = 1; k < n; k++)
            if (hypot(vr[k], vi[k]) > hypot(vr[big], vi[big]))
                big = k;
        out->ref = big;
        rr = vr[big];
        ri = vi[big];
        d = rr * rr + ri * ri;
    }
    const double sref = ss->xscale[out->ref];
    for (int k = 0; k < n; k++) {
        double a = (vr[k] * rr + vi[k] * ri) / d, b = (vi[k] * rr - vr[k] * ri) / d;
        out->re[k] = a;
        out->im[k] = b;
        out->mag[k] = hypot(a, b) * ss->xscale[k] / sref;
        double ph = atan2(b, a) / LHQ_DEG;
        if (ph < 0.0)
            ph += 360.0;
        if (out->mag[k] < 1e-12 || ph >= 359.9999999)
            ph = 0.0;
        out->phase_deg[k] = ph;
    }
    return LHQ_OK;
}
