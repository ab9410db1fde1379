/* loadhq sim — linear time response (eqs D66-D68) to the seed's inputs. */
#include "verb.h"
#include "loadhq/simpreset.h"
#include "loadhq/inputs.h"
#include "loadhq/presets.h"
#include "loadhq/simsummary.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const sim_opts[] = {"--trim", "--allow-extrapolation", "--n", "--bank", "--turn-rate", "--compat", "--fcs",
                                       "--input", "--on", "--magnitude", "--period", "--dt",
                                       "--duration", "--preset", "--csv", "--json", "--plot",
                                       "--input-csv", "--x0", "--ic", "--format", NULL};

static const char sim_help[] =
    "usage: loadhq sim FILE [--n N] [--fcs NAME] [--compat P] [--csv | --json | --format text]\n"
    "         --input step|pulse|doublet|impulse --on INPUT --magnitude M [--period P]\n"
    "         | --preset NAME [--magnitude M] [--period P]\n"
    "         | --input-csv HISTORY.csv\n"
    "         [--x0 STATE=VALUE,...] [--ic MODE:STATE=VALUE] [--dt T] [--duration D]\n"
    "\n"
    "Time response by exact zero-order hold (one matrix exponential of [[A B][0 0]] T;\n"
    "inputs held over each step).  M in the input's unit: deg for the surfaces\n"
    "delta_e, delta_r, delta_a of the basic aircraft; a pilot input of the\n"
    "flight_control section in its declared unit (lb, or rad if declared rad).  A pulse is\n"
    "floor(P/2T) samples at +M, a doublet as many at +M then at -M (the seed's\n"
    "program).  Defaults: dt 0.1 s (the seed's), duration 20 s.\n"
    "--preset NAME: an input of the file's presets section (for: sim;\n"
    "docs/data-format.md): a step, pulse or doublet on a surface's input, sized in its\n"
    "unit (--magnitude overrides), of a fixed period or a mode's (--period overrides;\n"
    "without that mode an error), or an initial condition on a mode's eigenvector\n"
    "(--magnitude: the state's value, deg).  A preset on a pilot input that opens a\n"
    "switch (open_while) flies the configuration's flight_control.simulate_as while\n"
    "the input is in, the configuration after it.  The presets a package offers are\n"
    "in its presets: section (docs/data-format.md).\n"
    "--input-csv: header t_s then input names (each in M's unit above), time\n"
    "increasing; sampled at kT by linear interpolation, zero before the first row,\n"
    "the last value after it.\n"
    "Initial state: --x0 alpha=0.02,phi_deg=10 (the state's unit, or degrees with\n"
    "_deg); --ic dutch_roll:beta_deg=5 starts on the real part of a mode's\n"
    "eigenvector scaled so that state has that value (Figures G24-G31).  Either\n"
    "alone gives the free response.\n"
    "CSV: t_s, every state (rad, rad/s, ft/s), n_z_g, a_y_ft_s2, delta_e_rad,\n"
    "delta_r_rad, delta_a_rad; in SI (the package's units or --units si) V in m/s\n"
    "and a_y_m_s2, and --x0 V=... in m/s.  --plot FILE draws a strip chart (V, alpha, q, theta,\n"
    "beta, p, r, phi, n_z; angles in deg) instead of printing the table.\n"
    "--format text: a table of those every k-th sample and a summary of every output\n"
    "(peak, time to peak, final value, settling time in a 2 % band, overshoot of a\n"
    "step; docs/cli.md, \"sim --format text\"); the default is the CSV."
    "\n  --trim K  nonlinear: the trim of the 6-DOF equations and their numerical\n"
    "           linearization (table aerodynamics always; docs/cli.md); linear: default";

static int pilot_or_surface(const lhq_ss *ss, const char *name)
{
    return lhq_input_index(ss, name);
}

static int state_index(const lhq_ss *ss, const char *name, size_t len)
{
    for (int i = 0; i < ss->nx; i++)
        if (strlen(ss->x[i].name) == len && strncmp(ss->x[i].name, name, len) == 0)
            return i;
    return -1;
}

/* "STATE=VALUE" in the state's unit, or "STATE_deg=VALUE" in degrees (deg/s)
 * for an angle or rate.  Returns the state index, -1 after a usage error. */
