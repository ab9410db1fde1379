/* loadhq — reader of the `flight_control` section of an aircraft file
 * (docs/data-format.md).  Names are resolved and checked here, so that an
 * undefined signal, an unknown switch or a lag without a pole is refused on
 * load with the field that says so. */
#include "model/fcs_reader.h"
#include "loadhq/table.h"
#include "loadhq/text.h"

#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* signals every aircraft provides (body axes, loadhq units) */
static const char *const aircraft_signals[] = {
    "V",     "alpha",    "q",       "theta",    "beta",    "p",    "r",    "phi",
    "Vdot",  "alphadot", "qdot",    "thetadot", "betadot", "pdot", "rdot", "phidot",
    "a_z",   "a_y",      NULL};

static int is_aircraft_signal(const char *s)
{
    for (const char *const *a = aircraft_signals; *a; a++)
        if (strcmp(*a, s) == 0)
            return 1;
    return 0;
}

/* copy a scalar's text into buf (NUL-terminated), 0 on success */
static int scalar_text(struct fy_node *n, char *buf, size_t len)
{
    if (!n || !fy_node_is_scalar(n) || fy_node_is_alias(n))
        return -1;
    size_t sl = 0;
    const char *s = fy_node_get_scalar(n, &sl);
    if (!s || sl == 0 || sl >= len)
        return -1;
    memcpy(buf, s, sl);
    buf[sl] = '\0';
    return 0;
}

static lhq_status name_of(rd *r, struct fy_node *n, const char *field, char *buf)
{
    lhq_status st = lhq_yr_scalar_string(r, n, field, buf, LHQ_NAME_MAX, "LHQ_NAME_MAX");
    if (st)
        return st;
    for (const char *c = buf; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
              *c == '_' || *c == '-'))
            return lhq_yr_fail(r, LHQ_EVALUE, field,
                               "names use letters, digits, '_' and '-' only", n);
    return LHQ_OK;
}

static int switch_index(const lhq_fcs *f, const char *s)
{
    for (int i = 0; i < f->nswitches; i++)
        if (strcmp(f->switches[i], s) == 0)
            return i;
    return -1;
}

static int schedule_index(const lhq_fcs *f, const char *s)
{
    for (int i = 0; i < f->nschedules; i++)
        if (strcmp(f->schedules[i].name, s) == 0)
            return i;
    return -1;
}

int lhq_fcs_config_index(const lhq_fcs *f, const char *name)
{
    for (int i = 0; i < f->nconfigs; i++)
        if (strcmp(f->configs[i].name, name) == 0)
            return i;
    return -1;
}

static lhq_status read_when(rd *r, lhq_fcs *f, struct fy_node *n, const char *field, int *out)
{
    char s[LHQ_FCS_NAME];
    lhq_status st = name_of(r, n, field, s);
    if (st)
        return st;
    *out = switch_index(f, s);
    if (*out < 0)
        return lhq_yr_fail(r, LHQ_EVALUE, field, "unknown switch (declare it in "
                           "flight_control.switches)", n);
    return LHQ_OK;
}

/* gain: a number or the name of a schedule */
static lhq_status read_gain(rd *r, lhq_fcs *f, struct fy_node *n, const char *field,
                            double *gain, int *sched)
{
    *sched = -1;
    *gain = 1.0;
    if (n && fy_node_is_scalar(n) && !fy_node_is_alias(n) && fy_node_get_style(n) == FYNS_PLAIN) {
        char s[64];
        if (!scalar_text(n, s, sizeof s) && ((s[0] >= 'a' && s[0] <= 'z') ||
                                             (s[0] >= 'A' && s[0] <= 'Z') || s[0] == '_')) {
            *sched = schedule_index(f, s);
            if (*sched >= 0)
                return LHQ_OK;
        }
    }
    lhq_status st = lhq_yr_scalar_number(r, n, field, gain);
    if (st && n && fy_node_is_scalar(n))
        return lhq_yr_fail(r, LHQ_EVALUE, field,
                           "expected a number or the name of a schedule", n);
    return st;
}

static lhq_status read_terms(rd *r, lhq_fcs *f, struct fy_node *in, const char *field,
                             lhq_fcs_block *b)
{
    if (!fy_node_is_mapping(in))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a mapping of signal: gain", in);
    void *it = NULL;
    struct fy_node_pair *p;
    b->nterms = 0;
    while ((p = fy_node_mapping_iterate(in, &it)) != NULL) {
        lhq_status st = lhq_yr_limit(r, field, fy_node_mapping_item_count(in), "inputs",
                                     LHQ_YR_CAP(b->terms), "LHQ_FCS_MAX_TERMS");
        if (st)
            return st;
        lhq_fcs_term *t = &b->terms[b->nterms];
        char tf[160];
        snprintf(tf, sizeof tf, "%s (key)", field);
        if ((st = name_of(r, fy_node_pair_key(p), tf, t->signal)))
            return st;
        snprintf(tf, sizeof tf, "%s.%s", field, t->signal);
        struct fy_node *v = fy_node_pair_value(p);
        t->when = -1;
        if (v && fy_node_is_mapping(v)) {
            static const char *const keys[] = {"gain", "when", NULL};
            if ((st = lhq_yr_check_keys(r, v, tf, keys)))
                return st;
            struct fy_node *g = lhq_yr_lookup(v, "gain"), *w = lhq_yr_lookup(v, "when");
            if (!g)
                return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s.gain: required field is "
                                     "missing", r->file, tf);
            char gf[200];
            snprintf(gf, sizeof gf, "%s.gain", tf);
            if ((st = read_gain(r, f, g, gf, &t->gain, &t->schedule)))
                return st;
            if (w) {
                snprintf(gf, sizeof gf, "%s.when", tf);
                if ((st = read_when(r, f, w, gf, &t->when)))
                    return st;
            }
        } else if ((st = read_gain(r, f, v, tf, &t->gain, &t->schedule))) {
            return st;
        }
        b->nterms++;
    }
    return LHQ_OK;
}

