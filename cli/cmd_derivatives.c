/* loadhq derivatives — the package's derivatives at its reference trim in
 * the form a textbook prints them (derivforms.h, docs/data-format.md
 * "Derivative forms"), in the package's units. */
#include "verb.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *const dv_opts[] = {"--trim", "--form", "--axes", "--per-unit", "--no-per-unit", "--primed",
                                      "--json", "--compat", NULL};

static const char dv_help[] =
    "usage: loadhq derivatives FILE [--form stability|body|dimensional] [--axes stability|body]\n"
    "                          [--per-unit|--no-per-unit] [--primed] [--json]\n"
    "                          [--trim linear|nonlinear]\n"
    "\n"
    "The package's derivatives at its 1 g reference trim, in one of the forms of\n"
    "docs/data-format.md (\"Derivative forms\"), in the package's units (--units to choose):\n"
    "  stability    loadhq's own set: non-dimensional stability-axis derivatives (default)\n"
    "  body         non-dimensional body-axis coefficients (Cx, Cz, Cx_alpha, ...)\n"
    "  dimensional  X_u, Z_w, M_q, ... N_r (Nelson, McRuer, NASA CR-2144): --axes\n"
    "               stability (default) or body, --per-unit (default: divided by mass\n"
    "               and inertia) or --no-per-unit (Etkin's force and moment\n"
    "               derivatives), --primed for L', N' (McRuer et al., (4-61))\n"
    "Each printed set read back with derivatives.form gives the same aircraft.\n"
    "With --trim nonlinear, or table aerodynamics (issue 12): the derivatives of the\n"
    "aerodynamic model at the non-linear 1 g trim (level flight), at its alpha.";

typedef struct {
    lhq_deriv_form form;
    lhq_dim_options opt;
} dv_state;

static int dv_check(cli_ctx *c)
{
    dv_state *s = c->state;
    if (!cli_format_is(c, "json") && !cli_format_is(c, "text"))
        return cli_usage(c, "--csv is not available; use --json");
    s->form = LHQ_FORM_STABILITY;
    if (c->o.form && lhq_deriv_form_parse(c->o.form, &s->form, NULL) != LHQ_OK)
        return cli_usage(c, "--form: expected stability, body or dimensional (got '%s')",
                         c->o.form);
    s->opt.axes = LHQ_AXES_STABILITY;
    if (c->o.axes) {
        if (!strcmp(c->o.axes, "body"))
            s->opt.axes = LHQ_AXES_BODY;
        else if (strcmp(c->o.axes, "stability"))
            return cli_usage(c, "--axes: expected stability or body (got '%s')", c->o.axes);
    }
    s->opt.per_unit = c->o.per_unit >= 0;
    s->opt.primed = c->o.primed;
    if (s->form != LHQ_FORM_DIMENSIONAL && (c->o.axes || c->o.per_unit || c->o.primed))
        return cli_usage(c, "--axes, --per-unit, --no-per-unit and --primed go with --form "
                         "dimensional");
    if (s->opt.primed && !s->opt.per_unit)
        return cli_usage(c, "--primed: primed derivatives are per unit inertia (drop "
                         "--no-per-unit)");
    return CLI_OK;
}

/* one derivative: name, value (in the package's units) and unit */
typedef struct {
    const char *name, *unit;
    double value;
} dv_item;

enum { DV_MAX = LHQ_DERIV_COUNT + LHQ_BODY_COUNT + LHQ_DIM_COUNT + 4 };

/* The derivatives at the reference trim; with lhq_trim_is_nonlinear (table
 * aerodynamics, --trim nonlinear: issue 12) those of the non-linear 1 g trim,
 * level flight, at its alpha and lift coefficient.  *alpha: where. */
static int dv_collect(const cli_ctx *c, const dv_state *s, dv_item *it, double *alpha,
                      lhq_error *e)
{
    const lhq_aircraft *ac = c->ac;
    lhq_coeffs co;
    lhq_form_condition fc;
    lhq_form_condition_of(ac, &fc);
    *alpha = ac->alpha0;
    if (lhq_trim_is_nonlinear(ac)) {
        const lhq_turn_spec one_g = {LHQ_TURN_LOAD_FACTOR, 1.0};
        lhq_trim t;
        if (lhq_trim_solve(ac, &one_g, LHQ_COMPAT_NONE, &t, e) != LHQ_OK)
            return -1;
        co = t.coeffs;
        fc.alpha = *alpha = t.alpha;
        fc.CL = t.CL_e;
    } else if (lhq_aircraft_coeffs(ac, ac->alpha0, &co, e) != LHQ_OK) {
        return -1;
    }
    int n = 0;
    if (s->form == LHQ_FORM_STABILITY) {
        for (int i = 0; i < LHQ_DERIV_COUNT; i++)
            it[n++] = (dv_item){lhq_deriv_key((lhq_deriv_id)i), "-", co.c[i]};
    } else if (s->form == LHQ_FORM_BODY) {
        double bd[LHQ_BODY_COUNT];
        lhq_stability_to_body(&fc, co.c, bd);
        for (int i = 0; i < LHQ_BODY_COUNT; i++)
            it[n++] = (dv_item){lhq_body_key((lhq_body_id)i), "-", bd[i]};
    } else {
        double d[LHQ_DIM_COUNT];
        if (lhq_stability_to_dim(&fc, s->opt, co.c, d, e) != LHQ_OK)
            return -1;
        it[n++] = (dv_item){"CD", "-", co.c[LHQ_CD]};
        for (int i = 0; i < LHQ_DIM_COUNT; i++) {
            const lhq_dim_id id = (lhq_dim_id)i;
            it[n++] = (dv_item){lhq_dim_key(id),
                                lhq_dim_unit_label(id, s->opt.per_unit, cli_units()),
                                d[i] / lhq_dim_unit_factor(id, s->opt.per_unit, cli_units())};
        }
    }
    if (ac->has_coeff0) { /* as given: every form carries them unchanged */
        it[n++] = (dv_item){"CL_0", "-", ac->CL0};
        it[n++] = (dv_item){"Cm_0", "-", ac->Cm0};
    }
    return n;
}

