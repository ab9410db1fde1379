/* loadhq — internal: opening input files (not part of the public API). */
#ifndef LOADHQ_FILEIO_H
#define LOADHQ_FILEIO_H

#include <stddef.h>
#include <stdio.h>
#include "loadhq/error.h"

/* Open path for reading when it is a regular file.  A FIFO, a directory or
 * a device is refused without blocking ("path: not a regular file (a
 * FIFO)"); a failed open carries strerror ("path: cannot open the file:
 * No such file or directory"). */
lhq_status lhq_open_regular(const char *path, FILE **out, lhq_error *err);

/* Read a regular file whole (at most max bytes, else refused naming the
 * limit) into a malloc'd buffer the caller frees. */
lhq_status lhq_read_regular(const char *path, size_t max, char **buf, size_t *len,
                            lhq_error *err);


#endif
