/* loadhq — figure-list reader (include/loadhq/figurelist.h). */
#include "loadhq/figurelist.h"
#include "loadhq/text.h"
#include "io/yaml_reader.h"

#include <stdio.h>
#include <string.h>

/* aircraft: a path relative to the list's folder unless absolute */
static lhq_status resolve_aircraft(rd *r, const char *path, const char *given,
                                   lhq_figure_list *fl)
{
    const char *slash = given[0] == '/' ? NULL : strrchr(path, '/');
    int dir = slash ? (int)(slash - path + 1) : 0;
    int n = snprintf(fl->aircraft, sizeof fl->aircraft, "%.*s%s", dir, path, given);
    if (n < 0 || (size_t)n >= sizeof fl->aircraft)
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: aircraft: a path of %d bytes exceeds "
                             "the limit of %d (LHQ_PATH_MAX)", path, n, LHQ_PATH_MAX - 1);
    return LHQ_OK;
}

static lhq_status read_header(rd *r, struct fy_node *root, lhq_figure_list *fl)
{
    static const char *const top[] = {"name", "aircraft", "compat", "figures", NULL};
    char given[LHQ_PATH_MAX], compat[LHQ_COMPAT_TEXT_MAX] = "";
    lhq_status st;
    if ((st = lhq_yr_check_keys(r, root, "", top)) ||
        (st = lhq_yr_get_string(r, root, "", "name", REQUIRED, fl->name, sizeof fl->name,
                                "LHQ_TITLE_MAX")) ||
        (st = lhq_yr_get_string(r, root, "", "aircraft", REQUIRED, given, sizeof given,
                                "LHQ_PATH_MAX")) ||
        (st = lhq_yr_get_string(r, root, "", "compat", OPTIONAL, compat, sizeof compat,
                                "LHQ_COMPAT_TEXT_MAX")) ||
        (st = resolve_aircraft(r, r->file, given, fl)))
        return st;
    if (!compat[0])
        return LHQ_OK;
    lhq_error e;
    if (lhq_compat_parse(compat, &fl->compat, &e) != LHQ_OK)
        return lhq_yr_fail(r, LHQ_EVALUE, "compat", e.msg + strlen("compat: "),
                           lhq_yr_lookup(root, "compat"));
    fl->has_compat = 1;
    return LHQ_OK;
}

static lhq_status read_figure(rd *r, struct fy_node *m, int i, lhq_figure_list *fl)
{
    static const char *const k[] = {"id", "n", "fcs", "out", "in", NULL};
    lhq_figure_case *f = &fl->fig[fl->nfig];
    char sec[32];
    snprintf(sec, sizeof sec, "figures[%d]", i);
    if (!m || !fy_node_is_mapping(m))
        return lhq_yr_fail(r, LHQ_ETYPE, sec, "expected a mapping", m);
    int present;
    lhq_status st;
    if ((st = lhq_yr_check_keys(r, m, sec, k)) ||
        (st = lhq_yr_get_string(r, m, sec, "id", REQUIRED, f->id, sizeof f->id,
                                "LHQ_NAME_MAX")) ||
        (st = lhq_yr_get_number(r, m, sec, "n", REQUIRED, LHQ_Q_NONE, &f->n, &present)) ||
        (st = lhq_yr_get_string(r, m, sec, "fcs", REQUIRED, f->fcs, sizeof f->fcs,
                                "LHQ_NAME_MAX")) ||
        (st = lhq_yr_get_string(r, m, sec, "out", REQUIRED, f->out, sizeof f->out,
                                "LHQ_NAME_MAX")) ||
        (st = lhq_yr_get_string(r, m, sec, "in", REQUIRED, f->in, sizeof f->in,
                                "LHQ_NAME_MAX")))
        return st;
    if (!(f->n >= 1.0))
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.n: a load factor >= 1 is required "
                             "(got %g)", r->file, sec, f->n);
    if (lhq_figure_find(fl, f->id))
        return lhq_error_set(r->err, LHQ_EVALUE, "%s: %s.id: '%s' is given twice", r->file, sec,
                             f->id);
    fl->nfig++;
    return LHQ_OK;
}

lhq_status lhq_figure_list_load(const char *path, lhq_figure_list *fl, lhq_error *err)
{
    memset(fl, 0, sizeof *fl);
    rd r = {.file = path, .err = err, .units = LHQ_UNITS_ENGLISH};
    lhq_yr_doc doc;
    lhq_status st = lhq_yr_parse_file(path, &doc, err);
    struct fy_node *root = st ? NULL : fy_document_root(doc.doc), *figs = NULL;
    if (!st && (!root || !fy_node_is_mapping(root)))
        st = lhq_error_set(err, LHQ_ETYPE, "%s: expected a mapping", path);
    if (!st)
        st = read_header(&r, root, fl);
    if (!st) {
        figs = lhq_yr_lookup(root, "figures");
        if (!figs || !fy_node_is_sequence(figs))
            st = lhq_yr_fail(&r, LHQ_ETYPE, "figures", "expected a list", figs);
        else
            st = lhq_yr_limit(&r, "figures", fy_node_sequence_item_count(figs), "figures",
                              LHQ_YR_CAP(fl->fig), "LHQ_FIGURES_MAX");
    }
    for (int i = 0; !st && i < fy_node_sequence_item_count(figs); i++)
        st = read_figure(&r, fy_node_sequence_get_by_index(figs, i), i, fl);
    lhq_yr_close(&doc);
    return st;
}

const lhq_figure_case *lhq_figure_find(const lhq_figure_list *fl, const char *id)
{
    for (int i = 0; i < fl->nfig; i++)
        if (strcmp(fl->fig[i].id, id) == 0)
            return &fl->fig[i];
    return NULL;
}
