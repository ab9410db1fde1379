/* loadhq — the package's presets and flight_control.simulate_as
 * (docs/data-format.md; see src/model/presets_reader.h). */
#include "model/presets_reader.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A required or optional string field of a preset. */
static lhq_status pstr(rd *r, struct fy_node *m, const char *field, const char *key, int req,
                       char *buf)
{
    buf[0] = '\0';
    return lhq_yr_get_string(r, m, field, key, req, buf, LHQ_NAME_MAX, "LHQ_NAME_MAX");
}

/* One of the NULL-terminated words; its index into *out. */
static lhq_status pword(rd *r, struct fy_node *m, const char *field, const char *key,
                        const char *const *words, int *out)
{
    char b[LHQ_NAME_MAX];
    lhq_status st = pstr(r, m, field, key, REQUIRED, b);
    if (st)
        return st;
    for (int i = 0; words[i]; i++)
        if (strcmp(b, words[i]) == 0) {
            *out = i;
            return LHQ_OK;
        }
    char what[160] = "expected ";
    for (int i = 0; words[i]; i++)
        snprintf(what + strlen(what), sizeof what - strlen(what), "%s%s",
                 i ? (words[i + 1] ? ", " : " or ") : "", words[i]);
    char f[96];
    snprintf(f, sizeof f, "%s.%s", field, key);
    return lhq_yr_fail(r, LHQ_EVALUE, f, what, lhq_yr_lookup(m, key));
}

static lhq_status pnum(rd *r, struct fy_node *m, const char *field, const char *key,
                       double scale, double *out)
{
    int present = 0;
    double v = NAN;
    lhq_status st = lhq_yr_get_number(r, m, field, key, OPTIONAL, LHQ_Q_NONE, &v, &present);
    *out = present ? v * scale : NAN;
    return st;
}

static lhq_status read_preset(rd *r, const lhq_aircraft *ac, struct fy_node *m, int i,
                              lhq_preset *p)
{
    char field[64];
    snprintf(field, sizeof field, "presets[%d]", i);
    if (!m || !fy_node_is_mapping(m))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a mapping {name, for, kind, ...}", m);
    static const char *const keys[] = {"name", "for", "kind", "surface", "input", "magnitude",
                                       "surface_magnitude_deg", "travel_fraction", "period",
                                       "period_s", "mode", "state", "value_deg", "notes", NULL};
    static const char *const verbs[] = {"sim", "nlsim", NULL};
    static const char *const kinds[] = {"step", "pulse", "doublet", "initial", NULL};
    static const char *const surfs[] = {"delta_e", "delta_r", "delta_a", NULL};
    lhq_status st;
    int verb = 0, kind = 0;
    if ((st = lhq_yr_check_keys(r, m, field, keys)) ||
        (st = pstr(r, m, field, "name", REQUIRED, p->name)))
        return st;
    /* a preset names the report's figure files and is typed after --preset:
     * the configurations' alphabet (fcs_reader.c), nothing HTML, a URL or a
     * path would read */
    for (const char *c = p->name; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
              *c == '_' || *c == '-'))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.name: '%s' may hold only letters, "
                                 "digits, '_' and '-' (it names figure files)", r->file, field,
                                 p->name);
    snprintf(field, sizeof field, "presets.%s", p->name);
    if ((st = pword(r, m, field, "for", verbs, &verb)) ||
        (st = pword(r, m, field, "kind", kinds, &kind)))
        return st;
    p->verb = (lhq_preset_for)verb;
    p->kind = (lhq_preset_kind)kind;
    p->surface = -1;
    if (p->kind != LHQ_PRESET_INITIAL && (st = pword(r, m, field, "surface", surfs, &p->surface)))
        return st;
    if ((st = pstr(r, m, field, "input", OPTIONAL, p->input)) ||
        (st = pnum(r, m, field, "magnitude", 1.0, &p->magnitude)) ||
        (st = pnum(r, m, field, "surface_magnitude_deg", 1.0, &p->surface_magnitude_deg)) ||
        (st = pnum(r, m, field, "travel_fraction", 1.0, &p->travel_fraction)) ||
        (st = pnum(r, m, field, "period_s", 1.0, &p->period)) ||
        (st = pstr(r, m, field, "period", OPTIONAL, p->period_mode)) ||
        (st = pstr(r, m, field, "mode", OPTIONAL, p->mode)) ||
        (st = pstr(r, m, field, "state", OPTIONAL, p->state)) ||
        (st = pnum(r, m, field, "value_deg", 1.0, &p->value_deg)))
        return st;
    if (p->input[0]) {
        int k = -1;
        for (int j = 0; j < ac->fcs.ninputs; j++)
            if (strcmp(ac->fcs.inputs[j].name, p->input) == 0)
                k = j;
        if (k < 0)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.input: '%s' is not a pilot input "
                                 "of flight_control.inputs", r->file, field, p->input);
    }
    if (isnan(p->travel_fraction))
        p->travel_fraction = 0.0;
    else if (!(p->travel_fraction > 0 && p->travel_fraction <= 1) || p->kind != LHQ_PRESET_STEP)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.travel_fraction: a step's fraction of "
                             "the travel, in (0, 1] (got %g)", r->file, field, p->travel_fraction);
    if (isnan(p->period))
        p->period = 0.0;
    else if (!(p->period > 0))
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.period_s: expected a positive time "
                             "(got %g)", r->file, field, p->period);
    if ((p->kind == LHQ_PRESET_PULSE || p->kind == LHQ_PRESET_DOUBLET) && !(p->period > 0) &&
        !p->period_mode[0])
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: a %s needs period (a mode) or "
                             "period_s", r->file, field, kinds[kind]);
    if (p->kind == LHQ_PRESET_INITIAL && (!p->mode[0] || !p->state[0] || isnan(p->value_deg)))
        return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: an initial condition needs mode, "
                             "state and value_deg", r->file, field);
    return LHQ_OK;
}

