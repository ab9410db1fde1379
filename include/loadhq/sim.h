/* loadhq — linear time response by exact zero-order-hold discretization
 * x[k+1] = Phi x[k] + Gamma u[k] (eqs D66-D68), inputs held over each step. */
#ifndef LOADHQ_SIM_H
#define LOADHQ_SIM_H

#include "loadhq/eigvec.h"
#include "loadhq/expm.h"
#include "loadhq/tf.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

/* The bank angles a step roll is timed through (t_bank of lhq_roll_step), deg:
 * 30, 45, 50, 60, 90 and 25 (25 last so that the older indices stay; Class II-C
 * Category C of MIL-F-8785C Table IX asks for 25). */
#define LHQ_N_BANK 6
extern const double lhq_bank_angles[LHQ_N_BANK];

typedef enum {
    LHQ_EXC_NONE = 0,  /* initial condition only */
    LHQ_EXC_STEP,      /* M from t = 0 */
    LHQ_EXC_PULSE,     /* NI = floor(P / 2T) samples at +M (program lines 650-940) */
    LHQ_EXC_DOUBLET,   /* NI samples at +M, then NI at -M */
    LHQ_EXC_IMPULSE,   /* an impulse of area M: x(0+) = x0 + B M */
    LHQ_EXC_TABLE      /* a time history: row k of `table` (every input) held
                          over [kT, (k+1)T), the last row after the table */
} lhq_exc_kind;

typedef struct {
    lhq_exc_kind kind;
    int input;          /* model input index */
    double magnitude;   /* in the input's unit */
    double period;      /* s, for pulse and doublet */
    const double *table; /* LHQ_EXC_TABLE: ntable rows of nu values, model units */
    int ntable;
} lhq_excitation;

/* Samples at +M of a pulse or doublet of period P at step T. */
int lhq_exc_samples(double period, double T);

/* The input held over [kT, (k+1)T). */
double lhq_exc_value(const lhq_excitation *x, double T, int k);

/* Factor from the unit a user gives input j in (--magnitude, --input-csv,
 * --roll-input) to the model's: the surfaces delta_e, delta_r, delta_a (in rad,
 * the basic aircraft's inputs; no pilot input may take these names) are given
 * in degrees, LHQ_DEG; the pilot inputs of the flight_control section in their
 * declared unit, whatever it is (lb, in, rad, deg), 1, since the gains are
 * written per that unit. */
double lhq_input_user_scale(const lhq_ss *ss, int j);

/* Read a time history of the inputs from a CSV file: a header `t_s` then
 * input names of the model (any subset, any order; inputs not named stay
 * zero), then rows of numbers with time increasing, each column in the
 * unit of lhq_input_user_scale (as --magnitude).  The history is
 * sampled at t = kT, k = 0..nsteps, by linear interpolation (zero before the
 * first time, the last value after the last), into table ((nsteps+1) x nu).
 * Errors name the file, line and column. */
lhq_status lhq_input_csv(const char *path, const lhq_ss *ss, double dt, int nsteps,
                         double *table, lhq_error *err);

/* Add to x0 the initial condition that excites only mode `kind`: the real
 * part of its eigenvector v scaled so that state `state` starts at `value`,
 * x0 += Re(v / v_state) value (seed Figures G24-G31).  Dividing by the
 * complex component first makes that component real.  An error when the
 * model has no such mode or the mode does not move that state. */
lhq_status lhq_mode_ic(const lhq_ss *ss, const lhq_modal *modal, lhq_mode_kind kind, int state,
                       double value, double *x0, lhq_error *err);

/* A simulation one sample at a time, so that a caller can use each sample as
 * it is produced and keep no history (memory independent of nsteps).  The
 * caller owns the struct; lhq_sim_begin validates the run, discretizes once
 * and sets sample 0; lhq_sim_step advances to the next.  At sample k, x is
 * the state at t = kT and u the input held over [kT, (k+1)T).  The
 * excitation (and its table) must outlive the stepper. */
typedef struct {
    const lhq_ss *ss;
    const lhq_excitation *ex;
    double dt;
    int nsteps, k;
    double phi[LHQ_MAX_X * LHQ_MAX_X], gam[LHQ_MAX_X * LHQ_MAX_U];
    double x[LHQ_MAX_X], u[LHQ_MAX_U];
} lhq_sim_stepper;

lhq_status lhq_sim_begin(lhq_sim_stepper *s, const lhq_ss *ss, const lhq_excitation *ex,
                         const double *x0, double dt, int nsteps, lhq_expm_work *w,
                         lhq_error *err);

/* The outputs at the current sample, y = c x + d u. */
void lhq_sim_outputs(const lhq_sim_stepper *s, const lhq_output *outs, int nout, double *y);

/* Advance to sample k + 1 (k < nsteps); an error when the response overflows. */
lhq_status lhq_sim_step(lhq_sim_stepper *s, lhq_error *err);

/* Simulate nsteps steps of dt from x0 (NULL: zero).  Writes the state at
 * every sample to xs ((nsteps+1) x nx, may be NULL) and the outputs to ys
 * ((nsteps+1) x nout, y = c x + d u[k]).  The workspace is the caller's. */
