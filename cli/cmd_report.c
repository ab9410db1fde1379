/* loadhq report — one HTML report of the whole analysis (report/index.html,
 * figures as SVG files beside it): parse, check every case, call
 * lhq_report_write (src/report/, docs/report.md), print where it is.
 *
 * Transitional (issue 10, item 3): the sections whose presentation still
 * lives in the verbs (eigenvectors, Bode figures, time histories,
 * MIL-F-8785C, flight test, non-linear step rolls) are written here by
 * running the verb with its output captured into the page; the library
 * writes the others from its own calls. */
#include "cli.h"
#include "loadhq/report.h"

#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *const rep_opts[] = {"--n", "--fcs", "--out", NULL};

static void rep_help(void)
{
    puts("usage: loadhq report [FILE] [--n LIST] [--fcs LIST] [--out DIR] [--force]\n"
         "\n"
         "Writes DIR/index.html (default report/): trim (Tables 2-2, 2-4), the A and B\n"
         "matrices, the modal characteristics (Table 3-1), eigenvectors with Argand\n"
         "diagrams, the pole map, the seed's Bode figures F1-F46, the Table 3-7 time\n"
         "histories, the MIL-F-8785C levels, the flight-test comparison and the\n"
         "differences between loadhq's physics and the thesis's (riemer1984).  FILE\n"
         "defaults to the A-7D; --n and --fcs to the file's report: section (without\n"
         "one: 1,2,3 and basic).  Figures are SVG files beside the page.  One progress\n"
         "line per stage on stderr.\n"
         "\n"
         "The report is built beside DIR and renamed into place when complete; a failed\n"
         "section leaves the previous report as it was.  DIR is replaced only if it is\n"
         "a loadhq report (it holds the marker .loadhq-report and only the files loadhq\n"
         "wrote); --force moves anything else aside to DIR.old-XXXXXX/ and says so.");
}

static void note(void *arg, const char *line)
{
    (void)arg;
    fprintf(stderr, "loadhq report: %s\n", line);
}

typedef struct {
    char *file, *nl, *fcsl;
    const lhq_aircraft *ac;
    int cfg[CLI_MAX_FCS], nf;
    char fnames[CLI_MAX_FCS][LHQ_FCS_NAME];
} rep_job;

/* A scratch file into the page, escaped for HTML. */
static int copy_html(FILE *from, FILE *html)
{
    char buf[4096];
    size_t got;
    rewind(from);
    while ((got = fread(buf, 1, sizeof buf, from)) > 0)
        for (size_t i = 0; i < got; i++) {
            char s[2] = {buf[i], '\0'};
            if (s[0]) /* a NUL has no place in a page */
                lhq_report_html_text(html, s);
        }
    return ferror(from) ? -1 : 0;
}

/* A scratch file as it is (a verb's warnings, to stderr). */
static void copy_raw(FILE *from, FILE *to)
{
    char buf[4096];
    size_t got;
    rewind(from);
    while ((got = fread(buf, 1, sizeof buf, from)) > 0)
        fwrite(buf, 1, got, to);
}

/* the last line the verb wrote on stderr: its error */
static void last_line(FILE *f, char *line, size_t n)
{
    char buf[1024];
    line[0] = '\0';
    rewind(f);
    while (fgets(buf, sizeof buf, f))
        if (buf[0] != '\n') {
            buf[strcspn(buf, "\n")] = '\0';
            snprintf(line, n, "%s", buf);
        }
}

/* "section 'VERB ARGS' failed (no report written): " into err, then why */
static lhq_status say_failed(char **argv, int argc, const char *why, lhq_error *err)
{
    char s[LHQ_ERRMSG_MAX];
    size_t k = (size_t)snprintf(s, sizeof s, "section '%s", argv[1]);
    for (int i = 3; i < argc && k < sizeof s; i++) {
        const char *a = argv[i];
        if (i > 3 && strcmp(argv[i - 1], "--plot") == 0 && strrchr(a, '/'))
            a = strrchr(a, '/') + 1; /* the figure, not the private folder */
        k += (size_t)snprintf(s + k, sizeof s - k, " %s", a);
    }
    return lhq_error_set(err, LHQ_EIO, "%s' failed (no report written): %s", s, why);
}

/* Run a verb with its stdout captured into the page as a <pre> block and its
 * stderr held back: passed on when it succeeds, its last line the reason
 * when it fails.  The scratch files are unlinked at once. */
