/* loadhq report — the report as one self-contained HTML file
 * (lhq_report_opts.single_file, `loadhq report --single-file FILE`,
 * docs/report.md "One file").
 *
 * The page and its figures are built in the private folder of the folder form
 * (report_folder.c: beside the target, locked, stamped, swept when a killed run
 * left it); the page is then copied into a new file beside FILE with every
 * figure it links replaced by a data: URI of the figure's text, and that file
 * is renamed over FILE.  A figure stays a document of its own inside an <img>
 * (never pasted as <svg>): cairo names the glyphs of every SVG glyph0-1, ...,
 * and in one document the names of two figures would collide.  The private
 * folder is removed whether the run succeeds or fails (a run killed by a
 * signal leaves it to the next run's sweep). */
#define _GNU_SOURCE
#include "report/report_page.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static lhq_status single_refused(const lhq_rep_folder *r, const char *why,
                                 lhq_report_result *res, lhq_error *err)
{
    res->target_error = res->refused = 1;
    snprintf(res->why, sizeof res->why, "%s", why);
    return lhq_error_set(err, LHQ_EINVAL, "'%s' %s; not replaced", r->t->target, why);
}

/* What is at PARENT/NAME: nothing or a regular file (replaced), else refused
 * (why). */
static lhq_status single_check(const lhq_rep_folder *r, int pfd, lhq_report_result *res,
                               lhq_error *err)
{
    struct stat st;
    if (fstatat(pfd, r->t->name, &st, AT_SYMLINK_NOFOLLOW) != 0) {
        if (errno == ENOENT)
            return LHQ_OK;
        char why[128];
        snprintf(why, sizeof why, "cannot be examined (%s)", strerror(errno));
        return single_refused(r, why, res, err);
    }
    if (S_ISLNK(st.st_mode))
        return single_refused(r, "is a symbolic link", res, err);
    if (S_ISDIR(st.st_mode))
        return single_refused(r, "is a folder", res, err);
    if (!S_ISREG(st.st_mode))
        return single_refused(r, "is not a regular file", res, err);
    return LHQ_OK;
}

lhq_status lhq_rep_single_target_ok(const lhq_rep_folder *r, lhq_report_result *res,
                                    lhq_error *err)
{
    int pfd = open(r->t->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd < 0) {
        res->target_error = 1;
        return lhq_error_set(err, LHQ_EIO, "cannot use the folder '%s' (%s)", r->t->parent,
                             strerror(errno));
    }
    lhq_status st = single_check(r, pfd, res, err);
    close(pfd);
    return st;
}

/* The whole of the regular file `name` in the folder dfd (NUL-terminated), or
 * NULL with errno set. */
static char *slurp_at(int dfd, const char *name, size_t *len)
{
    int fd = openat(dfd, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    struct stat st;
    if (fd < 0)
        return NULL;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        int e = errno;
        if (e == 0 || fstat(fd, &st) == 0)
            e = EINVAL; /* not a regular file */
        close(fd);
        errno = e;
        return NULL;
    }
    char *b = malloc((size_t)st.st_size + 1);
    size_t got = 0;
    while (b && got < (size_t)st.st_size) {
        ssize_t k = read(fd, b + got, (size_t)st.st_size - got);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0) {
            int e = k < 0 ? errno : EIO;
            free(b);
            b = NULL;
            errno = e;
            break;
        }
        got += (size_t)k;
    }
    close(fd);
    if (b) {
        b[got] = '\0';
        *len = got;
    }
    return b;
}

/* Whether `name` (n bytes) is one of the figures this run wrote. */
static int is_figure(const lhq_rep_folder *r, const char *name, size_t n)
{
    if (n < 5 || memcmp(name + n - 4, ".svg", 4) != 0)
        return 0;
    for (int i = 0; i < r->nfiles; i++)
        if (strlen(r->files[i]) == n && memcmp(r->files[i], name, n) == 0)
            return 1;
    return 0;
}

/* The SVG text as the body of a data: URI inside a double-quoted HTML attribute:
 * '#' (it would start the fragment), '%' (an escape) and '?' percent-encoded;
 * '"' written as ' when the text has none (XML allows either quote), else as
 * &quot;; '&' as &amp; (HTML); a line end as a space (the URL parser drops
 * tabs and line ends, XML takes any white space between attributes and tags
 * as one); other control bytes and bytes beyond ASCII percent-encoded. */
