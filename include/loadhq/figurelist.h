/* loadhq — a reproduction's figure list: the cases of a study's published
 * frequency-response figures (the seed's Appendix F in
 * data/riemer1984-figures.yaml), read from YAML (docs/data-format.md, Figure
 * lists).  Everything aircraft-specific about the figures is in that file. */
#ifndef LOADHQ_FIGURELIST_H
#define LOADHQ_FIGURELIST_H

#include "loadhq/compat.h"
#include "loadhq/error.h"
#include "loadhq/limits.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One figure: the response of `out` to `in` at load factor n, configuration fcs. */
typedef struct {
    char id[LHQ_NAME_MAX];   /* "F1" */
    double n;
    char fcs[LHQ_NAME_MAX], out[LHQ_NAME_MAX], in[LHQ_NAME_MAX];
} lhq_figure_case;

typedef struct {
    char name[LHQ_TITLE_MAX];
    char aircraft[LHQ_PATH_MAX]; /* the aircraft file, resolved against the list's folder */
    int has_compat;              /* compat given: the profile the figures were computed with */
    lhq_compat compat;
    int nfig;
    lhq_figure_case fig[LHQ_FIGURES_MAX];
} lhq_figure_list;

/* Read a figure list (ids unique, n >= 1).  Errors name file, field and value. */
lhq_status lhq_figure_list_load(const char *path, lhq_figure_list *fl, lhq_error *err);

/* The figure with this id, or NULL. */
const lhq_figure_case *lhq_figure_find(const lhq_figure_list *fl, const char *id);

#ifdef __cplusplus
}
#endif

#endif
