/* loadhq report — the report folder (docs/report.md).
 *
 * The report is built in a private folder made by mkdtemp beside the target
 * (PARENT/.NAME.tmp-XXXXXX, same file system) and renamed into place only when
 * every section succeeded, so a reader or an interruption sees the previous
 * complete report or the new complete one, never a mixture.  A marker file
 * (.loadhq-report: a version line, then the names loadhq wrote) tells a
 * loadhq report from anything else: only such a folder holding only those
 * files is replaced; anything else is refused, or moved aside with force.
 * Nothing loadhq did not write is ever deleted. */
#define _GNU_SOURCE /* renameat2 (glibc >= 2.28): the atomic swap of the folders */
#include "report/report_folder.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#define REP_MARKER ".loadhq-report"
#define REP_MAGIC "loadhq-report 1"
#define REP_STAMP ".loadhq-build" /* in a folder being built; removed before it is put in place */

_Static_assert(LHQ_REPORT_PATH_MAX == PATH_MAX, "LHQ_REPORT_PATH_MAX is PATH_MAX");
_Static_assert(LHQ_REPORT_NAME_MAX == NAME_MAX, "LHQ_REPORT_NAME_MAX is NAME_MAX");

void lhq_rep_note(const lhq_rep_folder *r, const char *fmt, ...)
{
    if (!r->note)
        return;
    char line[LHQ_REPORT_PATH_MAX * 2 + 256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    r->note(r->note_arg, line);
}

typedef struct {
    char *buf;                         /* the marker's text, split into lines */
    char *names[LHQ_REPORT_MAX_FILES]; /* the names listed in it */
    int n;
} rep_manifest;

lhq_status lhq_rep_join(char *buf, size_t n, const char *dir, const char *name, lhq_error *err)
{
    int k = snprintf(buf, n, "%s/%s", dir, name);
    if (k < 0 || (size_t)k >= n)
        return lhq_error_set(err, LHQ_EINVAL,
                             "the path '%s/%s' is longer than the limit of %zu characters", dir,
                             name, n - 1);
    return LHQ_OK;
}

lhq_status lhq_report_target_parse(const char *out, lhq_report_target *t, lhq_error *err)
{
    size_t len = strlen(out);
    if (len > LHQ_REPORT_OUT_MAX)
        return lhq_error_set(err, LHQ_EINVAL,
                             "the path is longer than the limit of %d characters",
                             LHQ_REPORT_OUT_MAX);
    char buf[PATH_MAX];
    memcpy(buf, out, len + 1);
    while (len > 1 && buf[len - 1] == '/')
        buf[--len] = '\0';
    char *slash = strrchr(buf, '/');
    const char *base = slash ? slash + 1 : buf;
    if (!*base || strcmp(base, ".") == 0 || strcmp(base, "..") == 0)
        return lhq_error_set(err, LHQ_EINVAL,
                             "'%s' names no folder that a report can replace "
                             "(give PARENT/NAME)", out);
    if (strlen(base) + 16 > NAME_MAX)
        return lhq_error_set(err, LHQ_EINVAL,
                             "the folder name is longer than the limit of %d characters",
                             NAME_MAX - 16);
    strcpy(t->name, base);
    if (!slash)
        strcpy(t->parent, ".");
    else if (slash == buf)
        strcpy(t->parent, "/");
    else {
        *slash = '\0';
        strcpy(t->parent, buf);
        *slash = '/';
    }
    strcpy(t->target, buf);
    return LHQ_OK;
}

/* Read the marker of the folder dfd: 0 and the listed names, or -1. */
static int manifest_read(int dfd, rep_manifest *m)
{
    m->n = 0;
    m->buf = NULL;
    int fd = openat(dfd, REP_MARKER, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return -1;
    struct stat st;
    m->buf = malloc(LHQ_REPORT_MANIFEST_MAX + 1);
    ssize_t got = -1;
    if (m->buf && fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
        st.st_size <= LHQ_REPORT_MANIFEST_MAX)
        got = read(fd, m->buf, LHQ_REPORT_MANIFEST_MAX);
    close(fd);
    if (got < 0) {
        free(m->buf);
        m->buf = NULL;
        return -1;
    }
    m->buf[got] = '\0';
    char *save, *line = strtok_r(m->buf, "\n", &save);
    if (!line || strcmp(line, REP_MAGIC) != 0) {
        free(m->buf);
        m->buf = NULL;
        return -1;
    }
    while ((line = strtok_r(NULL, "\n", &save)) && m->n < LHQ_REPORT_MAX_FILES)
        if (!strchr(line, '/') && strcmp(line, ".") && strcmp(line, "..") &&
            strcmp(line, REP_MARKER))
            m->names[m->n++] = line;
    return 0;
}

static int manifest_has(const rep_manifest *m, const char *name)
{
    for (int i = 0; i < m->n; i++)
        if (strcmp(m->names[i], name) == 0)
            return 1;
    return 0;
}

enum { REP_NONE, REP_OURS, REP_OTHER };

/* What is at PARENT/name: nothing, a loadhq report holding only files it
 * wrote (regular files listed in its marker), or something else (why says
 * what, for the message). */
static int rep_classify(int pfd, const char *name, char *why, size_t n)
{
    struct stat st;
    if (fstatat(pfd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) {
        if (errno == ENOENT)
            return REP_NONE;
        snprintf(why, n, "cannot be examined (%s)", strerror(errno));
        return REP_OTHER;
    }
    if (S_ISLNK(st.st_mode)) {
        snprintf(why, n, "is a symbolic link");
        return REP_OTHER;
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(why, n, "is not a folder");
        return REP_OTHER;
    }
    int dfd = openat(pfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    rep_manifest m;
    if (dfd < 0 || manifest_read(dfd, &m) != 0) {
        if (dfd >= 0)
            close(dfd);
        snprintf(why, n, "is not a loadhq report (no %s marker)", REP_MARKER);
        return REP_OTHER;
    }
    DIR *d = fdopendir(dfd);
    int kind = d ? REP_OURS : REP_OTHER;
    if (!d) {
        close(dfd);
        snprintf(why, n, "cannot be listed (%s)", strerror(errno));
    }
    for (struct dirent *e; d && (e = readdir(d));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || !strcmp(e->d_name, REP_MARKER))
            continue;
        if (!manifest_has(&m, e->d_name) ||
            fstatat(dirfd(d), e->d_name, &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode)) {
            snprintf(why, n, "holds '%s', which loadhq did not write", e->d_name);
            kind = REP_OTHER;
            break;
        }
    }
    if (d)
        closedir(d);
    free(m.buf);
    return kind;
}

/* Remove the loadhq report at PARENT/name: the regular files its marker
 * lists, the marker, the folder.  Anything else stays, and so does the
 * folder; the user is told where.  (Never a recursive delete.) */
static void rep_drop_old(const lhq_rep_folder *r, int pfd, const char *name, const char *shown)
{
    int dfd = openat(pfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    rep_manifest m;
    if (dfd >= 0 && manifest_read(dfd, &m) == 0) {
        struct stat st;
        for (int i = 0; i < m.n; i++)
            if (fstatat(dfd, m.names[i], &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode))
                unlinkat(dfd, m.names[i], 0);
        unlinkat(dfd, REP_MARKER, 0);
        free(m.buf);
    }
    if (dfd >= 0)
        close(dfd);
    if (unlinkat(pfd, name, AT_REMOVEDIR) != 0)
        lhq_rep_note(r, "the previous report held files loadhq did not write; "
                        "they are left in '%s'", shown);
}

/* Remove the private folder of a failed run: everything in it is ours. */
void lhq_rep_discard(lhq_rep_folder *r)
{
    if (r->tmpfd < 0 || !r->tmp[0])
        return;
    int fd = dup(r->tmpfd);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    for (struct dirent *e; d && (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            unlinkat(r->tmpfd, e->d_name, 0);
    if (d)
        closedir(d);
    else if (fd >= 0)
        close(fd);
    close(r->tmpfd);
    r->tmpfd = -1;
    if (rmdir(r->tmp) != 0)
        lhq_rep_note(r, "could not remove the unfinished '%s' (%s)", r->tmp, strerror(errno));
}

void lhq_rep_release(lhq_rep_folder *r)
{
    if (r->tmpfd >= 0)
        close(r->tmpfd);
    r->tmpfd = -1;
    for (int i = 0; i < r->nfiles; i++)
        free(r->files[i]);
    r->nfiles = 0;
}

/* The unfinished builds of killed runs: a private folder .*.tmp-XXXXXX in
 * the parent that holds loadhq's stamp and whose owner holds no lock on it
 * (a running build locks its folder until it exits).  Only its regular files
 * are removed, then the folder.  Runs under the lock of the parent, as does
 * the making and locking of a new folder, so a live build is never taken. */
static void rep_sweep(const lhq_rep_folder *r, int pfd, const char *parent)
{
    int fd = dup(pfd);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) {
        if (fd >= 0)
            close(fd);
        return;
    }
    for (struct dirent *e; (e = readdir(d));) {
        const char *t = strstr(e->d_name, ".tmp-");
        if (e->d_name[0] != '.' || !t || strlen(t) != 11)
            continue;
        struct stat st;
        int dfd = openat(pfd, e->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (dfd < 0)
            continue;
        if (flock(dfd, LOCK_EX | LOCK_NB) == 0 &&
            fstatat(dfd, REP_STAMP, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode)) {
            int lfd = dup(dfd);
            DIR *in = lfd >= 0 ? fdopendir(lfd) : NULL;
            for (struct dirent *f; in && (f = readdir(in));)
                if (fstatat(dfd, f->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode))
                    unlinkat(dfd, f->d_name, 0);
            if (in)
                closedir(in);
            else if (lfd >= 0)
                close(lfd);
            if (unlinkat(pfd, e->d_name, AT_REMOVEDIR) == 0)
                lhq_rep_note(r, "removed '%s/%s', left by an interrupted run", parent,
                             e->d_name);
        }
        close(dfd);
    }
    closedir(d);
}

/* mkdtemp beside the target, locked (flock, held until this process ends
 * or the folder is closed) and stamped as loadhq's. */
static lhq_status rep_make_tmp_locked(lhq_rep_folder *r, lhq_error *err)
{
    if (!mkdtemp(r->tmp)) {
        lhq_error_set(err, LHQ_EIO, "cannot create a folder in '%s' to build the report in (%s)",
                      r->t->parent, strerror(errno));
        r->tmp[0] = '\0';
        return LHQ_EIO;
    }
    r->tmpname = strrchr(r->tmp, '/') + 1;
    r->tmpfd = open(r->tmp, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int sfd = -1;
    if (r->tmpfd < 0 || flock(r->tmpfd, LOCK_EX) != 0 ||
        (sfd = openat(r->tmpfd, REP_STAMP, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                      0600)) < 0) {
        lhq_error_set(err, LHQ_EIO, "cannot prepare '%s' (%s)", r->tmp, strerror(errno));
        if (r->tmpfd >= 0)
            close(r->tmpfd);
        r->tmpfd = -1;
        rmdir(r->tmp);
        r->tmp[0] = '\0';
        return LHQ_EIO;
    }
    close(sfd);
    return LHQ_OK;
}

lhq_status lhq_rep_make_tmp(lhq_rep_folder *r, lhq_error *err)
{
    int k = snprintf(r->tmp, sizeof r->tmp, "%s/.%s.tmp-XXXXXX", r->t->parent, r->t->name);
    if (k < 0 || (size_t)k >= sizeof r->tmp) { /* the target's parse left room: not reached */
        r->tmp[0] = '\0';
        return lhq_error_set(err, LHQ_EINVAL, "the path is longer than the limit of %d characters",
                             PATH_MAX - 1);
    }
    int pfd = open(r->t->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd < 0 || flock(pfd, LOCK_EX) != 0) {
        lhq_error_set(err, LHQ_EIO, "cannot lock the folder '%s' (%s)", r->t->parent,
                      strerror(errno));
        if (pfd >= 0)
            close(pfd);
        r->tmp[0] = '\0';
        return LHQ_EIO;
    }
    rep_sweep(r, pfd, r->t->parent);
    lhq_status st = rep_make_tmp_locked(r, err);
    close(pfd);
    return st;
}

FILE *lhq_rep_create(lhq_rep_folder *r, const char *name, const char *mode, int perm,
                     lhq_error *err)
{
    int fd = openat(r->tmpfd, name, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, perm);
    FILE *f = fd >= 0 ? fdopen(fd, mode) : NULL;
    if (!f) {
        lhq_error_set(err, LHQ_EIO, "cannot create '%s/%s' (%s)", r->tmp, name, strerror(errno));
        if (fd >= 0)
            close(fd);
    }
    return f;
}

lhq_status lhq_rep_record(lhq_rep_folder *r, const char *name, lhq_error *err)
{
    if (r->nfiles >= LHQ_REPORT_MAX_FILES)
        return lhq_error_set(err, LHQ_ERANGE, "more than %d files in one report",
                             LHQ_REPORT_MAX_FILES);
    if (!(r->files[r->nfiles] = strdup(name)))
        return lhq_error_set(err, LHQ_ENOMEM, "out of memory");
    r->nfiles++;
    return LHQ_OK;
}

lhq_status lhq_rep_close(lhq_rep_folder *r, FILE *f, const char *name, lhq_error *err)
{
    int bad = ferror(f), e = errno;
    if (!bad && fflush(f) != 0)
        bad = 1, e = errno;
    if (!bad && fsync(fileno(f)) != 0)
        bad = 1, e = errno;
    if (fclose(f) != 0 && !bad)
        bad = 1, e = errno;
    if (bad)
        return lhq_error_set(err, LHQ_EIO, "cannot write '%s/%s' (%s)", r->tmp, name,
                             strerror(e ? e : EIO));
    return LHQ_OK;
}

lhq_status lhq_rep_figure_ok(lhq_rep_folder *r, const char *name, lhq_error *err)
{
    struct stat st;
    int there = fstatat(r->tmpfd, name, &st, AT_SYMLINK_NOFOLLOW) == 0;
    if (!there || !S_ISREG(st.st_mode) || st.st_size == 0)
        return lhq_error_set(err, LHQ_EIO, "the figure '%s/%s' was not written (%s)", r->tmp,
                             name, !there ? strerror(errno)
                                   : !S_ISREG(st.st_mode) ? "not a regular file"
                                                          : "it is empty");
    return lhq_rep_record(r, name, err);
}

/* The marker, written last: the folder is complete. */
static lhq_status rep_write_marker(lhq_rep_folder *r, lhq_error *err)
{
    FILE *f = lhq_rep_create(r, REP_MARKER, "w", 0644, err);
    if (!f)
        return LHQ_EIO;
    fprintf(f, "%s\n", REP_MAGIC);
    for (int i = 0; i < r->nfiles; i++)
        fprintf(f, "%s\n", r->files[i]);
    return lhq_rep_close(r, f, REP_MARKER, err);
}

lhq_status lhq_rep_finish(lhq_rep_folder *r, lhq_error *err)
{
    if (rep_write_marker(r, err))
        return err ? err->code : LHQ_EIO;
    if (unlinkat(r->tmpfd, REP_STAMP, 0) != 0)
        return lhq_error_set(err, LHQ_EIO, "cannot remove '%s/%s' (%s)", r->tmp, REP_STAMP,
                             strerror(errno));
    mode_t um = umask(0);
    umask(um);
    /* mkdtemp made it 0700; a report is as readable as any folder the user makes */
    if (fchmod(r->tmpfd, 0777 & ~um) != 0 || fsync(r->tmpfd) != 0)
        return lhq_error_set(err, LHQ_EIO, "cannot finish '%s' (%s)", r->tmp, strerror(errno));
    return LHQ_OK;
}

static int rename_noreplace(int pfd, const char *from, const char *to)
{
#ifdef RENAME_NOREPLACE
    if (renameat2(pfd, from, pfd, to, RENAME_NOREPLACE) == 0)
        return 0;
    if (errno != EINVAL && errno != ENOSYS)
        return -1;
#endif
    /* under the lock of the parent: no other loadhq creates the name meanwhile */
    struct stat st;
    if (fstatat(pfd, to, &st, AT_SYMLINK_NOFOLLOW) == 0) {
        errno = EEXIST;
        return -1;
    }
    return renameat(pfd, from, pfd, to);
}

/* Move PARENT/NAME into a new PARENT/NAME.old-XXXXXX/ and the new report in
 * its place.  *aside gets the folder made. */
static lhq_status rep_move_aside(lhq_rep_folder *r, int pfd, char *aside, size_t n,
                                 lhq_error *err)
{
    const lhq_report_target *t = r->t;
    int k = snprintf(aside, n, "%s/%s.old-XXXXXX", t->parent, t->name);
    if (k < 0 || (size_t)k >= n || !mkdtemp(aside))
        return lhq_error_set(err, LHQ_EIO, "cannot create a folder in '%s' to move '%s' into (%s)",
                             t->parent, t->target,
                             k < 0 || (size_t)k >= n ? "path too long" : strerror(errno));
    int afd = open(aside, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (afd < 0 || renameat(pfd, t->name, afd, t->name) != 0) {
        lhq_error_set(err, LHQ_EIO, "cannot move '%s' into '%s' (%s)", t->target, aside,
                      strerror(errno));
        if (afd >= 0)
            close(afd);
        rmdir(aside);
        return LHQ_EIO;
    }
    if (rename_noreplace(pfd, r->tmpname, t->name) != 0) {
        int e = errno;
        renameat(afd, t->name, pfd, t->name); /* put the previous one back */
        close(afd);
        rmdir(aside);
        return lhq_error_set(err, LHQ_EIO, "cannot rename '%s' to '%s' (%s)", r->tmp, t->target,
                             strerror(e));
    }
    close(afd);
    return LHQ_OK;
}

static lhq_status refused(const lhq_rep_folder *r, const char *why, lhq_report_result *res,
                          lhq_error *err)
{
    res->target_error = res->refused = 1;
    snprintf(res->why, sizeof res->why, "%s", why);
    return lhq_error_set(err, LHQ_EINVAL, "'%s' %s; not replaced", r->t->target, why);
}

/* Put the finished private folder in place, under an exclusive lock of the
 * parent folder (concurrent runs: the last to finish wins, each report whole). */
static lhq_status rep_swap(lhq_rep_folder *r, int pfd, lhq_report_result *res, lhq_error *err)
{
    const lhq_report_target *t = r->t;
    char why[NAME_MAX + 64], aside[PATH_MAX], shown[PATH_MAX];
    int kind = rep_classify(pfd, t->name, why, sizeof why);
    if (kind == REP_NONE) {
        if (rename_noreplace(pfd, r->tmpname, t->name) == 0)
            return LHQ_OK;
        return lhq_error_set(err, LHQ_EIO, "cannot rename '%s' to '%s' (%s)", r->tmp, t->target,
                             strerror(errno));
    }
    if (kind == REP_OTHER && !r->force)
        return refused(r, why, res, err);
#ifdef RENAME_EXCHANGE
    if (kind == REP_OURS) {
        if (renameat2(pfd, r->tmpname, pfd, t->name, RENAME_EXCHANGE) == 0) {
            rep_drop_old(r, pfd, r->tmpname, r->tmp); /* the previous report is there now */
            return LHQ_OK;
        }
        if (errno != EINVAL && errno != ENOSYS)
            return lhq_error_set(err, LHQ_EIO, "cannot exchange '%s' and '%s' (%s)", r->tmp,
                                 t->target, strerror(errno));
    }
#endif
    if (rep_move_aside(r, pfd, aside, sizeof aside, err) != LHQ_OK)
        return LHQ_EIO;
    /* the new report is in place: nothing below may fail the run */
    int k = snprintf(shown, sizeof shown, "%s/%s", aside, t->name);
    if (k < 0 || (size_t)k >= sizeof shown)
        snprintf(shown, sizeof shown, "%s", aside);
    if (kind == REP_OTHER) {
        lhq_rep_note(r, "'%s' %s: moved it to '%s'", t->target, why, shown);
        return LHQ_OK;
    }
    int afd = open(aside, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (afd >= 0) {
        rep_drop_old(r, afd, t->name, shown);
        close(afd);
    }
    rmdir(aside);
    return LHQ_OK;
}

lhq_status lhq_rep_install(lhq_rep_folder *r, lhq_report_result *res, lhq_error *err)
{
    int pfd = open(r->t->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd < 0 || flock(pfd, LOCK_EX) != 0) {
        lhq_error_set(err, LHQ_EIO, "cannot lock the folder '%s' (%s)", r->t->parent,
                      strerror(errno));
        if (pfd >= 0)
            close(pfd);
        return LHQ_EIO;
    }
    lhq_status st = rep_swap(r, pfd, res, err);
    if (st == LHQ_OK) {
        r->tmp[0] = '\0'; /* nothing to discard any more */
        fsync(pfd);       /* the renames, durable */
    }
    close(pfd); /* and the lock released */
    return st;
}

lhq_status lhq_rep_target_ok(const lhq_rep_folder *r, lhq_report_result *res, lhq_error *err)
{
    int pfd = open(r->t->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd < 0) {
        res->target_error = 1;
        return lhq_error_set(err, LHQ_EIO, "cannot use the folder '%s' (%s)", r->t->parent,
                             strerror(errno));
    }
    char why[NAME_MAX + 64];
    int kind = rep_classify(pfd, r->t->name, why, sizeof why);
    close(pfd);
    if (kind == REP_OTHER && !r->force)
        return refused(r, why, res, err);
    return LHQ_OK;
}