/* a small dense matrix given as a sequence of rows */
static lhq_status read_matrix(rd *r, struct fy_node *n, const char *field, int rows, int cols,
                              double *out)
{
    if (!n || !fy_node_is_sequence(n) || fy_node_sequence_item_count(n) != rows)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: expected %d rows", r->file, field,
                             rows);
    for (int i = 0; i < rows; i++) {
        struct fy_node *row = fy_node_sequence_get_by_index(n, i);
        if (!row || !fy_node_is_sequence(row) || fy_node_sequence_item_count(row) != cols)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s[%d]: expected %d numbers", r->file,
                                 field, i, cols);
        for (int j = 0; j < cols; j++) {
            char ef[160];
            snprintf(ef, sizeof ef, "%s[%d][%d]", field, i, j);
            lhq_status st =
                lhq_yr_scalar_number(r, fy_node_sequence_get_by_index(row, j), ef, &out[i * cols + j]);
            if (st)
                return st;
        }
    }
    return LHQ_OK;
}

/* limits / limits_deg of a saturation (or any sum), and the spring of a
 * spring_lag: a limiter of zero width or an inverted range is refused. */
static lhq_status read_nonlinear(rd *r, struct fy_node *n, const char *field, const char *type,
                                 int want_limits, lhq_fcs_block *b)
{
    lhq_status st;
    struct fy_node *lr = lhq_yr_lookup(n, "limits"), *ld = lhq_yr_lookup(n, "limits_deg");
    if (lr && ld)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: give limits or limits_deg, not both",
                             r->file, field);
    if ((lr || ld) && b->kind != LHQ_BLK_SUM)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: limits belong to sum and saturation "
                             "blocks (a %s)", r->file, field, type);
    if (want_limits && !lr && !ld)
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s.limits: required for a saturation "
                             "([lower, upper] in the block's unit, or limits_deg)", r->file,
                             field);
    if (lr || ld) {
        char sub[128];
        snprintf(sub, sizeof sub, "%s.%s", field, lr ? "limits" : "limits_deg");
        struct fy_node *v = lr ? lr : ld;
        if (fy_node_is_sequence(v) && fy_node_sequence_item_count(v) != 2)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: expected [lower, upper] (got %d "
                                 "values)", r->file, sub, fy_node_sequence_item_count(v));
        double x[2];
        int cnt = 0;
        if ((st = lhq_yr_get_vector(r, v, sub, lr ? 1.0 : LHQ_DEG, x, LHQ_YR_CAP(x),
                                    "[lower, upper]", &cnt)))
            return st;
        if (!(x[0] < x[1]))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: the lower limit %g must be below "
                                 "the upper %g (zero width or inverted range)", r->file, sub,
                                 lr ? x[0] : x[0] / LHQ_DEG, lr ? x[1] : x[1] / LHQ_DEG);
        b->has_limits = 1;
        b->lo = x[0];
        b->hi = x[1];
    }
    int hg = 0, hb = 0, h2 = 0;
    if ((st = lhq_yr_get_number(r, n, field, "gradient", OPTIONAL, LHQ_Q_NONE, &b->k1, &hg)) ||
        (st = lhq_yr_get_number(r, n, field, "breakout", OPTIONAL, LHQ_Q_NONE, &b->breakout,
                                &hb)) ||
        (st = lhq_yr_get_number(r, n, field, "gradient2", OPTIONAL, LHQ_Q_NONE, &b->k2, &h2)))
        return st;
    if (!b->spring && (hg || hb || h2))
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: gradient, breakout, gradient2 belong "
                             "to spring_lag blocks (a %s)", r->file, field, type);
    if (b->spring) {
        if (!hg || !(b->k1 > 0.0))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.gradient: a spring_lag needs a "
                                 "positive spring gradient (got %g)", r->file, field,
                                 hg ? b->k1 : 0.0);
        if (!hb) {
            b->breakout = INFINITY; /* one gradient */
            b->k2 = b->k1;
        } else {
            if (!(b->breakout > 0.0))
                return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.breakout: must be positive "
                                     "(got %g)", r->file, field, b->breakout);
            if (!h2 || !(b->k2 > 0.0))
                return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.gradient2: a spring with a "
                                     "breakout needs a positive second gradient (got %g)",
                                     r->file, field, h2 ? b->k2 : 0.0);
        }
    }
    return LHQ_OK;
}