static void put_svg_uri(FILE *f, const char *s, size_t n)
{
    int swap = memchr(s, '\'', n) == NULL;
    static const char hex[] = "0123456789ABCDEF";
    fputs("data:image/svg+xml,", f);
    size_t i = 0;
    /* the XML declaration says what a data: URI of image/svg+xml is already */
    if (n > 5 && memcmp(s, "<?xml", 5) == 0) {
        const char *e = strstr(s, "?>");
        if (e)
            i = (size_t)(e + 2 - s);
    }
    for (; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        /* only a browser reads the page: SVG 2's href for xlink:href (SVG 2, 16.1.3:
         * "xlink:href is deprecated"; every current browser takes href), a sixth of
         * every glyph drawn */
        if (c == ' ' && i + 12 < n && memcmp(s + i + 1, "xlink:href=", 11) == 0) {
            fputs(" href=", f);
            i += 11;
            continue;
        }
        if (c == '"')
            fputs(swap ? "'" : "&quot;", f);
        else if (c == '&')
            fputs("&amp;", f);
        else if (c == '\n' || c == '\r' || c == '\t')
            putc(' ', f);
        else if (c == '#' || c == '%' || c == '?' || c == '\'' || c < 0x20 || c >= 0x7f) {
            putc('%', f);
            putc(hex[c >> 4], f);
            putc(hex[c & 15], f);
        } else
            putc(c, f);
    }
}

/* The page s[0..n) with every src="F.svg" / href="F.svg" of a figure of this
 * run inlined. */
static lhq_status put_page(lhq_rep_folder *r, FILE *f, const char *s, size_t n, lhq_error *err)
{
    size_t i = 0;
    while (i < n) {
        const char *hit = NULL;
        size_t at = 0, al = 0;
        for (size_t k = i; k + 5 < n; k++) {
            if (memcmp(s + k, "src=\"", 5) == 0)
                al = 5;
            else if (k + 6 < n && memcmp(s + k, "href=\"", 6) == 0)
                al = 6;
            else
                continue;
            if (k > 0 && s[k - 1] != ' ' && s[k - 1] != '\n' && s[k - 1] != '\t') {
                al = 0;
                continue;
            }
            hit = s + k;
            at = k;
            break;
        }
        if (!hit) {
            fwrite(s + i, 1, n - i, f);
            break;
        }
        const char *v = s + at + al, *q = memchr(v, '"', n - (at + al));
        size_t vl = q ? (size_t)(q - v) : 0;
        fwrite(s + i, 1, at + al - i, f);
        i = at + al;
        if (!q || !is_figure(r, v, vl))
            continue;
        char name[LHQ_REPORT_NAME_MAX + 1];
        if (vl > LHQ_REPORT_NAME_MAX)
            continue;
        memcpy(name, v, vl);
        name[vl] = '\0';
        size_t len = 0;
        char *svg = slurp_at(r->tmpfd, name, &len);
        if (!svg)
            return lhq_error_set(err, LHQ_EIO, "cannot read '%s/%s' (%s)", r->tmp, name,
                                 strerror(errno));
        put_svg_uri(f, svg, len);
        free(svg);
        i += vl;
    }
    return LHQ_OK;
}

/* A new file PARENT/.NAME.loadhq-XXXXXX beside the target, O_EXCL|O_NOFOLLOW (never an
 * existing file, never through a link), mode 0666 less the umask like any file
 * the user makes; its name in tmp. */
static int create_beside(int pfd, const char *name, char *tmp, size_t n)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    unsigned long x = (unsigned long)ts.tv_nsec ^ ((unsigned long)getpid() << 16) ^
                      (unsigned long)(uintptr_t)tmp;
    static const char al[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    for (int attempt = 0; attempt < 100; attempt++) {
        char suf[7];
        for (int i = 0; i < 6; i++) {
            x = x * 6364136223846793005UL + 1442695040888963407UL;
            suf[i] = al[(x >> 33) % (sizeof al - 1)];
        }
        suf[6] = '\0';
        int k = snprintf(tmp, n, ".%s.loadhq-%s", name, suf);
        if (k < 0 || (size_t)k >= n) {
            errno = ENAMETOOLONG;
            return -1;
        }
        int fd = openat(pfd, tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0 || errno != EEXIST)
            return fd;
    }
    errno = EEXIST;
    return -1;
}

/* The temporary pages PARENT/.NAME.loadhq-XXXXXX of killed runs: a regular file
 * whose writer holds no lock on it (a running writer locks its page from the
 * moment it makes it, under the parent's lock, as this runs).  Removed, and
 * the user told. */
