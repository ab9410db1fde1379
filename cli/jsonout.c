/* loadhq CLI — JSON output through libfyaml (docs/json.md). */
#include "cli.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

jdoc *j_new(void)
{
    return fy_document_create(NULL);
}

struct fy_node *j_map(jdoc *d)
{
    return fy_node_create_mapping(d);
}

struct fy_node *j_seq(jdoc *d)
{
    return fy_node_create_sequence(d);
}

struct fy_node *j_num(jdoc *d, double v)
{
    if (!isfinite(v))
        return fy_node_create_scalar_copy(d, "null", FY_NT);
    char buf[40];
    snprintf(buf, sizeof buf, "%.15g", v == 0.0 ? 0.0 : v);
    return fy_node_create_scalar_copy(d, buf, FY_NT);
}

struct fy_node *j_int(jdoc *d, long v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    return fy_node_create_scalar_copy(d, buf, FY_NT);
}

/* Always a JSON string: build it as a double-quoted YAML scalar so that
 * "1" or "null" stay strings. */
struct fy_node *j_str(jdoc *d, const char *s)
{
    size_t n = strlen(s);
    char *q = malloc(n * 6 + 3);
    if (!q)
        return NULL;
    size_t k = 0;
    q[k++] = '"';
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c == '"' || c == '\\') {
            q[k++] = '\\';
            q[k++] = (char)c;
        } else if (c < 0x20) {
            k += (size_t)sprintf(q + k, "\\x%02x", c);
        } else {
            q[k++] = (char)c;
        }
    }
    q[k++] = '"';
    q[k] = '\0';
    /* the document takes ownership of q (it keeps pointing into it) */
    struct fy_node *node = fy_node_build_from_malloc_string(d, q, k);
    if (!node)
        free(q);
    return node;
}

void j_put(jdoc *d, struct fy_node *map, const char *key, struct fy_node *v)
{
    fy_node_mapping_append(map, fy_node_create_scalar_copy(d, key, FY_NT), v);
}

void j_push(struct fy_node *seq, struct fy_node *v)
{
    fy_node_sequence_append(seq, v);
}

struct fy_node *j_pair(jdoc *d, double a, double b)
{
    struct fy_node *s = j_seq(d);
    j_push(s, j_num(d, a));
    j_push(s, j_num(d, b));
    return s;
}

int j_emit(jdoc *d, struct fy_node *root, FILE *fp)
{
    fy_document_set_root(d, root);
    int rc = fy_emit_document_to_fp(d, FYECF_MODE_JSON | FYECF_INDENT_2 | FYECF_WIDTH_INF, fp);
    fy_document_destroy(d);
    return rc;
}