/* switches: - NAME: {open_while: {signal: PILOT_INPUT, gain: G, above: X}} */
static lhq_status read_open_while(rd *r, lhq_fcs *f, int i, struct fy_node *v)
{
    char field[96], sub[128];
    snprintf(field, sizeof field, "flight_control.switches.%s", f->switches[i]);
    static const char *const k1[] = {"open_while", NULL};
    static const char *const k2[] = {"signal", "gain", "above", NULL};
    lhq_status st;
    if (!v || !fy_node_is_mapping(v))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected {open_while: {signal, gain, above}}", v);
    if ((st = lhq_yr_check_keys(r, v, field, k1)))
        return st;
    struct fy_node *ow = lhq_yr_lookup(v, "open_while");
    snprintf(sub, sizeof sub, "%s.open_while", field);
    if (!ow || !fy_node_is_mapping(ow))
        return lhq_yr_fail(r, LHQ_ETYPE, sub, "expected {signal, gain, above}", ow);
    if ((st = lhq_yr_check_keys(r, ow, sub, k2)))
        return st;
    char sig[LHQ_FCS_NAME] = "";
    if ((st = lhq_yr_get_string(r, ow, sub, "signal", REQUIRED, sig, sizeof sig, "LHQ_NAME_MAX")))
        return st;
    lhq_fcs_open_while *o = &f->open_while[i];
    o->input = -1;
    for (int k = 0; k < f->ninputs; k++)
        if (strcmp(f->inputs[k].name, sig) == 0)
            o->input = k;
    if (o->input < 0)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.signal: '%s' is not a pilot input (a "
                             "switch condition must not depend on the loop it opens)", r->file,
                             sub, sig);
    int hg = 0;
    o->gain = 1.0;
    if ((st = lhq_yr_get_number(r, ow, sub, "gain", OPTIONAL, LHQ_Q_NONE, &o->gain, &hg)) ||
        (st = lhq_yr_get_number(r, ow, sub, "above", REQUIRED, LHQ_Q_NONE, &o->above, NULL)))
        return st;
    if (!(o->above > 0.0) || o->gain == 0.0)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: needs above > 0 and a non-zero gain "
                             "(got above %g, gain %g)", r->file, sub, o->above, o->gain);
    o->active = 1;
    return LHQ_OK;
}

/* The block's name: present, not an aircraft signal, a pilot input, a sensor
 * or an earlier block; field becomes flight_control.blocks.NAME. */
static lhq_status block_name(rd *r, const lhq_fcs *f, struct fy_node *n, int idx,
                             lhq_fcs_block *b, char *field, size_t fieldsz)
{
    char sub[128];
    snprintf(sub, sizeof sub, "%s.name", field);
    struct fy_node *nm = lhq_yr_lookup(n, "name");
    if (!nm)
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: required field is missing", r->file,
                             sub);
    lhq_status st;
    if ((st = name_of(r, nm, sub, b->name)))
        return st;
    /* from here on name the block in messages */
    snprintf(field, fieldsz, "flight_control.blocks.%s", b->name);
    if (is_aircraft_signal(b->name))
        return lhq_yr_fail(r, LHQ_EVALUE, field, "the name is an aircraft signal", nm);
    for (int i = 0; i < idx; i++)
        if (strcmp(f->blocks[i].name, b->name) == 0)
            return lhq_yr_fail(r, LHQ_EVALUE, field, "a block of that name already exists", nm);
    for (int i = 0; i < f->ninputs; i++)
        if (strcmp(f->inputs[i].name, b->name) == 0)
            return lhq_yr_fail(r, LHQ_EVALUE, field, "the name is a pilot input", nm);
    for (int i = 0; i < f->nsensors; i++)
        if (strcmp(f->sensors[i].name, b->name) == 0)
            return lhq_yr_fail(r, LHQ_EVALUE, field, "the name is a sensor", nm);
    return LHQ_OK;
}

/* The block's type: its kind, a spring or a saturation (limits wanted). */
static lhq_status block_type(rd *r, struct fy_node *n, const char *field, lhq_fcs_block *b,
                             char type[LHQ_NAME_MAX], int *want_limits)
{
    char sub[128];
    snprintf(sub, sizeof sub, "%s.type", field);
    lhq_status st;
    if ((st = lhq_yr_get_string(r, n, field, "type", REQUIRED, type, LHQ_NAME_MAX,
                                "LHQ_NAME_MAX")))
        return st;
    *want_limits = 0;
    if (strcmp(type, "sum") == 0 || strcmp(type, "gain") == 0)
        b->kind = LHQ_BLK_SUM;
    else if (strcmp(type, "saturation") == 0)
        b->kind = LHQ_BLK_SUM, *want_limits = 1;
    else if (strcmp(type, "spring_lag") == 0)
        b->kind = LHQ_BLK_LAG, b->spring = 1;
    else if (strcmp(type, "lag") == 0)
        b->kind = LHQ_BLK_LAG;
    else if (strcmp(type, "washout") == 0)
        b->kind = LHQ_BLK_WASHOUT;
    else if (strcmp(type, "integrator") == 0)
        b->kind = LHQ_BLK_INTEGRATOR;
    else if (strcmp(type, "state_space") == 0)
        b->kind = LHQ_BLK_STATE_SPACE;
    else
        return lhq_yr_fail(r, LHQ_EVALUE, sub, "expected sum, gain, saturation, lag, spring_lag, "
                           "washout, integrator or state_space", lhq_yr_lookup(n, "type"));
    return LHQ_OK;
}