static int state_value(const lhq_ss *ss, const char *opt, const char *item, size_t len,
                       double *value)
{
    const char *eq = memchr(item, '=', len);
    if (!eq) {
        cli_error("sim", "%s: expected STATE=VALUE (got '%.*s')", opt, (int)len, item);
        return -1;
    }
    size_t nl = (size_t)(eq - item);
    double scale = 1.0;
    int i = state_index(ss, item, nl);
    if (i < 0 && nl > 4 && strncmp(item + nl - 4, "_deg", 4) == 0) {
        i = state_index(ss, item, nl - 4);
        if (i >= 0 && strncmp(ss->x[i].unit, "rad", 3) != 0) {
            cli_error("sim", "%s: %s is in %s, not an angle", opt, ss->x[i].name, ss->x[i].unit);
            return -1;
        }
        scale = LHQ_DEG;
    }
    if (i < 0) {
        cli_error("sim", "%s: '%.*s' is not a state of the model", opt, (int)nl, item);
        return -1;
    }
    /* the value in place, all of it: strtod stops at the ',' that ends the item */
    const char *val = eq + 1, *stop = item + len;
    char *end = NULL;
    double x = val < stop && !isspace((unsigned char)*val) ? strtod(val, &end) : 0.0;
    if (val == stop || isspace((unsigned char)*val) || end != stop || !isfinite(x)) {
        cli_error("sim", "%s: %s: '%.*s' is not a finite number", opt, ss->x[i].name,
                  LHQ_UTF8_ARG(val, (size_t)(stop - val) < 60 ? (size_t)(stop - val) : 60));
        return -1;
    }
    /* in the output units (--units, the package's): V in m/s for SI */
    const double f = cli_usignal(ss->x[i].unit, NULL);
    *value = f != 1.0 ? x * scale / f : x * scale;
    return i;
}

/* --x0 STATE=VALUE[,STATE=VALUE...] sets x0; a state given twice (alpha=1,alpha_deg=2)
 * is refused rather than the last value silently winning. */
static int parse_x0(const lhq_ss *ss, const char *arg, double *x0)
{
    const char *s = arg;
    unsigned long long seen = 0; /* LHQ_MAX_X = 32 states */
    while (*s) {
        const char *c = strchr(s, ',');
        size_t len = c ? (size_t)(c - s) : strlen(s);
        double v;
        int i = state_value(ss, "--x0", s, len, &v);
        if (i < 0)
            return -1;
        if (seen & (1ULL << i)) {
            cli_error("sim", "--x0: %s is given twice", ss->x[i].name);
            return -1;
        }
        seen |= 1ULL << i;
        x0[i] = v;
        s += len + (c ? 1 : 0);
    }
    return 0;
}

/* --ic MODE:STATE=VALUE (seed Figures G24-G31), see lhq_mode_ic. */
static int parse_ic(const lhq_ss *ss, const lhq_modal *modal, const char *arg, double *x0,
                    const char *file)
{
    const char *colon = strchr(arg, ':');
    if (!colon) {
        cli_error("sim", "--ic: expected MODE:STATE=VALUE, e.g. dutch_roll:beta_deg=5 (got '%s')",
                  arg);
        return CLI_EUSAGE;
    }
    int k;
    for (k = 1; k < LHQ_MODE_KIND_COUNT; k++) {
        const char *nm = lhq_mode_name((lhq_mode_kind)k);
        if (strlen(nm) == (size_t)(colon - arg) && strncmp(nm, arg, strlen(nm)) == 0)
            break;
    }
    if (k == LHQ_MODE_KIND_COUNT) {
        cli_error("sim", "--ic: '%.*s' is not a mode (phugoid, short_period, dutch_roll, "
                  "spiral, roll, spiral_fcs)", (int)(colon - arg), arg);
        return CLI_EUSAGE;
    }
    double v;
    int si = state_value(ss, "--ic", colon + 1, strlen(colon + 1), &v);
    if (si < 0)
        return CLI_EUSAGE;
    lhq_error e;
    if (lhq_mode_ic(ss, modal, (lhq_mode_kind)k, si, v, x0, &e) != LHQ_OK) {
        fprintf(stderr, "loadhq: %s: %s\n", file, e.msg);
        return CLI_EDATA;
    }
    return CLI_OK;
}

/* One run of the response: phase 1 with model ss1 from x0 for k1 steps, then
 * (rudder-doublet under full augmentation) phase 2 with ss2 from the state
 * there, free, to nsteps; the sample at k1 is phase 2's first. */
typedef struct {
    const lhq_ss *ss1, *ss2;    /* ss2 NULL: one phase */
    const lhq_output *outs1, *outs2;
    int nout, k1, nsteps;
    const lhq_excitation *ex;
    const double *x0;
    double dt;
    lhq_expm_work *w;
} sim_run;

/* Called with each sample as it is produced; non-zero stops the run. */
typedef int (*sim_sample_fn)(void *arg, int k, const double *y);

/* Step through the run, handing each sample's outputs to fn (NULL: only
 * check that the run completes).  Nothing is stored: memory does not grow
 * with nsteps.  Returns 1 when fn stopped it. */
static int sim_pass(const sim_run *r, sim_sample_fn fn, void *arg, lhq_status *st,
                    lhq_error *e)
{
    lhq_sim_stepper s;
    double y[LHQ_MAX_X + 5];
    const int last1 = r->ss2 ? r->k1 - 1 : r->k1; /* the last sample of phase 1 */
    *st = lhq_sim_begin(&s, r->ss1, r->ex, r->x0, r->dt, r->k1, r->w, e);
    for (int k = 0; *st == LHQ_OK && k <= r->k1; k++) {
        if (fn && k <= last1) {
            lhq_sim_outputs(&s, r->outs1, r->nout, y);
            if (fn(arg, k, y))
                return 1;
        }
        if (k < r->k1)
            *st = lhq_sim_step(&s, e);
    }
    if (*st != LHQ_OK || !r->ss2)
        return 0;
    const lhq_excitation none = {LHQ_EXC_NONE, -1, 0.0, 0.0, NULL, 0};
    double xk[LHQ_MAX_X];
    memcpy(xk, s.x, sizeof xk);
    const int n2 = r->nsteps - r->k1;
    *st = lhq_sim_begin(&s, r->ss2, &none, xk, r->dt, n2, r->w, e);
    for (int k = 0; *st == LHQ_OK && k <= n2; k++) {
        if (fn) {
            lhq_sim_outputs(&s, r->outs2, r->nout, y);
            if (fn(arg, r->k1 + k, y))
                return 1;
        }
        if (k < n2)
            *st = lhq_sim_step(&s, e);
    }
    return 0;
}

