/* loadhq — the MIL-F-8785C inputs of one analysed point
 * (src/criteria/hq_inputs.c), as `loadhq hq` and the report evaluate them. */
#ifndef LOADHQ_HQINPUTS_H
#define LOADHQ_HQINPUTS_H

#include "loadhq/hqparams.h"
#include "loadhq/milspec.h"
#include "loadhq/pipeline.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

/* The criteria's inputs from p's modes and its handling-qualities
 * parameters h; a mode not found gives NaN.  No step roll: the times to
 * bank and p_osc_ratio are NaN, speed_range -1 (the caller fills them when
 * it flies one). */
void lhq_hq_inputs_at(const lhq_point *p, const lhq_hqparams *h, lhq_hq_inputs *in);

LHQ_END_DECLS

#endif
