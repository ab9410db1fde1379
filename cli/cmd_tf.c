/* loadhq tf — poles, zeros and gains of one output/input transfer function. */
#include "verb.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const tf_opts[] = {"--trim", "--allow-extrapolation", "--n", "--bank", "--turn-rate", "--compat", "--fcs",
                                      "--out", "--in", "--json", "--csv", "--format", NULL};

static const char tf_help[] =
    "usage: loadhq tf FILE --out NAME --in NAME [--n N] [--fcs NAME] [--compat P]\n"
    "                 [--json | --csv]\n"
    "\n"
    "Transfer function of one output against one input at an operating point.\n"
    "  --out  a state (V, alpha, q, theta, beta, p, r, phi, or a control-system state),\n"
    "         n_z or n_z@X (normal load factor, g, at the cg or X ft ahead of it),\n"
    "         a_y or a_y@X (lateral specific force, ft/s^2 or m/s^2 in SI output;\n"
    "         X in ft either way), gamma (rad),\n"
    "         delta_e, delta_r, delta_a (surface deflections, rad)\n"
    "  --in   a model input: delta_e, delta_r, delta_a for --fcs basic (rad), the\n"
    "         pilot inputs of a flight control configuration (the file's\n"
    "         flight_control.inputs, in their units)\n"
    "Zeros are the transmission zeros of the system pencil (LAPACK dggev); zeros\n"
    "that cancel a pole are marked.  Gain: root-locus form K (G = K prod(s-z)/prod(s-p))\n"
    "and Bode form; the factored form gives omega_n, zeta of each quadratic and 1/T\n"
    "of each first-order factor.  G(s) is printed in one line, gain first, and again\n"
    "after cancelling the marked pairs (docs/cli.md, \"tf: the factored forms\").\n"
    "--json, --csv (--format json|csv): for a program, CSV one row per pole and zero\n"
    "with the gains (docs/json.md)."
    "\n  --trim K  nonlinear: the trim of the 6-DOF equations and their numerical\n"
    "           linearization (table aerodynamics always; docs/cli.md); linear: default";

/* The roots' largest modulus: the scale of "at the origin" below. */
static double root_scale(const lhq_tf *t)
{
    double rho = 0.0;
    for (int i = 0; i < t->npoles; i++)
        rho = fmax(rho, hypot(t->pole_re[i], t->pole_im[i]));
    for (int i = 0; i < t->nzeros; i++)
        rho = fmax(rho, hypot(t->zero_re[i], t->zero_im[i]));
    return rho;
}

/* A real root at the origin: |r| <= 1e-9 (1 + the largest |root|), the
 * relative size below which lhq_tf_compute's Bode form counts a root as s
 * (transfer_functions.c, tf_bode_form, there against max |A|). */
static int at_origin(double re, double im, double rho)
{
    return im == 0.0 && fabs(re) <= 1e-9 * (1.0 + rho);
}

/* One factor in the documented form (docs/cli.md, "tf"): s for a root at the
 * origin, (s + a) for a real root -a, (s - a) for a real root a, and
 * (s^2 + b s + c) for a complex pair (b = 2 zeta omega_n, c = omega_n^2; the
 * sign of b follows the pair's stability). */
static void factor_text(char *buf, size_t n, double re, double im, double rho)
{
    if (at_origin(re, im, rho)) {
        snprintf(buf, n, "s");
    } else if (im > 0) {
        const double b = -2.0 * re, c = re * re + im * im;
        if (b == 0.0)
            snprintf(buf, n, "(s^2 + %.6g)", c);
        else
            snprintf(buf, n, "(s^2 %c %.6g s + %.6g)", b > 0 ? '+' : '-', fabs(b), c);
    } else {
        snprintf(buf, n, "(s %c %.6g)", re < 0 ? '+' : '-', fabs(re));
    }
}

/* the product of one root list: s^k first, then the factors in list order;
 * "1" when there is none */
