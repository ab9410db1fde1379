/* loadhq — steady level turn trim (Appendix D, "Delta Alpha Solver").
 *
 * Given a load factor (stability axes, as the seed), a bank angle or a turn
 * rate, find the change in alpha and elevator from the 1 g trim (eqs
 * D23-D33), the turn rate (D16), the body-axis attitude, load factor and
 * rates (D34-D53), and the lateral trim beta, delta_r, delta_a (D54/D55).
 * Derivatives are re-read from their alpha tables at the new alpha and the
 * solution iterated until alpha no longer moves.
 */
#ifndef LOADHQ_TRIM_H
#define LOADHQ_TRIM_H

#include "loadhq/aircraft.h"

typedef enum {
    LHQ_TURN_LOAD_FACTOR = 0,  /* value: n (stability axes), >= 1 */
    LHQ_TURN_BANK = 1,         /* value: stability-axis bank angle, rad */
    LHQ_TURN_RATE = 2          /* value: turn rate psi-dot, rad/s */
} lhq_turn_kind;

typedef struct {
    lhq_turn_kind kind;
    double value;
} lhq_turn_spec;

typedef struct {
    double n;             /* stability-axis load factor */
    double dalpha, dde;   /* change from the 1 g trim, rad (Table 2-2) */
    double alpha, de;     /* equilibrium alpha and elevator, rad */
    double phi_s;         /* stability-axis bank, rad (acos 1/n) */
    double phi;           /* body-axis bank, rad */
    double theta;         /* pitch attitude, rad */
    double n_body;        /* body-axis normal load factor */
    double turn_rate;     /* psi-dot, rad/s */
    double p, q, r;       /* body-axis rates, rad/s */
    double beta, dr, da;  /* lateral trim, rad */
    double CL_e, CD_e;    /* trim lift and drag coefficients (CL_e = n W/(qbar S), eq D19) */
    int iterations;       /* alpha-table re-reads until converged */
    lhq_coeffs coeffs;    /* stability-axis derivatives at alpha */
    lhq_compat compat;    /* profile the trim was solved under */
} lhq_trim;

/* Largest load factor accepted before the tables are even consulted. */
#define LHQ_TRIM_N_MAX 15.0

/* The load factor, stability-axis bank and turn rate of a turn (eqs D16,
 * D19), with the checks of lhq_trim_solve (n >= 1, |phi| < 90 deg, ...). */
lhq_status lhq_turn_resolve(const lhq_aircraft *ac, const lhq_turn_spec *spec, double *n,
                            double *phi_s, double *turn_rate, lhq_error *err);

lhq_status lhq_trim_solve(const lhq_aircraft *ac, const lhq_turn_spec *spec,
                          lhq_compat compat, lhq_trim *out, lhq_error *err);

#endif
