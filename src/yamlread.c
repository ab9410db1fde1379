/* loadhq — YAML reading helpers shared by the data-package readers
 * (internal; see yamlread.h).  Every refusal is one line: file: field:
 * problem (got value). */
#include "yamlread.h"
#include "loadhq/table.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

struct fy_node *lhq_yr_lookup(struct fy_node *map, const char *key)
{
    if (!map || !fy_node_is_mapping(map))
        return NULL;
    return fy_node_mapping_lookup_by_string(map, key, FY_NT);
}

/* Printable copy of a node's text for messages (scalars only). */
void lhq_yr_node_text(struct fy_node *n, char *buf, size_t len)
{
    if (!n) {
        snprintf(buf, len, "(nothing)");
        return;
    }
    if (fy_node_is_mapping(n)) {
        snprintf(buf, len, "a mapping");
        return;
    }
    if (fy_node_is_sequence(n)) {
        snprintf(buf, len, "a sequence");
        return;
    }
    size_t sl = 0;
    const char *s = fy_node_get_scalar(n, &sl);
    if (!s)
        s = "";
    if (sl > 40)
        sl = 40;
    snprintf(buf, len, "'%.*s'", (int)sl, s);
    for (char *c = buf; *c; c++)
        if (*c == '\n' || *c == '\r' || *c == '\t')
            *c = ' ';
}

lhq_status lhq_yr_fail(rd *r, lhq_status code, const char *field, const char *what,
                       struct fy_node *n)
{
    char v[64];
    lhq_yr_node_text(n, v, sizeof v);
    return lhq_error_set(r->err, code, "%s: %s: %s (got %s)", r->file, field, what, v);
}

/* Parse a plain scalar as a finite number. */
lhq_status lhq_yr_scalar_number(rd *r, struct fy_node *n, const char *field, double *out)
{
    if (n && fy_node_is_alias(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number; anchors and aliases are not "
                    "supported in data files", n);
    if (!n || !fy_node_is_scalar(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number", n);
    enum fy_node_style st = fy_node_get_style(n);
    if (st != FYNS_PLAIN)
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number, not a quoted string", n);
    size_t len = 0;
    const char *s = fy_node_get_scalar(n, &len);
    char buf[64];
    if (!s || len == 0 || len >= sizeof buf)
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number", n);
    memcpy(buf, s, len);
    buf[len] = '\0';
    char *end = NULL;
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0') {
        /* YAML's own spellings: .nan .NaN .NAN, [+-].inf .Inf .INF */
        const char *t = buf + (buf[0] == '+' || buf[0] == '-');
        if (strcasecmp(t, ".nan") == 0 || strcasecmp(t, ".inf") == 0)
            return lhq_yr_fail(r, LHQ_EVALUE, field, "must be finite", n);
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number", n);
    }
    if (!isfinite(v))
        return lhq_yr_fail(r, LHQ_EVALUE, field, "must be finite", n);
    *out = v;
    return LHQ_OK;
}

/* Read section.key as a number in the file's units, converted to English.
 * Absent optional fields leave *out untouched and return LHQ_OK with
 * *present = 0. */
lhq_status lhq_yr_get_number(rd *r, struct fy_node *map, const char *section, const char *key,
                             int required, lhq_quantity q, double *out, int *present)
{
    char field[128];
    snprintf(field, sizeof field, "%s.%s", section, key);
    struct fy_node *n = lhq_yr_lookup(map, key);
    if (present)
        *present = n != NULL;
    if (!n) {
        if (required)
            return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: required field is missing",
                                 r->file, field);
        return LHQ_OK;
    }
    double v;
    lhq_status st = lhq_yr_scalar_number(r, n, field, &v);
    if (st)
        return st;
    v *= lhq_unit_factor(r->units, q);
    if (!isfinite(v))
        return lhq_yr_fail(r, LHQ_EVALUE, field, "overflows on conversion to English units", n);
    *out = v;
    return LHQ_OK;
}

lhq_status lhq_yr_get_positive(rd *r, struct fy_node *map, const char *section, const char *key,
                               lhq_quantity q, double *out)
{
    lhq_status st = lhq_yr_get_number(r, map, section, key, REQUIRED, q, out, NULL);
    if (st)
        return st;
    if (!(*out > 0.0))
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.%s: must be positive (got %g)", r->file,
                             section, key, *out / lhq_unit_factor(r->units, q));
    return LHQ_OK;
}