typedef struct {
    jout *j;
    int nout;
    double dt;
    double f[LHQ_MAX_X + 5]; /* each output's factor to the display units */
} sim_out;

static int sample_json(void *arg, int k, const double *y)
{
    const sim_out *so = arg;
    j_arr(so->j);
    j_num(so->j, k * so->dt);
    for (int i = 0; i < so->nout; i++)
        j_num(so->j, so->f[i] != 1.0 ? y[i] * so->f[i] : y[i]);
    j_end(so->j);
    return ferror(stdout); /* stop a long run once stdout fails */
}

static int sample_csv(void *arg, int k, const double *y)
{
    const sim_out *so = arg;
    printf("%.10g", k * so->dt);
    for (int i = 0; i < so->nout; i++)
        printf(",%.10g", cli_nz(so->f[i] != 1.0 ? y[i] * so->f[i] : y[i]));
    putchar('\n');
    return ferror(stdout);
}

/* The strip chart keeps a history, decimated to at most SIM_PLOT_MAX samples
 * (every stride-th; the chart is far coarser): at most 8 MB however long the
 * run. */
#define SIM_PLOT_MAX 100001
typedef struct {
    int n, stride, npts; /* model states; samples kept */
    double *t, *cols;    /* npts, and LHQ_NX_AIRCRAFT + 1 columns of npts */
} sim_plot;

static int sample_plot(void *arg, int k, const double *y)
{
    sim_plot *sp = arg;
    if (k % sp->stride)
        return 0;
    const int i = k / sp->stride;
    for (int j = 0; j <= LHQ_NX_AIRCRAFT; j++) {
        int src = j < LHQ_NX_AIRCRAFT ? j : sp->n; /* n_z follows the states */
        double sc = j == LHQ_X_V ? cli_u(LHQ_Q_SPEED, 1.0)
                    : j == LHQ_NX_AIRCRAFT ? 1.0 : 1.0 / LHQ_DEG;
        sp->cols[(size_t)j * sp->npts + i] = y[src] * sc;
    }
    return 0;
}

/* The input is given one way: --preset, --input-csv, or --input/--on/--magnitude/--period
 * (--magnitude and --period also size a preset).  An option the chosen way would not read
 * is a usage error rather than ignored.  pr: the preset once the file is read (NULL
 * before: the checks that need its kind wait for it).  Returns 0, or -1 after the
 * message. */
static int sim_exclusive(const cli_opts *o, const lhq_preset *pr)
{
    const char *bad = NULL, *with = NULL;
    if (o->preset) {
        with = "--preset";
        bad = o->input_csv ? "--input-csv" : o->input ? "--input" : o->on ? "--on" : NULL;
        if (!bad && pr) {
            const int uses_period = pr->kind == LHQ_PRESET_PULSE || pr->kind == LHQ_PRESET_DOUBLET;
            bad = o->have_period && !uses_period ? "--period"
                  : pr->kind == LHQ_PRESET_INITIAL && (o->x0 || o->ic) ? (o->x0 ? "--x0" : "--ic")
                  : NULL;
        }
    } else if (pr) {
        return 0;
    } else if (o->input_csv) {
        with = "--input-csv";
        bad = o->input ? "--input" : o->on ? "--on" : o->have_magnitude ? "--magnitude"
              : o->have_period ? "--period" : NULL;
    } else if (o->input && o->have_period && strcmp(o->input, "pulse") != 0 &&
               strcmp(o->input, "doublet") != 0) {
        with = "--input step or impulse";
        bad = "--period";
    } else if (!o->input && (o->x0 || o->ic) && (o->on || o->have_magnitude || o->have_period)) {
        with = "an initial condition alone";
        bad = o->on ? "--on" : o->have_magnitude ? "--magnitude" : "--period";
    }
    if (!bad)
        return 0;
    cli_error("sim", "%s cannot be combined with %s (it would be ignored)", bad, with);
    return -1;
}

/* The file's sim preset --preset NAME; NULL after the message. */
static const lhq_preset *sim_find_preset(const lhq_aircraft *ac, const cli_opts *o)
{
    lhq_error e;
    const lhq_preset *pr;
    if (lhq_preset_find(&ac->presets, ac->source, LHQ_PRESET_FOR_SIM, o->preset, &pr, &e)) {
        char names[LHQ_PRESETS_MAX * (LHQ_NAME_MAX + 4)];
        lhq_preset_names(&ac->presets, LHQ_PRESET_FOR_SIM, names, sizeof names);
        if (names[0])
            cli_error("sim", "--preset: expected %s (got '%s')", names, o->preset);
        else
            cli_error("sim", "--preset: %s", e.msg);
    }
    return pr;
}