/* The gain k and the pole a of k/(s+a), as the kind allows. */
static lhq_status block_gain_and_pole(rd *r, struct fy_node *n, const char *field,
                                      const char *type, lhq_fcs_block *b, int *have_k,
                                      int *have_a)
{
    lhq_status st;
    b->k = 1.0;
    b->a = 0.0;
    *have_k = 0, *have_a = 0;
    if ((st = lhq_yr_get_number(r, n, field, "k", OPTIONAL, LHQ_Q_NONE, &b->k, have_k)))
        return st;
    if ((st = lhq_yr_get_number(r, n, field, "a", OPTIONAL, LHQ_Q_NONE, &b->a, have_a)))
        return st;
    if (b->spring) {
        if (*have_a)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.a: a spring_lag takes its pole from "
                                 "k * gradient, not a", r->file, field);
        if (!*have_k || !(b->k > 0.0))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.k: a spring_lag needs a positive k "
                                 "(got %g)", r->file, field, *have_k ? b->k : 0.0);
        b->a = b->k * b->k1; /* the small-signal lag k/(s + k k1) */
    } else if (b->kind == LHQ_BLK_LAG || b->kind == LHQ_BLK_WASHOUT) {
        if (!*have_a)
            return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s.a: required for a %s (k/(s+a))",
                                 r->file, field, type);
        if (!(b->a > 0.0))
            return lhq_error_set(r->err, LHQ_EVALUE,
                                 "%s: %s.a: a %s k/(s+a) needs a positive pole a (got %g); use an "
                                 "integrator for a = 0", r->file, field, type, b->a);
    } else if (*have_a && b->kind != LHQ_BLK_STATE_SPACE) {
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.a: a %s has no pole", r->file, field,
                             type);
    }
    return LHQ_OK;
}

/* The block's inputs: the optional when (a switch) and the in terms. */
static lhq_status block_inputs(rd *r, lhq_fcs *f, struct fy_node *n, const char *field,
                               lhq_fcs_block *b)
{
    char sub[128];
    lhq_status st;
    b->when = -1;
    struct fy_node *w = lhq_yr_lookup(n, "when");
    if (w) {
        snprintf(sub, sizeof sub, "%s.when", field);
        if ((st = read_when(r, f, w, sub, &b->when)))
            return st;
    }
    struct fy_node *in = lhq_yr_lookup(n, "in");
    snprintf(sub, sizeof sub, "%s.in", field);
    if (!in)
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: required field is missing", r->file,
                             sub);
    if ((st = read_terms(r, f, in, sub, b)))
        return st;
    if (b->nterms == 0)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: a block needs at least one input",
                             r->file, sub);
    return LHQ_OK;
}

/* A state_space block's A, B, C, D (and not k or a). */
static lhq_status block_state_space(rd *r, struct fy_node *n, const char *field,
                                    lhq_fcs_block *b, int have_k, int have_a)
{
    char sub[128];
    lhq_status st;
    struct fy_node *A = lhq_yr_lookup(n, "A");
    if (!A || !fy_node_is_sequence(A))
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s.A: required (a square matrix)",
                             r->file, field);
    b->ns = fy_node_sequence_item_count(A);
    snprintf(sub, sizeof sub, "%s.A", field);
    if ((st = lhq_yr_limit(r, sub, b->ns, "states", LHQ_FCS_MAX_SS, "LHQ_FCS_MAX_SS")))
        return st;
    if (b->ns < 1)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.A: 1 to %d states (got %d)", r->file,
                             field, LHQ_FCS_MAX_SS, b->ns);
    /* its states are NAME_1..NAME_n in the model (LHQ_NAME_MAX, linear/augmentation.c) */
    if (strlen(b->name) + 2 >= LHQ_NAME_MAX)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.name: a state_space block's name "
                             "takes at most %d bytes (its states are %s_1...; LHQ_NAME_MAX)",
                             r->file, field, LHQ_NAME_MAX - 3, b->name);
    snprintf(sub, sizeof sub, "%s.A", field);
    if ((st = read_matrix(r, A, sub, b->ns, b->ns, b->ssA)))
        return st;
    snprintf(sub, sizeof sub, "%s.B", field);
    if ((st = read_matrix(r, lhq_yr_lookup(n, "B"), sub, b->ns, b->nterms, b->ssB)))
        return st;
    snprintf(sub, sizeof sub, "%s.C", field);
    if ((st = read_matrix(r, lhq_yr_lookup(n, "C"), sub, 1, b->ns, b->ssC)))
        return st;
    struct fy_node *D = lhq_yr_lookup(n, "D");
    snprintf(sub, sizeof sub, "%s.D", field);
    if (D && (st = read_matrix(r, D, sub, 1, b->nterms, b->ssD)))
        return st;
    if (have_k || have_a)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: a state_space block takes A, B, "
                             "C, D, not k or a", r->file, field);
    return LHQ_OK;
}

