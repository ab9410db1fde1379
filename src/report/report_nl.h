/* loadhq report — the non-linear step rolls: one run of both models and
 * its summary (report_nlsim.c), written by report_nonlinear.c.  Internal
 * to the report layer. */
#ifndef LOADHQ_REPORT_NL_H
#define LOADHQ_REPORT_NL_H

#include "report/report_page.h"

#include "loadhq/nlmodel.h"
#include "loadhq/nlsim.h"
#include "loadhq/sim.h"

/* One run: the linear model at the linear trim, the non-linear spec, the input. */
typedef struct {
    const lhq_aircraft *ac;
    const lhq_point *pt;
    lhq_nlsim_spec s;       /* its input is the report's nl_input */
    lhq_excitation ex;      /* the preset's input, on ex.input */
    lhq_expm_work *w;
    double dt, release_at, t_end, n, trim_u[3], x0[LHQ_NL_NX];
    int nsteps, nu, basic, sj;
    const char *fname, *preset;
} lhq_rep_nlrun;

/* What the summary shows. */
typedef struct {
    const lhq_rep_nlrun *r;
    lhq_roll_acc n, l;      /* non-linear, linear */
    int saturated, over;
    double lin_peak_surf, lin_peak_dr, nl_peak_dr, peak_nl;
    lhq_nlsim_stats st;
} lhq_rep_nlsum;

/* Row k of the input history both models fly (r: the run; the basic
 * aircraft's surfaces saturated here): the spec's input function. */
void lhq_rep_nl_input(void *r, int k, double *u);

/* Fly r (twice at most), fill the summary, draw the figure at path. */
lhq_status lhq_rep_nl_summarize(const lhq_rep_nlrun *r, const char *path, lhq_rep_nlsum *sm,
                                lhq_error *e);

#endif
