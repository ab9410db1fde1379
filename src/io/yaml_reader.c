/* loadhq — YAML reading helpers shared by the data-package readers
 * (internal; see yaml_reader.h).  Every refusal is one line: file: field:
 * problem (got value). */
#include "io/yaml_reader.h"
#include "io/file_io.h"
#include "loadhq/table.h"
#include "loadhq/text.h"

#include <ctype.h>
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
    sl = lhq_utf8_prefix(s, sl, 40); /* never inside a character */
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

/* The core-schema name of a node's tag ("str", "int", ...), the tag itself
 * when it is another, or NULL when the node has none. */
const char *lhq_yr_tag(struct fy_node *n, char *buf, size_t len)
{
    size_t tl = 0;
    const char *t = n ? fy_node_get_tag(n, &tl) : NULL;
    if (!t || tl == 0)
        return NULL;
    static const char core[] = "tag:yaml.org,2002:";
    size_t cl = sizeof core - 1;
    if (tl > cl && memcmp(t, core, cl) == 0) {
        t += cl;
        tl -= cl;
    }
    tl = lhq_utf8_prefix(t, tl, len - 1);
    memcpy(buf, t, tl);
    buf[tl] = '\0';
    return buf;
}

/* The YAML 1.2 core schema's integer: [-+]?[0-9]+ or 0x[0-9a-fA-F]+ (a value
 * tagged !!int must be one; "!!int 25338.5" is not an integer). */
static int core_int_text(const char *t)
{
    const char *d = t + (t[0] == '+' || t[0] == '-');
    int hex = t == d && d[0] == '0' && d[1] == 'x';
    if (hex)
        d += 2;
    if (!*d)
        return 0;
    for (; *d; d++)
        if (!(hex ? isxdigit((unsigned char)*d) : isdigit((unsigned char)*d)))
            return 0;
    return 1;
}

/* A float of the YAML 1.2 core schema (10.2.1.4):
 * [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?  -- strtod also takes
 * hex floats (0x1p3), inf, nan and infinity, which YAML reads as strings. */
static int core_float_text(const char *t)
{
    const char *d = t + (t[0] == '+' || t[0] == '-');
    int digits = 0;
    while (isdigit((unsigned char)*d))
        d++, digits++;
    if (*d == '.') {
        d++;
        while (isdigit((unsigned char)*d))
            d++, digits++;
    }
    if (!digits)
        return 0;
    if (*d == 'e' || *d == 'E') {
        d++;
        d += *d == '+' || *d == '-';
        if (!isdigit((unsigned char)*d))
            return 0;
        while (isdigit((unsigned char)*d))
            d++;
    }
    return *d == '\0';
}

/* Parse a plain scalar as a finite number.  A tag is honoured: !!int and
 * !!float are numbers, !!str (or any other) is not. */
lhq_status lhq_yr_scalar_number(rd *r, struct fy_node *n, const char *field, double *out)
{
    if (n && fy_node_is_alias(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number; anchors and aliases are not "
                    "supported in data files", n);
    if (!n || !fy_node_is_scalar(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number", n);
    char tb[48];
    const char *tag = lhq_yr_tag(n, tb, sizeof tb);
    if (tag && strcmp(tag, "int") != 0 && strcmp(tag, "float") != 0) {
        char what[96];
        snprintf(what, sizeof what, "expected a number, not a value tagged !!%s", tag);
        return lhq_yr_fail(r, LHQ_ETYPE, field, what, n);
    }
    enum fy_node_style st = fy_node_get_style(n);
    if (st != FYNS_PLAIN)
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number, not a quoted string", n);
    size_t len = 0;
    const char *s = fy_node_get_scalar(n, &len);
    char buf[LHQ_NUMBER_TEXT_MAX];
    if (!s || len == 0)
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number", n);
    if (lhq_strlcpy_checked(buf, sizeof buf, s, len))
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: a number of %zu characters exceeds "
                             "the limit of %d (LHQ_NUMBER_TEXT_MAX)", r->file, field, len,
                             LHQ_NUMBER_TEXT_MAX - 1);
    char *end = NULL;
    double v = strtod(buf, &end);
    if (end == buf || *end != '\0') {
        /* YAML's own spellings: .nan .NaN .NAN, [+-].inf .Inf .INF */
        const char *t = buf + (buf[0] == '+' || buf[0] == '-');
        if (strcasecmp(t, ".nan") == 0 || strcasecmp(t, ".inf") == 0)
            return lhq_yr_fail(r, LHQ_EVALUE, field, "must be finite", n);
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number", n);
    }
    if (!core_float_text(buf) && !core_int_text(buf))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a number (decimal digits, or a 0x "
                           "integer: YAML 1.2 reads other spellings as strings)", n);
    if (!isfinite(v))
        return lhq_yr_fail(r, LHQ_EVALUE, field, "must be finite", n);
    if (tag && strcmp(tag, "int") == 0 && !core_int_text(buf))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected an integer, as tagged !!int", n);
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
                                 section, *section ? "." : "", (int)lhq_utf8_prefix(s, len, 60), s);
        }
    }
    return LHQ_OK;
}