/* "dutch_roll" as "dutch-roll" for a message. */
static void mode_words(const char *name, char *buf, size_t len)
{
    snprintf(buf, len, "%s", name);
    for (char *c = buf; *c; c++)
        if (*c == '_')
            *c = '-';
}

/* The spiral-like initial condition of a preset: the mode's eigenvector's real
 * part scaled so that the state has the value.  Returns CLI_OK or the exit code
 * after the message. */
static int sim_preset_initial(const cli_opts *o, const lhq_aircraft *ac, const lhq_point *p,
                              const lhq_preset *pr, double *x0)
{
    const double value = o->have_magnitude ? o->magnitude : pr->value_deg;
    lhq_preset_x0_fail why;
    lhq_error e;
    if (!lhq_preset_x0(ac, p, pr, value, x0, &why, &e))
        return CLI_OK;
    const lhq_ss *ss = &p->model;
    if (why == LHQ_PRESET_X0_NO_MODE_KIND || why == LHQ_PRESET_X0_NO_STATE)
        fprintf(stderr, "loadhq: %s: presets.%s: '%s' is not a %s\n", o->file, pr->name,
                why == LHQ_PRESET_X0_NO_MODE_KIND ? pr->mode : pr->state,
                why == LHQ_PRESET_X0_NO_MODE_KIND ? "mode" : "state of the model");
    else if (why == LHQ_PRESET_X0_NO_MODE)
        fprintf(stderr, "loadhq: %s: no %s mode to start from\n", o->file, pr->mode);
    else if (strcmp(pr->state, ss->x[LHQ_X_PHI].name) == 0)
        fprintf(stderr, "loadhq: %s: the %s does not move the bank angle\n", o->file,
                pr->mode);
    else
        fprintf(stderr, "loadhq: %s: the %s does not move %s\n", o->file, pr->mode, pr->state);
    return CLI_EDATA;
}

/* The run's context, set up by cmd_sim and its steps. */
typedef struct {
    const cli_opts *o;
    const lhq_aircraft *ac;
    lhq_point *p, *p2;
    lhq_expm_work *w;
    double *utab;
    lhq_output *outs;
    int cfg;
    char fname[LHQ_FCS_NAME];
    lhq_excitation ex;
    double x0[LHQ_MAX_X];
    int second;                 /* the configuration after the input (-1: none) */
    lhq_error e;
} sim_ctx;

/* --preset: ex (or x0) from the file's preset; with the configuration's
 * stand-in (lhq_sim_stand_in), p becomes that model and second the configuration
 * after the input.  Returns CLI_OK, CLI_EDATA with e set (rc -1) or an exit code
 * after the message. */
static int sim_preset(sim_ctx *c, const lhq_preset *pr)
{
    static const char *const surf[3] = {"delta_e", "delta_r", "delta_a"};
    const cli_opts *o = c->o;
    const int basic = c->cfg == LHQ_FCS_BASIC;
    if (pr->kind == LHQ_PRESET_INITIAL)
        return sim_preset_initial(o, c->ac, c->p, pr, c->x0);
    if (pr->travel_fraction > 0) {
        cli_error("sim", "--preset %s: a step of a fraction of the travel is an nlsim preset",
                  pr->name);
        return CLI_EUSAGE;
    }
    lhq_excitation *ex = &c->ex;
    ex->kind = pr->kind == LHQ_PRESET_STEP ? LHQ_EXC_STEP
               : pr->kind == LHQ_PRESET_PULSE ? LHQ_EXC_PULSE : LHQ_EXC_DOUBLET;
    if (ex->kind != LHQ_EXC_STEP) {
        ex->period = o->have_period ? o->period : pr->period;
        if (!o->have_period && !(pr->period > 0)) {
            const lhq_mode *md = lhq_modes_find_named(&c->p->modal, pr->period_mode);
            char words[LHQ_NAME_MAX];
            mode_words(pr->period_mode, words, sizeof words);
            if (!md) {
                fprintf(stderr, "loadhq: %s: --preset %s: no %s mode at n = %g to take the period "
                        "from; give --period\n", o->file, pr->name, words, c->p->trim.n);
                return CLI_EDATA;
            }
            ex->period = md->period;
        }
    }
    const double def = basic ? pr->surface_magnitude_deg : pr->magnitude;
    if (!o->have_magnitude && isnan(def)) {
        cli_error("sim", "--preset %s: the file gives no %s; give --magnitude", pr->name,
                  basic ? "surface_magnitude_deg" : "magnitude");
        return CLI_EUSAGE;
    }
    ex->magnitude = o->have_magnitude ? o->magnitude : def;
    const char *pin = basic || !pr->input[0] ? surf[pr->surface] : pr->input;
    if (!basic && !pr->input[0]) {
        if (lhq_input_for_surface(c->ac, &c->p->trim, c->cfg, pr->surface, &ex->input, &c->e))
            return -1;
    } else {
        ex->input = lhq_input_index(&c->p->model, pin);
    }
    if (ex->input < 0) {
        cli_error("sim", "--preset %s: the model has no input %s", pr->name, pin);
        return CLI_EUSAGE;
    }
    const int stand_in = lhq_sim_stand_in(c->ac, &c->p->model, c->cfg, ex->input);
    if (stand_in >= 0) {
        c->second = c->cfg; /* the switch closes again after the input */
        if (lhq_point_run(c->ac, &o->cases[0], o->compat, stand_in, c->p, &c->e) != LHQ_OK)
            return -1;
    }
    return CLI_OK;
}

