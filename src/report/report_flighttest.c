/* loadhq report — the flight-test comparison (seed Tables 4-2, 4-3):
 * equilibrium alpha, p, q, r in the steady turns, and the short-period /
 * Dutch-roll omega_n, zeta, T_d, n/alpha, |phi/beta| at each measured load
 * factor and configuration, predicted beside measured. */
#include "report/report_page.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "loadhq/flighttest.h"
#include "loadhq/hqparams.h"
#include "loadhq/modes.h"
#include "loadhq/trim.h"

static double nz(double x)
{
    return (x < 1e-12 && x > -1e-12) ? 0.0 : x;
}

static void ft_print(FILE *h, const lhq_ft_row *r)
{
    double d = r->pred - r->meas;
    char pct[16] = "-";
    if (r->meas != 0.0)
        snprintf(pct, sizeof pct, "%+.0f", 100.0 * d / fabs(r->meas));
    fprintf(h, "<tr><td>%s</td><td class=\"n\">%g</td><td>", r->what, r->n);
    lhq_rep_esc(h, r->fcs);
    fprintf(h, "</td><td class=\"n\">%.4g</td><td class=\"n\">%.4g</td><td class=\"n\">%+.4g"
               "</td><td class=\"n\">%s</td><td>%s</td></tr>\n",
            nz(r->pred), r->meas, nz(d), pct, r->estimate ? "pilot estimate" : "");
}

lhq_status lhq_rep_sec_flighttest(lhq_report_page *pg, lhq_error *err)
{
    lhq_rep_section(pg, "flight test", "ft",
                    pg->thesis ? "Flight test (Tables 4-2, 4-3)" : "Flight test");
    FILE *h = pg->html;
    const char *path = pg->o->flight_test ? pg->o->flight_test : pg->ac->report.flight_test;
    if (pg->ac->aero_kind == LHQ_AERO_TABLES) {
        lhq_rep_left_out(pg, "the flight-test comparison needs the linear trim of a "
                         "derivatives: package, and this one gives aerodynamics: tables");
        return LHQ_OK;
    }
    if (!path[0]) {
        lhq_rep_left_out(pg, "the data package names no flight test of this aircraft to compare "
                         "with (report.flight_test)");
        return LHQ_OK;
    }
    lhq_flighttest *ft = malloc(sizeof *ft);
    lhq_ft_row *rows = malloc(sizeof *rows * LHQ_FT_ROWS_MAX);
    int nr = 0;
    lhq_error e;
    lhq_status st = (ft && rows) ? LHQ_OK : lhq_error_set(&e, LHQ_ENOMEM, "out of memory");
    if (!st)
        st = lhq_flighttest_load(path, ft, &e);
    if (!st)
        st = lhq_flighttest_compare(pg->ac, pg->o->compat, ft, path, &pg->work[0], rows, &nr,
                                    &e);
    if (st) {
        lhq_error_set(err, st, "section 'flight test' failed (no report written): %s", e.msg);
    } else {
        fputs("<p>", h);
        lhq_rep_esc(h, pg->ac->name);
        fputs(" against ", h);
        lhq_rep_esc(h, ft->name);
        fprintf(h, " (compat: %s)</p>\n<table><tr><th>QUANTITY</th><th>N (G)</th><th>FCS</th>"
                   "<th>PREDICTED</th><th>MEASURED</th><th>DIFFERENCE</th><th>DIFF (%%)</th>"
                   "<th></th></tr>\n", lhq_compat_name(pg->o->compat));
        for (int i = 0; i < nr; i++)
            ft_print(h, &rows[i]);
        fputs("</table>\n", h);
    }
    free(ft);
    free(rows);
    return st;
}
