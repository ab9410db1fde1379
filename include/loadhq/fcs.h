/* loadhq — flight control system as data, and its assembly with the
 * aircraft into one state-space model.
 *
 * A flight-control description (the `flight_control` section of an aircraft
 * file, docs/data-format.md) is a network of named scalar signals and linear
 * blocks: sums (gains), first-order lags k/(s+a), washouts k s/(s+a),
 * integrators k/s and small state-space blocks.  Block inputs are weighted
 * sums of signals: aircraft states, state rates (qdot, pdot, rdot, ...),
 * accelerations a_z and a_y at the cg or at a sensor station, pilot inputs
 * and other blocks.  The blocks named delta_e, delta_r, delta_a command the
 * surfaces.  Named switches, grouped into configurations, turn terms and
 * blocks on and off; gains may be scheduled against the trim.
 *
 * Assembly writes every signal as a linear function of the aircraft states,
 * the control-system states, the pilot inputs and the other signals, and
 * solves that set exactly (LAPACK), so direct-feedthrough loops such as a
 * rate derivative that depends on the surface it commands are closed
 * without approximation.
 */
#ifndef LOADHQ_FCS_H
#define LOADHQ_FCS_H

#include "loadhq/error.h"

#include "loadhq/limits.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

typedef enum {
    LHQ_BLK_SUM = 0,        /* y = sum g_i u_i */
    LHQ_BLK_LAG,            /* y = k/(s+a) sum g_i u_i, a > 0; state = y */
    LHQ_BLK_WASHOUT,        /* y = k s/(s+a) sum g_i u_i, a > 0 */
    LHQ_BLK_INTEGRATOR,     /* y = k/s sum g_i u_i; state = y */
    LHQ_BLK_STATE_SPACE     /* xdot = A x + B u, y = C x + D u; u_i = terms */
} lhq_block_kind;

/* A weighted input: gain (constant or schedule) times a signal, present
 * only when its switch (if any) is on. */
typedef struct {
    char signal[LHQ_FCS_NAME];
    double gain;
    int schedule;   /* index into schedules, -1: constant gain */
    int when;       /* switch index, -1: always */
} lhq_fcs_term;

typedef struct {
    char name[LHQ_FCS_NAME];
    char unit[LHQ_FCS_NAME];  /* of the block's state(s), "-" when not given */
    lhq_block_kind kind;
    double k, a;
    int when;                 /* the whole block's switch, -1: always */
    int nterms;
    lhq_fcs_term terms[LHQ_FCS_MAX_TERMS];
    int ns;                   /* state-space: states */
    double ssA[LHQ_FCS_MAX_SS * LHQ_FCS_MAX_SS];
    double ssB[LHQ_FCS_MAX_SS * LHQ_FCS_MAX_TERMS];
    double ssC[LHQ_FCS_MAX_SS];
    double ssD[LHQ_FCS_MAX_TERMS];
    /* non-linear elements (docs/nonlinear-model.md); the linear model takes
     * each at its small-signal gain */
    int has_limits;           /* sum: output saturated to [lo, hi] (gain 1 inside) */
    double lo, hi;
    int spring;               /* lag: ydot = k (u - F(y)), F a dual-gradient spring:
                                 F = k1 y for |y| <= breakout, else
                                 sign(y) (k1 breakout + k2 (|y| - breakout));
                                 small-signal a = k k1 */
    double k1, breakout, k2;
} lhq_fcs_block;

typedef enum { LHQ_SCHED_BY_N = 0, LHQ_SCHED_BY_DE_TRIM = 1 } lhq_sched_by;

typedef struct {
    char name[LHQ_FCS_NAME];
    lhq_sched_by by;          /* load factor, or trim elevator (rad) */
    int n;
    double x[LHQ_FCS_SCHED_MAX], y[LHQ_FCS_SCHED_MAX];
} lhq_fcs_schedule;

typedef enum { LHQ_SENSOR_AZ = 0, LHQ_SENSOR_AY = 1 } lhq_sensor_kind;

typedef struct {
    char name[LHQ_FCS_NAME];
    lhq_sensor_kind kind;     /* accelerometer axis (body z or y) */
    double r[3];              /* station relative to the cg, body axes, ft */
} lhq_fcs_sensor;

typedef struct {
    char name[LHQ_FCS_NAME];
    char unit[LHQ_FCS_NAME];
} lhq_fcs_input;

typedef struct {
    char name[LHQ_FCS_NAME];
    unsigned switches;        /* bit i: switch i on */
} lhq_fcs_config;

/* A switch that opens while |gain * pilot input| exceeds `above` (the A-7D's
 * a_y loop, cut while the rudder pedal command exceeds .02 rad); in the
 * linear model it stays as the configuration sets it (small signal). */
typedef struct {
    int active;
    int input;                /* index into inputs */
    double gain, above;
} lhq_fcs_open_while;

typedef struct {
    int present;
    int ninputs, nswitches, nconfigs, nschedules, nsensors, nblocks;
    lhq_fcs_open_while open_while[LHQ_FCS_MAX_SWITCHES];
    lhq_fcs_input inputs[LHQ_FCS_MAX_INPUTS];
    char switches[LHQ_FCS_MAX_SWITCHES][LHQ_FCS_NAME];
    lhq_fcs_config configs[LHQ_FCS_MAX_CONFIGS];
    lhq_fcs_schedule schedules[LHQ_FCS_MAX_SCHEDULES];
    lhq_fcs_sensor sensors[LHQ_FCS_MAX_SENSORS];
    lhq_fcs_block blocks[LHQ_FCS_MAX_BLOCKS];

    /* added for issue 10 item 5: flight_control.simulate_as (src/model/presets_reader.c),
     * 1 + the configuration the linear time response flies while a preset's input opens a
     * switch of configuration i (open_while); 0: configuration i itself */
    int simulate_as[LHQ_FCS_MAX_CONFIGS];
} lhq_fcs;

/* Index of a configuration by name, or -1.  "basic" is never in the list:
 * it means no flight control system. */
int lhq_fcs_config_index(const lhq_fcs *f, const char *name);

LHQ_END_DECLS
#endif