lhq_status lhq_yr_scalar_string(rd *r, struct fy_node *n, const char *field, char *buf,
                                size_t buflen, const char *limit)
{
    if (!n || !fy_node_is_scalar(n) || fy_node_is_alias(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a string", n);
    char tb[48];
    const char *tag = lhq_yr_tag(n, tb, sizeof tb);
    if (tag && strcmp(tag, "str") != 0) {
        char what[96];
        snprintf(what, sizeof what, "expected a string, not a value tagged !!%s", tag);
        return lhq_yr_fail(r, LHQ_ETYPE, field, what, n);
    }
    size_t len = 0;
    const char *s = fy_node_get_scalar(n, &len);
    if (!s || len == 0)
        return lhq_yr_fail(r, LHQ_EVALUE, field, "must not be empty", n);
    /* a plain ~, null, Null, NULL is YAML 1.2's null (core schema 10.3.2), not text */
    if (!tag && fy_node_get_style(n) == FYNS_PLAIN &&
        ((len == 1 && s[0] == '~') ||
         (len == 4 && (!memcmp(s, "null", 4) || !memcmp(s, "Null", 4) || !memcmp(s, "NULL", 4)))))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a string, not null (quote it to mean "
                           "the text)", n);
    /* the file is UTF-8, but an escape ("\0", "\ud800") can make a string that is not */
    if (lhq_utf8_invalid_at(s, len) < len)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: not valid UTF-8 text (or a NUL) at "
                             "byte %zu", r->file, field, lhq_utf8_invalid_at(s, len));
    if (lhq_strlcpy_checked(buf, buflen, s, len))
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: %zu bytes exceed the limit of %zu "
                             "(%s)", r->file, field, len, buflen - 1, limit);
    return LHQ_OK;
}

lhq_status lhq_yr_get_string(rd *r, struct fy_node *map, const char *section, const char *key,
                             int required, char *buf, size_t buflen, const char *limit)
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
    return lhq_yr_scalar_string(r, n, field, buf, buflen, limit);
}

lhq_status lhq_yr_scalar_bool(rd *r, struct fy_node *n, const char *field, int *out)
{
    char tb[48];
    const char *tag = lhq_yr_tag(n, tb, sizeof tb);
    size_t len = 0;
    const char *s = n && fy_node_is_scalar(n) && !fy_node_is_alias(n) &&
                            (!tag || strcmp(tag, "bool") == 0)
                        ? fy_node_get_scalar(n, &len)
                        : NULL;
    if (s && len == 4 && memcmp(s, "true", 4) == 0)
        *out = 1;
    else if (s && len == 5 && memcmp(s, "false", 5) == 0)
        *out = 0;
    else
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected true or false", n);
    return LHQ_OK;
}

lhq_status lhq_yr_limit(rd *r, const char *field, int n, const char *what, int max,
                        const char *name)
{
    if (n <= max)
        return LHQ_OK;
    return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: %d %s exceed the limit of %d (%s)",
                         r->file, field, n, what, max, name);
}

/* A sequence of finite numbers (breakpoints or values). */
lhq_status lhq_yr_get_vector(rd *r, struct fy_node *n, const char *field, double scale,
                             double *out, int cap, const char *limit, int *count)
{
    if (!fy_node_is_sequence(n))
        return lhq_yr_fail(r, LHQ_ETYPE, field, "expected a sequence of numbers", n);
    int cnt = fy_node_sequence_item_count(n);
    if (cnt < 2)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: a table needs at least 2 points (got %d)",
                             r->file, field, cnt);
    lhq_status st = lhq_yr_limit(r, field, cnt, "points", cap, limit);
    if (st)
        return st;
    for (int i = 0; i < cnt; i++) {
        char f[160];
        snprintf(f, sizeof f, "%s[%d]", field, i);
        double v;
        st = lhq_yr_scalar_number(r, fy_node_sequence_get_by_index(n, i), f, &v);
        if (st)
            return st;
        out[i] = v * scale;
    }
    *count = cnt;
    return LHQ_OK;
}


