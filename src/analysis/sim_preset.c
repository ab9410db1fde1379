/* loadhq — the period mode and the stand-in configuration of a preset's run
 * (include/loadhq/simpreset.h). */
#include "loadhq/simpreset.h"

#include <string.h>

int lhq_mode_kind_of(const char *name)
{
    for (int k = 1; k < LHQ_MODE_KIND_COUNT; k++)
        if (strcmp(lhq_mode_name((lhq_mode_kind)k), name) == 0)
            return k;
    return -1;
}

const lhq_mode *lhq_modes_find_named(const lhq_modal *m, const char *name)
{
    const int mk = lhq_mode_kind_of(name);
    return mk < 0 ? NULL : lhq_modes_find(m, (lhq_mode_kind)mk);
}

int lhq_sim_stand_in(const lhq_aircraft *ac, const lhq_ss *ss, int cfg, int input)
{
    const lhq_fcs *f = &ac->fcs;
    if (cfg < 0 || input < 0 || !f->simulate_as[cfg])
        return -1;
    for (int i = 0; i < f->nswitches; i++)
        if (f->open_while[i].active && (f->configs[cfg].switches & (1u << i)) &&
            strcmp(f->inputs[f->open_while[i].input].name, ss->u[input].name) == 0)
            return f->simulate_as[cfg] - 1;
    return -1;
}
