/* loadhq — a transfer function with its cancelling pole-zero pairs removed
 * (see include/loadhq/tf.h, lhq_tf_cancel). */
#include "loadhq/tf.h"

#include <complex.h>
#include <math.h>
#include <string.h>

/* |z - p| <= LHQ_TF_CANCEL_REL (1 + |p|): the rule lhq_tf_compute marks a
 * zero by (transfer_functions.c, tf_cancellations) */
static int cancels(double zr, double zi, double pr, double pi)
{
    return hypot(zr - pr, zi - pi) <= LHQ_TF_CANCEL_REL * (1.0 + hypot(pr, pi));
}

lhq_status lhq_tf_cancel(const lhq_tf *t, lhq_tf *out, lhq_error *err)
{
    if (t == out)
        return lhq_error_set(err, LHQ_EINVAL, "tf: cancel: the result must not overwrite "
                             "the transfer function");
    *out = *t;
    out->npoles = out->nzeros = out->ncancel = 0;
    memset(out->zero_cancels, 0, sizeof out->zero_cancels);
    if (t->identically_zero)
        return LHQ_OK; /* no roots to cancel: G = 0 */
    /* the pairing of tf_cancellations replayed: each marked zero, in order,
     * takes the first pole not yet taken within the tolerance */
    int used[LHQ_MAX_X] = {0};
    double complex ratio = 1.0; /* prod p/z over the removed pairs: the Bode gain's change */
    for (int z = 0; z < t->nzeros; z++) {
        if (!t->zero_cancels[z]) {
            out->zero_re[out->nzeros] = t->zero_re[z];
            out->zero_im[out->nzeros++] = t->zero_im[z];
            continue;
        }
        int p = 0;
        while (p < t->npoles &&
               (used[p] || !cancels(t->zero_re[z], t->zero_im[z], t->pole_re[p], t->pole_im[p])))
            p++;
        if (p == t->npoles)
            return lhq_error_set(err, LHQ_EVALUE, "tf: cancel: zero %d (%g%+gi) is marked as "
                                 "cancelling but no pole lies within %g of it", z + 1,
                                 t->zero_re[z], t->zero_im[z], LHQ_TF_CANCEL_REL);
        used[p] = 1;
        const double complex zc = t->zero_re[z] + I * t->zero_im[z];
        const double complex pc = t->pole_re[p] + I * t->pole_im[p];
        /* a pair at the origin leaves s^k and K_b as they are; elsewhere K_b
         * = K prod(-z)/prod(-p) loses the factor -z/-p */
        if (cabs(zc) > 0.0 && cabs(pc) > 0.0)
            ratio *= pc / zc;
    }
    for (int p = 0; p < t->npoles; p++)
        if (!used[p]) {
            out->pole_re[out->npoles] = t->pole_re[p];
            out->pole_im[out->npoles++] = t->pole_im[p];
        }
    /* the root-locus K multiplies monic factors: unchanged; the static gain
     * is G(0) of the same function (within the tolerance): kept as it was */
    out->bode_gain = t->bode_gain * creal(ratio);
    return LHQ_OK;
}
