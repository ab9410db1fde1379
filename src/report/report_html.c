/* loadhq report — the HTML of the page: escaping, the head, the figures. */
#include "report/report_page.h"

#include <fcntl.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

/* the five characters with a meaning in HTML text and attribute values */
void lhq_rep_esc(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '&': fputs("&amp;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&#39;", f); break;
        default: fputc(*s, f);
        }
    }
}

void lhq_rep_left_out(lhq_report_page *pg, const char *why)
{
    fputs("<p>Left out: ", pg->html);
    lhq_rep_esc(pg->html, why);
    fputs(".</p>\n", pg->html);
}

void lhq_rep_section(lhq_report_page *pg, const char *stage, const char *id, const char *title)
{
    lhq_rep_note(&pg->f, "%s", stage);
    fprintf(pg->html, "<h2 id=\"%s\">%s</h2>\n", id, title);
}

/* The flight condition the page analyses, in the page's units: a reader
 * must see which point of the envelope every number below belongs to. */
static void condition_line(FILE *h, const lhq_aircraft *ac, lhq_units u)
{
    fputs("<p>Flight condition <b>", h);
    lhq_rep_esc(h, ac->condition);
    fputs("</b>", h);
    if (ac->configuration[0]) {
        fputs(" (", h);
        lhq_rep_esc(h, ac->configuration);
        fputs(")", h);
    }
    fprintf(h, ": altitude %.6g %s, Mach %.4g, true airspeed %.5g %s, weight %.6g %s",
            lhq_unit_to(u, LHQ_Q_LENGTH, ac->altitude), lhq_unit_label_in(u, LHQ_Q_LENGTH),
            ac->mach, lhq_unit_to(u, LHQ_Q_SPEED, ac->V), lhq_unit_label_in(u, LHQ_Q_SPEED),
            lhq_unit_to(u, LHQ_Q_FORCE, ac->weight), lhq_unit_label_in(u, LHQ_Q_FORCE));
    if (isfinite(ac->cg_pct_mac))
        fprintf(h, ", cg %.4g %% MAC", ac->cg_pct_mac);
    if (ac->aero_kind == LHQ_AERO_TABLES) { /* issue 12: no reference trim */
        fputs("; aerodynamics: tables (every trim solved on the non-linear equations).</p>\n", h);
        return;
    }
    fprintf(h, "; 1 g reference trim alpha %.4g deg, elevator %.4g deg (%s).</p>\n",
            ac->alpha0 / LHQ_DEG, ac->de0 / LHQ_DEG,
            ac->reference_trim_given ? "as the package gives it" : "solved from the data");
}

void lhq_rep_head(lhq_report_page *pg)
{
    FILE *h = pg->html;
    const lhq_report_opts *o = pg->o;
    fprintf(h, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
               "<title>loadhq report: ");
    lhq_rep_esc(h, pg->ac->name);
    fputs("</title><style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;"
          "line-height:1.4}pre{background:#f6f6f6;padding:.6em;overflow-x:auto;font-size:12px}"
          "img{max-width:100%;border:1px solid #ddd;margin:.3em 0}h2{border-bottom:1px solid "
          "#ccc}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
          "font-size:13px}td.n{text-align:right;font-family:monospace}</style></head><body>\n",
          h);
    fputs("<h1>loadhq report: ", h);
    lhq_rep_esc(h, pg->ac->name);
    fprintf(h, "</h1>\n<p>Data package <code>");
    lhq_rep_esc(h, o->file);
    fputs("</code>; load factors ", h);
    lhq_rep_esc(h, o->n_text);
    fputs("; configurations ", h);
    lhq_rep_esc(h, o->fcs_text);
    fputs(".  loadhq ", h);
    lhq_rep_esc(h, o->version ? o->version : "");
    fputs(".  Default profile "
          "(correct physics) unless a section says <code>riemer1984</code> (what the "
          "thesis computed, docs/compat.md).</p>\n", h);
    condition_line(h, pg->ac, o->units);
    fputs("<ul><li><a href=\"#trim\">Trim</a></li><li><a href=\"#matrices\">Matrices</a></li>"
          "<li><a href=\"#modes\">Modal characteristics</a></li><li><a href=\"#eigvec\">"
          "Eigenvectors</a></li><li><a href=\"#bode\">Frequency response</a></li><li><a "
          "href=\"#sim\">Time histories</a></li><li><a href=\"#hq\">MIL-F-8785C</a></li><li>"
          "<a href=\"#ft\">Flight test</a></li><li><a href=\"#nl\">Non-linear step rolls</a></li>"
          "<li><a href=\"#sweep\">Envelope sweep</a></li><li><a href=\"#diff\">Differences from the thesis</a></li></ul>\n", h);
}

lhq_status lhq_rep_fig_path(lhq_report_page *pg, char *buf, size_t n, const char *name,
                            lhq_error *err)
{
    return lhq_rep_join(buf, n, pg->f.tmp, name, err);
}

/* The figure drawn: it must be there, a regular file, not empty; then it is
 * linked (never a figure not written in this run). */
lhq_status lhq_rep_img(lhq_report_page *pg, const char *name, const char *alt, const char *width,
                       lhq_error *err)
{
    lhq_status st = lhq_rep_figure_ok(&pg->f, name, err);
    if (st)
        return st;
    FILE *h = pg->html;
    fputs("<img src=\"", h);
    lhq_rep_esc(h, name);
    fputs("\" alt=\"", h);
    lhq_rep_esc(h, alt);
    if (width)
        fprintf(h, "\" style=\"width:%s", width);
    fputs("\">\n", h);
    return LHQ_OK;
}

/* STUB (issue 14, H1b): the figure grid's container */
void lhq_rep_grid_begin(lhq_report_page *pg)
{
    (void)pg;
}

void lhq_rep_grid_end(lhq_report_page *pg)
{
    (void)pg;
}
