/* loadhq — single-input single-output transfer functions and frequency
 * response of a state-space model.
 *
 * Outputs are rows y = c x + d u built from an operating point: any state,
 * n_z (normal load factor, at the cg or at a station x ft ahead of it:
 * "n_z@7"), a_y (lateral specific force, ft/s^2, likewise "a_y@7"), gamma
 * (flight-path angle), the surfaces delta_e, delta_r, delta_a; inputs are
 * the model's inputs.  Zeros are the finite generalized eigenvalues of the
 * system pencil [[A b][c d]] - s [[I 0][0 0]] (LAPACK dggev); zeros that
 * coincide with poles are reported as cancelled. */
#ifndef LOADHQ_TF_H
#define LOADHQ_TF_H

#include "loadhq/pipeline.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

typedef struct {
    char name[LHQ_NAME_MAX];
    char unit[LHQ_NAME_MAX];
    double c[LHQ_MAX_X];
    double d[LHQ_MAX_U];
} lhq_output;

/* Output row `name` of the point's model; LHQ_EVALUE for an unknown name or
 * a station farther than LHQ_STATION_SPANS spans from the cg. */
lhq_status lhq_output_row(const lhq_aircraft *ac, const lhq_point *p, const char *name,
                          lhq_output *out, lhq_error *err);

/* Index of the model input `name`, or -1. */
int lhq_input_index(const lhq_ss *ss, const char *name);

typedef struct {
    int npoles, nzeros, ncancel;
    double pole_re[LHQ_MAX_X], pole_im[LHQ_MAX_X];
    double zero_re[LHQ_MAX_X + 1], zero_im[LHQ_MAX_X + 1];
    int zero_cancels[LHQ_MAX_X + 1];  /* 1: this zero coincides with a pole */
    double gain;          /* root-locus form K: G = K prod(s - z) / prod(s - p) */
    double bode_gain;     /* Bode form: G = K_b s^k prod(1 - s/z) / prod(1 - s/p) over nonzero roots */
    int origin_order;     /* k: zeros minus poles at the origin */
    double static_gain;   /* G(0); NaN when a pole sits at the origin (k < 0) */
    int identically_zero; /* no path from the input to the output */
} lhq_tf;

/* Poles, zeros and gains of output row `y` against model input `in`. */
lhq_status lhq_tf_compute(const lhq_ss *ss, const lhq_output *y, int in, lhq_tf *out,
                          lhq_error *err);

/* Only the zeros (and which cancel a pole) of lhq_tf_compute, by the same
 * operations, against the poles given (ss->nx of them: the eigenvalues of
 * ss's A from the modal analysis, the same bits as lhq_tf_compute's, dgeev's
 * eigenvalues not depending on whether it computes vectors): no dgeev and no
 * gain; gain, bode_gain and static_gain are NaN.  A non-finite pole or zero
 * is an error, as in lhq_tf_compute. */
lhq_status lhq_tf_zeros(const lhq_ss *ss, const lhq_output *y, int in, const double *pole_re,
                        const double *pole_im, lhq_tf *out, lhq_error *err);

/* Frequency response by one Hessenberg reduction of A (LAPACK dgehrd) and an
 * O(n^2) Hessenberg solve per frequency (Laub 1981; ab and rhs hold its
 * real and imaginary parts): workspace owned by the caller. */
typedef struct {
    int n;
    double h[LHQ_MAX_X * LHQ_MAX_X];  /* Hessenberg form, column-major */
    double b[LHQ_MAX_X], c[LHQ_MAX_X], d;
    double ab[2 * (LHQ_MAX_X + 2) * LHQ_MAX_X]; /* complex band storage */
    double rhs[2 * LHQ_MAX_X];
    int ipiv[LHQ_MAX_X];
    double tau[LHQ_MAX_X], work[64 * LHQ_MAX_X];
} lhq_freq_work;

lhq_status lhq_freq_prepare(const lhq_ss *ss, const lhq_output *y, int in, lhq_freq_work *w,
                            lhq_error *err);

/* G(j omega) as (re, im); LHQ_ESINGULAR at a pole on the j omega axis,
 * LHQ_EVALUE when the response is not finite. */
lhq_status lhq_freq_eval(lhq_freq_work *w, double omega, double *re, double *im);

/* Magnitude (dB) and phase (deg) at omega, the phase on the branch given by
 * the poles and zeros (continuous except where a pole or zero lies on the
 * j omega axis), not by the sampled curve.  LHQ_ESINGULAR at a pole on the
 * axis, LHQ_EVALUE when either is not finite. */
lhq_status lhq_bode_point(lhq_freq_work *w, const lhq_tf *tf, double omega, double *mag_db,
                          double *phase_deg);

/* The branch of a phase curve (issue 14 item 4; docs/figures.md, "Phase"). */
typedef enum {
    /* each factor's argument continuous in omega, the curve shifted by the
     * multiple of 360 deg that puts its phase at its lowest frequency in
     * (-180, 180] */
    LHQ_PHASE_CONVENTIONAL = 0,
    /* lhq_bode_point's, as the seed drew its Figures F1-F46 (riemer1984) */
    LHQ_PHASE_SEED
} lhq_phase_branch;

/* A curve: magnitude (dB) and phase (deg) at omega[0 .. n-1] on `branch`
 * (the seed branch: lhq_bode_point's values bit for bit).  A pole on the
 * j omega axis at omega[i]: mag_db[i] and phase_deg[i] NaN (a gap), and the
 * lowest frequency is that of the finite points.  LHQ_EVALUE when the
 * response at a point is not finite, *bad its index (-1 otherwise).  No
 * allocation. */
lhq_status lhq_bode_curve(lhq_freq_work *w, const lhq_tf *tf, lhq_phase_branch branch, int n,
                          const double *omega, double *mag_db, double *phase_deg, int *bad);

/* Zeros that cancel a pole: lhq_tf_compute marks a zero (zero_cancels) when
 * it lies within LHQ_TF_CANCEL_REL (1 + |p|) of a pole p not yet taken, each
 * pole once, zeros in order: a relative tolerance, not a limit (the roots of
 * a model with exactly cancelling blocks agree to ~1e-12; a near-cancellation
 * by 1e-4 is a dipole, kept). */
#define LHQ_TF_CANCEL_REL 1e-6

/* t with the cancelled pairs removed: the marked zeros and the poles they
 * cancel (the same pairing), ncancel 0.  The root-locus gain and the static
 * gain are kept (the same function); the Bode-form gain loses the removed
 * pairs' factors p/z.  LHQ_EVALUE when a marked zero has no pole within the
 * tolerance (t not from lhq_tf_compute/lhq_tf_zeros); out must not be t. */
lhq_status lhq_tf_cancel(const lhq_tf *t, lhq_tf *out, lhq_error *err);

LHQ_END_DECLS
#endif
