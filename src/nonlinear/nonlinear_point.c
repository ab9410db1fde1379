/* loadhq — a linear model at the non-linear trim (see include/loadhq/nlpoint.h). */
#include "loadhq/nlpoint.h"

#include <string.h>

lhq_status lhq_point_model_nltrim(const lhq_aircraft *ac, const lhq_turn_spec *spec,
                                  lhq_nltrim_lateral lateral, lhq_tables_mode tables,
                                  lhq_compat compat, int config, lhq_nlpoint_kind kind,
                                  lhq_nltrim *nt, lhq_point *out, lhq_error *err)
{
    lhq_status st;
    if ((st = lhq_nltrim_solve(ac, spec, lateral, tables, nt, err)) ||
        (st = lhq_nltrim_as_trim(ac, nt, tables, &out->trim, err)) ||
        (st = lhq_trim_check_data(ac, &out->trim, LHQ_BEYOND_TABLES, err)))
        return st;
    lhq_accel_rows acc;
    const lhq_nl_model m = {ac, tables, 0.0, 0, 0};
    if (kind == LHQ_NLPOINT_NUMERICAL) {
        if ((st = lhq_nl_linearize(&m, nt, &out->basic, err)))
            return st;
    } else {
        out->trim.compat = compat;
        if ((st = lhq_linearize(ac, &out->trim, compat, &out->basic, err)))
            return st;
    }
    if (config == LHQ_FCS_BASIC) {
        lhq_point_use_basic(out);
        return LHQ_OK;
    }
    if (kind == LHQ_NLPOINT_NUMERICAL) {
        if ((st = lhq_nl_accel_rows(&m, nt, &acc, err)))
            return st;
    } else {
        lhq_accel_rows_at(ac, &out->trim, &acc);
    }
    lhq_point_work ws; /* on the stack, as lhq_point_model's (pipeline.h) */
    return lhq_fcs_assemble(ac, &out->trim, &out->basic, &acc, config, compat, &ws.fcs,
                            &out->model, &out->surf, err);
}