static void product_text(const double *re, const double *im, int n, double rho)
{
    int k = 0, any = 0;
    for (int i = 0; i < n; i++)
        k += at_origin(re[i], im[i], rho);
    if (k == 1)
        printf("s");
    else if (k > 1)
        printf("s^%d", k);
    for (int i = 0; i < n; i++) {
        char f[96];
        if (im[i] < 0 || at_origin(re[i], im[i], rho))
            continue;
        factor_text(f, sizeof f, re[i], im[i], rho);
        printf("%s%s", k || any ? " " : "", f);
        any = 1;
    }
    if (!k && !any)
        printf("1");
}

/* G(s) = K N(s) / D(s) on one line, the gain first */
static void tf_product(const lhq_tf *t, double rho)
{
    printf("  G(s) = %.6g", cli_nz(t->gain));
    if (t->nzeros) {
        putchar(' ');
        product_text(t->zero_re, t->zero_im, t->nzeros, rho);
    }
    printf(" / [");
    product_text(t->pole_re, t->pole_im, t->npoles, rho);
    printf("]\n");
}

/* print one factor list: quadratics for complex pairs, (s + 1/T) for real roots */
static void factors(const char *what, const double *re, const double *im, const int *skip,
                    int n, double rho)
{
    printf("%s:\n", what);
    int any = 0;
    for (int i = 0; i < n; i++) {
        if ((skip && skip[i]) || im[i] < 0)
            continue;
        any = 1;
        char f[96];
        factor_text(f, sizeof f, re[i], im[i], rho);
        if (im[i] > 0) {
            double wn = hypot(re[i], im[i]);
            printf("  %s   omega_n %.5g rad/s, zeta %.5g   [%.6g +- %.6gi]\n", f, wn,
                   -re[i] / wn, cli_nz(re[i]), im[i]);
        } else {
            printf("  %s   1/T %.5g 1/s   [%.6g]\n", f, cli_nz(-re[i]), cli_nz(re[i]));
        }
    }
    if (!any)
        printf("  none\n");
}

static int tf_check(cli_ctx *c)
{
    if (!c->o.out || !c->o.in || c->o.ncases != 1)
        return cli_usage(c, "give --out, --in and one operating point");
    if (cli_format_is(c, "m"))
        return cli_usage(c, "--format: expected text, json or csv (got '%s')", c->o.format);
    return CLI_OK;
}

/* The output y and the gains of t in the display units: the poles and zeros
 * do not depend on units, every gain scales by the output's factor (the
 * input keeps its unit, cli_ss_display). */
static void tf_display(const lhq_output *y, const lhq_tf *t, lhq_output *yd, lhq_tf *td)
{
    const char *lab;
    const double f = cli_usignal(y->unit, &lab);
    *yd = *y;
    *td = *t;
    snprintf(yd->unit, sizeof yd->unit, "%s", lab);
    if (f != 1.0) {
        td->gain = t->gain * f;
        td->bode_gain = t->bode_gain * f;
        td->static_gain = t->static_gain * f;
    }
}

static int tf_json(const cli_ctx *c, const lhq_point *p, const lhq_output *y, int in,
                   const lhq_tf *t)
{
    jout j;
    j_start(&j, stdout);
    j_obj(&j);
    j_kstr(&j, "aircraft", c->ac->name);
    j_kstr(&j, "file", c->o.file);
    j_knum(&j, "n", p->trim.n);
    j_kstr(&j, "fcs", c->fnames[0]);
    j_kstr(&j, "compat", lhq_compat_name(c->o.compat));
    j_kstr(&j, "output", y->name);
    j_kstr(&j, "output_unit", y->unit);
    j_kstr(&j, "input", p->model.u[in].name);
    j_kstr(&j, "input_unit", p->model.u[in].unit);
    j_karr(&j, "poles");
    for (int i = 0; i < t->npoles; i++)
        j_pair(&j, t->pole_re[i], t->pole_im[i]);
    j_end(&j);
    j_karr(&j, "zeros");
    for (int i = 0; i < t->nzeros; i++)
        j_pair(&j, t->zero_re[i], t->zero_im[i]);
    j_end(&j);
    j_karr(&j, "cancelled");
    for (int i = 0; i < t->nzeros; i++)
        if (t->zero_cancels[i])
            j_pair(&j, t->zero_re[i], t->zero_im[i]);
    j_end(&j);
    j_knum(&j, "gain", t->gain);
    j_knum(&j, "bode_gain", t->bode_gain);
    j_kint(&j, "origin_order", t->origin_order);
    j_knum(&j, "static_gain", t->static_gain);
    j_end(&j);
    return j_finish(&j) ? CLI_EDATA : CLI_OK;
}

