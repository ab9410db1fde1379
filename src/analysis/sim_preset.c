/* loadhq — the period mode and the stand-in configuration of a preset's run
 * (include/loadhq/simpreset.h). */
#include "loadhq/simpreset.h"
#include "loadhq/eigvec.h"
#include "loadhq/sim.h"
#include "loadhq/units.h"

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

static int state_index(const lhq_ss *ss, const char *name)
{
    for (int i = 0; i < ss->nx; i++)
        if (strcmp(ss->x[i].name, name) == 0)
            return i;
    return -1;
}

lhq_status lhq_preset_x0(const lhq_aircraft *ac, const lhq_point *p, const lhq_preset *pr,
                         double value, double *x0, lhq_preset_x0_fail *why, lhq_error *e)
{
    lhq_preset_x0_fail w = LHQ_PRESET_X0_OK;
    const lhq_ss *ss = &p->model;
    const int mk = lhq_mode_kind_of(pr->mode), si = state_index(ss, pr->state);
    const lhq_mode *md = mk < 0 ? NULL : lhq_modes_find(&p->modal, (lhq_mode_kind)mk);
    const int n = ss->nx;
    lhq_eigvec ev;
    lhq_error ee;
    if (mk < 0)
        w = LHQ_PRESET_X0_NO_MODE_KIND;
    else if (si < 0)
        w = LHQ_PRESET_X0_NO_STATE;
    else if (!md || lhq_eigvec_of(ss, &p->modal, md, &ev, &ee) != LHQ_OK)
        w = LHQ_PRESET_X0_NO_MODE;
    else if (p->modal.vr[md->index * n + si] == 0.0)
        w = LHQ_PRESET_X0_NOT_MOVED;
    if (why)
        *why = w;
    if (w == LHQ_PRESET_X0_NO_MODE_KIND || w == LHQ_PRESET_X0_NO_STATE)
        return lhq_error_set(e, LHQ_EVALUE, "%s: presets.%s: '%s' is not a %s", ac->source,
                             pr->name, mk < 0 ? pr->mode : pr->state,
                             mk < 0 ? "mode" : "state of the model");
    if (w)
        return lhq_error_set(e, LHQ_EVALUE, "%s: presets.%s: no %s mode that moves %s",
                             ac->source, pr->name, pr->mode, pr->state);
    const double ref = p->modal.vr[md->index * n + si];
    const double scale = strncmp(ss->x[si].unit, "rad", 3) == 0 ? LHQ_DEG : 1.0;
    for (int i = 0; i < n; i++)
        x0[i] = p->modal.vr[md->index * n + i] / ref * (value * scale);
    return LHQ_OK;
}

int lhq_sim_first_phase(double period, double dt, int nsteps)
{
    const int ks = 2 * lhq_exc_samples(period, dt);
    return ks < nsteps ? ks : nsteps;
}
