/* loadhq — compatibility profiles (see include/loadhq/compat.h). */
#include "loadhq/compat.h"

#include <string.h>

lhq_status lhq_compat_parse(const char *name, lhq_compat *out, lhq_error *err)
{
    if (strcmp(name, "none") == 0) {
        *out = LHQ_COMPAT_NONE;
        return LHQ_OK;
    }
    if (strcmp(name, "riemer1984") == 0) {
        *out = LHQ_COMPAT_RIEMER1984;
        return LHQ_OK;
    }
    return lhq_error_set(err, LHQ_EVALUE,
                         "compat: unknown profile '%s' (known: none, riemer1984)", name);
}

const char *lhq_compat_name(lhq_compat c)
{
    return c == LHQ_COMPAT_RIEMER1984 ? "riemer1984" : "none";
}
