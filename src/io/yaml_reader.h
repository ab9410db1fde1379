/* loadhq — internal YAML reading helpers (not part of the public API). */
#ifndef LOADHQ_YAMLREAD_H
#define LOADHQ_YAMLREAD_H

#include <libfyaml.h>
#include <stddef.h>
#include "loadhq/error.h"
#include "loadhq/units.h"

typedef struct {
    const char *file;   /* name used in messages */
    lhq_error *err;
    lhq_units units;    /* units of the dimensional fields */
} rd;

enum { OPTIONAL = 0, REQUIRED = 1 };

/* Capacity, in elements, of an array the readers write to. */
#define LHQ_YR_CAP(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* One parsed YAML text: exactly one document, UTF-8 checked, without
 * anchors, aliases or tags outside the core schema. */
typedef struct {
    struct fy_diag *diag;
    struct fy_parser *parser;
    struct fy_document *doc;
    char *text;              /* the file's text (parse_file), freed by close */
} lhq_yr_doc;

/* Parse text (name stands for the file in messages); on success doc->doc
 * holds the document (never NULL).  lhq_yr_close in every case. */
lhq_status lhq_yr_parse(const char *name, const char *text, size_t len, lhq_yr_doc *doc,
                        lhq_error *err);
void lhq_yr_close(lhq_yr_doc *doc);
/* Read a regular file (lhq_read_regular) and parse it. */
lhq_status lhq_yr_parse_file(const char *path, lhq_yr_doc *doc, lhq_error *err);
/* The core-schema name of n's tag ("str", "int", "float", "bool", ...), the
 * tag itself when it is another, NULL when n has none. */
const char *lhq_yr_tag(struct fy_node *n, char *buf, size_t len);
/* true or false (untagged or !!bool) into *out as 1 or 0. */
lhq_status lhq_yr_scalar_bool(rd *r, struct fy_node *n, const char *field, int *out);
/* "file: field: N what exceed the limit of MAX (NAME)" when n > max. */
lhq_status lhq_yr_limit(rd *r, const char *field, int n, const char *what, int max,
                        const char *name);
/* A scalar's text as a string: refused when tagged other than !!str, not
 * valid UTF-8, or longer than buflen - 1 bytes (the limit is named). */
lhq_status lhq_yr_scalar_string(rd *r, struct fy_node *n, const char *field, char *buf,
                                size_t buflen, const char *limit);

/* Value of key in a mapping, or NULL. */
struct fy_node *lhq_yr_lookup(struct fy_node *map, const char *key);
/* Printable short text of a node for messages. */
void lhq_yr_node_text(struct fy_node *n, char *buf, size_t len);
/* "file: field: what (got text)"; returns code. */
lhq_status lhq_yr_fail(rd *r, lhq_status code, const char *field, const char *what, struct fy_node *n);
/* A plain scalar as a finite number. */
lhq_status lhq_yr_scalar_number(rd *r, struct fy_node *n, const char *field, double *out);
/* section.key as a number converted to English units; *present says whether it was there. */
lhq_status lhq_yr_get_number(rd *r, struct fy_node *map, const char *section, const char *key,
                      int required, lhq_quantity q, double *out, int *present);
lhq_status lhq_yr_get_positive(rd *r, struct fy_node *map, const char *section, const char *key,
                        lhq_quantity q, double *out);
/* A required or optional mapping. */
lhq_status lhq_yr_get_section(rd *r, struct fy_node *root, const char *key, int required,
                       struct fy_node **out);
/* Refuse keys of map not in the NULL-terminated list allowed. */
lhq_status lhq_yr_check_keys(rd *r, struct fy_node *map, const char *section, const char *const *allowed);
/* section.key as a string into buf (buflen bytes: the limit named `limit`). */
lhq_status lhq_yr_get_string(rd *r, struct fy_node *map, const char *section, const char *key,
                      int required, char *buf, size_t buflen, const char *limit);
/* A sequence of 2..cap numbers times scale into out (cap elements, the
 * limit named `limit`, e.g. "LHQ_TABLE_MAX"). */
lhq_status lhq_yr_get_vector(rd *r, struct fy_node *n, const char *field, double scale, double *out,
                      int cap, const char *limit, int *count);

#endif