static lhq_status rep_run(lhq_report_page *pg, int (*verb)(int, char **), int argc, char **argv,
                          lhq_error *err)
{
    FILE *out = lhq_report_page_scratch(pg, ".part.txt", err);
    FILE *er = out ? lhq_report_page_scratch(pg, ".part.err", err) : NULL;
    if (!er) {
        if (out)
            fclose(out);
        return LHQ_EIO;
    }
    fflush(stdout);
    fflush(stderr);
    int so = dup(1), se = dup(2);
    if (so < 0 || se < 0 || dup2(fileno(out), 1) < 0 || dup2(fileno(er), 2) < 0) {
        lhq_error_set(err, LHQ_EIO, "cannot redirect the output of loadhq %s (%s)", argv[1],
                      strerror(errno));
        fclose(out);
        fclose(er);
        return LHQ_EIO;
    }
    clearerr(stdout);
    int rc = verb(argc, argv);
    int werr = (fflush(stdout) != 0 || ferror(stdout)) ? (errno ? errno : EIO) : 0;
    fflush(stderr);
    dup2(so, 1);
    dup2(se, 2);
    close(so);
    close(se);
    clearerr(stdout);
    lhq_status st = LHQ_OK;
    if (rc != CLI_OK || werr) {
        char line[1024], why[LHQ_ERRMSG_MAX];
        last_line(er, line, sizeof line);
        if (werr) /* the verb's own message may not be about this */
            snprintf(why, sizeof why, "cannot capture its output in '%s' (%s)",
                     lhq_report_page_folder(pg), strerror(werr));
        else if (line[0])
            snprintf(why, sizeof why, "%.*s", /* cut at a character, never inside one */
                     (int)lhq_utf8_prefix(line, strlen(line), sizeof why - 1), line);
        else
            snprintf(why, sizeof why, "exit status %d", rc);
        st = say_failed(argv, argc, why, err);
    } else {
        copy_raw(er, stderr); /* its warnings */
        FILE *h = lhq_report_page_html(pg);
        fputs("<pre>", h);
        int bad = copy_html(out, h);
        fputs("</pre>\n", h);
        if (bad)
            st = lhq_error_set(err, LHQ_EIO, "cannot read back the output of loadhq %s",
                               argv[1]);
    }
    fclose(out);
    fclose(er);
    return st;
}

/* A verb that draws NAME in the private folder (its path replaces the
 * argument "PLOT"), then the figure linked. */
static lhq_status rep_fig(lhq_report_page *pg, int (*verb)(int, char **), int argc, char **argv,
                          const char *name, const char *alt, const char *width, lhq_error *err)
{
    char fn[PATH_MAX];
    lhq_status st = lhq_report_page_figure(pg, name, fn, sizeof fn, err);
    for (int i = 0; !st && i < argc; i++)
        if (strcmp(argv[i], "PLOT") == 0)
            argv[i] = fn;
    if (!st)
        st = rep_run(pg, verb, argc, argv, err);
    return st ? st : lhq_report_page_img(pg, name, alt, width, err);
}

static lhq_status sec_bode(lhq_report_page *pg, rep_job *j, lhq_error *err)
{
    FILE *h = lhq_report_page_html(pg);
    lhq_report_page_note(pg, "frequency response (seed Figures F1-F46)");
    fputs("<h2 id=\"bode\">Frequency response: the seed's Figures F1-F46 "
          "(<code>riemer1984</code>)</h2>\n", h);
    if (j->ac->report.nseed_configs == 0) {
        fputs("<p>The data file asks for none of the seed's figures "
              "(<code>report.seed_figure_configurations</code>).</p>\n", h);
        return LHQ_OK;
    }
    lhq_status st = LHQ_OK;
    for (int k = 1; !st && k <= 46; k++) {
        char id[8], name[16], alt[32];
        snprintf(id, sizeof id, "F%d", k);
        snprintf(name, sizeof name, "%s.svg", id);
        snprintf(alt, sizeof alt, "seed Figure %s", id);
        char *b[] = {"loadhq", "bode", j->file, "--seed-figure", id, "--plot", "PLOT", NULL};
        st = rep_fig(pg, cmd_bode, 7, b, name, alt, "48%", err);
    }
    return st;
}

static lhq_status sec_sim(lhq_report_page *pg, rep_job *j, lhq_error *err)
{
    lhq_report_page_note(pg, "time histories (Table 3-7)");
    fputs("<h2 id=\"sim\">Time histories (Table 3-7 inputs)</h2>\n", lhq_report_page_html(pg));
    static const char *const presets[4] = {"pitch-doublet", "rudder-doublet", "step-aileron",
                                           "bank-20"};
    lhq_status st = LHQ_OK;
    for (int fi = 0; !st && fi < j->nf; fi++)
        for (int pidx = 0; !st && pidx < 4; pidx++)
            for (int g = 1; !st && g <= 3; g++) {
                if (pidx == 3 && g > 1)
                    continue; /* the seed evaluated the spiral at 1 g */
                char ns[8], pr[32], name[96];
                snprintf(ns, sizeof ns, "%d", g);
                snprintf(pr, sizeof pr, "%s", presets[pidx]);
                snprintf(name, sizeof name, "sim_%s_%s_%dg.svg", pr, j->fnames[fi], g);
                char *b[] = {"loadhq", "sim", j->file, "--n", ns, "--fcs", j->fnames[fi],
                             "--preset", pr, "--duration", pidx == 3 ? "60" : "20", "--plot",
                             "PLOT", NULL};
                st = rep_fig(pg, cmd_sim, 13, b, name, pr, "32%", err);
            }
    return st;
}