static lhq_status read_block(rd *r, lhq_fcs *f, struct fy_node *n, int idx)
{
    char field[96];
    snprintf(field, sizeof field, "flight_control.blocks[%d]", idx);
    if (!n || !fy_node_is_mapping(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a mapping", n);
    static const char *const keys[] = {"name", "type", "k", "a", "in", "when", "A", "B", "C",
                                       "D", "unit", "note", "limits", "limits_deg",
                                       "gradient", "breakout", "gradient2", NULL};
    lhq_status st = lhq_yr_check_keys(r, n, field, keys);
    if (st)
        return st;
    lhq_fcs_block *b = &f->blocks[idx];
    memset(b, 0, sizeof *b);
    if ((st = block_name(r, f, n, idx, b, field, sizeof field)))
        return st;

    if ((st = lhq_yr_get_string(r, n, field, "unit", OPTIONAL, b->unit, sizeof b->unit,
                                "LHQ_NAME_MAX")))
        return st;
    if (!b->unit[0])
        snprintf(b->unit, sizeof b->unit, "-");
    char type[LHQ_NAME_MAX];
    int want_limits;
    if ((st = block_type(r, n, field, b, type, &want_limits)))
        return st;
    if ((st = read_nonlinear(r, n, field, type, want_limits, b)))
        return st;
    int have_k, have_a;
    if ((st = block_gain_and_pole(r, n, field, type, b, &have_k, &have_a)) ||
        (st = block_inputs(r, f, n, field, b)))
        return st;

    int has_ss = lhq_yr_lookup(n, "A") || lhq_yr_lookup(n, "B") || lhq_yr_lookup(n, "C") ||
                 lhq_yr_lookup(n, "D");
    if (b->kind == LHQ_BLK_STATE_SPACE)
        return block_state_space(r, n, field, b, have_k, have_a);
    if (has_ss)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: A, B, C, D belong to state_space "
                             "blocks only", r->file, field);
    return LHQ_OK;
}

/* The blocks' own direct-feedthrough network must be solvable in every
 * configuration: I - Mb nonsingular, Mb[b][c] the gain from block c's output
 * straight into block b's (sums, washouts, state-space D).  Loops through
 * the aircraft are checked when the model is assembled. */
static lhq_status check_static_loops(rd *r, const lhq_fcs *f)
{
    const int nb = f->nblocks;
    for (int c = 0; c < f->nconfigs; c++)
        for (int pass = 0; pass < 2; pass++) { /* schedules at their first and last point */
            double M[LHQ_FCS_MAX_BLOCKS * LHQ_FCS_MAX_BLOCKS] = {0};
            int any = 0;
            for (int b = 0; b < nb; b++) {
                const lhq_fcs_block *bl = &f->blocks[b];
                if (bl->kind == LHQ_BLK_LAG || bl->kind == LHQ_BLK_INTEGRATOR)
                    continue;
                if (bl->when >= 0 && !(f->configs[c].switches & (1u << bl->when)))
                    continue;
                for (int t = 0; t < bl->nterms; t++) {
                    const lhq_fcs_term *tm = &bl->terms[t];
                    if (tm->when >= 0 && !(f->configs[c].switches & (1u << tm->when)))
                        continue;
                    int src = -1;
                    for (int j = 0; j < nb; j++)
                        if (strcmp(f->blocks[j].name, tm->signal) == 0)
                            src = j;
                    if (src < 0)
                        continue;
                    double g = tm->schedule >= 0
                                   ? f->schedules[tm->schedule].y[pass ? f->schedules[tm->schedule].n - 1 : 0]
                                   : tm->gain;
                    double ft = bl->kind == LHQ_BLK_SUM       ? 1.0
                                : bl->kind == LHQ_BLK_WASHOUT ? bl->k
                                                              : bl->ssD[t];
                    M[src * nb + b] -= ft * g; /* column-major I - Mb */
                    any |= ft * g != 0.0;
                }
            }
            if (!any)
                continue;
            for (int b = 0; b < nb; b++)
                M[b * nb + b] += 1.0;
            lapack_int ipiv[LHQ_FCS_MAX_BLOCKS];
            double rhs[LHQ_FCS_MAX_BLOCKS] = {0};
            if (LAPACKE_dgesv_work(LAPACK_COL_MAJOR, nb, 1, M, nb, ipiv, rhs, nb) != 0)
                return lhq_error_set(r->err, LHQ_ESINGULAR,
                                     "%s: flight_control.blocks: in configuration '%s' a loop "
                                     "of blocks without dynamics has loop gain 1 and cannot be "
                                     "solved", r->file, f->configs[c].name);
        }
    return LHQ_OK;
}

static lhq_status resolve(rd *r, lhq_fcs *f)
{
    for (int i = 0; i < f->nblocks; i++) {
        lhq_fcs_block *b = &f->blocks[i];
        for (int t = 0; t < b->nterms; t++) {
            const char *s = b->terms[t].signal;
            int ok = is_aircraft_signal(s);
            for (int j = 0; !ok && j < f->ninputs; j++)
                ok = strcmp(f->inputs[j].name, s) == 0;
            for (int j = 0; !ok && j < f->nsensors; j++)
                ok = strcmp(f->sensors[j].name, s) == 0;
            for (int j = 0; !ok && j < f->nblocks; j++)
                ok = strcmp(f->blocks[j].name, s) == 0;
            if (!ok)
                return lhq_error_set(r->err, LHQ_EVALUE,
                                     "%s: flight_control.blocks.%s.in.%s: undefined signal '%s' "
                                     "(not an aircraft signal, pilot input, sensor or block)",
                                     r->file, b->name, s, s);
        }
    }
    int surfaces = 0;
    for (int i = 0; i < f->nblocks; i++)
        surfaces += strcmp(f->blocks[i].name, "delta_e") == 0 ||
                    strcmp(f->blocks[i].name, "delta_r") == 0 ||
                    strcmp(f->blocks[i].name, "delta_a") == 0;
    if (!surfaces)
        return lhq_error_set(r->err, LHQ_EMISSING,
                             "%s: flight_control.blocks: no block named delta_e, delta_r or "
                             "delta_a commands a surface", r->file);
    return check_static_loops(r, f);
}

/* inputs: name: unit (the pilot inputs) */
static lhq_status read_inputs(rd *r, struct fy_node *sec, lhq_fcs *f)
{
    lhq_status st;
    void *it = NULL;
    struct fy_node_pair *p;
    struct fy_node *in;
    if ((st = lhq_yr_get_section(r, sec, "inputs", REQUIRED, &in)))
        return lhq_error_set(r->err, st, "%s: flight_control.inputs: %s", r->file,
                             st == LHQ_EMISSING ? "required mapping of pilot input: unit is "
                                                  "missing" : "expected a mapping of name: unit");
    while ((p = fy_node_mapping_iterate(in, &it)) != NULL) {
        if ((st = lhq_yr_limit(r, "flight_control.inputs", fy_node_mapping_item_count(in),
                               "inputs", LHQ_YR_CAP(f->inputs), "LHQ_FCS_MAX_INPUTS")))
            return st;
        lhq_fcs_input *pi = &f->inputs[f->ninputs];
        if ((st = name_of(r, fy_node_pair_key(p), "flight_control.inputs (key)", pi->name)))
            return st;
        if (is_aircraft_signal(pi->name))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: flight_control.inputs.%s: the name is "
                                 "an aircraft signal", r->file, pi->name);
        /* the surface names are the basic aircraft's inputs, given in degrees (sim.h) */
        if (!strcmp(pi->name, "delta_e") || !strcmp(pi->name, "delta_r") ||
            !strcmp(pi->name, "delta_a"))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: flight_control.inputs.%s: the name is "
                                 "a control surface's (a block's output)", r->file, pi->name);
        char uf[64];
        snprintf(uf, sizeof uf, "flight_control.inputs.%s", pi->name);
        if ((st = lhq_yr_scalar_string(r, fy_node_pair_value(p), uf, pi->unit, sizeof pi->unit,
                                       "LHQ_NAME_MAX")))
            return st;
        for (int j = 0; j < f->ninputs; j++)
            if (strcmp(f->inputs[j].name, pi->name) == 0)
                return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: declared twice", r->file, uf);
        f->ninputs++;
    }
    if (f->ninputs == 0)
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: flight_control.inputs: declare at least "
                             "one pilot input", r->file);
    return LHQ_OK;
}