static void sweep_pages(const lhq_rep_folder *r, int pfd)
{
    const char *name = r->t->name;
    size_t nl = strlen(name);
    int dfd = dup(pfd);
    DIR *d = dfd >= 0 ? fdopendir(dfd) : NULL;
    if (!d) {
        if (dfd >= 0)
            close(dfd);
        return;
    }
    for (struct dirent *e; (e = readdir(d));) {
        const char *s = e->d_name;
        if (s[0] != '.' || strlen(s) != nl + 15 || memcmp(s + 1, name, nl) != 0 ||
            memcmp(s + nl + 1, ".loadhq-", 8) != 0)
            continue;
        int fd = openat(pfd, s, O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
        struct stat st;
        if (fd < 0)
            continue;
        if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && flock(fd, LOCK_EX | LOCK_NB) == 0 &&
            unlinkat(pfd, s, 0) == 0)
            lhq_rep_note(r, "removed '%s/%s', left by an interrupted run", r->t->parent, s);
        close(fd);
    }
    closedir(d);
}

lhq_status lhq_rep_single_install(lhq_rep_folder *r, lhq_report_result *res, lhq_error *err)
{
    const lhq_report_target *t = r->t;
    size_t len = 0;
    char *page = slurp_at(r->tmpfd, "index.html", &len);
    if (!page)
        return lhq_error_set(err, LHQ_EIO, "cannot read '%s/index.html' (%s)", r->tmp,
                             strerror(errno));
    int pfd = open(t->parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (pfd < 0) {
        free(page);
        res->target_error = 1;
        return lhq_error_set(err, LHQ_EIO, "cannot use the folder '%s' (%s)", t->parent,
                             strerror(errno));
    }
    char tmp[LHQ_REPORT_NAME_MAX + 1];
    /* under the parent's lock: the pages a killed run left swept, ours made and
     * locked (so no other run's sweep takes it) */
    int fd = -1, lockfd = -1;
    if (flock(pfd, LOCK_EX) == 0) {
        sweep_pages(r, pfd);
        fd = create_beside(pfd, t->name, tmp, sizeof tmp);
        if (fd >= 0 && ((lockfd = dup(fd)) < 0 || flock(lockfd, LOCK_EX) != 0)) {
            int e = errno;
            close(fd);
            unlinkat(pfd, tmp, 0);
            fd = -1;
            errno = e;
        }
        int e = errno;
        flock(pfd, LOCK_UN);
        errno = e;
    }
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    lhq_status st = LHQ_OK;
    if (!f) {
        st = lhq_error_set(err, LHQ_EIO, "cannot create a file in '%s' to write '%s' in (%s)",
                           t->parent, t->target, strerror(errno));
        res->target_error = 1;
        if (fd >= 0) {
            close(fd);
            unlinkat(pfd, tmp, 0);
        }
        if (lockfd >= 0)
            close(lockfd);
        close(pfd);
        free(page);
        return st;
    }
    st = put_page(r, f, page, len, err);
    free(page);
    /* every write checked: the stream's error, the flush, the sync, the close */
    int e = 0;
    if (!st && ferror(f))
        e = errno ? errno : EIO;
    if (!st && !e && fflush(f) != 0)
        e = errno;
    if (!st && !e && fsync(fileno(f)) != 0)
        e = errno;
    if (fclose(f) != 0 && !st && !e)
        e = errno;
    if (!st && e) {
        res->target_error = 1;
        st = lhq_error_set(err, LHQ_EIO, "cannot write '%s' (%s)", t->target, strerror(e));
    }
    /* under the parent's lock, as the folder form: what is at FILE is checked
     * again just before the rename (a link planted meanwhile is refused, not
     * replaced); of two runs, the last rename wins and FILE is one whole page */
    if (!st && flock(pfd, LOCK_EX) != 0)
        st = lhq_error_set(err, LHQ_EIO, "cannot lock the folder '%s' (%s)", t->parent,
                           strerror(errno));
    if (!st)
        st = single_check(r, pfd, res, err);
    if (!st && renameat(pfd, tmp, pfd, t->name) != 0) {
        res->target_error = 1;
        st = lhq_error_set(err, LHQ_EIO, "cannot rename '%s/%s' to '%s' (%s)", t->parent, tmp,
                           t->target, strerror(errno));
    }
    if (st)
        unlinkat(pfd, tmp, 0);
    else
        fsync(pfd); /* the rename, durable */
    close(lockfd);
    close(pfd);
    if (!st)
        snprintf(res->index, sizeof res->index, "%s", t->target);
    return st;
}
