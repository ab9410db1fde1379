/* loadhq — flight-test data reader (see include/loadhq/flighttest.h). */
#include "loadhq/flighttest.h"
#include "io/yaml_reader.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static lhq_status num(rd *r, struct fy_node *m, const char *sec, const char *key, double *out)
{
    int present = 0;
    *out = NAN;
    return lhq_yr_get_number(r, m, sec, key, OPTIONAL, LHQ_Q_NONE, out, &present);
}

lhq_status lhq_flighttest_load(const char *path, lhq_flighttest *ft, lhq_error *err)
{
    memset(ft, 0, sizeof *ft);
    rd r = {.file = path, .err = err, .units = LHQ_UNITS_ENGLISH};
    /* the data package's reader: a regular file, UTF-8, one document */
    lhq_yr_doc doc;
    lhq_status st = lhq_yr_parse_file(path, &doc, err);
    if (st) {
        lhq_yr_close(&doc);
        return st;
    }
    struct fy_node *root = fy_document_root(doc.doc);
    if (!root || !fy_node_is_mapping(root)) {
        st = lhq_error_set(err, LHQ_ETYPE, "%s: expected a mapping", path);
        goto done;
    }
    static const char *const top[] = {"name", "equilibrium", "modes", NULL};
    if ((st = lhq_yr_check_keys(&r, root, "", top)) ||
        (st = lhq_yr_get_string(&r, root, "", "name", REQUIRED, ft->name, sizeof ft->name,
                                "LHQ_TITLE_MAX")))
        goto done;
    struct fy_node *eq = lhq_yr_lookup(root, "equilibrium"), *mo = lhq_yr_lookup(root, "modes");
    if (eq && !fy_node_is_sequence(eq)) {
        st = lhq_yr_fail(&r, LHQ_ETYPE, "equilibrium", "expected a list", eq);
        goto done;
    }
    if (mo && !fy_node_is_sequence(mo)) {
        st = lhq_yr_fail(&r, LHQ_ETYPE, "modes", "expected a list", mo);
        goto done;
    }
    if ((eq && (st = lhq_yr_limit(&r, "equilibrium", fy_node_sequence_item_count(eq), "points",
                                  LHQ_YR_CAP(ft->eq), "LHQ_FT_MAX"))) ||
        (mo && (st = lhq_yr_limit(&r, "modes", fy_node_sequence_item_count(mo), "points",
                                  LHQ_YR_CAP(ft->modes), "LHQ_FT_MAX"))))
        goto done;
    for (int i = 0; eq && i < fy_node_sequence_item_count(eq); i++) {
        struct fy_node *m = fy_node_sequence_get_by_index(eq, i);
        char sec[32];
        snprintf(sec, sizeof sec, "equilibrium[%d]", i);
        static const char *const k[] = {"n", "weight", "alpha_deg", "p_deg_s", "q_deg_s",
                                        "r_deg_s", "elevator_deg", NULL};
        lhq_ft_equilibrium *e = &ft->eq[ft->neq];
        if (!m || !fy_node_is_mapping(m)) {
            st = lhq_yr_fail(&r, LHQ_ETYPE, sec, "expected a mapping", m);
            goto done;
        }
        if ((st = lhq_yr_check_keys(&r, m, sec, k)) || (st = num(&r, m, sec, "n", &e->n)) ||
            (st = num(&r, m, sec, "weight", &e->weight)) ||
            (st = num(&r, m, sec, "alpha_deg", &e->alpha_deg)) ||
            (st = num(&r, m, sec, "p_deg_s", &e->p_deg_s)) ||
            (st = num(&r, m, sec, "q_deg_s", &e->q_deg_s)) ||
            (st = num(&r, m, sec, "r_deg_s", &e->r_deg_s)) ||
            (st = num(&r, m, sec, "elevator_deg", &e->elevator_deg)))
            goto done;
        if (!(e->n >= 1.0)) {
            st = lhq_error_set(err, LHQ_EVALUE, "%s: %s.n: a load factor >= 1 is required",
                               path, sec);
            goto done;
        }
        ft->neq++;
    }
    for (int i = 0; mo && i < fy_node_sequence_item_count(mo); i++) {
        struct fy_node *m = fy_node_sequence_get_by_index(mo, i);
        char sec[32];
        snprintf(sec, sizeof sec, "modes[%d]", i);
        static const char *const k[] = {"mode", "n", "fcs", "omega_n", "zeta", "T_d", "n_alpha",
                                        "phi_beta", "pilot_estimate", NULL};
        lhq_ft_mode *e = &ft->modes[ft->nmodes];
        if (!m || !fy_node_is_mapping(m)) {
            st = lhq_yr_fail(&r, LHQ_ETYPE, sec, "expected a mapping", m);
            goto done;
        }
        if ((st = lhq_yr_check_keys(&r, m, sec, k)) ||
            (st = lhq_yr_get_string(&r, m, sec, "mode", REQUIRED, e->mode, sizeof e->mode,
                                    "LHQ_NAME_MAX")) ||
            (st = lhq_yr_get_string(&r, m, sec, "fcs", REQUIRED, e->fcs, sizeof e->fcs,
                                    "LHQ_NAME_MAX")) ||
            (st = num(&r, m, sec, "n", &e->n)) || (st = num(&r, m, sec, "omega_n", &e->omega_n)) ||
            (st = num(&r, m, sec, "zeta", &e->zeta)) || (st = num(&r, m, sec, "T_d", &e->t_d)) ||
            (st = num(&r, m, sec, "n_alpha", &e->n_alpha)) ||
            (st = num(&r, m, sec, "phi_beta", &e->phi_beta)))
            goto done;
        struct fy_node *pe = lhq_yr_lookup(m, "pilot_estimate");
        char pf[48];
        snprintf(pf, sizeof pf, "%s.pilot_estimate", sec);
        if (pe && (st = lhq_yr_scalar_bool(&r, pe, pf, &e->pilot_estimate)))
            goto done;
        if (strcmp(e->mode, "short_period") && strcmp(e->mode, "dutch_roll")) {
            st = lhq_error_set(err, LHQ_EVALUE, "%s: %s.mode: short_period or dutch_roll (got "
                               "'%s')", path, sec, e->mode);
            goto done;
        }
        if (!(e->n >= 1.0)) {
            st = lhq_error_set(err, LHQ_EVALUE, "%s: %s.n: a load factor >= 1 is required",
                               path, sec);
            goto done;
        }
        ft->nmodes++;
    }
done:
    lhq_yr_close(&doc);
    return st;
}
