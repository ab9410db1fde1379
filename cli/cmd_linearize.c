/* loadhq linearize — the 8x8 A and 8x3 B of the seed's Tables 2-6..2-8. */
#include "verb.h"
#include "loadhq/nlpoint.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const lin_opts[] = {"--allow-extrapolation", "--n", "--bank", "--turn-rate", "--compat", "--format",
                                       "--json", "--csv", "--fcs", "--trim", "--alpha-tables",
                                       NULL};

static const char lin_help[] =
    "usage: loadhq linearize FILE [--n N | --bank DEG | --turn-rate DEG_S] [--fcs NAME]\n"
    "                        [--compat PROFILE] [--format text|json|csv|m]\n"
    "\n"
    "Coupled body-axis linear model xdot = A x + B u at a steady level turn\n"
    "(eqs 2.22-2.29).  States V (ft/s), alpha (rad), q (rad/s), theta (rad),\n"
    "beta (rad), p (rad/s), r (rad/s), phi (rad); inputs delta_e, delta_r,\n"
    "delta_a (rad); with --fcs a configuration of the file's flight control\n"
    "system, the control-system states follow and the inputs are the pilot's.\n"
    "Under riemer1984 the matrices are rounded to 5 decimals\n"
    "as printed in the seed.  --format m writes an Octave/MATLAB script: A, B,\n"
    "C, D and the names and units as cell arrays, rounding noise written as 0.\n"
    "With SI output units (--units, below) V is in m/s: the similarity\n"
    "transform of the model, docs/json.md.\n"
    "  --trim linear      the seed's steady-turn trim (default, eqs D23-D55)\n"
    "  --trim nonlinear   the non-linear model's trim (nltrim): the analytic model at the\n"
    "                     point where nllinearize differentiates, to compare the two\n"
    "  --alpha-tables M   with --trim nonlinear: clamp (default), file or extrapolate";

static void print_matrix_text(const char *title, const double *M, int rows, int cols,
                              const lhq_signal *rn, const lhq_signal *cn)
{
    printf("%s\n%-16s", title, "");
    for (int j = 0; j < cols; j++) {
        char h[64];
        snprintf(h, sizeof h, "%s (%s)", cn[j].name, cn[j].unit);
        printf(" %14s", h);
    }
    putchar('\n');
    for (int i = 0; i < rows; i++) {
        char h[64];
        snprintf(h, sizeof h, "d%s/dt", rn[i].name);
        printf("%-16s", h);
        for (int j = 0; j < cols; j++)
            printf(" %14.5f", cli_nz(M[i * cols + j])); /* 5 decimals, as Tables 2-6..2-8 */
        putchar('\n');
    }
}

/* CSV: the header row over the columns of a matrix, and a row's label. */
static void csv_header(const lhq_signal *cols, int n)
{
    printf("matrix,row");
    for (int j = 0; j < n; j++) {
        putchar(',');
        esc_csv(stdout, cols[j].name);
    }
    putchar('\n');
}

static void csv_label(const char *matrix, const char *row)
{
    printf("%s,", matrix);
    esc_csv(stdout, row);
}

/* Octave: " name[unit]" for each signal after a comment's `lead`. */
static void m_signals(const char *lead, const lhq_signal *s, int n)
{
    fputs(lead, stdout);
    for (int i = 0; i < n; i++) {
        putchar(' ');
        esc_m_comment(stdout, s[i].name);
        putchar('[');
        esc_m_comment(stdout, s[i].unit);
        putchar(']');
    }
}

static void model_json(const lhq_aircraft *ac, const char *file, const char *compat,
                       const char *fcs, const lhq_trim *tr, const lhq_ss *ss)
{
    jout jw;
    j_start(&jw, stdout);
    j_obj(&jw);
    j_kstr(&jw, "aircraft", ac->name);
    j_kstr(&jw, "file", file);
    j_kstr(&jw, "compat", compat);
    j_knum(&jw, "n", tr->n);
    j_kstr(&jw, "fcs", fcs);
    j_knum(&jw, "alpha_deg", tr->alpha / LHQ_DEG);
    j_karr(&jw, "states");
    for (int i = 0; i < ss->nx; i++) {
        j_obj(&jw);
        j_kstr(&jw, "name", ss->x[i].name);
        j_kstr(&jw, "unit", ss->x[i].unit);
        j_end(&jw);
    }
    j_end(&jw);
    j_karr(&jw, "inputs");
    for (int j = 0; j < ss->nu; j++) {
        j_obj(&jw);
        j_kstr(&jw, "name", ss->u[j].name);
        j_kstr(&jw, "unit", ss->u[j].unit);
        j_end(&jw);
    }
    j_end(&jw);
    j_karr(&jw, "A");
    for (int i = 0; i < ss->nx; i++) {
        j_arr(&jw);
        for (int j = 0; j < ss->nx; j++)
            j_num(&jw, LHQ_A(ss, i, j));
        j_end(&jw);
    }
    j_end(&jw);
    j_karr(&jw, "B");
    for (int i = 0; i < ss->nx; i++) {
        j_arr(&jw);
        for (int j = 0; j < ss->nu; j++)
            j_num(&jw, LHQ_B(ss, i, j));
        j_end(&jw);
    }
    j_end(&jw);
    j_end(&jw);
    j_finish(&jw);
}

