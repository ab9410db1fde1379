/* loadhq — one operating point (see include/loadhq/pipeline.h). */
#include "loadhq/pipeline.h"

lhq_status lhq_point_model(const lhq_aircraft *ac, const lhq_turn_spec *spec, lhq_compat compat,
                           lhq_point *out, lhq_error *err)
{
    lhq_status st = lhq_trim_solve(ac, spec, compat, &out->trim, err);
    if (st)
        return st;
    st = lhq_linearize(ac, &out->trim, compat, &out->model, err);
    if (st)
        return st;
    if (compat & LHQ_COMPAT_ROUND5)
        lhq_ss_round(&out->model, 5); /* the printed matrices fed Table 3-1 */
    return LHQ_OK;
}

lhq_status lhq_point_run(const lhq_aircraft *ac, const lhq_turn_spec *spec, lhq_compat compat,
                         lhq_point *out, lhq_error *err)
{
    lhq_status st = lhq_point_model(ac, spec, compat, out, err);
    if (st)
        return st;
    return lhq_modes_analyze(&out->model, &out->modal, err);
}