static lhq_status sec_nl(lhq_report_page *pg, rep_job *j, lhq_error *err)
{
    lhq_report_page_note(pg, "non-linear model (trim, step rolls)");
    fputs("<h2 id=\"nl\">Non-linear model: trim and the Table 4-1 step rolls (recommendation "
          "R1)</h2>\n<p>The same data package on the non-linear 6-DOF model with surface travel, "
          "the control system's limiters, feel spring and a_y switch in the loop "
          "(docs/nonlinear-model.md).  Full roll command into the turn, released at 3 s; the "
          "linear prediction dashed.</p>\n", lhq_report_page_html(pg));
    char *a[] = {"loadhq", "nltrim", j->file, "--n", j->nl, NULL};
    lhq_status st = rep_run(pg, cmd_nltrim, 5, a, err);
    const lhq_aircraft *ac = j->ac;
    for (int k = 0; !st && k < ac->report.nroll_configs; k++)
        for (int i = 0; !st && i < ac->report.nroll_n; i++) {
            char ns[32], fcn[LHQ_FCS_NAME], name[96], alt[128];
            double g = ac->report.roll_n[i];
            snprintf(ns, sizeof ns, "%g", g);
            snprintf(fcn, sizeof fcn, "%s", ac->report.roll_configs[k]);
            snprintf(name, sizeof name, "nl_roll_%s_%gg.svg", fcn, g);
            snprintf(alt, sizeof alt, "non-linear step roll, %s, %g g", fcn, g);
            char *b[] = {"loadhq", "nlsim", j->file, "--n", ns, "--fcs", fcn, "--preset",
                         "roll-full", "--duration", "8", "--release-at", "3", "--plot", "PLOT",
                         "--overlay-linear", NULL};
            st = rep_fig(pg, cmd_nlsim, 16, b, name, alt, "49%", err);
        }
    return st;
}

/* The caller's sections of lhq_report_write. */
static lhq_status rep_more(void *arg, const char *id, lhq_report_page *pg, lhq_error *err)
{
    if (strcmp(id, "bode") == 0)
        return sec_bode(pg, arg, err);
    if (strcmp(id, "sim") == 0)
        return sec_sim(pg, arg, err);
    if (strcmp(id, "nl") == 0)
        return sec_nl(pg, arg, err);
    return LHQ_OK;
}

/* Every case the report analyses trims and linearizes: checked before any
 * folder is made, so that a bad --n fails at once with the reason. */
static int rep_precheck(const rep_job *j, const cli_opts *o, lhq_compat compat)
{
    lhq_point *p = malloc(sizeof *p);
    if (!p) {
        cli_error("report", "out of memory");
        return CLI_EDATA;
    }
    int rc = CLI_OK;
    for (int i = 0; rc == CLI_OK && i < o->ncases; i++)
        for (int k = 0; rc == CLI_OK && k < j->nf; k++) {
            lhq_error e;
            if (lhq_point_run(j->ac, &o->cases[i], compat, j->cfg[k], p, &e) != LHQ_OK) {
                cli_error("report", "--n %g, --fcs %s: %s", o->cases[i].value, j->fnames[k],
                          e.msg);
                rc = CLI_EDATA;
            }
        }
    free(p);
    return rc;
}

/* The defaults of --n and --fcs from the file's report: section. */
static void rep_defaults(const lhq_aircraft *ac, char *fcsdef, size_t nf, char *ndef, size_t nn)
{
    size_t k = (size_t)snprintf(fcsdef, nf, "basic");
    for (int i = 0; i < ac->report.nconfigs && k < nf; i++)
        k += (size_t)snprintf(fcsdef + k, nf - k, ",%s", ac->report.configs[i]);
    k = 0;
    ndef[0] = '\0';
    for (int i = 0; i < ac->report.nn && k < nn; i++)
        k += (size_t)snprintf(ndef + k, nn - k, "%s%g", i ? "," : "", ac->report.n[i]);
}

/* Resolve the data file, the configurations and the load factors; all
 * checked before any folder is made.  CLI exit code. */