/* switches: a list of names, or NAME: {open_while: ...} */
static lhq_status read_switches(rd *r, struct fy_node *sec, lhq_fcs *f)
{
    lhq_status st;
    struct fy_node *pending_ow[LHQ_FCS_MAX_SWITCHES] = {0};
    struct fy_node *sw = lhq_yr_lookup(sec, "switches");
    if (sw) {
        if (!fy_node_is_sequence(sw))
            return lhq_yr_fail(r, LHQ_ETYPE, "flight_control.switches", "expected a list of names",
                               sw);
        int cnt = fy_node_sequence_item_count(sw);
        if ((st = lhq_yr_limit(r, "flight_control.switches", cnt, "switches",
                               LHQ_YR_CAP(f->switches), "LHQ_FCS_MAX_SWITCHES")))
            return st;
        for (int i = 0; i < cnt; i++) {
            char sf[64];
            snprintf(sf, sizeof sf, "flight_control.switches[%d]", i);
            struct fy_node *sn = fy_node_sequence_get_by_index(sw, i);
            if (sn && fy_node_is_mapping(sn)) {
                /* NAME: {open_while: {signal: INPUT, gain: G, above: X}} */
                if (fy_node_mapping_item_count(sn) != 1)
                    return lhq_yr_fail(r, LHQ_EVALUE, sf, "expected one NAME: {open_while: ...}",
                                       sn);
                struct fy_node_pair *pr = fy_node_mapping_get_by_index(sn, 0);
                if ((st = name_of(r, fy_node_pair_key(pr), sf, f->switches[i])))
                    return st;
                f->open_while[i].active = 1;
                pending_ow[i] = fy_node_pair_value(pr);
                continue;
            }
            if ((st = name_of(r, sn, sf, f->switches[i])))
                return st;
            for (int j = 0; j < i; j++)
                if (strcmp(f->switches[j], f->switches[i]) == 0)
                    return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: '%s' declared twice",
                                         r->file, sf, f->switches[i]);
        }
        f->nswitches = cnt;
        for (int i = 0; i < cnt; i++)
            if (pending_ow[i] && (st = read_open_while(r, f, i, pending_ow[i])))
                return st;
    }
    return LHQ_OK;
}

