/* loadhq — opening input files (see file_io.h).  A FIFO given as a data file
 * would block for ever and a directory would read as an error, so anything
 * that is not a regular file is refused up front: the file is opened
 * without blocking and checked with fstat (no race between a stat and the
 * open). */
#define _POSIX_C_SOURCE 200809L
#include "io/file_io.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *kind_of(mode_t m)
{
    return S_ISDIR(m) ? "a directory" : S_ISFIFO(m) ? "a FIFO" : S_ISCHR(m) ? "a character device"
           : S_ISBLK(m) ? "a block device" : S_ISSOCK(m) ? "a socket" : "not a file";
}

lhq_status lhq_open_regular(const char *path, FILE **out, lhq_error *err)
{
    *out = NULL;
    char eb[LHQ_STRERROR_BUF];
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return lhq_error_set(err, LHQ_EIO, "%s: cannot open the file: %s", path,
                             lhq_strerror(errno, eb, sizeof eb));
    struct stat sb;
    if (fstat(fd, &sb) != 0) {
        int e = errno;
        close(fd);
        return lhq_error_set(err, LHQ_EIO, "%s: cannot open the file: %s", path,
                             lhq_strerror(e, eb, sizeof eb));
    }
    if (!S_ISREG(sb.st_mode)) {
        close(fd);
        return lhq_error_set(err, LHQ_EIO, "%s: not a regular file (%s); give a data file",
                             path, kind_of(sb.st_mode));
    }
    /* back to blocking reads for the regular file */
    int fl = fcntl(fd, F_GETFL);
    if (fl >= 0)
        (void)fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        int e = errno;
        close(fd);
        return lhq_error_set(err, LHQ_EIO, "%s: cannot open the file: %s", path,
                             lhq_strerror(e, eb, sizeof eb));
    }
    *out = f;
    return LHQ_OK;
}

lhq_status lhq_read_regular(const char *path, size_t max, char **out, size_t *outlen,
                            lhq_error *err)
{
    *out = NULL;
    *outlen = 0;
    FILE *f;
    lhq_status st = lhq_open_regular(path, &f, err);
    if (st)
        return st;
    size_t cap = 1 << 16, len = 0;
    char *buf = malloc(cap);
    if (!buf) {
        fclose(f);
        return lhq_error_set(err, LHQ_ENOMEM, "%s: out of memory", path);
    }
    for (;;) {
        if (len == cap) {
            if (cap > max) { /* read max + 1 bytes at most: one more than allowed */
                free(buf);
                fclose(f);
                return lhq_error_set(err, LHQ_EIO, "%s: larger than the limit of %zu bytes "
                                     "(%zu MiB, LHQ_FILE_BYTES_MAX)", path, max, max >> 20);
            }
            size_t ncap = cap * 2 > max + 1 ? max + 1 : cap * 2;
            char *nb = realloc(buf, ncap);
            if (!nb) {
                free(buf);
                fclose(f);
                return lhq_error_set(err, LHQ_ENOMEM, "%s: out of memory", path);
            }
            buf = nb;
            cap = ncap;
        }
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0)
            break;
    }
    if (len > max) {
        free(buf);
        fclose(f);
        return lhq_error_set(err, LHQ_EIO, "%s: larger than the limit of %zu bytes (%zu MiB, "
                             "LHQ_FILE_BYTES_MAX)", path, max, max >> 20);
    }
    int bad = ferror(f);
    int e = errno;
    fclose(f);
    if (bad) {
        free(buf);
        char eb[LHQ_STRERROR_BUF];
        return lhq_error_set(err, LHQ_EIO, "%s: read error: %s", path,
                             lhq_strerror(e, eb, sizeof eb));
    }
    *out = buf;
    *outlen = len;
    return LHQ_OK;
}
