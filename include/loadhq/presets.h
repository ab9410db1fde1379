/* loadhq — named test inputs of an aircraft package (its `presets:`
 * section, docs/data-format.md): what `sim --preset` and `nlsim --preset`
 * fly, so that the inputs and their sizes are data, not code. */
#ifndef LOADHQ_PRESETS_H
#define LOADHQ_PRESETS_H

#include <stddef.h>

#include "loadhq/error.h"
#include "loadhq/limits.h"
#include "loadhq/export.h"
LHQ_BEGIN_DECLS

typedef enum { LHQ_PRESET_FOR_SIM = 0, LHQ_PRESET_FOR_NLSIM } lhq_preset_for;

typedef enum {
    LHQ_PRESET_STEP = 0,  /* held from t = 0 */
    LHQ_PRESET_PULSE,     /* of `period` (lhq_exc_samples) */
    LHQ_PRESET_DOUBLET,
    LHQ_PRESET_INITIAL    /* no input: the free response from a mode's eigenvector */
} lhq_preset_kind;

typedef struct {
    char name[LHQ_NAME_MAX];
    lhq_preset_for verb;        /* which time response flies it */
    lhq_preset_kind kind;
    int surface;                /* 0 delta_e, 1 delta_r, 2 delta_a: the input of the basic
                                   aircraft; -1 for an initial condition */
    char input[LHQ_NAME_MAX];   /* with a control system: this pilot input; "": the input
                                   that drives `surface` (lhq_input_for_surface) */
    double magnitude;           /* with a control system, in the pilot input's declared unit;
                                   NaN: not given */
    double surface_magnitude_deg; /* the basic aircraft, deg; NaN: not given */
    double travel_fraction;     /* > 0: a step of this fraction of the surface travel from
                                   neutral, into the turn (a roll); magnitudes unused */
    double period;              /* s; 0: from period_mode */
    char period_mode[LHQ_NAME_MAX]; /* a mode name (lhq_mode_name), or "" */
    char mode[LHQ_NAME_MAX];    /* initial: the mode, */
    char state[LHQ_NAME_MAX];   /* the state it is scaled on, */
    double value_deg;           /* and that state's value, deg (deg/s) */
} lhq_preset;

typedef struct {
    int n;
    lhq_preset p[LHQ_PRESETS_MAX];
} lhq_presets;

/* The preset `name` for `verb` into *out; else *out NULL and err set
 * ("FILE: presets: ...", source naming the file), naming the presets there
 * are (LHQ_EVALUE) or saying the file has none (LHQ_EMISSING). */
lhq_status lhq_preset_find(const lhq_presets *ps, const char *source, lhq_preset_for verb,
                           const char *name, const lhq_preset **out, lhq_error *err);

/* The names of verb's presets as "a, b, c or d" into buf (empty: none). */
void lhq_preset_names(const lhq_presets *ps, lhq_preset_for verb, char *buf, size_t len);

LHQ_END_DECLS

#endif