static void model_csv(const lhq_ss *ss)
{
    csv_header(ss->x, ss->nx);
    for (int i = 0; i < ss->nx; i++) {
        csv_label("A", ss->x[i].name);
        for (int j = 0; j < ss->nx; j++)
            printf(",%.15g", LHQ_A(ss, i, j) + 0.0);
        putchar('\n');
    }
    csv_header(ss->u, ss->nu);
    for (int i = 0; i < ss->nx; i++) {
        csv_label("B", ss->x[i].name);
        for (int j = 0; j < ss->nu; j++)
            printf(",%.15g", LHQ_B(ss, i, j) + 0.0);
        putchar('\n');
    }
}

/* One matrix of the script, rows x cols: an entry that is exactly 0 or
 * smaller in magnitude than M_ZERO_REL times the matrix's largest |entry| is
 * written as 0 (docs/cli.md, "linearize --format m").  Such an entry is a
 * structural zero reached through rounding (the 1e-19 of a product of
 * sin(0) and a derivative, the 1e-21 of a rotation by the trim's angles);
 * 1e-15 is ~5 units of double rounding, far below any entry that is data. */
#define M_ZERO_REL 1e-15
static void m_matrix(const char *name, const double *M, int rows, int cols)
{
    double big = 0.0;
    for (int i = 0; i < rows * cols; i++)
        big = fmax(big, fabs(M[i]));
    printf("%s = [\n", name);
    for (int i = 0; i < rows; i++) {
        for (int j = 0; j < cols; j++) {
            const double v = M[i * cols + j];
            if (v == 0.0 || fabs(v) < M_ZERO_REL * big)
                printf(" 0");
            else
                printf(" %.15g", v);
        }
        printf(";\n");
    }
    printf("];\n");
}

/* A row cell array of the signals' names (or units) as string literals. */
static void m_cell(const char *name, const lhq_signal *s, int n, int units)
{
    printf("%s = {", name);
    for (int i = 0; i < n; i++) {
        if (i)
            fputs(", ", stdout);
        esc_m_string(stdout, units ? s[i].unit : s[i].name);
    }
    printf("};\n");
}

static void model_m(const lhq_aircraft *ac, const char *compat, const char *fcs,
                    const lhq_trim *tr, const lhq_ss *ss)
{
    /* every data string is comment text or a string literal (cli/escape.c) */
    fputs("% ", stdout);
    esc_m_comment(stdout, ac->name);
    printf(", n = %g, fcs ", tr->n);
    esc_m_comment(stdout, fcs);
    fputs(", compat ", stdout);
    esc_m_comment(stdout, compat);
    printf(" (loadhq %s)\n", LOADHQ_VERSION);
    m_signals("% states:", ss->x, ss->nx);
    m_signals("\n% inputs:", ss->u, ss->nu);
    printf("\n%% outputs: the states (C = eye, D = 0); an entry below %g x its matrix's\n"
           "%% largest |entry| is written as 0\n", M_ZERO_REL);
    printf("%% sys = ss(A, B, C, D, 'StateName', states, 'InputName', inputs, "
           "'OutputName', outputs);\n");
    m_matrix("A", ss->A, ss->nx, ss->nx);
    m_matrix("B", ss->B, ss->nx, ss->nu);
    printf("C = eye(%d);\nD = zeros(%d, %d);\n", ss->nx, ss->nx, ss->nu);
    m_cell("states", ss->x, ss->nx, 0);
    m_cell("state_units", ss->x, ss->nx, 1);
    m_cell("inputs", ss->u, ss->nu, 0);
    m_cell("input_units", ss->u, ss->nu, 1);
    printf("outputs = states;\noutput_units = state_units;\n");
}

static void model_text(const lhq_aircraft *ac, const char *compat, const char *fcs,
                       const lhq_trim *tr, const lhq_ss *ss, const char *what)
{
    printf("%s — A and B matrices%s at n = %g g, fcs %s (compat: %s)\n", ac->name, what, tr->n,
           fcs, compat);
    printf("trim: alpha %.3f deg, theta %.3f deg, phi %.3f deg, beta %.3f deg\n\n",
           tr->alpha / LHQ_DEG, tr->theta / LHQ_DEG, tr->phi / LHQ_DEG, tr->beta / LHQ_DEG);
    print_matrix_text("A-MATRIX (row: state derivative; column: state, unit)", ss->A, ss->nx,
                      ss->nx, ss->x, ss->x);
    putchar('\n');
    print_matrix_text("B-MATRIX (row: state derivative; column: input, unit)", ss->B, ss->nx,
                      ss->nu, ss->x, ss->u);
}

