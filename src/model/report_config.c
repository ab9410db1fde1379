/* loadhq — the report: section of an aircraft data package: which
 * configurations and load factors `loadhq report` shows, which
 * configurations its seed figures and step rolls need.  Aircraft specifics
 * live here, in data, not in the report's code (issue 10, item 5). */
#include "model/report_config.h"

#include "model/hq_class_reader.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A list of load factors, each finite and > 0 (a turn at n < 1 g is not a
 * level turn: the trim refuses it with its own reason). */
static lhq_status read_n_node(rd *r, struct fy_node *n, const char *key, double *out,
                              int *count)
{
    char field[80];
    snprintf(field, sizeof field, "report.%s", key);
    if (!fy_node_is_sequence(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a sequence of load factors", n);
    int cnt = fy_node_sequence_item_count(n);
    lhq_status st = lhq_yr_limit(r, field, cnt, "load factors", LHQ_REPORT_MAX_N,
                                 "LHQ_REPORT_MAX_N");
    if (st)
        return st;
    if (cnt < 1)
        return lhq_yr_fail(r, LHQ_EVALUE, field, "expected at least one load factor", n);
    for (int i = 0; i < cnt; i++) {
        char f[96];
        snprintf(f, sizeof f, "%s[%d]", field, i);
        struct fy_node *it = fy_node_sequence_get_by_index(n, i);
        if ((st = lhq_yr_scalar_number(r, it, f, &out[i])))
            return st;
        if (!(out[i] > 0.0))
            return lhq_yr_fail(r, LHQ_EVALUE, f, "expected a load factor > 0 g", it);
    }
    *count = cnt;
    return LHQ_OK;
}

static lhq_status read_n(rd *r, struct fy_node *sec, const char *key, double *out, int *count)
{
    struct fy_node *n = lhq_yr_lookup(sec, key);
    return n ? read_n_node(r, n, key, out, count) : LHQ_OK;
}

/* A list of configuration names the file defines ("basic" is always there). */
static lhq_status read_configs(rd *r, struct fy_node *sec, const char *key, const lhq_fcs *fcs,
                               char (*out)[LHQ_NAME_MAX], int *count, const char *name, int cap)
{
    struct fy_node *n = lhq_yr_lookup(sec, key);
    if (!n)
        return LHQ_OK;
    char field[64];
    snprintf(field, sizeof field, "report.%s", name ? name : key);
    if (!fy_node_is_sequence(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a sequence of configuration names", n);
    int cnt = fy_node_sequence_item_count(n);
    /* the sweep's list holds basic too: one more than the report's (LHQ_CLI_MAX_FCS) */
    lhq_status st = cap == LHQ_REPORT_MAX_CONFIGS
                        ? lhq_yr_limit(r, field, cnt, "configurations", LHQ_REPORT_MAX_CONFIGS,
                                       "LHQ_REPORT_MAX_CONFIGS")
                        : lhq_yr_limit(r, field, cnt, "configurations", cap, "LHQ_CLI_MAX_FCS");
    if (st)
        return st;
    for (int i = 0; i < cnt; i++) {
        char f[80];
        snprintf(f, sizeof f, "%s[%d]", field, i);
        struct fy_node *it = fy_node_sequence_get_by_index(n, i);
        if ((st = lhq_yr_scalar_string(r, it, f, out[i], LHQ_NAME_MAX, "LHQ_NAME_MAX")))
            return st;
        int known = strcmp(out[i], "basic") == 0;
        for (int c = 0; !known && c < fcs->nconfigs; c++)
            known = strcmp(fcs->configs[c].name, out[i]) == 0;
        if (!known)
            return lhq_yr_fail(r, LHQ_EVALUE, f,
                               "names no configuration defined in flight_control.configurations",
                               it);
    }
    *count = cnt;
    return LHQ_OK;
}

/* report.flight_test, report.figure_list: a path relative to the data
 * file's folder (as the file names it), or absolute; kept whole or refused,
 * never cut. */
static lhq_status read_path(rd *r, struct fy_node *sec, const char *key, char *out, size_t size)
{
    char rel[LHQ_PATH_MAX];
    rel[0] = '\0';
    lhq_status st = lhq_yr_get_string(r, sec, "report", key, OPTIONAL, rel, sizeof rel,
                                      "LHQ_PATH_MAX");
    if (st || !rel[0])
        return st;
    const char *slash = strrchr(r->file, '/');
    int dirlen = rel[0] == '/' || !slash ? 0 : (int)(slash - r->file) + 1;
    int k = snprintf(out, size, "%.*s%s", dirlen, r->file, rel);
    if (k < 0 || (size_t)k >= size)
        return lhq_error_set(r->err, LHQ_EINVAL, "%s: report.%s: the path from the data file's "
                             "folder exceeds the limit of %d bytes (LHQ_PATH_MAX)", r->file, key,
                             LHQ_PATH_MAX - 1);
    return LHQ_OK;
}

/* An optional positive duration (s) at sec.key into *out (kept when absent). */
static lhq_status read_seconds(rd *r, struct fy_node *sec, const char *field, const char *key,
                               double *out)
{
    struct fy_node *n = lhq_yr_lookup(sec, key);
    if (!n)
        return LHQ_OK;
    char f[96];
    snprintf(f, sizeof f, "%s.%s", field, key);
    lhq_status st = lhq_yr_scalar_number(r, n, f, out);
    if (!st && !(*out > 0.0))
        st = lhq_yr_fail(r, LHQ_EVALUE, f, "expected a time > 0 s", n);
    return st;
}

/* A preset of the package's presets: for `verb` (read before this section). */
static lhq_status check_preset(rd *r, const lhq_aircraft *ac, lhq_preset_for verb,
                               const char *field, const char *name, struct fy_node *n)
{
    for (int i = 0; i < ac->presets.n; i++)
        if (ac->presets.p[i].verb == verb && strcmp(ac->presets.p[i].name, name) == 0)
            return LHQ_OK;
    return lhq_yr_fail(r, LHQ_EVALUE, field,
                       verb == LHQ_PRESET_FOR_SIM ? "names no preset for: sim in presets"
                                                  : "names no preset for: nlsim in presets",
                       n);
}

/* report.time_histories: [{preset: NAME, duration_s: D, load_factors: [..]}, ...];
 * absent: every sim preset of the package, 20 s, at report.load_factors. */
static lhq_status read_histories(rd *r, struct fy_node *sec, lhq_aircraft *ac)
{
    struct fy_node *n = sec ? lhq_yr_lookup(sec, "time_histories") : NULL;
    if (!n) {
        int k = 0;
        for (int i = 0; i < ac->presets.n; i++)
            if (ac->presets.p[i].verb == LHQ_PRESET_FOR_SIM) {
                snprintf(ac->report.hist[k].preset, LHQ_NAME_MAX, "%s", ac->presets.p[i].name);
                ac->report.hist[k].duration = 20.0;
                ac->report.hist[k].nn = ac->report.nn;
                memcpy(ac->report.hist[k].n, ac->report.n, sizeof ac->report.n);
                k++;
            }
        ac->report.nhist = k;
        return LHQ_OK;
    }
    if (!fy_node_is_sequence(n))
        return lhq_yr_fail(r, LHQ_ETYPE, "report.time_histories",
                           "expected a sequence of {preset, duration_s, load_factors}", n);
    int cnt = fy_node_sequence_item_count(n);
    lhq_status st = lhq_yr_limit(r, "report.time_histories", cnt, "time histories",
                                 LHQ_PRESETS_MAX, "LHQ_PRESETS_MAX");
    static const char *const keys[] = {"preset", "duration_s", "load_factors", NULL};
    for (int i = 0; !st && i < cnt; i++) {
        char f[64];
        snprintf(f, sizeof f, "report.time_histories[%d]", i);
        struct fy_node *it = fy_node_sequence_get_by_index(n, i);
        if (!fy_node_is_mapping(it))
            return lhq_yr_fail(r, LHQ_ETYPE, f, "expected {preset, duration_s, load_factors}",
                               it);
        ac->report.hist[i].duration = 20.0;
        ac->report.hist[i].nn = ac->report.nn;
        memcpy(ac->report.hist[i].n, ac->report.n, sizeof ac->report.n);
        char pf[80];
        snprintf(pf, sizeof pf, "%s.preset", f);
        struct fy_node *pn = lhq_yr_lookup(it, "preset");
        if (!pn)
            return lhq_yr_fail(r, LHQ_EMISSING, pf, "is required", it);
        if ((st = lhq_yr_check_keys(r, it, f, keys)) ||
            (st = lhq_yr_scalar_string(r, pn, pf, ac->report.hist[i].preset, LHQ_NAME_MAX,
                                       "LHQ_NAME_MAX")) ||
            (st = check_preset(r, ac, LHQ_PRESET_FOR_SIM, pf, ac->report.hist[i].preset, pn)) ||
            (st = read_seconds(r, it, f, "duration_s", &ac->report.hist[i].duration)))
            return st;
        struct fy_node *ln = lhq_yr_lookup(it, "load_factors");
        if (ln) {
            char key[48]; /* named report.KEY */
            snprintf(key, sizeof key, "time_histories[%d].load_factors", i);
            if ((st = read_n_node(r, ln, key, ac->report.hist[i].n, &ac->report.hist[i].nn)))
                return st;
        }
    }
    if (!st)
        ac->report.nhist = cnt;
    return st;
}

/* report.sweep.n: a sequence of load factors, or "lo:hi:count" (count
 * evenly spaced from lo to hi, as `sweep --n`); each > 0 and increasing
 * (the level map's columns). */
static lhq_status read_sweep_n(rd *r, struct fy_node *n, lhq_aircraft *ac)
{
    const char *field = "report.sweep.n";
    double *v = ac->report.sweep_n;
    int cnt = 0;
    lhq_status st;
    if (fy_node_is_sequence(n)) {
        cnt = fy_node_sequence_item_count(n);
        if ((st = lhq_yr_limit(r, field, cnt, "load factors", LHQ_PLOT_MAP_MAX_COLS,
                               "LHQ_PLOT_MAP_MAX_COLS")))
            return st;
        for (int i = 0; i < cnt; i++) {
            char f[64];
            snprintf(f, sizeof f, "%s[%d]", field, i);
            if ((st = lhq_yr_scalar_number(r, fy_node_sequence_get_by_index(n, i), f, &v[i])))
                return st;
        }
    } else if (fy_node_is_scalar(n)) {
        char text[LHQ_NAME_MAX], *end;
        if ((st = lhq_yr_scalar_string(r, n, field, text, sizeof text, "LHQ_NAME_MAX")))
            return st;
        double lo = strtod(text, &end), hi = lo;
        long count = 1;
        if (end != text && *end == ':') {
            char *p = end + 1;
            hi = strtod(p, &end);
            if (end == p || *end != ':')
                return lhq_yr_fail(r, LHQ_EVALUE, field, "expected lo:hi:count", n);
            p = end + 1;
            count = strtol(p, &end, 10);
            if (end == p)
                return lhq_yr_fail(r, LHQ_EVALUE, field, "expected lo:hi:count", n);
        }
        if (end == text || *end || !isfinite(lo) || !isfinite(hi))
            return lhq_yr_fail(r, LHQ_EVALUE, field,
                               "expected a sequence of load factors or lo:hi:count", n);
        if (count < 1 || count > LHQ_PLOT_MAP_MAX_COLS)
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: a count of 1 to %d load factors "
                                 "is required (got %ld, LHQ_PLOT_MAP_MAX_COLS)", r->file, field,
                                 LHQ_PLOT_MAP_MAX_COLS, count);
        cnt = (int)count;
        for (int i = 0; i < cnt; i++)
            v[i] = cnt == 1 ? lo : lo + (hi - lo) * i / (cnt - 1);
    } else {
        return lhq_yr_fail(r, LHQ_ETYPE, field,
                           "expected a sequence of load factors or lo:hi:count", n);
    }
    if (cnt < 1)
        return lhq_yr_fail(r, LHQ_EVALUE, field, "expected at least one load factor", n);
    for (int i = 0; i < cnt; i++)
        if (!(v[i] > 0.0) || (i && !(v[i] > v[i - 1])))
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: load factor %d (%g) must be > 0 g "
                                 "and above the one before", r->file, field, i + 1, v[i]);
    ac->report.sweep_nn = cnt;
    return LHQ_OK;
}

/* report.sweep: {n, conditions, configurations, samples, seed}, all
 * optional (docs/report.md, "Sweep"). */
static lhq_status read_sweep(rd *r, struct fy_node *sec, lhq_aircraft *ac)
{
    ac->report.sweep_given = 0;
    ac->report.sweep_nn = 13; /* 1 to 4 g by 0.25 */
    for (int i = 0; i < 13; i++)
        ac->report.sweep_n[i] = 1.0 + 0.25 * i;
    ac->report.sweep_nconds = 0;
    ac->report.sweep_nconfigs = 0;
    ac->report.sweep_samples = 0;
    ac->report.sweep_seed = 1;
    struct fy_node *sw = sec ? lhq_yr_lookup(sec, "sweep") : NULL;
    if (!sw)
        return LHQ_OK;
    if (!fy_node_is_mapping(sw))
        return lhq_yr_fail(r, LHQ_ETYPE, "report.sweep",
                           "expected {n, conditions, configurations, samples, seed}", sw);
    static const char *const keys[] = {"n", "conditions", "configurations", "samples", "seed",
                                       NULL};
    lhq_status st = lhq_yr_check_keys(r, sw, "report.sweep", keys);
    if (st)
        return st;
    ac->report.sweep_given = 1;
    struct fy_node *n = lhq_yr_lookup(sw, "n");
    if (n && (st = read_sweep_n(r, n, ac)))
        return st;
    struct fy_node *cn = lhq_yr_lookup(sw, "conditions");
    if (cn) {
        if (!fy_node_is_sequence(cn))
            return lhq_yr_fail(r, LHQ_ETYPE, "report.sweep.conditions",
                               "expected a sequence of condition names (absent: every one)", cn);
        int cnt = fy_node_sequence_item_count(cn);
        if ((st = lhq_yr_limit(r, "report.sweep.conditions", cnt, "conditions",
                               LHQ_CONDITIONS_MAX, "LHQ_CONDITIONS_MAX")))
            return st;
        for (int i = 0; i < cnt; i++) {
            char f[64];
            snprintf(f, sizeof f, "report.sweep.conditions[%d]", i);
            if ((st = lhq_yr_scalar_string(r, fy_node_sequence_get_by_index(cn, i), f,
                                           ac->report.sweep_conds[i], LHQ_NAME_MAX,
                                           "LHQ_NAME_MAX")))
                return st;
        }
        ac->report.sweep_nconds = cnt;
    }
    if ((st = read_configs(r, sw, "configurations", &ac->fcs, ac->report.sweep_configs,
                           &ac->report.sweep_nconfigs, "sweep.configurations",
                           LHQ_REPORT_MAX_CONFIGS + 1)))
        return st;
    double x;
    struct fy_node *sn = lhq_yr_lookup(sw, "samples");
    if (sn) {
        if ((st = lhq_yr_scalar_number(r, sn, "report.sweep.samples", &x)))
            return st;
        if (!(x >= 0 && x <= LHQ_REPORT_SWEEP_MAX_UNITS && x == floor(x)))
            return lhq_yr_fail(r, LHQ_EVALUE, "report.sweep.samples",
                               "expected a whole number of samples from 0 to 20000 "
                               "(LHQ_REPORT_SWEEP_MAX_UNITS)", sn);
        ac->report.sweep_samples = (long)x;
    }
    struct fy_node *sd = lhq_yr_lookup(sw, "seed");
    if (sd) {
        if ((st = lhq_yr_scalar_number(r, sd, "report.sweep.seed", &x)))
            return st;
        if (!(x >= 0 && x <= 9007199254740992.0 && x == floor(x))) /* 2^53: exact in a double */
            return lhq_yr_fail(r, LHQ_EVALUE, "report.sweep.seed",
                               "expected a whole number from 0 to 2^53", sd);
        ac->report.sweep_seed = (unsigned long long)x;
    }
    /* the grid the file can count: the conditions are checked by lhq_sweep_open */
    double units = (double)ac->report.sweep_nn * (ac->report.sweep_nconfigs ? ac->report.sweep_nconfigs : 1) *
                   (ac->report.sweep_nconds ? ac->report.sweep_nconds : 1) *
                   (ac->report.sweep_samples ? (double)ac->report.sweep_samples : 1.0);
    if (units > LHQ_REPORT_SWEEP_MAX_UNITS)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: report.sweep: %.0f work units (load "
                             "factors x conditions x configurations x samples) exceed the limit "
                             "of %d (LHQ_REPORT_SWEEP_MAX_UNITS)", r->file, units,
                             LHQ_REPORT_SWEEP_MAX_UNITS);
    return LHQ_OK;
}

/* report.riemer1984 (true|false) and report.class / report.category: the
 * MIL-F-8785C class and category the report rates against, each overriding
 * its half of handling_qualities (checked as handling_qualities is). */
static lhq_status read_thesis_and_class(rd *r, struct fy_node *sec, lhq_aircraft *ac)
{
    lhq_status st;
    struct fy_node *n = lhq_yr_lookup(sec, "riemer1984");
    if (n && (st = lhq_yr_scalar_bool(r, n, "report.riemer1984", &ac->report.thesis_reproduction)))
        return st;
    if ((st = lhq_yr_get_string(r, sec, "report", "class", OPTIONAL, ac->report.hq_class,
                                sizeof ac->report.hq_class, "LHQ_NAME_MAX")) ||
        (st = lhq_yr_get_string(r, sec, "report", "category", OPTIONAL, ac->report.hq_category,
                                sizeof ac->report.hq_category, "LHQ_NAME_MAX")))
        return st;
    if (ac->report.hq_class[0] && !lhq_hq_class_known(ac->report.hq_class))
        return lhq_yr_fail(r, LHQ_EVALUE, "report.class", "expected I, II-C, II-L, III or IV",
                           lhq_yr_lookup(sec, "class"));
    if (ac->report.hq_category[0] && !lhq_hq_category_known(ac->report.hq_category))
        return lhq_yr_fail(r, LHQ_EVALUE, "report.category", "expected A, B or C",
                           lhq_yr_lookup(sec, "category"));
    return LHQ_OK;
}

lhq_status lhq_report_config_read(rd *r, struct fy_node *root, lhq_aircraft *ac)
{
    /* the defaults: generic, nothing that needs a particular aircraft */
    ac->report.nconfigs = 0; /* basic only */
    ac->report.nn = 3;       /* 1, 2, 3 g */
    for (int i = 0; i < 3; i++)
        ac->report.n[i] = ac->report.matrices_n[i] = i + 1;
    ac->report.nmatrices_n = 3;
    ac->report.ntrim_n = 5; /* 1 to 3 g by 0.5 */
    for (int i = 0; i < 5; i++)
        ac->report.trim_n[i] = 1.0 + 0.5 * i;
    ac->report.nseed_configs = 0;
    ac->report.nroll_configs = 0;
    ac->report.nroll_n = 2;
    ac->report.roll_n[0] = 1;
    ac->report.roll_n[1] = 3;
    ac->report.flight_test[0] = '\0';
    ac->report.figure_list[0] = '\0';
    ac->report.roll_preset[0] = '\0';
    ac->report.roll_duration = 8.0;
    ac->report.roll_release = 3.0;
    ac->report.thesis_reproduction = 0; /* issue 14: only a package that asks for it */
    ac->report.hq_class[0] = ac->report.hq_category[0] = '\0';

    struct fy_node *sec;
    lhq_status st;
    if ((st = lhq_yr_get_section(r, root, "report", OPTIONAL, &sec)) || !sec)
        return st ? st : (st = read_histories(r, NULL, ac)) ? st : read_sweep(r, NULL, ac);
    static const char *const keys[] = {"notes", "configurations", "load_factors",
                                       "trim_load_factors", "matrices_load_factors",
                                       "seed_figure_configurations", "step_roll_configurations",
                                       "step_roll_load_factors", "step_roll_preset",
                                       "step_roll_duration_s", "step_roll_release_s",
                                       "time_histories", "flight_test", "figure_list", "sweep",
                                       "riemer1984", "class", "category", NULL};
    if ((st = lhq_yr_check_keys(r, sec, "report", keys)))
        return st;
    const lhq_fcs *f = &ac->fcs;
    if ((st = read_configs(r, sec, "configurations", f, ac->report.configs,
                           &ac->report.nconfigs, NULL, LHQ_REPORT_MAX_CONFIGS)) ||
        (st = read_configs(r, sec, "seed_figure_configurations", f, ac->report.seed_configs,
                           &ac->report.nseed_configs, NULL, LHQ_REPORT_MAX_CONFIGS)) ||
        (st = read_configs(r, sec, "step_roll_configurations", f, ac->report.roll_configs,
                           &ac->report.nroll_configs, NULL, LHQ_REPORT_MAX_CONFIGS)))
        return st;
    if ((st = read_n(r, sec, "load_factors", ac->report.n, &ac->report.nn)) ||
        (st = read_n(r, sec, "trim_load_factors", ac->report.trim_n, &ac->report.ntrim_n)) ||
        (st = read_n(r, sec, "matrices_load_factors", ac->report.matrices_n,
                     &ac->report.nmatrices_n)) ||
        (st = read_n(r, sec, "step_roll_load_factors", ac->report.roll_n, &ac->report.nroll_n)))
        return st;
    struct fy_node *rp = lhq_yr_lookup(sec, "step_roll_preset");
    if (rp && ((st = lhq_yr_scalar_string(r, rp, "report.step_roll_preset", ac->report.roll_preset,
                                          LHQ_NAME_MAX, "LHQ_NAME_MAX")) ||
               (st = check_preset(r, ac, LHQ_PRESET_FOR_NLSIM, "report.step_roll_preset",
                                  ac->report.roll_preset, rp))))
        return st;
    if ((st = read_seconds(r, sec, "report", "step_roll_duration_s", &ac->report.roll_duration)) ||
        (st = read_seconds(r, sec, "report", "step_roll_release_s", &ac->report.roll_release)) ||
        (st = read_histories(r, sec, ac)) || (st = read_sweep(r, sec, ac)))
        return st;
    if ((st = read_thesis_and_class(r, sec, ac)))
        return st;
    if ((st = read_path(r, sec, "flight_test", ac->report.flight_test,
                        sizeof ac->report.flight_test)) ||
        (st = read_path(r, sec, "figure_list", ac->report.figure_list,
                        sizeof ac->report.figure_list)))
        return st;
    if (ac->report.nseed_configs && !ac->report.figure_list[0])
        return lhq_yr_fail(r, LHQ_EMISSING, "report.seed_figure_configurations",
                           "needs report.figure_list (the figures to draw on them)",
                           lhq_yr_lookup(sec, "seed_figure_configurations"));
    return LHQ_OK;
}