lhq_status lhq_yr_get_section(rd *r, struct fy_node *root, const char *key, int required,
                              struct fy_node **out)
{
    struct fy_node *n = lhq_yr_lookup(root, key);
    *out = n;
    if (!n) {
        if (required)
            return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: required section is missing",
                                 r->file, key);
        return LHQ_OK;
    }
    if (!fy_node_is_mapping(n))
        return lhq_yr_fail(r, LHQ_ETYPE, key, "expected a mapping", n);
    return LHQ_OK;
}

/* Refuse keys a section does not know: a typo must not pass silently. */
lhq_status lhq_yr_check_keys(rd *r, struct fy_node *map, const char *section,
                             const char *const *allowed)
{
    void *it = NULL;
    struct fy_node_pair *p;
    while ((p = fy_node_mapping_iterate(map, &it)) != NULL) {
        struct fy_node *k = fy_node_pair_key(p);
        size_t len = 0;
        const char *s = k && fy_node_is_scalar(k) ? fy_node_get_scalar(k, &len) : NULL;
        if (!s)
            return lhq_error_set(r->err, LHQ_ETYPE, "%s: %s: keys must be plain strings",
                                 r->file, section);
        int ok = 0;
        for (const char *const *a = allowed; *a; a++)
            if (strlen(*a) == len && memcmp(*a, s, len) == 0)
                ok = 1;
        if (!ok) {
            if (len == 2 && memcmp(s, "CL", 2) == 0)
                return lhq_error_set(r->err, LHQ_EVALUE,
                                     "%s: %s.CL: not a data field: the trim lift coefficient "
                                     "is computed as n W / (qbar S) (eq D19); remove it",
                                     r->file, section);
            return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s%s%.*s: unknown field", r->file,
                                 section, *section ? "." : "", (int)(len > 60 ? 60 : len), s);
        }
    }
    return LHQ_OK;
}

lhq_status lhq_yr_get_string(rd *r, struct fy_node *map, const char *section, const char *key,
                             int required, char *buf, size_t buflen)
{
    char field[128];
    snprintf(field, sizeof field, "%s%s%s", section, *section ? "." : "", key);
    struct fy_node *n = lhq_yr_lookup(map, key);
    if (!n) {
        if (required)
            return lhq_error_set(r->err, LHQ_EMISSING, "%s: %s: required field is missing",
                                 r->file, field);
        buf[0] = '\0';
        return LHQ_OK;
    }
    if (!fy_node_is_scalar(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a string", n);
    size_t len = 0;
    const char *s = fy_node_get_scalar(n, &len);
    if (!s || len == 0)
        return lhq_yr_fail(r, LHQ_EVALUE, field, "must not be empty", n);
    if (len >= buflen)
        len = buflen - 1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return LHQ_OK;
}

/* A sequence of finite numbers (breakpoints or values). */
lhq_status lhq_yr_get_vector(rd *r, struct fy_node *n, const char *field, double scale,
                             double *out, int *count)
{
    if (!fy_node_is_sequence(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a sequence of numbers", n);
    int cnt = fy_node_sequence_item_count(n);
    if (cnt < 2)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: a table needs at least 2 points (got %d)",
                             r->file, field, cnt);
    if (cnt > LHQ_TABLE_MAX)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: at most %d points (got %d)", r->file,
                             field, LHQ_TABLE_MAX, cnt);
    for (int i = 0; i < cnt; i++) {
        char f[160];
        snprintf(f, sizeof f, "%s[%d]", field, i);
        double v;
        lhq_status st = lhq_yr_scalar_number(r, fy_node_sequence_get_by_index(n, i), f, &v);
        if (st)
            return st;
        out[i] = v * scale;
    }
    *count = cnt;
    return LHQ_OK;
}

