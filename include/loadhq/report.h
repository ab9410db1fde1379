/* loadhq — the report: one HTML page of the whole analysis of an aircraft
 * (DIR/index.html, figures as SVG files beside it), built from library
 * calls (docs/report.md).
 *
 * The page is built in a private folder beside DIR and put in place only
 * when every section succeeded (an atomic exchange where the file system
 * can): a reader or an interruption sees the previous complete report or
 * the new one, never a mixture.  Only a folder holding loadhq's marker and
 * nothing else than the files it lists is replaced; anything else is
 * refused, or moved aside with `force`.  Nothing loadhq did not write is
 * ever deleted.  Nothing is printed: progress and notices go through the
 * caller's callback.  Figures are drawn by the plot layer (one at a time:
 * PLplot keeps global state). */
#ifndef LOADHQ_REPORT_H
#define LOADHQ_REPORT_H

#include "loadhq/aircraft.h"
#include "loadhq/compat.h"
#include "loadhq/error.h"
#include "loadhq/pipeline.h"

#include <stdio.h>
#include "loadhq/export.h"
LHQ_BEGIN_DECLS


#define LHQ_REPORT_PATH_MAX 4096   /* PATH_MAX on Linux */
#define LHQ_REPORT_NAME_MAX 255    /* NAME_MAX on Linux */
#define LHQ_REPORT_NAME_ROOM 64    /* room kept in a path for the longest name written in the folder */
/* the target: room for "/.", ".tmp-XXXXXX", "/" and that name within PATH_MAX */
#define LHQ_REPORT_OUT_MAX (LHQ_REPORT_PATH_MAX - 16 - LHQ_REPORT_NAME_ROOM)

/* One line for the user (a stage begun, a leftover removed, a folder moved
 * aside), without a trailing newline. */
typedef void (*lhq_report_note)(void *arg, const char *line);

/* The folder a report goes to, split into PARENT and NAME. */
typedef struct {
    char parent[LHQ_REPORT_PATH_MAX], name[LHQ_REPORT_NAME_MAX + 1];
    char target[LHQ_REPORT_PATH_MAX];
} lhq_report_target;

/* Split `out`.  Refuses (LHQ_EINVAL) what cannot be replaced by a rename
 * ("/", ".", "..") and a path that leaves no room for the private folder
 * beside it (longer than LHQ_REPORT_OUT_MAX, or a last component longer
 * than LHQ_REPORT_NAME_MAX - 16). */
lhq_status lhq_report_target_parse(const char *out, lhq_report_target *t, lhq_error *err);

typedef struct {
    const char *file;      /* the data file's path, shown in the page */
    const char *n_text;    /* the load factors and configurations as given, shown */
    const char *fcs_text;
    int ncases;            /* the load factors analysed (every case must trim) */
    const lhq_turn_spec *cases;
    int nf;                /* the configurations: indices and names */
    const int *cfg;
    const char (*fnames)[LHQ_FCS_NAME];
    lhq_compat compat;     /* the profile of the page (riemer1984 sections aside) */
    const char *version;   /* the program's version, shown (may be NULL) */
    int force;             /* move a target that is not a report aside */
    lhq_report_note note;  /* may be NULL */
    void *note_arg;
    const char *flight_test; /* a flight-test file (flighttest.h) to compare with; NULL:
                              * the data file's report.flight_test, if any */
    const char *figure_list; /* the figure list (figurelist.h) of the seed's Bode figures,
                              * found by the caller (the library looks up no data folder);
                              * NULL: that section says none was given */
    lhq_units units;       /* output units of the page's dimensional values and axes
                            * (docs/json.md, Units); 0: English */
    int single_file;       /* the target names one HTML file, every figure inline as a
                            * data: URI (docs/report.md, One file); a link, a folder or
                            * anything but a regular file there is refused (force or
                            * not); the figures are drawn in a private folder beside it,
                            * removed however the run ends.  0: the folder form */
} lhq_report_opts;

typedef struct {
    int target_error;      /* the error is about the target folder */
    int refused;           /* ... which is there and is not a loadhq report: */
    char why[LHQ_REPORT_NAME_MAX + 64]; /* what it is ("is a symbolic link", ...): a message
                                         * with a long target may be cut, this never */
    char index[LHQ_REPORT_PATH_MAX]; /* TARGET/index.html, when written */
} lhq_report_result;

/* Build the report of `ac` and put it in place at t (a folder, or with
 * o->single_file one file; res->index then names that file).  Every configuration
 * name must use only letters, digits, '_' and '-' (it names figure files).
 * Errors: one line (a section's failure names the section; I/O names the
 * file and the system's reason). */
lhq_status lhq_report_write(const lhq_aircraft *ac, const lhq_report_opts *o,
                            const lhq_report_target *t, lhq_report_result *res,
                            lhq_error *err);

LHQ_END_DECLS

#endif
