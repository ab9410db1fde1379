/* loadhq report — one HTML report of the whole analysis (report/index.html,
 * figures as SVG files beside it): parse, check every case, find the seed's
 * figure list among the shipped data, call lhq_report_write (src/report/,
 * docs/report.md), print where it is. */
#include "cli.h"
#include "loadhq/report.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

static const char *const rep_opts[] = {"--trim", "--n", "--fcs", "--out", NULL};

static void rep_help(void)
{
    puts("usage: loadhq report [FILE] [--n LIST] [--fcs LIST] [--out DIR] [--force]\n"
         "       loadhq report [FILE] [--n LIST] [--fcs LIST] --single-file PAGE.html\n"
         "\n"
         "Writes DIR/index.html (default report/): handling qualities at a glance (the\n"
         "worst MIL-F-8785C level per criterion, load factor and configuration; the\n"
         "modes' trends with n), the steady-turn trim, the A and B matrices, the modal\n"
         "characteristics and pole map, eigenvectors with Argand diagrams, Bode plots,\n"
         "time histories, the MIL-F-8785C levels, the flight test (report.flight_test),\n"
         "the non-linear trim and step rolls and an envelope sweep, as the package's\n"
         "report: section asks (docs/report.md).  A package with report: riemer1984: true\n"
         "(the A-7D's) also gets the thesis reproduction: its trim tables, Figures\n"
         "F1-F46 and the differences between loadhq's physics and the thesis's.\n"
         "A section that does not\n"
         "apply is one line saying why.  FILE defaults to the package\n"
         "data/defaults.yaml names; --n and --fcs to the file's report: section (without\n"
         "one: 1,2,3 and basic).  Figures are SVG files beside the page.  One progress\n"
         "line per stage on stderr.\n"
         "\n"
         "The report is built beside DIR and renamed into place when complete; a failed\n"
         "section leaves the previous report as it was.  DIR is replaced only if it is\n"
         "a loadhq report (it holds the marker .loadhq-report and only the files loadhq\n"
         "wrote); --force moves anything else aside to DIR.old-XXXXXX/ and says so.\n"
         "  --single-file PAGE.html  one self-contained page instead of the folder: every\n"
         "           figure inline (a data: URI), nothing beside it; written beside PAGE and\n"
         "           renamed over it (a regular file is replaced; a link or a folder there\n"
         "           is refused, with or without --force).  Not with --out\n"
         "  --trim K  nonlinear: every section on the trim of the 6-DOF equations (table\n"
         "           aerodynamics always); the sections of the linear trim or the seed are\n"
         "           left out with one line why (docs/cli.md); linear: the default");
    printf("\n%s\n", cli_common_help); /* the condition options and --units (args.c) */
    /* tests/cli_help.sh runs each line */
    puts("\nExamples:\n"
         "  loadhq report data/a7d.yaml --out a7d-report   # a7d-report/index.html\n"
         "  loadhq report data/f16.yaml --single-file f16-report.html   # one file\n"
         "  loadhq report data/nt33a.yaml --units si --out nt33a-report   # another aircraft");
}

static void note(void *arg, const char *line)
{
    (void)arg;
    fprintf(stderr, "loadhq report: %s\n", line);
}

typedef struct {
    char *nl, *fcsl;
    const lhq_aircraft *ac;
    int cfg[CLI_MAX_FCS], nf;
    char fnames[CLI_MAX_FCS][LHQ_FCS_NAME];
} rep_job;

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

