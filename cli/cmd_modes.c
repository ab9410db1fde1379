/* loadhq modes — eigenvalues and named modes, the seed's Table 3-1. */
#include "cli.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const modes_opts[] = {"--n", "--bank", "--turn-rate", "--compat", "--fcs",
                                         "--json", "--format", NULL};

static void modes_help(void)
{
    puts("usage: loadhq modes FILE [--n LIST | --bank LIST | --turn-rate LIST]\n"
         "                    [--fcs basic] [--compat none|riemer1984] [--json]\n"
         "\n"
         "Eigenvalues of the coupled model with the phugoid, short period, dutch roll,\n"
         "spiral and roll modes named from their participation factors (seed Table 3-1).\n"
         "  --fcs basic       the aircraft without flight control system (the only\n"
         "                    configuration of this version)\n"
         "  --compat P        riemer1984 reproduces the thesis's numbers\n"
         "Columns: eigenvalue (1/s), natural frequency (rad/s), damping ratio, damped\n"
         "period 2 pi/omega_d (s), time constant -1/lambda of real roots (s), time to\n"
         "half (stable) or double (unstable) amplitude (s).");
}

static void fmt_opt(char *buf, size_t n, double v, const char *f)
{
    if (isfinite(v))
        snprintf(buf, n, f, v);
    else
        snprintf(buf, n, "-");
}

#define COLW 24

/* one row of the Table 3-1 layout: a label, then one cell per case */
typedef void (*cell_fn)(const lhq_mode *md, char *buf, size_t n);

static void cell_eig(const lhq_mode *md, char *b, size_t n)
{
    if (md->oscillatory)
        snprintf(b, n, "%.4f +- %.4fi", cli_nz(md->re), md->im);
    else
        snprintf(b, n, "%.4f", cli_nz(md->re));
}
static void cell_wn(const lhq_mode *md, char *b, size_t n) { snprintf(b, n, "%.4f", md->omega_n); }
static void cell_zeta(const lhq_mode *md, char *b, size_t n) { snprintf(b, n, "%.4f", md->zeta); }
static void cell_period(const lhq_mode *md, char *b, size_t n) { fmt_opt(b, n, md->period, "%.3f"); }
static void cell_tc(const lhq_mode *md, char *b, size_t n) { fmt_opt(b, n, md->time_constant, "%.3f"); }
static void cell_t2(const lhq_mode *md, char *b, size_t n)
{
    if (isfinite(md->t_half))
        snprintf(b, n, "%.2f (half)", md->t_half);
    else if (isfinite(md->t_double))
        snprintf(b, n, "%.2f (double)", md->t_double);
    else
        snprintf(b, n, "-");
}

static void row(const char *label, const lhq_point *pts, int ncases, lhq_mode_kind kind,
                int nth_other, cell_fn fn)
{
    printf("  %-24s", label);
    for (int i = 0; i < ncases; i++) {
        const lhq_mode *md = NULL;
        int seen = 0;
        for (int j = 0; j < pts[i].modal.nmodes && !md; j++)
            if (pts[i].modal.modes[j].kind == kind && (kind != LHQ_MODE_OTHER || seen++ == nth_other))
                md = &pts[i].modal.modes[j];
        char b[64] = "-";
        if (md)
            fn(md, b, sizeof b);
        else
            snprintf(b, sizeof b, "(not found)");
        printf(" %-*s", COLW, b);
    }
    putchar('\n');
}