/* configurations: name: [switches on] */
static lhq_status read_configurations(rd *r, struct fy_node *sec, lhq_fcs *f)
{
    lhq_status st;
    void *it = NULL;
    struct fy_node_pair *p;
    struct fy_node *cf;
    if ((st = lhq_yr_get_section(r, sec, "configurations", REQUIRED, &cf)))
        return st;
    while ((p = fy_node_mapping_iterate(cf, &it)) != NULL) {
        if ((st = lhq_yr_limit(r, "flight_control.configurations", fy_node_mapping_item_count(cf),
                               "configurations", LHQ_YR_CAP(f->configs), "LHQ_FCS_MAX_CONFIGS")))
            return st;
        lhq_fcs_config *c = &f->configs[f->nconfigs];
        if ((st = name_of(r, fy_node_pair_key(p), "flight_control.configurations (key)", c->name)))
            return st;
        char cfld[96];
        snprintf(cfld, sizeof cfld, "flight_control.configurations.%s", c->name);
        if (strcmp(c->name, "basic") == 0)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: 'basic' is reserved for the "
                                 "aircraft without flight control system", r->file, cfld);
        if (lhq_fcs_config_index(f, c->name) >= 0)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: declared twice", r->file, cfld);
        struct fy_node *v = fy_node_pair_value(p);
        if (!v || !fy_node_is_sequence(v))
            return lhq_yr_fail(r, LHQ_ETYPE, cfld, "expected a list of switches (may be [])", v);
        c->switches = 0;
        for (int i = 0; i < fy_node_sequence_item_count(v); i++) {
            char sf[128];
            snprintf(sf, sizeof sf, "%s[%d]", cfld, i);
            int si;
            if ((st = read_when(r, f, fy_node_sequence_get_by_index(v, i), sf, &si)))
                return st;
            if (c->switches & (1u << si))
                return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: switch '%s' listed twice",
                                     r->file, sf, f->switches[si]);
            c->switches |= 1u << si;
        }
        f->nconfigs++;
    }
    if (f->nconfigs == 0)
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: flight_control.configurations: declare at "
                             "least one", r->file);
    return LHQ_OK;
}

/* schedules: name: {by: n | delta_e_trim_deg, at: [...], values: [...]} */
static lhq_status read_schedules(rd *r, struct fy_node *sec, lhq_fcs *f)
{
    lhq_status st;
    void *it = NULL;
    struct fy_node_pair *p;
    struct fy_node *sc;
    if ((st = lhq_yr_get_section(r, sec, "schedules", OPTIONAL, &sc)))
        return st;
    while (sc && (p = fy_node_mapping_iterate(sc, &it)) != NULL) {
        if ((st = lhq_yr_limit(r, "flight_control.schedules", fy_node_mapping_item_count(sc),
                               "schedules", LHQ_YR_CAP(f->schedules), "LHQ_FCS_MAX_SCHEDULES")))
            return st;
        lhq_fcs_schedule *s = &f->schedules[f->nschedules];
        if ((st = name_of(r, fy_node_pair_key(p), "flight_control.schedules (key)", s->name)))
            return st;
        char sfld[96];
        snprintf(sfld, sizeof sfld, "flight_control.schedules.%s", s->name);
        struct fy_node *v = fy_node_pair_value(p);
        if (!v || !fy_node_is_mapping(v))
            return lhq_yr_fail(r, LHQ_ETYPE, sfld, "expected a mapping {by, at, values}", v);
        static const char *const sk[] = {"by", "at", "values", NULL};
        if ((st = lhq_yr_check_keys(r, v, sfld, sk)))
            return st;
        char by[LHQ_NAME_MAX];
        if ((st = lhq_yr_get_string(r, v, sfld, "by", REQUIRED, by, sizeof by, "LHQ_NAME_MAX")))
            return st;
        double scale = 1.0;
        if (strcmp(by, "n") == 0)
            s->by = LHQ_SCHED_BY_N;
        else if (strcmp(by, "delta_e_trim_deg") == 0) {
            s->by = LHQ_SCHED_BY_DE_TRIM;
            scale = LHQ_DEG;
        } else
            return lhq_yr_fail(r, LHQ_EVALUE, sfld, "by: expected n or delta_e_trim_deg",
                               lhq_yr_lookup(v, "by"));
        struct fy_node *at = lhq_yr_lookup(v, "at"), *vals = lhq_yr_lookup(v, "values");
        if (!at || !vals)
            return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: needs both at and values",
                                 r->file, sfld);
        char af[128];
        int na = 0, nv = 0;
        snprintf(af, sizeof af, "%s.at", sfld);
        if ((st = lhq_yr_get_vector(r, at, af, scale, s->x, LHQ_YR_CAP(s->x), "LHQ_FCS_SCHED_MAX",
                                    &na)))
            return st;
        for (int i = 1; i < na; i++)
            if (!(s->x[i] > s->x[i - 1]))
                return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s[%d]: must increase strictly",
                                     r->file, af, i);
        snprintf(af, sizeof af, "%s.values", sfld);
        if ((st = lhq_yr_get_vector(r, vals, af, 1.0, s->y, LHQ_YR_CAP(s->y), "LHQ_FCS_SCHED_MAX",
                                    &nv)))
            return st;
        if (na != nv)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: %d values for %d points", r->file,
                                 sfld, nv, na);
        s->n = na;
        f->nschedules++;
    }
    return LHQ_OK;
}