static int rep_main(const lhq_report_target *t, cli_opts *o, int force, int single)
{
    rep_job j;
    memset(&j, 0, sizeof j);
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
                              .note = note, .units = o->units,
                              .figure_list = ac->report.nseed_configs ? ac->report.figure_list : NULL,
                              .single_file = single};
        lhq_report_result res;
        lhq_error e;
        lhq_status st = lhq_report_write(ac, &ro, t, &res, &e);
        if (st != LHQ_OK && res.refused && single) {
            cli_error("report", "--single-file: '%s' %s; not replaced (choose another file)",
                      t->target, res.why);
            rc = CLI_EDATA;
        } else if (st != LHQ_OK && res.refused) {
            /* from its parts: a long target would cut e.msg */
            cli_error("report", "--out: '%s' %s; not replaced (choose another --out, or --force "
                                "to move it aside)", t->target, res.why);
            rc = CLI_EDATA;
        } else if (st != LHQ_OK) {
            cli_error("report", "%s%s", !res.target_error ? "" : single ? "--single-file: "
                                                                            : "--out: ", e.msg);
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

/* --force and --single-file are the report's own: taken out before the common
 * parser (an option's value is never taken for them).  *single: the value of
 * --single-file, NULL if not given; -1 when it has no value. */
static int take_own(int argc, char **argv, char **av, int *force, const char **single)
{
    int n = 0;
    *force = 0;
    *single = NULL;
    for (int i = 0; i < argc; i++) {
        int value = 0;
        for (const char *const *q = rep_opts; *q; q++)
            value |= i > 2 && strcmp(argv[i - 1], *q) == 0;
        if (i >= 2 && !value && strcmp(argv[i], "--force") == 0)
            *force = 1;
        else if (i >= 2 && !value && strcmp(argv[i], "--single-file") == 0) {
            if (i + 1 >= argc || argv[i + 1][0] == '\0')
                return -1;
            *single = argv[++i];
        } else
            av[n++] = argv[i];
    }
    av[n] = NULL;
    return 0;
}

/* The page of --single-file names a file: not a folder's path ("x/", "/", ".") */
static int single_ok(const char *path, lhq_report_target *t)
{
    size_t n = strlen(path);
    lhq_error e;
    if (path[n - 1] == '/' || lhq_report_target_parse(path, t, &e)) {
        /* a name too long says so (the private folder beside it needs room),
         * anything else is not a file's name */
        if (path[n - 1] != '/' && strstr(e.msg, "folder name"))
            cli_error("report", "--single-file: '%s': the file name is longer than the limit "
                      "of %d bytes (a private folder beside it takes 16 more)", path,
                      LHQ_REPORT_NAME_MAX - 16);
        else if (path[n - 1] != '/' && strstr(e.msg, "longer than"))
            cli_error("report", "--single-file: '%s': %s", path, e.msg);
        else
            cli_error("report", "--single-file: '%s' names no file that a report can replace "
                                "(give PARENT/NAME.html)", path);
        return CLI_EUSAGE;
    }
    return CLI_OK;
}

int cmd_report(int argc, char **argv)
{
    if (cli_list_options_asked(argc, argv)) { /* the completion's list (cli.h) */
        for (const char *const *q = rep_opts; *q; q++)
            cli_list_option(*q);
        puts("--force"); /* take_force's: a flag */
        puts("--single-file VALUE"); /* a file name, parsed below */
        for (const char *const *q = cli_common_opts; *q; q++)
            cli_list_option(*q);
        cli_list_option("--units");
        cli_list_option("--help");
        return CLI_OK;
    }
    char **av = malloc(sizeof *av * (size_t)(argc + 1));
    lhq_report_target *t = calloc(1, sizeof *t);
    if (!av || !t) {
        free(av);
        free(t);
        cli_error("report", "out of memory");
        return CLI_EDATA;
    }
    int force, nav = 0;
    const char *single;
    if (take_own(argc, argv, av, &force, &single)) {
        cli_error("report", "--single-file needs a file name");
        free(t);
        free(av);
        return CLI_EUSAGE;
    }
    while (av[nav])
        nav++;
    cli_opts o;
    lhq_error e;
    int rc = cli_parse(nav, av, 2, "report", rep_opts, &o) ? CLI_EUSAGE : CLI_OK;
    if (rc == CLI_OK && o.help)
        rep_help();
    else if (rc == CLI_OK && single && o.out) {
        cli_error("report", "--single-file and --out: give one of them");
        rc = CLI_EUSAGE;
    } else if (rc == CLI_OK && single) {
        if ((rc = single_ok(single, t)) == CLI_OK)
            rc = rep_main(t, &o, force, 1);
    } else if (rc == CLI_OK && lhq_report_target_parse(o.out ? o.out : "report", t, &e)) {
        cli_error("report", "--out: %s", e.msg);
        rc = CLI_EUSAGE;
    } else if (rc == CLI_OK)
        rc = rep_main(t, &o, force, 0);
    free(t);
    free(av);
    return rc;
}