static void print_table(const lhq_aircraft *ac, const cli_opts *o, const lhq_point *pts)
{
    printf("%s — modal characteristics, fcs basic (compat: %s)\n", ac->name,
           lhq_compat_name(o->compat));
    printf("(seed Table 3-1 layout: modes down, cases across; roots named from participation "
           "factors)\n\n");
    printf("  %-24s", "");
    for (int i = 0; i < o->ncases; i++) {
        char h[48];
        snprintf(h, sizeof h, "n = %.4g g", pts[i].trim.n);
        printf(" %-*s", COLW, h);
    }
    putchar('\n');
    static const struct { lhq_mode_kind k; const char *title; int osc; } mk[] = {
        {LHQ_MODE_PHUGOID, "PHUGOID", 1},       {LHQ_MODE_SHORT_PERIOD, "SHORT PERIOD", 1},
        {LHQ_MODE_DUTCH_ROLL, "DUTCH ROLL", 1}, {LHQ_MODE_SPIRAL, "SPIRAL", 0},
        {LHQ_MODE_ROLL, "ROLL", 0}};
    for (size_t k = 0; k < sizeof mk / sizeof mk[0]; k++) {
        printf("%s\n", mk[k].title);
        row("eigenvalue (1/s)", pts, o->ncases, mk[k].k, 0, cell_eig);
        if (mk[k].osc) {
            row("omega_n (rad/s)", pts, o->ncases, mk[k].k, 0, cell_wn);
            row("zeta", pts, o->ncases, mk[k].k, 0, cell_zeta);
            row("period 2pi/wd (s)", pts, o->ncases, mk[k].k, 0, cell_period);
        } else {
            row("time constant (s)", pts, o->ncases, mk[k].k, 0, cell_tc);
        }
        row("time to half/double (s)", pts, o->ncases, mk[k].k, 0, cell_t2);
    }
    int nother = 0;
    for (int i = 0; i < o->ncases; i++) {
        int c = 0;
        for (int j = 0; j < pts[i].modal.nmodes; j++)
            c += pts[i].modal.modes[j].kind == LHQ_MODE_OTHER;
        if (c > nother)
            nother = c;
    }
    if (nother) {
        printf("OTHER ROOTS (not aircraft modes)\n");
        for (int r = 0; r < nother; r++)
            row("eigenvalue (1/s)", pts, o->ncases, LHQ_MODE_OTHER, r, cell_eig);
    }
}

int cmd_modes(int argc, char **argv)
{
    cli_opts o;
    if (cli_parse(argc, argv, 2, "modes", modes_opts, &o))
        return CLI_EUSAGE;
    if (o.help) {
        modes_help();
        return CLI_OK;
    }
    if (strcmp(o.fcs, "basic") != 0) {
        cli_error("modes", "--fcs: configuration '%s' is not available; this version models "
                  "the basic aircraft only (--fcs basic)", o.fcs);
        return CLI_EUSAGE;
    }
    int json = strcmp(o.format, "json") == 0;
    if (!json && strcmp(o.format, "text") != 0) {
        cli_error("modes", "--format: expected text or json (got '%s')", o.format);
        return CLI_EUSAGE;
    }
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *pts = malloc(sizeof *pts * (size_t)o.ncases);
    int rc = CLI_EDATA;
    if (!ac || !pts || cli_load(&o, ac))
        goto out;
    for (int i = 0; i < o.ncases; i++) {
        lhq_error e;
        if (lhq_point_run(ac, &o.cases[i], o.compat, LHQ_FCS_BASIC, &pts[i], &e) != LHQ_OK) {
            fprintf(stderr, "loadhq: %s\n", e.msg);
            goto out;
        }
    }
    if (json) {
        jdoc *jd = j_new();
        struct fy_node *root = j_map(jd), *cases = j_seq(jd);
        j_put(jd, root, "aircraft", j_str(jd, ac->name));
        j_put(jd, root, "file", j_str(jd, o.file));
        for (int i = 0; i < o.ncases; i++) {
            const lhq_point *p = &pts[i];
            struct fy_node *c = j_map(jd), *ms = j_seq(jd);
            j_put(jd, c, "n", j_num(jd, p->trim.n));
            j_put(jd, c, "fcs", j_str(jd, "basic"));
            j_put(jd, c, "compat", j_str(jd, lhq_compat_name(o.compat)));
            j_put(jd, c, "alpha_deg", j_num(jd, p->trim.alpha / LHQ_DEG));
            for (int k = 0; k < p->modal.nmodes; k++) {
                const lhq_mode *md = &p->modal.modes[k];
                struct fy_node *m = j_map(jd);
                j_put(jd, m, "name", j_str(jd, lhq_mode_name(md->kind)));
                j_put(jd, m, "eigenvalue", j_pair(jd, md->re, md->im));
                j_put(jd, m, "omega_n", j_num(jd, md->omega_n));
                j_put(jd, m, "zeta", j_num(jd, md->zeta));
                j_put(jd, m, "period_s", j_num(jd, md->period));
                j_put(jd, m, "time_constant_s", j_num(jd, md->time_constant));
                j_put(jd, m, "t_half_s", j_num(jd, md->t_half));
                j_put(jd, m, "t_double_s", j_num(jd, md->t_double));
                j_put(jd, m, "aircraft_participation", j_num(jd, md->aircraft_participation));
                j_push(ms, m);
            }
            j_put(jd, c, "modes", ms);
            j_push(cases, c);
        }
        j_put(jd, root, "cases", cases);
        j_emit(jd, root, stdout);
    } else {
        print_table(ac, &o, pts);
    }
    rc = CLI_OK;
out:
    free(ac);
    free(pts);
    return rc;
}