/* flight_control.simulate_as: {CONFIGURATION: CONFIGURATION, ...} */
static lhq_status read_simulate_as(rd *r, struct fy_node *root, lhq_fcs *f)
{
    struct fy_node *fc = lhq_yr_lookup(root, "flight_control");
    struct fy_node *sa = fc && fy_node_is_mapping(fc) ? lhq_yr_lookup(fc, "simulate_as") : NULL;
    if (!sa)
        return LHQ_OK;
    if (!fy_node_is_mapping(sa))
        return lhq_yr_fail(r, LHQ_ETYPE, "flight_control.simulate_as",
                           "expected {CONFIGURATION: CONFIGURATION}", sa);
    void *it = NULL;
    struct fy_node_pair *pr;
    while ((pr = fy_node_mapping_iterate(sa, &it)) != NULL) {
        char a[LHQ_NAME_MAX], b[LHQ_NAME_MAX], field[96];
        lhq_status st = lhq_yr_scalar_string(r, fy_node_pair_key(pr),
                                             "flight_control.simulate_as (key)", a, sizeof a,
                                             "LHQ_NAME_MAX");
        if (st)
            return st;
        snprintf(field, sizeof field, "flight_control.simulate_as.%s", a);
        if ((st = lhq_yr_scalar_string(r, fy_node_pair_value(pr), field, b, sizeof b,
                                       "LHQ_NAME_MAX")))
            return st;
        int ia = lhq_fcs_config_index(f, a), ib = lhq_fcs_config_index(f, b);
        if (ia < 0 || ib < 0)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: '%s' is not a configuration of "
                                 "flight_control.configurations", r->file, field,
                                 ia < 0 ? a : b);
        f->simulate_as[ia] = 1 + ib;
    }
    return LHQ_OK;
}

lhq_status lhq_presets_read(rd *r, struct fy_node *root, lhq_aircraft *ac)
{
    memset(&ac->presets, 0, sizeof ac->presets);
    lhq_status st = read_simulate_as(r, root, &ac->fcs);
    struct fy_node *ps = st ? NULL : lhq_yr_lookup(root, "presets");
    if (st || !ps)
        return st;
    if (!fy_node_is_sequence(ps))
        return lhq_yr_fail(r, LHQ_ETYPE, "presets", "expected a list of presets", ps);
    const int n = fy_node_sequence_item_count(ps);
    if ((st = lhq_yr_limit(r, "presets", n, "presets", LHQ_PRESETS_MAX, "LHQ_PRESETS_MAX")))
        return st;
    for (int i = 0; i < n; i++) {
        lhq_preset *p = &ac->presets.p[i];
        if ((st = read_preset(r, ac, fy_node_sequence_get_by_index(ps, i), i, p)))
            return st;
        for (int j = 0; j < i; j++)
            if (ac->presets.p[j].verb == p->verb && strcmp(ac->presets.p[j].name, p->name) == 0)
                return lhq_error_set(r->err, LHQ_EVALUE, "%s: presets.%s: declared twice for "
                                     "the same verb", r->file, p->name);
        ac->presets.n = i + 1;
    }
    return LHQ_OK;
}

static const char *const verb_name[2] = {"sim", "nlsim"};

void lhq_preset_names(const lhq_presets *ps, lhq_preset_for verb, char *buf, size_t len)
{
    int total = 0, seen = 0;
    for (int i = 0; i < ps->n; i++)
        total += ps->p[i].verb == verb;
    buf[0] = '\0';
    for (int i = 0; i < ps->n; i++) {
        if (ps->p[i].verb != verb)
            continue;
        size_t at = strlen(buf);
        snprintf(buf + at, len - at, "%s%s", seen ? (seen == total - 1 ? " or " : ", ") : "",
                 ps->p[i].name);
        seen++;
    }
}

lhq_status lhq_preset_find(const lhq_presets *ps, const char *source, lhq_preset_for verb,
                           const char *name, const lhq_preset **out, lhq_error *err)
{
    *out = NULL;
    for (int i = 0; i < ps->n; i++)
        if (ps->p[i].verb == verb && strcmp(ps->p[i].name, name) == 0) {
            *out = &ps->p[i];
            return LHQ_OK;
        }
    char names[LHQ_PRESETS_MAX * (LHQ_NAME_MAX + 4)];
    lhq_preset_names(ps, verb, names, sizeof names);
    if (!names[0])
        return lhq_error_set(err, LHQ_EMISSING, "%s: presets: the file defines no %s presets "
                             "('%s' asked for)", source, verb_name[verb], name);
    return lhq_error_set(err, LHQ_EVALUE, "%s: presets: '%s' is not a %s preset (%s)", source,
                         name, verb_name[verb], names);
}