/* --input/--on/--magnitude/--period or --input-csv.  Returns CLI_OK or an exit
 * code after the message. */
static int sim_given_input(sim_ctx *c)
{
    const cli_opts *o = c->o;
    lhq_excitation *ex = &c->ex;
    if (o->input_csv) {
        if (o->input) {
            cli_error("sim", "give --input or --input-csv, not both");
            return CLI_EUSAGE;
        }
        ex->kind = LHQ_EXC_TABLE;
        return CLI_OK;
    }
    if (!o->input && (o->x0 || o->ic))
        return CLI_OK;
    if (!o->input || !o->on || !o->have_magnitude) {
        cli_error("sim", "give --input, --on and --magnitude, --input-csv, --x0, --ic or "
                  "--preset");
        return CLI_EUSAGE;
    }
    static const char *const kinds[] = {"none", "step", "pulse", "doublet", "impulse"};
    int k;
    for (k = 1; k < 5; k++)
        if (strcmp(o->input, kinds[k]) == 0)
            break;
    if (k == 5) {
        cli_error("sim", "--input: expected step, pulse, doublet or impulse (got '%s')",
                  o->input);
        return CLI_EUSAGE;
    }
    ex->kind = (lhq_exc_kind)k;
    if ((ex->kind == LHQ_EXC_PULSE || ex->kind == LHQ_EXC_DOUBLET) && !o->have_period) {
        cli_error("sim", "--input %s needs --period", o->input);
        return CLI_EUSAGE;
    }
    ex->period = o->period;
    ex->input = pilot_or_surface(&c->p->model, o->on);
    if (ex->input < 0) {
        cli_error("sim", "--on: '%s' is not an input of the %s model", o->on, c->fname);
        return CLI_EUSAGE;
    }
    ex->magnitude = o->magnitude;
    return CLI_OK;
}

/* outputs: every state, then n_z, a_y and the surfaces */
static const char *const extra[5] = {"n_z", "a_y", "delta_e", "delta_r", "delta_a"};
static const char *const extra_col[5] = {"n_z_g", "a_y_ft_s2", "delta_e_rad", "delta_r_rad",
                                         "delta_a_rad"};

/* The output rows of point p into outs (nout of them). */
static lhq_status sim_output_rows(const lhq_aircraft *ac, const lhq_point *p, lhq_output *outs,
                                  int nout, lhq_error *e)
{
    const int n = p->model.nx;
    for (int i = 0; i < nout; i++) {
        lhq_status st = lhq_output_row(ac, p, i < n ? p->model.x[i].name : extra[i - n],
                                       &outs[i], e);
        if (st)
            return st;
    }
    return LHQ_OK;
}

/* The strip chart of the run.  Returns CLI_OK, -1 with e set, CLI_EDATA. */
static int sim_plot_write(sim_ctx *c, const sim_run *run, int nsteps)
{
    const cli_opts *o = c->o;
    const int n = c->p->model.nx;
    /* the aircraft states and n_z, angles and rates in degrees for reading */
    const int np = LHQ_NX_AIRCRAFT + 1;
    sim_plot sp = {n, 1 + (nsteps - 1) / (SIM_PLOT_MAX - 1), 0, NULL, NULL};
    sp.npts = nsteps / sp.stride + 1;
    sp.t = malloc(sizeof(double) * (size_t)sp.npts);
    sp.cols = malloc(sizeof(double) * (size_t)sp.npts * np);
    if (!sp.t || !sp.cols) {
        free(sp.t);
        free(sp.cols);
        return CLI_EDATA;
    }
    lhq_status sst;
    sim_pass(run, sample_plot, &sp, &sst, &c->e);
    const char *names[LHQ_NX_AIRCRAFT + 1], *units[LHQ_NX_AIRCRAFT + 1];
    const double *ptr[LHQ_NX_AIRCRAFT + 1];
    const char *const du[LHQ_NX_AIRCRAFT] = {cli_ulabel(LHQ_Q_SPEED), "deg", "deg/s", "deg",
                                             "deg", "deg/s", "deg/s", "deg"};
    for (int j = 0; j < np; j++) {
        names[j] = j < LHQ_NX_AIRCRAFT ? c->p->model.x[j].name : "n_z";
        units[j] = j < LHQ_NX_AIRCRAFT ? du[j] : "g";
        ptr[j] = sp.cols + (size_t)j * sp.npts;
    }
    for (int k = 0; k < sp.npts; k++)
        sp.t[k] = (double)k * sp.stride * o->dt;
    char title[200];
    snprintf(title, sizeof title, "%.*s, n = %g g, fcs %s: %s", LHQ_UTF8_ARG(c->ac->name, 60),
             c->p->trim.n, c->fname, o->preset ? o->preset : o->input);
    lhq_utf8_clip(title);
    lhq_status pst = lhq_plot_strip(o->plot, title, np, names, units, sp.npts, sp.t, ptr, &c->e);
    free(sp.t);
    free(sp.cols);
    return pst ? -1 : CLI_OK;
}