static int rep_setup(rep_job *j, cli_opts *o, lhq_aircraft *ac, char *fcsdef, char *ndef)
{
    if (cli_load(o, ac))
        return CLI_EDATA;
    j->ac = ac;
    rep_defaults(ac, fcsdef, 256, ndef, 256);
    j->fcsl = o->fcs_given ? (char *)o->fcs : fcsdef;
    if (strlen(j->fcsl) > 255) {
        cli_error("report", "--fcs: the list is longer than the limit of 255 characters");
        return CLI_EUSAGE;
    }
    cli_opts oo = *o;
    oo.fcs = j->fcsl;
    if (cli_fcs_list("report", &oo, ac, j->cfg, j->fnames, &j->nf))
        return CLI_EUSAGE;
    for (int k = 0; k < j->nf; k++) {
        const char *s = j->fnames[k];
        for (; *s; s++)
            if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') ||
                  (*s >= '0' && *s <= '9') || *s == '_' || *s == '-')) {
                cli_error("report", "--fcs: '%s' cannot name a figure file", j->fnames[k]);
                return CLI_EUSAGE;
            }
    }
    j->nl = o->n_arg ? (char *)o->n_arg : ndef;
    if (!o->n_arg) {
        for (int i = 0; i < ac->report.nn; i++)
            o->cases[i] = (lhq_turn_spec){LHQ_TURN_LOAD_FACTOR, ac->report.n[i]};
        o->ncases = ac->report.nn;
    }
    return rep_precheck(j, o, o->compat);
}

static int rep_main(const lhq_report_target *t, cli_opts *o, int force)
{
    rep_job j;
    memset(&j, 0, sizeof j);
    j.file = (char *)o->file;
    char fcsdef[256], ndef[256];
    lhq_aircraft *ac = malloc(sizeof *ac);
    if (!ac) {
        cli_error("report", "out of memory");
        return CLI_EDATA;
    }
    int rc = rep_setup(&j, o, ac, fcsdef, ndef);
    if (rc == CLI_OK) {
        lhq_report_opts ro = {.file = o->file, .n_text = j.nl, .fcs_text = j.fcsl,
                              .ncases = o->ncases, .cases = o->cases, .nf = j.nf, .cfg = j.cfg,
                              .fnames = (const char(*)[LHQ_FCS_NAME])j.fnames,
                              .compat = o->compat, .version = LOADHQ_VERSION, .force = force,
                              .note = note,
                              .more = rep_more, .more_arg = &j};
        lhq_report_result res;
        lhq_error e;
        lhq_status st = lhq_report_write(ac, &ro, t, &res, &e);
        if (st != LHQ_OK && res.refused) {
            /* from its parts: a long target would cut e.msg */
            cli_error("report", "--out: '%s' %s; not replaced (choose another --out, or --force "
                                "to move it aside)", t->target, res.why);
            rc = CLI_EDATA;
        } else if (st != LHQ_OK) {
            cli_error("report", "%s%s", res.target_error ? "--out: " : "", e.msg);
            rc = CLI_EDATA;
        } else {
            fprintf(stderr, "loadhq report: wrote %s\n", res.index);
            printf("%s\n", res.index);
            if (fflush(stdout) != 0 || ferror(stdout)) {
                cli_error("report", "cannot write to stdout (%s)", strerror(errno));
                rc = CLI_EDATA;
            }
        }
    }
    free(ac);
    return rc;
}

/* --force is the report's own flag: taken out before the common parser
 * (an option's value is never taken for it). */
static int take_force(int argc, char **argv, char **av)
{
    int n = 0, force = 0;
    for (int i = 0; i < argc; i++) {
        int value = 0;
        for (const char *const *q = rep_opts; *q; q++)
            value |= i > 2 && strcmp(argv[i - 1], *q) == 0;
        if (i >= 2 && !value && strcmp(argv[i], "--force") == 0)
            force = 1;
        else
            av[n++] = argv[i];
    }
    av[n] = NULL;
    return force;
}

int cmd_report(int argc, char **argv)
{
    char **av = malloc(sizeof *av * (size_t)(argc + 1));
    lhq_report_target *t = calloc(1, sizeof *t);
    if (!av || !t) {
        free(av);
        free(t);
        cli_error("report", "out of memory");
        return CLI_EDATA;
    }
    int force = take_force(argc, argv, av), nav = 0;
    while (av[nav])
        nav++;
    cli_opts o;
    lhq_error e;
    int rc = cli_parse(nav, av, 2, "report", rep_opts, &o) ? CLI_EUSAGE : CLI_OK;
    if (rc == CLI_OK && o.help)
        rep_help();
    else if (rc == CLI_OK && lhq_report_target_parse(o.out ? o.out : "report", t, &e)) {
        cli_error("report", "--out: %s", e.msg);
        rc = CLI_EUSAGE;
    } else if (rc == CLI_OK)
        rc = rep_main(t, &o, force);
    free(t);
    free(av);
    return rc;
}
