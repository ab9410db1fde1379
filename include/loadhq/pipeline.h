/* loadhq — one operating point: trim, linear model, modal analysis.
 *
 * The CLI and the benchmark run exactly this sequence, so that the
 * compatibility profile is applied in one place.
 */
#ifndef LOADHQ_PIPELINE_H
#define LOADHQ_PIPELINE_H

#include "loadhq/trim.h"
#include "loadhq/linmodel.h"
#include "loadhq/modes.h"

typedef struct {
    lhq_trim trim;
    lhq_ss model;      /* rounded to 5 decimals under riemer1984 */
    lhq_modal modal;
} lhq_point;

/* Trim and linearize (no modal analysis). */
lhq_status lhq_point_model(const lhq_aircraft *ac, const lhq_turn_spec *spec,
                           lhq_compat compat, lhq_point *out, lhq_error *err);

/* Trim, linearize and analyse. */
lhq_status lhq_point_run(const lhq_aircraft *ac, const lhq_turn_spec *spec,
                         lhq_compat compat, lhq_point *out, lhq_error *err);

#endif