/* The rows as JSON or CSV.  Returns CLI_OK, -1 with e set, CLI_EDATA. */
static int sim_rows_write(sim_ctx *c, const sim_run *run, int nout)
{
    const cli_opts *o = c->o;
    const int n = c->p->model.nx;
    sim_out so = {NULL, nout, o->dt, {0}};
    lhq_status sst;
    char ay[64]; /* a_y_ft_s2 | a_y_m_s2 */
    const char *col[LHQ_MAX_X + 5];
    for (int i = 0; i < nout; i++) {
        so.f[i] = cli_usignal(c->outs[i].unit, NULL);
        col[i] = i < n ? c->p->model.x[i].name : extra_col[i - n];
        if (i >= n && strcmp(extra[i - n], "a_y") == 0)
            col[i] = cli_ukey(ay, sizeof ay, "a_y", LHQ_Q_ACCEL);
    }
    if (strcmp(o->format, "json") == 0) {
        jout j;
        j_start(&j, stdout);
        j_obj(&j);
        j_kstr(&j, "aircraft", c->ac->name);
        j_kstr(&j, "file", o->file);
        j_knum(&j, "n", c->p->trim.n);
        j_kstr(&j, "fcs", c->fname);
        j_kstr(&j, "compat", lhq_compat_name(o->compat));
        j_knum(&j, "dt_s", o->dt);
        j_karr(&j, "columns");
        j_str(&j, "t_s");
        for (int i = 0; i < nout; i++)
            j_str(&j, col[i]);
        j_end(&j);
        j_karr(&j, "rows");
        so.j = &j;
        if (sim_pass(run, sample_json, &so, &sst, &c->e))
            return CLI_EDATA;
        j_end(&j);
        j_end(&j);
        return j_finish(&j) ? CLI_EDATA : CLI_OK;
    }
    printf("t_s");
    for (int i = 0; i < nout; i++) {
        putchar(',');
        esc_csv(stdout, col[i]);
    }
    putchar('\n');
    return sim_pass(run, sample_csv, &so, &sst, &c->e) ? CLI_EDATA : CLI_OK;
}

/* --format text (docs/cli.md, "sim --format text"): the aircraft states and
 * n_z every stride-th sample (at most SIM_TEXT_ROWS + 1 rows; the CSV has
 * them all), then a summary of every output (simsummary.h).  Angles and
 * rates in deg and deg/s, as the strip chart; the rest in the display units. */
#define SIM_TEXT_ROWS 40
typedef struct {
    int nout, stride, nsteps, pass; /* pass 1: summaries; 2: the table and settling */
    double dt;
    double f[LHQ_MAX_X + 5];
    const char *unit[LHQ_MAX_X + 5];
    const char *const *name;        /* the outputs' names */
    lhq_sim_summary *sum;
    lhq_error *e;
    int n;                          /* model states: n_z is output n */
} sim_text;

static int sample_text(void *arg, int k, const double *y)
{
    sim_text *st = arg;
    const double t = k * st->dt;
    for (int i = 0; i < st->nout; i++) {
        const double v = y[i] * st->f[i];
        if (!isfinite(v) && isfinite(y[i])) { /* finite in the model, not in the display */
            lhq_error_set(st->e, LHQ_EVALUE, "sim --format text: %s at t = %g s, %g in the "
                          "model's units, is beyond double precision in %s (--csv and --json "
                          "print the model's units)", st->name[i], t, y[i], st->unit[i]);
            return 1;
        }
        lhq_status s = st->pass == 1 ? lhq_sim_summary_add(&st->sum[i], t, v, st->e)
                                     : lhq_sim_summary_settle(&st->sum[i], t, v, st->e);
        if (s)
            return 1;
    }
    if (st->pass == 2 && (k % st->stride == 0 || k == st->nsteps)) {
        printf("  %-8.4g", t);
        for (int j = 0; j <= LHQ_NX_AIRCRAFT; j++)
            printf(" %-10.4g", cli_nz(y[j < LHQ_NX_AIRCRAFT ? j : st->n] *
                                      st->f[j < LHQ_NX_AIRCRAFT ? j : st->n]));
        putchar('\n');
    }
    return ferror(stdout);
}

/* an output's factor and label for reading: rad as deg, rad/s as deg/s */
static double text_unit(const char *unit, const char **label)
{
    if (strcmp(unit, "rad") == 0) {
        *label = "deg";
        return 1.0 / LHQ_DEG;
    }
    if (strcmp(unit, "rad/s") == 0) {
        *label = "deg/s";
        return 1.0 / LHQ_DEG;
    }
    return cli_usignal(unit, label);
}

