/* loadhq — flight-test data (measured equilibrium and modal characteristics)
 * for side-by-side comparison with the predictions (docs/data-format.md). */
#ifndef LOADHQ_FLIGHTTEST_H
#define LOADHQ_FLIGHTTEST_H

#include "loadhq/error.h"

#include "loadhq/limits.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

/* One measured quantity: NaN where the table has no value. */
typedef struct {
    double n, weight, alpha_deg, p_deg_s, q_deg_s, r_deg_s, elevator_deg;
} lhq_ft_equilibrium;

typedef struct {
    char mode[LHQ_NAME_MAX];   /* short_period | dutch_roll */
    char fcs[LHQ_NAME_MAX];
    double n, omega_n, zeta, t_d, n_alpha, phi_beta;
    int pilot_estimate;
} lhq_ft_mode;

typedef struct {
    char name[LHQ_TITLE_MAX];
    int neq, nmodes;
    lhq_ft_equilibrium eq[LHQ_FT_MAX];
    lhq_ft_mode modes[LHQ_FT_MAX];
} lhq_flighttest;

lhq_status lhq_flighttest_load(const char *path, lhq_flighttest *ft, lhq_error *err);

LHQ_END_DECLS
#endif
