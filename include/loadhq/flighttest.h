/* loadhq — flight-test data (measured equilibrium and modal characteristics)
 * for side-by-side comparison with the predictions (docs/data-format.md). */
#ifndef LOADHQ_FLIGHTTEST_H
#define LOADHQ_FLIGHTTEST_H

#include "loadhq/error.h"

#include "loadhq/limits.h"
#include "loadhq/pipeline.h"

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

/* One prediction beside its measured value (seed Tables 4-2, 4-3). */
typedef struct {
    const char *what;         /* the quantity and its unit */
    double n;                 /* g */
    const char *fcs;          /* "trim" for an equilibrium, else the configuration */
    double pred, meas;
    int estimate;             /* the measured value is the pilot's estimate */
} lhq_ft_row;

/* At most 4 rows per equilibrium and 5 per mode. */
#define LHQ_FT_ROWS_MAX (9 * LHQ_FT_MAX)

/* The predictions of ac (compat) beside every measured value of ft (read
 * from ft_path, named in errors): the trim of each equilibrium, then the
 * short-period or dutch-roll mode and the parameters of each mode entry
 * (a mode not found gives no rows), into rows (LHQ_FT_ROWS_MAX), *nr of
 * them; work is the point analysed (src/analysis/flight_test_compare.c). */
lhq_status lhq_flighttest_compare(const lhq_aircraft *ac, lhq_compat compat,
                                  const lhq_flighttest *ft, const char *ft_path,
                                  lhq_point *work, lhq_ft_row *rows, int *nr, lhq_error *err);

LHQ_END_DECLS
#endif
