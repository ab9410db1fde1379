/* loadhq — internal to the library: the one wording of "a derivative table
 * does not reach this alpha", used by every reader of the tables (the
 * aerodynamic model, the trim's chord means). */
#ifndef LOADHQ_MODEL_DERIVATIVES_H
#define LOADHQ_MODEL_DERIVATIVES_H

#include "loadhq/aircraft.h"

/* LHQ_ERANGE: "FILE: derivatives.KEY: CONTEXTalpha A deg is outside the
 * table (LO to HI deg) and the file does not allow extrapolation"; context
 * is "" or ends with a space ("at n = 3.5 the trim "). */
lhq_status lhq_deriv_range_error(const lhq_aircraft *ac, lhq_deriv_id id, const char *context,
                                 double alpha, lhq_error *err);

#endif