/* A data file has no use for anchors, aliases or application tags: refuse
 * each where it stands, naming the path to it.  Core-schema tags are left
 * to the readers, which honour them (!!str where a number is expected is
 * refused there).  Recursion is bounded by LHQ_YAML_DEPTH_MAX. */
static lhq_status check_node(rd *r, struct fy_node *n, const char *path, int depth)
{
    const char *where = *path ? path : "(top level)";
    if (!n)
        return LHQ_OK;
    if (depth > LHQ_YAML_DEPTH_MAX)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s: nesting deeper than the limit of %d "
                             "levels (LHQ_YAML_DEPTH_MAX)", r->file, where, LHQ_YAML_DEPTH_MAX);
    if (fy_node_is_alias(n)) {
        size_t al = 0;
        const char *at = fy_node_get_scalar(n, &al);
        al = at ? lhq_utf8_prefix(at, al, 40) : 0;
        return lhq_error_set(r->err, LHQ_ETYPE, "%s: %s: anchors and aliases are not supported "
                             "in data files (got *%.*s)", r->file, where, (int)al, at ? at : "");
    }
    struct fy_anchor *a = fy_node_get_anchor(n);
    if (a) {
        size_t al = 0;
        const char *at = fy_anchor_get_text(a, &al);
        al = at ? lhq_utf8_prefix(at, al, 40) : 0;
        return lhq_error_set(r->err, LHQ_ETYPE, "%s: %s: anchors and aliases are not supported "
                             "in data files (got &%.*s)", r->file, where, (int)al, at ? at : "");
    }
    char tb[48];
    const char *tag = lhq_yr_tag(n, tb, sizeof tb);
    if (tag) {
        static const char *const scalar_tags[] = {"str", "int", "float", "bool", "null", NULL};
        int ok = fy_node_is_mapping(n) ? strcmp(tag, "map") == 0
                 : fy_node_is_sequence(n) ? strcmp(tag, "seq") == 0 : 0;
        for (const char *const *t = scalar_tags; !ok && *t && fy_node_is_scalar(n); t++)
            ok = strcmp(tag, *t) == 0;
        if (!ok)
            return lhq_error_set(r->err, LHQ_ETYPE, "%s: %s: the tag '%s' is not supported in "
                                 "data files (core-schema tags only, matching the value)",
                                 r->file, where, tag);
    }
    char sub[256];
    lhq_status st;
    if (fy_node_is_sequence(n)) {
        void *it = NULL;
        struct fy_node *c;
        for (int i = 0; (c = fy_node_sequence_iterate(n, &it)) != NULL; i++) {
            snprintf(sub, sizeof sub, "%.200s[%d]", path, i);
            if ((st = check_node(r, c, sub, depth + 1)))
                return st;
        }
    } else if (fy_node_is_mapping(n)) {
        void *it = NULL;
        struct fy_node_pair *p;
        while ((p = fy_node_mapping_iterate(n, &it)) != NULL) {
            struct fy_node *k = fy_node_pair_key(p);
            size_t kl = 0;
            const char *ks = k && fy_node_is_scalar(k) ? fy_node_get_scalar(k, &kl) : NULL;
            kl = ks ? lhq_utf8_prefix(ks, kl, 40) : 0;
            snprintf(sub, sizeof sub, "%.*s%s%.*s", (int)lhq_utf8_prefix(path, strlen(path), 200),
                     path, *path ? "." : "", (int)kl, ks ? ks : "?");
            if ((st = check_node(r, k, sub, depth + 1)) ||
                (st = check_node(r, fy_node_pair_value(p), sub, depth + 1)))
                return st;
        }
    }
    return LHQ_OK;
}

static struct fy_diag *make_diag(void)
{
    struct fy_diag_cfg dc;
    fy_diag_cfg_default(&dc);
    dc.fp = NULL;
    dc.output_fn = NULL;
    dc.colorize = false;
    struct fy_diag *d = fy_diag_create(&dc);
    if (d)
        fy_diag_set_collect_errors(d, true);
    return d;
}

