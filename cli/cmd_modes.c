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
        if (lhq_point_run(ac, &o.cases[i], o.compat, &pts[i], &e) != LHQ_OK) {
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
        printf("%s — modal characteristics, fcs basic (compat: %s)\n", ac->name,
               lhq_compat_name(o.compat));
        printf("%-13s %-7s %-24s %-9s %-8s %-9s %-10s %-9s %-9s\n", "MODE", "N (G)",
               "EIGENVALUE (1/s)", "WN (R/S)", "ZETA", "PERIOD", "TIME CONST", "T HALF",
               "T DOUBLE");
        printf("%-13s %-7s %-24s %-9s %-8s %-9s %-10s %-9s %-9s\n", "", "", "", "", "", "(S)",
               "(S)", "(S)", "(S)");
        for (int k = LHQ_MODE_PHUGOID; k <= LHQ_MODE_KIND_COUNT; k++) {
            /* the five named modes in seed order, then the other roots */
            lhq_mode_kind kind = k == LHQ_MODE_KIND_COUNT ? LHQ_MODE_OTHER : (lhq_mode_kind)k;
            for (int i = 0; i < o.ncases; i++) {
                const lhq_modal *m = &pts[i].modal;
                for (int j = 0; j < m->nmodes; j++) {
                    const lhq_mode *md = &m->modes[j];
                    if (md->kind != kind)
                        continue;
                    char ev[40], wn[16], ze[16], pe[16], tc[16], th[16], td[16];
                    if (md->oscillatory)
                        snprintf(ev, sizeof ev, "%.4f +- %.4fi", md->re, md->im);
                    else
                        snprintf(ev, sizeof ev, "%.4f", md->re);
                    fmt_opt(wn, sizeof wn, md->omega_n, "%.4f");
                    fmt_opt(ze, sizeof ze, md->oscillatory ? md->zeta : NAN, "%.4f");
                    fmt_opt(pe, sizeof pe, md->period, "%.3f");
                    fmt_opt(tc, sizeof tc, md->time_constant, "%.3f");
                    fmt_opt(th, sizeof th, md->t_half, "%.2f");
                    fmt_opt(td, sizeof td, md->t_double, "%.2f");
                    printf("%-13s %-7.3g %-24s %-9s %-8s %-9s %-10s %-9s %-9s\n",
                           lhq_mode_name(md->kind), pts[i].trim.n, ev, wn, ze, pe, tc, th, td);
                }
            }
        }
    }
    rc = CLI_OK;
out:
    free(ac);
    free(pts);
    return rc;
}