static void sim_summary_print(const sim_text *st, const char *const *col, int step)
{
    printf("\nsummary: peak = the sample farthest from the initial value; final = the value "
           "at t = %g s;\nsettling = the time from which the output stays within %g %% of the "
           "change final - initial\n(of the peak excursion when it ends within 2 %% of that), "
           "\"not settled\" when only in the last 10 %% of the run;\novershoot (a step "
           "input, a settled output) = how far it goes beyond the final value, in %% of\n"
           "the change\n",
           st->sum[0].t_final, 100.0 * LHQ_SIM_SETTLE_BAND);
    printf("  %-14s %-8s %-11s %-11s %-11s %-11s %-13s %s\n", "output", "unit", "initial",
           "peak", "t peak (s)", "final", "settling (s)", "overshoot (%)");
    for (int i = 0; i < st->nout; i++) {
        const lhq_sim_summary *s = &st->sum[i];
        char settle[32] = "-", over[32] = "-";
        if (s->band > 0 && s->settled)
            snprintf(settle, sizeof settle, "%.4g", s->t_settle);
        else if (s->band > 0)
            snprintf(settle, sizeof settle, "not settled");
        if (step && s->settled && isfinite(s->overshoot_pct)) /* of a settled step */
            snprintf(over, sizeof over, "%.3g", s->overshoot_pct);
        printf("  %-14s %-8s %-11.4g %-11.4g %-11.4g %-11.4g %-13s %s\n", col[i], st->unit[i],
               cli_nz(s->y0), cli_nz(s->peak), s->t_peak, cli_nz(s->final), settle, over);
    }
}

/* Returns CLI_OK, -1 with e set, CLI_EDATA. */
static int sim_text_write(sim_ctx *c, const sim_run *run, int nout)
{
    const int n = c->p->model.nx;
    const int nsteps = run->nsteps;
    sim_text st = {nout, nsteps > SIM_TEXT_ROWS ? nsteps / SIM_TEXT_ROWS : 1, nsteps, 1,
                   c->o->dt, {0}, {NULL}, NULL, NULL, &c->e, n};
    const char *col[LHQ_MAX_X + 5];
    st.name = col;
    for (int i = 0; i < nout; i++) {
        st.f[i] = text_unit(c->outs[i].unit, &st.unit[i]);
        col[i] = i < n ? c->p->model.x[i].name : extra[i - n];
    }
    st.sum = malloc(sizeof *st.sum * (size_t)nout);
    if (!st.sum)
        return CLI_EDATA;
    for (int i = 0; i < nout; i++)
        lhq_sim_summary_init(&st.sum[i]);
    lhq_status sst;
    int rc = CLI_OK;
    if (sim_pass(run, sample_text, &st, &sst, &c->e) || sst)
        rc = -1;
    for (int i = 0; rc == CLI_OK && i < nout; i++)
        if (lhq_sim_summary_band(&st.sum[i], c->ex.kind == LHQ_EXC_STEP, &c->e))
            rc = -1;
    if (rc == CLI_OK) {
        printf("%s — time response at n = %g g, fcs %s: %s (compat: %s)\n", c->ac->name,
               c->p->trim.n, c->fname, c->o->preset ? c->o->preset
               : c->o->input ? c->o->input : c->o->input_csv ? "input history" : "free response",
               lhq_compat_name(c->o->compat));
        printf("every %d%s sample (dt %g s; --csv gives all)\n", st.stride,
               st.stride == 1 ? "" : "th", c->o->dt);
        printf("  %-8s", "t (s)");
        for (int j = 0; j <= LHQ_NX_AIRCRAFT; j++) {
            char h[48];
            const int src = j < LHQ_NX_AIRCRAFT ? j : n;
            snprintf(h, sizeof h, "%s (%s)", col[src], st.unit[src]);
            printf(" %-10s", h);
        }
        putchar('\n');
        st.pass = 2;
        if (sim_pass(run, sample_text, &st, &sst, &c->e))
            rc = ferror(stdout) ? CLI_EDATA : -1;
        else if (sst)
            rc = -1;
    }
    for (int i = 0; rc == CLI_OK && i < nout; i++)
        if (lhq_sim_summary_finish(&st.sum[i], c->ex.kind == LHQ_EXC_STEP, &c->e))
            rc = -1;
    if (rc == CLI_OK)
        sim_summary_print(&st, col, c->ex.kind == LHQ_EXC_STEP);
    free(st.sum);
    return rc;
}

/* Build the run (outputs, input table, the second phase), check that it
 * completes, then write it.  Returns CLI_OK, -1 with e set, CLI_EDATA. */