/* CSV (docs/json.md, tf): one row per root, the poles then the zeros, with
 * the case, the pair and the gains of the JSON repeated on each row;
 * `cancelled` says for a zero whether it is in the JSON's "cancelled" list
 * (empty for a pole) */
static void tf_csv(const cli_ctx *c, const lhq_point *p, const lhq_output *y, int in,
                   const lhq_tf *t)
{
    fputs("n,fcs,compat,output,output_unit,input,input_unit,gain,bode_gain,origin_order,"
          "static_gain,root,re_per_s,im_per_s,cancelled\n", stdout);
    for (int i = 0; i < t->npoles + t->nzeros; i++) {
        const int zero = i >= t->npoles, r = zero ? i - t->npoles : i;
        cli_csv_num(stdout, p->trim.n);
        const char *s[] = {c->fnames[0], lhq_compat_name(c->o.compat), y->name, y->unit,
                           p->model.u[in].name, p->model.u[in].unit};
        for (size_t k = 0; k < sizeof s / sizeof s[0]; k++) {
            putchar(',');
            esc_csv(stdout, s[k]);
        }
        putchar(',');
        cli_csv_num(stdout, t->gain);
        putchar(',');
        cli_csv_num(stdout, t->bode_gain);
        printf(",%d,", t->origin_order);
        cli_csv_num(stdout, t->static_gain);
        printf(",%s,", zero ? "zero" : "pole");
        cli_csv_num(stdout, zero ? t->zero_re[r] : t->pole_re[r]);
        putchar(',');
        cli_csv_num(stdout, zero ? t->zero_im[r] : t->pole_im[r]);
        printf(",%s\n", !zero ? "" : t->zero_cancels[r] ? "true" : "false");
    }
}

static void tf_text(const cli_ctx *c, const lhq_point *p, const lhq_output *y, int in,
                    const lhq_tf *t)
{
    const lhq_signal *u = &p->model.u[in];
    printf("%s — %s/%s (%s per %s) at n = %g g, fcs %s (compat: %s)\n", c->ac->name, y->name,
           u->name, y->unit, u->unit, p->trim.n, c->fnames[0], lhq_compat_name(c->o.compat));
    if (t->identically_zero) { /* its "zeros" are rounding: nothing to factor */
        printf("G(s) = 0: no path from the input to the output\n");
        factors("denominator (poles)", t->pole_re, t->pole_im, NULL, t->npoles, root_scale(t));
        return;
    }
    printf("gain K (root-locus form) %.6g; Bode-form gain %.6g with s^%d\n", t->gain,
           t->bode_gain, t->origin_order);
    if (isfinite(t->static_gain))
        printf("static gain (s -> 0) %.6g %s/%s\n", cli_nz(t->static_gain), y->unit, u->unit);
    else
        printf("static gain: none (a pole at the origin)\n");
    const double rho = root_scale(t);
    if (t->identically_zero) {
        printf("G(s) = 0: no path from the input to the output\n");
    } else {
        printf("factored, gain first (s: a root at the origin; (s + a): a real root -a;\n"
               "(s^2 + b s + c): a complex pair, b = 2 zeta omega_n, c = omega_n^2):\n");
        tf_product(t, rho);
        lhq_tf r;
        lhq_error e;
        if (t->ncancel && lhq_tf_cancel(t, &r, &e) == LHQ_OK) {
            printf("after cancelling %d pole-zero pair%s (a zero within %g (1 + |p|) of a "
                   "pole p):\n", t->ncancel, t->ncancel == 1 ? "" : "s", LHQ_TF_CANCEL_REL);
            tf_product(&r, rho);
        }
    }
    factors("numerator (zeros; cancelled ones listed apart)", t->zero_re, t->zero_im,
            t->zero_cancels, t->nzeros, rho);
    int inv[LHQ_MAX_X + 1];
    for (int i = 0; i < t->nzeros; i++)
        inv[i] = !t->zero_cancels[i];
    if (t->ncancel)
        factors("cancelled pole-zero pairs", t->zero_re, t->zero_im, inv, t->nzeros, rho);
    factors("denominator (poles)", t->pole_re, t->pole_im, NULL, t->npoles, rho);
}

