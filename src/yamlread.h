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
lhq_status lhq_yr_get_string(rd *r, struct fy_node *map, const char *section, const char *key,
                      int required, char *buf, size_t buflen);
/* A sequence of 2..LHQ_TABLE_MAX numbers times scale. */
lhq_status lhq_yr_get_vector(rd *r, struct fy_node *n, const char *field, double scale, double *out,
                      int *count);

#endif
