/* loadhq — a non-linear step roll beside the linear prediction, as
 * `loadhq nlsim` and the report fly it (src/nonlinear/nonlinear_roll_run.c):
 * the non-linear model from its trim (lhq_nlsim_each) and the linear model
 * at the linear trim fed the same input history sample by sample, the roll
 * measurements of both (lhq_roll_acc_*), and the strip chart's curves.
 * Nothing of the run is stored: it is flown once for the summary and the
 * curves, again only as far as needed for the roll time constant (its 63 %
 * level needs the peak first), and as often as a caller wants the rows.  The
 * integration is deterministic, so every pass sees bit-identical samples. */
#ifndef LOADHQ_NLROLL_H
#define LOADHQ_NLROLL_H

#include "loadhq/nlsim.h"
#include "loadhq/linmodel.h"
#include "loadhq/pipeline.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

/* One run: the linear model at the linear trim, the non-linear spec, the input. */
typedef struct {
    const lhq_aircraft *ac;
    const lhq_point *pt;      /* the linear model at the linear trim */
    lhq_nlsim_spec s;         /* its input is lhq_nlroll_input on this run */
    lhq_excitation ex;        /* the input, on ex.input */
    lhq_expm_work *w;
    double dt, release_at, t_end, trim_u[3], x0[LHQ_NL_NX];
    int nsteps, nu, basic, sj; /* sj: the surface shown (0 delta_e, 1 delta_r, 2 delta_a) */
} lhq_nlroll_run;

/* The run of `ex` from the non-linear trim t (and the linear point pt at the
 * linear trim): dt, duration (s) and release_at (s, <= 0: never); fc NULL for
 * the basic aircraft.  r must stay where it is while it flies (its spec's
 * input refers to it). */
void lhq_nlroll_init(lhq_nlroll_run *r, const lhq_aircraft *ac, lhq_tables_mode tm,
                     const lhq_nltrim *t, const lhq_point *pt, const lhq_nlfcs *fc,
                     lhq_expm_work *w, const lhq_excitation *ex, int sj, double dt,
                     double duration, double release_at);

/* Row k of the input history both models fly (run: an lhq_nlroll_run; the
 * basic aircraft's surfaces saturated here): the spec's input function. */
void lhq_nlroll_input(void *run, int k, double *u);

/* Sample k: the non-linear row, the linear model's state and input; non-zero: stop. */
typedef int (*lhq_nlroll_sample_fn)(void *arg, int k, const double *row, const double *lx,
                                    const double *lu);

/* One flight of both models, sample by sample into fn (st may be NULL). */
lhq_status lhq_nlroll_pass(const lhq_nlroll_run *r, lhq_nlroll_sample_fn fn, void *arg,
                           lhq_nlsim_stats *st, lhq_error *e);

/* The strip chart's curves (deg, deg/s), decimated to every stride-th sample
 * (at most LHQ_NLROLL_PLOT_MAX: 12 MB however long the run): y the
 * non-linear model, y2 the linear; panels phi, p, r, beta, alpha, the
 * surface sj, delta_r. */
#define LHQ_NLROLL_PLOT_MAX 100001
typedef struct {
    int stride, npts;
    double *t, *y[7], *y2[7];
} lhq_nlroll_curves;

/* NULL: out of memory. */
lhq_nlroll_curves *lhq_nlroll_curves_alloc(int nsteps);
void lhq_nlroll_curves_free(lhq_nlroll_curves *c);

/* What the summary shows (angles rad, from the trim). */
typedef struct {
    const lhq_nlroll_run *r;
    lhq_roll_acc n, l;        /* non-linear, linear */
    int saturated, over;      /* samples at a surface limit, beyond one */
    double lin_peak_surf, lin_peak_dr, nl_peak_dr, peak_nl;
    lhq_nlsim_stats st;
} lhq_nlroll_summary;

/* Passes one and (need_tau: the roll time constants wanted) two: the
 * summary, and the curves when cv is not NULL (from lhq_nlroll_curves_alloc
 * of r->nsteps), every error found before a caller writes anything. */
lhq_status lhq_nlroll_summarize(const lhq_nlroll_run *r, int need_tau, lhq_nlroll_curves *cv,
                                lhq_nlroll_summary *sm, lhq_error *e);

LHQ_END_DECLS

#endif
