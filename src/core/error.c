/* loadhq — error reporting (see include/loadhq/error.h). */
#include "loadhq/error.h"
#include "loadhq/text.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *lhq_status_name(lhq_status code)
{
    switch (code) {
    case LHQ_OK: return "ok";
    case LHQ_EIO: return "io";
    case LHQ_EPARSE: return "parse";
    case LHQ_EMISSING: return "missing-field";
    case LHQ_ETYPE: return "wrong-type";
    case LHQ_EVALUE: return "bad-value";
    case LHQ_ERANGE: return "out-of-range";
    case LHQ_ESINGULAR: return "singular";
    case LHQ_ENOCONV: return "no-convergence";
    case LHQ_EINVAL: return "invalid-argument";
    case LHQ_ENOMEM: return "out-of-memory";
    case LHQ_ELAPACK: return "lapack";
    }
    return "unknown";
}

lhq_status lhq_error_set(lhq_error *err, lhq_status code, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        int n = vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        if (n >= (int)sizeof err->msg) /* cut: never inside a character */
            lhq_utf8_clip(err->msg);
        err->code = code;
        /* one line, always: fold any newline a caller let through */
        for (char *c = err->msg; *c; c++)
            if (*c == '\n' || *c == '\r')
                *c = ' ';
    }
    return code;
}

void lhq_error_clear(lhq_error *err)
{
    if (err) {
        err->code = LHQ_OK;
        err->msg[0] = '\0';
    }
}

const char *lhq_strerror(int e, char *buf, size_t n)
{
    /* the XSI strerror_r (no _GNU_SOURCE here): it fills buf, also with
     * "Unknown error N" for a value it does not know */
    snprintf(buf, n, "Unknown error %d", e);
    (void)strerror_r(e, buf, n);
    buf[n - 1] = '\0';
    return buf;
}