/* the model's input named by --in, the output row named by --out: usage errors */
static int tf_signals(const cli_ctx *c, const lhq_point *p, int *in, lhq_output *y)
{
    const cli_opts *o = &c->o;
    const lhq_ss *m = &p->model;
    lhq_error e;
    *in = lhq_input_index(m, o->in);
    if (*in < 0)
        return cli_usage(c, "--in: '%s' is not an input of the %s model (inputs: %s%s%s%s%s)",
                         o->in, c->fnames[0], m->u[0].name, m->nu > 1 ? ", " : "",
                         m->nu > 1 ? m->u[1].name : "", m->nu > 2 ? ", " : "",
                         m->nu > 2 ? m->u[2].name : "");
    if (lhq_output_row(c->ac, p, o->out, y, &e) != LHQ_OK)
        return cli_usage(c, "--out: %s", e.msg);
    return CLI_OK;
}

static int tf_run(cli_ctx *c)
{
    if (c->nf != 1)
        return cli_usage(c, "--fcs: give a single configuration");
    lhq_point *p = malloc(sizeof *p);
    lhq_error e;
    lhq_output y;
    lhq_tf t;
    int in = -1, rc;
    if (!p)
        return CLI_EDATA;
    if (lhq_point_run(c->ac, &c->o.cases[0], c->o.compat, c->cfg[0], p, &e) != LHQ_OK)
        rc = cli_fail(&e);
    else
        rc = tf_signals(c, p, &in, &y);
    if (rc == CLI_OK && lhq_tf_compute(&p->model, &y, in, &t, &e) != LHQ_OK)
        rc = cli_fail(&e);
    lhq_output yd;
    lhq_tf td;
    if (rc == CLI_OK)
        tf_display(&y, &t, &yd, &td);
    if (rc == CLI_OK && cli_format_is(c, "json"))
        rc = tf_json(c, p, &yd, in, &td);
    else if (rc == CLI_OK && cli_format_is(c, "csv"))
        tf_csv(c, p, &yd, in, &td);
    else if (rc == CLI_OK)
        tf_text(c, p, &yd, in, &td);
    free(p);
    return rc;
}

/* the end of --help; tests/cli_help.sh runs each line (verb.h) */
static const char tf_examples[] =
    "  loadhq tf data/a7d.yaml --n 3 --fcs full --out alpha --in delta_ep\n"
    "  loadhq tf data/a7d.yaml --n 2 --out n_z --in delta_e --csv\n";

static const cli_verb tf_verb = {
    .name = "tf",
    .help = tf_help,
    .examples = tf_examples,
    .options = tf_opts,
    .flags = CLI_VERB_AIRCRAFT | CLI_VERB_FCS,
    .check = tf_check,
    .run = tf_run,
};

int cmd_tf(int argc, char **argv)
{
    return cli_verb_main(&tf_verb, argc, argv);
}
