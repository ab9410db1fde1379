/* loadhq report — the report folder: a private folder built beside the
 * target, a marker, an atomic exchange under a lock, the sweep of the
 * unfinished builds of killed runs (docs/report.md).  Internal to the report
 * layer. */
#ifndef LOADHQ_REPORT_FOLDER_H
#define LOADHQ_REPORT_FOLDER_H

#include <stdio.h>
#include "loadhq/report.h"

typedef struct {
    const lhq_report_target *t;
    int force;
    char tmp[LHQ_REPORT_PATH_MAX]; /* the private folder; "" until made */
    const char *tmpname;           /* its last component */
    int tmpfd;
    char *files[LHQ_REPORT_MAX_FILES]; /* names written, for the marker */
    int nfiles;
    lhq_report_note note; /* one line for the user (removed, moved, left) */
    void *note_arg;
} lhq_rep_folder;

void lhq_rep_note(const lhq_rep_folder *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Refuse, before any work, a target that is there and is not a report
 * (res->refused), or a parent folder that cannot be used. */
lhq_status lhq_rep_target_ok(const lhq_rep_folder *r, lhq_report_result *res, lhq_error *err);
/* Sweep the parent under its lock, then mkdtemp, lock and stamp. */
lhq_status lhq_rep_make_tmp(lhq_rep_folder *r, lhq_error *err);
/* A new file in the private folder: never an existing one, never through a link. */
FILE *lhq_rep_create(lhq_rep_folder *r, const char *name, const char *mode, int perm,
                     lhq_error *err);
/* A name for the marker. */
lhq_status lhq_rep_record(lhq_rep_folder *r, const char *name, lhq_error *err);
/* Flush, sync and close a file written in the private folder, checked. */
lhq_status lhq_rep_close(lhq_rep_folder *r, FILE *f, const char *name, lhq_error *err);
/* The figure written as NAME: there, a regular file, not empty; recorded. */
lhq_status lhq_rep_figure_ok(lhq_rep_folder *r, const char *name, lhq_error *err);
/* dir/name into buf, or an error naming the limit (never a cut path). */
lhq_status lhq_rep_join(char *buf, size_t n, const char *dir, const char *name, lhq_error *err);
/* Marker, stamp removed, modes, sync: the folder is complete. */
lhq_status lhq_rep_finish(lhq_rep_folder *r, lhq_error *err);
/* Put the finished private folder in place. */
lhq_status lhq_rep_install(lhq_rep_folder *r, lhq_report_result *res, lhq_error *err);
/* Remove the private folder of a failed run, close what is open; free names. */
void lhq_rep_discard(lhq_rep_folder *r);
void lhq_rep_release(lhq_rep_folder *r);

/* report_single.c, lhq_report_opts.single_file: the target is one HTML file.
 * Refuse, before any work, a link, a folder or anything not a regular file
 * there (res->refused), or a parent folder that cannot be used. */
lhq_status lhq_rep_single_target_ok(const lhq_rep_folder *r, lhq_report_result *res,
                                    lhq_error *err);
/* The private folder's index.html with its figures inlined as data: URIs,
 * written beside the target and renamed over it. */
lhq_status lhq_rep_single_install(lhq_rep_folder *r, lhq_report_result *res, lhq_error *err);

#endif