static int sim_fly(sim_ctx *c)
{
    const cli_opts *o = c->o;
    lhq_point *p = c->p;
    const int n = p->model.nx, nsteps = (int)floor(o->duration / o->dt + 1e-9);
    const int nout = n + 5;
    c->outs = calloc((size_t)nout * 2, sizeof *c->outs); /* phase 1, phase 2 */
    if (!c->outs)
        return CLI_EDATA;
    if (sim_output_rows(c->ac, p, c->outs, nout, &c->e))
        return -1;
    lhq_excitation *ex = &c->ex;
    if (ex->kind == LHQ_EXC_TABLE) {
        c->utab = malloc(sizeof(double) * (size_t)(nsteps + 1) * (size_t)(p->model.nu));
        if (!c->utab)
            return CLI_EDATA;
        if (lhq_input_csv(o->input_csv, &p->model, o->dt, nsteps, c->utab, &c->e) != LHQ_OK)
            return -1;
        ex->table = c->utab;
        ex->ntable = nsteps + 1;
    }
    int k1 = nsteps;
    if (c->second >= 0) /* first phase: while the input is in */
        k1 = lhq_sim_first_phase(ex->period, o->dt, nsteps);
    sim_run run = {&p->model, NULL, c->outs, c->outs + nout, nout, k1, nsteps, ex, c->x0, o->dt,
                   c->w};
    if (c->second >= 0 && k1 < nsteps) {
        c->p2 = malloc(sizeof *c->p2);
        if (!c->p2 || lhq_point_run(c->ac, &o->cases[0], o->compat, c->second, c->p2, &c->e) ||
            sim_output_rows(c->ac, c->p2, c->outs + nout, nout, &c->e))
            return -1;
        run.ss2 = &c->p2->model;
    }
    /* a first pass prints nothing: an error (an overflowing response) leaves
     * stdout empty; the second prints each sample as it is produced */
    lhq_status sst;
    sim_pass(&run, NULL, NULL, &sst, &c->e);
    if (sst)
        return -1;
    if (o->plot)
        return sim_plot_write(c, &run, nsteps);
    if (o->format_given && strcmp(o->format, "text") == 0)
        return sim_text_write(c, &run, nout);
    return sim_rows_write(c, &run, nout);
}

/* Usage checks that need no aircraft. */
static int sim_check(cli_ctx *cc)
{
    if (sim_exclusive(&cc->o, NULL))
        return CLI_EUSAGE;
    if (cc->o.ncases != 1)
        return cli_usage(cc, "give a single operating point");
    if (cli_check_steps("sim", &cc->o))
        return CLI_EUSAGE;
    if (cc->o.format_given && strcmp(cc->o.format, "m") == 0)
        return cli_usage(cc, "--format: expected text, csv or json (got 'm')");
    return CLI_OK;
}

/* Choose the input, fly.  Returns an exit code; -1: e is to be printed. */
static int sim_main(cli_ctx *cc, sim_ctx *c)
{
    const cli_opts *o = c->o;
    const lhq_preset *pr = o->preset ? sim_find_preset(c->ac, o) : NULL;
    if (o->preset && !pr)
        return CLI_EUSAGE;
    if (pr && sim_exclusive(o, pr))
        return CLI_EUSAGE;
    if (cc->nf != 1) {
        if (cc->nf > 1)
            cli_usage(cc, "--fcs: give a single configuration");
        return CLI_EUSAGE;
    }
    c->cfg = cc->cfg[0];
    memcpy(c->fname, cc->fnames[0], sizeof c->fname);
    if (lhq_point_run(c->ac, &o->cases[0], o->compat, c->cfg, c->p, &c->e) != LHQ_OK)
        return -1;
    int rc = pr ? sim_preset(c, pr) : sim_given_input(c);
    if (rc)
        return rc;
    const lhq_ss *ss = &c->p->model;
    if (o->x0 && parse_x0(ss, o->x0, c->x0))
        return CLI_EUSAGE;
    if (o->ic && (rc = parse_ic(ss, &c->p->modal, o->ic, c->x0, o->file)) != CLI_OK)
        return rc;
    /* surfaces of the basic aircraft in degrees, pilot inputs in their declared unit */
    if (c->ex.input >= 0)
        c->ex.magnitude *= lhq_input_user_scale(ss, c->ex.input);
    return sim_fly(c);
}

static int sim_run_verb(cli_ctx *cc)
{
    sim_ctx *c = cc->state;
    c->o = &cc->o;
    c->ac = cc->ac;
    c->p = malloc(sizeof *c->p);
    c->w = malloc(sizeof *c->w);
    c->ex = (lhq_excitation){LHQ_EXC_NONE, -1, 0.0, 0.0, NULL, 0};
    c->second = -1;
    int rc = c->p && c->w ? sim_main(cc, c) : CLI_EDATA;
    if (rc < 0)
        rc = cli_fail(&c->e);
    free(c->p);
    free(c->p2);
    free(c->w);
    free(c->outs);
    free(c->utab);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char sim_examples[] =
    "  loadhq sim data/a7d.yaml --n 2 --fcs full --preset pitch-doublet --magnitude 5 --plot g6.svg\n"
    "  loadhq sim data/a7d.yaml --n 1 --ic dutch_roll:beta_deg=5 --duration 10 > dutch-roll.csv\n";

static const cli_verb sim_verb = {
    .name = "sim",
    .help = sim_help,
    .examples = sim_examples,
    .options = sim_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .state_size = sizeof(sim_ctx),
    .check = sim_check,
    .run = sim_run_verb,
};

int cmd_sim(int argc, char **argv)
{
    return cli_verb_main(&sim_verb, argc, argv);
}