/* sensors: name: {axis: y | z, x, y, z} (station in the file's length unit) */
static lhq_status read_sensors(rd *r, struct fy_node *sec, lhq_fcs *f)
{
    lhq_status st;
    void *it = NULL;
    struct fy_node_pair *p;
    struct fy_node *se;
    if ((st = lhq_yr_get_section(r, sec, "sensors", OPTIONAL, &se)))
        return st;
    while (se && (p = fy_node_mapping_iterate(se, &it)) != NULL) {
        if ((st = lhq_yr_limit(r, "flight_control.sensors", fy_node_mapping_item_count(se),
                               "sensors", LHQ_YR_CAP(f->sensors), "LHQ_FCS_MAX_SENSORS")))
            return st;
        lhq_fcs_sensor *s = &f->sensors[f->nsensors];
        if ((st = name_of(r, fy_node_pair_key(p), "flight_control.sensors (key)", s->name)))
            return st;
        char sfld[96];
        snprintf(sfld, sizeof sfld, "flight_control.sensors.%s", s->name);
        if (is_aircraft_signal(s->name))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: the name is an aircraft signal",
                                 r->file, sfld);
        struct fy_node *v = fy_node_pair_value(p);
        if (!v || !fy_node_is_mapping(v))
            return lhq_yr_fail(r, LHQ_ETYPE, sfld, "expected a mapping {axis, x, y, z}", v);
        static const char *const sk[] = {"axis", "x", "y", "z", NULL};
        if ((st = lhq_yr_check_keys(r, v, sfld, sk)))
            return st;
        char ax[LHQ_NAME_MAX];
        if ((st = lhq_yr_get_string(r, v, sfld, "axis", REQUIRED, ax, sizeof ax, "LHQ_NAME_MAX")))
            return st;
        if (strcmp(ax, "y") == 0)
            s->kind = LHQ_SENSOR_AY;
        else if (strcmp(ax, "z") == 0)
            s->kind = LHQ_SENSOR_AZ;
        else
            return lhq_yr_fail(r, LHQ_EVALUE, sfld, "axis: expected y (lateral) or z (normal)",
                               lhq_yr_lookup(v, "axis"));
        static const char *const xyz[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; k++) {
            s->r[k] = 0.0;
            if ((st = lhq_yr_get_number(r, v, sfld, xyz[k], OPTIONAL, LHQ_Q_LENGTH, &s->r[k], NULL)))
                return st;
        }
        for (int j = 0; j < f->nsensors; j++)
            if (strcmp(f->sensors[j].name, s->name) == 0)
                return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: declared twice", r->file, sfld);
        f->nsensors++;
    }
    return LHQ_OK;
}

/* blocks, in file order (their states follow the aircraft's in this order) */
static lhq_status read_blocks(rd *r, struct fy_node *sec, lhq_fcs *f)
{
    lhq_status st;
    struct fy_node *bl = lhq_yr_lookup(sec, "blocks");
    if (!bl)
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: flight_control.blocks: required list is "
                             "missing", r->file);
    if (!fy_node_is_sequence(bl))
        return lhq_yr_fail(r, LHQ_ETYPE, "flight_control.blocks", "expected a list of blocks", bl);
    int nb = fy_node_sequence_item_count(bl);
    if ((st = lhq_yr_limit(r, "flight_control.blocks", nb, "blocks", LHQ_YR_CAP(f->blocks),
                           "LHQ_FCS_MAX_BLOCKS")))
        return st;
    for (int i = 0; i < nb; i++) {
        if ((st = read_block(r, f, fy_node_sequence_get_by_index(bl, i), i)))
            return st;
        f->nblocks = i + 1;
    }
    return LHQ_OK;
}

lhq_status lhq_fcs_read(rd *r, struct fy_node *sec, lhq_fcs *f)
{
    memset(f, 0, sizeof *f);
    if (!sec)
        return LHQ_OK;
    f->present = 1;
    static const char *const keys[] = {"notes", "inputs", "switches", "configurations",
                                       "schedules", "sensors", "blocks", "simulate_as", NULL};
    lhq_status st;
    if ((st = lhq_yr_check_keys(r, sec, "flight_control", keys)) ||
        (st = read_inputs(r, sec, f)) || (st = read_switches(r, sec, f)) ||
        (st = read_configurations(r, sec, f)) || (st = read_schedules(r, sec, f)) ||
        (st = read_sensors(r, sec, f)) || (st = read_blocks(r, sec, f)))
        return st;
    return resolve(r, f);
}