/* A model as text, JSON, CSV or an Octave script (shared with nllinearize;
 * `what` is added to the text title). */
void cli_print_model(const char *format, const lhq_aircraft *ac, const char *file,
                     const char *compat, const char *fcs, const lhq_trim *tr, const lhq_ss *ss,
                     const char *what)
{
    /* the model in the output units: the similarity transform of cli_ss_display */
    lhq_ss *d = malloc(sizeof *d);
    if (!d) {
        fprintf(stderr, "loadhq: out of memory\n");
        return;
    }
    cli_ss_display(ss, d);
    ss = d;
    if (strcmp(format, "json") == 0)
        model_json(ac, file, compat, fcs, tr, ss);
    else if (strcmp(format, "csv") == 0)
        model_csv(ss);
    else if (strcmp(format, "m") == 0)
        model_m(ac, compat, fcs, tr, ss);
    else
        model_text(ac, compat, fcs, tr, ss, what);
    free(d);
}

static int lin_check(cli_ctx *c)
{
    if (c->o.ncases != 1)
        return cli_usage(c, "give a single operating point (got %d)", c->o.ncases);
    return CLI_OK;
}

/* --trim nonlinear: the analytic model at the non-linear model's trim (nltrim),
 * where nllinearize differentiates */
static int lin_at_nltrim(cli_ctx *c, lhq_point *pt)
{
    const cli_opts *o = &c->o;
    const lhq_aircraft *ac = c->ac;
    lhq_error e;
    lhq_tables_mode tm = LHQ_TABLES_CLAMP;
    if (o->alpha_tables && lhq_tables_mode_parse(o->alpha_tables, &tm, &e))
        return cli_usage(c, "--alpha-tables: %s", e.msg);
    lhq_nltrim nt;
    /* table aerodynamics have no analytic model: the numerical one (issue 12) */
    const lhq_nlpoint_kind kind = ac->aero_kind == LHQ_AERO_TABLES ? LHQ_NLPOINT_NUMERICAL
                                                                    : LHQ_NLPOINT_ANALYTIC;
    if (lhq_point_model_nltrim(ac, &o->cases[0], LHQ_NLTRIM_COORDINATED, tm, o->compat,
                               c->cfg[0], kind, &nt, pt, &e) != LHQ_OK)
        return cli_fail(&e);
    return CLI_OK;
}

static int lin_run(cli_ctx *c)
{
    const cli_opts *o = &c->o;
    if (c->nf != 1)
        return cli_usage(c, "--fcs: give a single configuration (got %d)", c->nf);
    int nltrim = 0;
    if (o->trim_kind && strcmp(o->trim_kind, "nonlinear") == 0)
        nltrim = 1;
    else if (o->trim_kind && strcmp(o->trim_kind, "linear") != 0)
        return cli_usage(c, "--trim: expected linear or nonlinear (got '%s')", o->trim_kind);
    if (o->trim_kind && !nltrim && c->ac->aero_kind == LHQ_AERO_TABLES)
        return cli_refuse_tables(c, "has no linear trim (--trim linear)");
    lhq_point *pt = malloc(sizeof *pt);
    lhq_error e;
    int rc = CLI_EDATA;
    if (!pt)
        return rc;
    if (nltrim)
        rc = lin_at_nltrim(c, pt);
    else if (lhq_point_model(c->ac, &o->cases[0], o->compat, c->cfg[0], pt, &e) != LHQ_OK)
        rc = cli_fail(&e);
    else
        rc = CLI_OK;
    if (rc == CLI_OK)
        cli_print_model(o->format, c->ac, o->file, lhq_compat_name(o->compat), c->fnames[0],
                        &pt->trim, &pt->model,
                        !nltrim ? "" : c->ac->aero_kind == LHQ_AERO_TABLES
                        ? " (numerical, at the non-linear trim)"
                        : " (analytic, at the non-linear trim)");
    free(pt);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char lin_examples[] =
    "  loadhq linearize data/a7d.yaml --n 2 --format m > a7d_2g.m\n"
    "  loadhq linearize data/a7d.yaml --n 3 --fcs full --format json\n";

static const cli_verb linearize_verb = {
    .name = "linearize",
    .help = lin_help,
    .examples = lin_examples,
    .options = lin_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .check = lin_check,
    .run = lin_run,
};

int cmd_linearize(int argc, char **argv)
{
    return cli_verb_main(&linearize_verb, argc, argv);
}