static lhq_status parse_error(const char *name, struct fy_diag *diag, lhq_error *err)
{
    /* first collected diagnostic: line, column, message */
    void *it = NULL;
    struct fy_diag_error *de = diag ? fy_diag_errors_iterate(diag, &it) : NULL;
    if (de)
        return lhq_error_set(err, LHQ_EPARSE, "%s:%d:%d: not valid YAML: %s", name, de->line + 1,
                             de->column + 1, de->msg ? de->msg : "?");
    return lhq_error_set(err, LHQ_EPARSE, "%s: not valid YAML", name);
}

void lhq_yr_close(lhq_yr_doc *doc)
{
    if (doc->doc)
        fy_parse_document_destroy(doc->parser, doc->doc);
    if (doc->parser)
        fy_parser_destroy(doc->parser);
    if (doc->diag)
        fy_diag_destroy(doc->diag);
    doc->doc = NULL;
    doc->parser = NULL;
    doc->diag = NULL;
    free(doc->text);
    doc->text = NULL;
}

lhq_status lhq_yr_parse(const char *name, const char *text, size_t len, lhq_yr_doc *doc,
                        lhq_error *err)
{
    doc->doc = NULL;
    doc->parser = NULL;
    doc->diag = NULL;
    doc->text = NULL;
    /* libfyaml 0.7.12 loops forever on some invalid sequences after a '%'
     * directive indicator, so the text is checked before it is parsed */
    size_t bad = lhq_utf8_invalid_at(text, len);
    if (bad < len)
        return lhq_error_set(err, LHQ_EPARSE,
                             "%s: not valid YAML: %s at byte %zu (data files are UTF-8 text)",
                             name, text[bad] ? "invalid UTF-8" : "a NUL byte", bad);
    doc->diag = make_diag();
    struct fy_parse_cfg cfg = {.flags = FYPCF_QUIET | FYPCF_DISABLE_RECYCLING, .diag = doc->diag};
    doc->parser = fy_parser_create(&cfg);
    if (!doc->parser || fy_parser_set_string(doc->parser, text, len) != 0)
        return lhq_error_set(err, LHQ_ENOMEM, "%s: out of memory", name);
    /* No fy_document_resolve(): resolving aliases would let a small file
     * expand without bound ("billion laughs"); they are refused below. */
    doc->doc = fy_parse_load_document(doc->parser);
    if (!doc->doc) {
        if (fy_parser_get_stream_error(doc->parser))
            return parse_error(name, doc->diag, err);
        /* libfyaml builds no document, silently, from an empty stream */
        return lhq_error_set(err, LHQ_EMISSING, "%s: the document is empty", name);
    }
    /* exactly one document: what follows '...' or a second '---' is not ignored */
    struct fy_document *next = fy_parse_load_document(doc->parser);
    if (next) {
        fy_parse_document_destroy(doc->parser, next);
        return lhq_error_set(err, LHQ_EPARSE, "%s: a second YAML document follows the first "
                             "(a data file holds exactly one; nothing may follow '...')", name);
    }
    if (fy_parser_get_stream_error(doc->parser))
        return parse_error(name, doc->diag, err);
    /* YAML 1.1 reads `no`, `on` and 025338 differently: read it as 1.2 only if it says so */
    struct fy_document_state *ds = fy_document_get_document_state(doc->doc);
    const struct fy_version *v = ds ? fy_document_state_version(ds) : NULL;
    if (ds && v && fy_document_state_version_explicit(ds) && (v->major != 1 || v->minor != 2))
        return lhq_error_set(err, LHQ_EPARSE, "%s: %%YAML %d.%d: data files are read by the rules "
                             "of YAML 1.2 (write %%YAML 1.2 or no directive)", name, v->major,
                             v->minor);
    rd r = {.file = name, .err = err, .units = LHQ_UNITS_ENGLISH};
    return check_node(&r, fy_document_root(doc->doc), "", 0);
}

lhq_status lhq_yr_parse_file(const char *path, lhq_yr_doc *doc, lhq_error *err)
{
    char *buf = NULL;
    size_t len = 0;
    doc->doc = NULL;
    doc->parser = NULL;
    doc->diag = NULL;
    doc->text = NULL;
    lhq_status st = lhq_read_regular(path, LHQ_FILE_BYTES_MAX, &buf, &len, err);
    if (st)
        return st;
    st = lhq_yr_parse(path, buf, len, doc, err);
    /* the parser reads the text in place: it must outlive the document */
    doc->text = buf;
    return st;
}