static const char *axes_name(const dv_state *s)
{
    if (s->form == LHQ_FORM_DIMENSIONAL)
        return s->opt.axes == LHQ_AXES_BODY ? "body" : "stability";
    return s->form == LHQ_FORM_BODY ? "body" : "stability";
}

static int dv_json(const cli_ctx *c, const dv_state *s, const dv_item *it, int n, double alpha)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", c->ac->name);
    j_kstr(&j, "file", c->o.file);
    j_kstr(&j, "compat", lhq_compat_name(c->o.compat));
    j_kstr(&j, "form", lhq_deriv_form_name(s->form));
    j_kstr(&j, "axes", axes_name(s));
    if (s->form == LHQ_FORM_DIMENSIONAL) {
        j_kbool(&j, "per_unit", s->opt.per_unit);
        j_kstr(&j, "lateral", s->opt.primed ? "primed" : "unprimed");
    }
    j_kstr(&j, "units", cli_units() == LHQ_UNITS_SI ? "si" : "english");
    j_knum(&j, "alpha_deg", alpha / LHQ_DEG);
    if (lhq_trim_is_nonlinear(c->ac))
        j_kstr(&j, "trim", "nonlinear");
    j_karr(&j, "derivatives");
    for (int i = 0; i < n; i++) {
        j_obj(&j);
        j_kstr(&j, "name", it[i].name);
        j_knum(&j, "value", it[i].value);
        j_kstr(&j, "unit", it[i].unit);
        j_end(&j);
    }
    j_end(&j);
    j_end(&j);
    return j_finish(&j) ? CLI_EDATA : CLI_OK;
}

static void dv_text(const cli_ctx *c, const dv_state *s, const dv_item *it, int n, double alpha)
{
    printf("%s — derivatives, form %s, %s axes", c->ac->name, lhq_deriv_form_name(s->form),
           axes_name(s));
    if (s->form == LHQ_FORM_DIMENSIONAL)
        printf(", %s, %s", s->opt.per_unit ? "per unit mass and inertia" : "not per unit",
               s->opt.primed ? "primed" : "unprimed");
    printf("\n(at the %s, alpha = %.6g deg; per rad; units %s)\n",
           lhq_trim_is_nonlinear(c->ac) ? "non-linear 1 g trim" : "reference trim",
           alpha / LHQ_DEG, cli_units() == LHQ_UNITS_SI ? "si" : "english");
    /* the YAML of the derivatives: section (a unit as a comment) */
    printf("derivatives:\n  form: %s\n", lhq_deriv_form_name(s->form));
    if (s->form == LHQ_FORM_DIMENSIONAL) {
        printf("  axes: %s\n  per_unit: %s\n", axes_name(s), s->opt.per_unit ? "true" : "false");
        if (s->opt.per_unit)
            printf("  lateral: %s\n", s->opt.primed ? "primed" : "unprimed");
    }
    for (int i = 0; i < n; i++) {
        char key[32];
        snprintf(key, sizeof key, "%s:", it[i].name);
        printf("  %-13s %.10g", key, cli_nz(it[i].value));
        printf(strcmp(it[i].unit, "-") ? "   # %s\n" : "\n", it[i].unit);
    }
}

static int dv_run(cli_ctx *c)
{
    const dv_state *s = c->state;
    dv_item it[DV_MAX];
    lhq_error e;
    double alpha = 0.0;
    int n = dv_collect(c, s, it, &alpha, &e);
    if (n < 0)
        return cli_fail(&e);
    if (cli_format_is(c, "json"))
        return dv_json(c, s, it, n, alpha);
    dv_text(c, s, it, n, alpha);
    return CLI_OK;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char dv_examples[] =
    "  loadhq derivatives data/a7d.yaml --form dimensional --units si\n"
    "  loadhq derivatives data/a7d.yaml --form body --json\n";

static const cli_verb derivatives_verb = {
    .name = "derivatives",
    .help = dv_help,
    .examples = dv_examples,
    .options = dv_opts,
    .flags = CLI_VERB_AIRCRAFT,
    .state_size = sizeof(dv_state),
    .check = dv_check,
    .run = dv_run,
};

int cmd_derivatives(int argc, char **argv)
{
    return cli_verb_main(&derivatives_verb, argc, argv);
}
