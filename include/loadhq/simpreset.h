/* loadhq — what a preset's run needs beyond its input
 * (src/analysis/sim_preset.c), as `loadhq sim`, `loadhq nlsim` and the
 * report fly presets: the mode a preset takes its period from, the
 * configuration flown while its input is in, and the state an initial
 * condition starts from. */
#ifndef LOADHQ_SIMPRESET_H
#define LOADHQ_SIMPRESET_H

#include "loadhq/aircraft.h"
#include "loadhq/pipeline.h"
#include "loadhq/presets.h"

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

/* Why lhq_preset_x0 refused (LHQ_PRESET_X0_OK: it did not). */
typedef enum {
    LHQ_PRESET_X0_OK = 0,
    LHQ_PRESET_X0_NO_MODE_KIND, /* pr->mode names no mode kind */
    LHQ_PRESET_X0_NO_STATE,     /* pr->state is not a state of the model */
    LHQ_PRESET_X0_NO_MODE,      /* the analysis found no such mode */
    LHQ_PRESET_X0_NOT_MOVED     /* the mode's eigenvector does not move the state */
} lhq_preset_x0_fail;

/* The initial condition of preset pr (kind LHQ_PRESET_INITIAL) at point p:
 * the real part of the mode's eigenvector scaled so that the state has
 * `value` (deg for an angle or a rate in rad, else the state's unit) into
 * x0.  LHQ_EVALUE with e naming ac->source and the preset when refused,
 * and *why (may be NULL) the reason. */
lhq_status lhq_preset_x0(const lhq_aircraft *ac, const lhq_point *p, const lhq_preset *pr,
                         double value, double *x0, lhq_preset_x0_fail *why, lhq_error *e);

/* The last sample of a run's first phase when a stand-in configuration
 * flies while the input is in (lhq_sim_stand_in): two of the input's
 * periods (a doublet's length, lhq_exc_samples at step dt), at most nsteps;
 * the configuration itself flies the rest. */
int lhq_sim_first_phase(double period, double dt, int nsteps);

LHQ_END_DECLS

#endif
