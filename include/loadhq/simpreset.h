/* loadhq — what a preset's run needs beyond its input
 * (src/analysis/sim_preset.c), as `loadhq sim`, `loadhq nlsim` and the
 * report fly presets: the mode a preset takes its period from, and the
 * configuration flown while its input is in. */
#ifndef LOADHQ_SIMPRESET_H
#define LOADHQ_SIMPRESET_H

#include "loadhq/aircraft.h"
#include "loadhq/pipeline.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

/* The kind whose lhq_mode_name is `name`; -1: no kind has that name. */
int lhq_mode_kind_of(const char *name);

/* The mode of m named `name` (a preset's period_mode); NULL: no such mode
 * kind, or the analysis did not find it. */
const lhq_mode *lhq_modes_find_named(const lhq_modal *m, const char *name);

/* The configuration flown while a preset's input `input` of model ss is in:
 * the file's flight_control.simulate_as of configuration cfg when that
 * input opens one of cfg's switches (open_while: the linear model cannot
 * open it mid-run); -1: cfg throughout. */
int lhq_sim_stand_in(const lhq_aircraft *ac, const lhq_ss *ss, int cfg, int input);

LHQ_END_DECLS

#endif