lhq_status lhq_sim_run(const lhq_ss *ss, const lhq_excitation *ex, const double *x0, double dt,
                       int nsteps, const lhq_output *outs, int nout, double *xs, double *ys,
                       lhq_expm_work *w, lhq_error *err);

/* A step roll command of `magnitude` on input `input` (MIL-F-8785C 3.3.4,
 * 3.3.2.2): the time to bank through lhq_bank_angles (30, 45, 50, 60, 90 and
 * 25 deg; linear interpolation between samples; NaN when not reached within
 * `duration`),
 * and the roll-rate oscillation ratio, the first minimum of p after its
 * first peak over that peak (1 when p does not oscillate). */
/* The same two measures from sampled bank angle and roll rate (every
 * `stride`-th value from phi and p, ns + 1 samples dt apart), relative to
 * phi0 and p0: shared by the linear and the non-linear step rolls. */
/* A roll response is negligible ("no roll": its metrics are NaN) when the
 * peak roll rate is below this fraction of the peak angular rate |p|, |q|,
 * |r| of the same run, e.g. p from rounding in a pitch doublet. */
#define LHQ_ROLL_NEGLIGIBLE 1e-6

void lhq_roll_metrics(const double *phi, const double *p, size_t stride, int ns, double dt,
                      double phi0, double p0, double t_bank[LHQ_N_BANK], double *p_ratio);

lhq_status lhq_roll_step(const lhq_ss *ss, int input, double magnitude, double dt,
                         double duration, double t_bank[LHQ_N_BANK], double *p_ratio, lhq_expm_work *w,
                         lhq_error *err);

/* ---- A roll response measured sample by sample (src/analysis/roll_response.c)
 * without keeping its history: lhq_roll_acc_add (and lhq_roll_acc_rates) at
 * every sample of a first pass, lhq_roll_acc_settle after it, then
 * lhq_roll_acc_tau at every sample of a second pass until it returns 1 (the
 * 63.2 % level needs the peak first).  Angles and rates from the trim, rad,
 * rad/s.  A roll rate below LHQ_ROLL_NEGLIGIBLE of the peak |p|, |q|, |r|
 * (e.g. a pitch doublet: p is rounding noise) is "no roll": tau and the
 * times to bank are NaN. */

/* The roll-mode time constant is the time |p| first reaches this fraction of
 * its peak: 1 - 1/e to the three figures the seed uses, which for a
 * first-order roll p_ss (1 - e^(-t/tau)) is tau ln(1/.368) = 1.0005 tau. */
#define LHQ_ROLL_TAU_LEVEL 0.632

typedef struct {
    double peak_beta, peak_p, pk, w_peak; /* |beta|, |p| to t_end, |p|, max |p|,|q|,|r| */
    double tau, t_bank[LHQ_N_BANK];       /* s; NaN: not reached or no roll */
    double phi_prev, p_prev, t_prev;
    int tau_done;
} lhq_roll_acc;

void lhq_roll_acc_init(lhq_roll_acc *a);

/* The angular rates of sample k (for the "no roll" test). */
void lhq_roll_acc_rates(lhq_roll_acc *a, double p, double q, double r);

/* Sample k at time t (k dt): peaks (|p| only while t <= t_end, e.g. up to the
 * release of the input) and the first crossing of each of lhq_bank_angles,
 * interpolated linearly as lhq_roll_metrics. */
void lhq_roll_acc_add(lhq_roll_acc *a, int k, double t, double t_end, double dt, double phi,
                      double p, double beta);

/* After the first pass: whether a roll time constant is still to be found. */
void lhq_roll_acc_settle(lhq_roll_acc *a);

/* Second pass, sample k: tau where |p| first reaches LHQ_ROLL_TAU_LEVEL of
 * peak_p (interpolated between samples), within t <= t_end.  Returns 1 once
 * tau is found or cannot be. */
int lhq_roll_acc_tau(lhq_roll_acc *a, int k, double t, double t_end, double p);

/* The aileron that rolls into a turn of rate turn_rate: *dir = +-1, the sign
 * of the aileron whose rolling moment (Cl_da at the 1 g alpha, inside every
 * table) has the sign of the turn, and *travel the aileron travel that way
 * (surface_limits, rad, positive).  An error when the file gives no aileron
 * travel. */
lhq_status lhq_roll_into_turn(const lhq_aircraft *ac, double turn_rate, double *dir,
                              double *travel, lhq_error *err);

/* The step of a roll preset: frac of the aileron travel into the turn.  The
 * basic aircraft (config LHQ_FCS_BASIC): dir frac travel from neutral, less
 * the trim aileron trim_da (a step from the trim), rad.  A control system:
 * frac of full_force (its unit; NaN: the force whose static gain to the
 * aileron through the control system commands the full travel) on pilot
 * input `input`, signed so that it rolls into the turn.  LHQ_EVALUE when
 * the control system has no finite static gain from that input to the
 * aileron (the sign needs it even with full_force given). */
lhq_status lhq_roll_step_size(const lhq_aircraft *ac, const lhq_trim *t, int config, int input,
                              double turn_rate, double trim_da, double frac, double full_force,
                              double *magnitude, lhq_error *err);

LHQ_END_DECLS
#endif
