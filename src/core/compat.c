/* loadhq — compatibility profiles (see include/loadhq/compat.h). */
#include "loadhq/compat.h"
#include "loadhq/text.h"

#include <string.h>

static const struct {
    const char *name;
    lhq_compat bits;
} words[] = {
    {"none", LHQ_COMPAT_NONE},
    {"riemer1984", LHQ_COMPAT_RIEMER1984},
    {"riemer1984:lr", LHQ_COMPAT_LR_IN_NDA},
    {"riemer1984:round", LHQ_COMPAT_ROUND5},
    {"riemer1984:kinematics", LHQ_COMPAT_THETA_ALPHA},
    {"riemer1984:sensor", LHQ_COMPAT_SENSOR},
    {"riemer1984:partials", LHQ_COMPAT_PARTIALS},
};

lhq_status lhq_compat_parse(const char *name, lhq_compat *out, lhq_error *err)
{
    lhq_compat bits = 0;
    const char *p = name;
    if (!*p)
        return lhq_error_set(err, LHQ_EVALUE, "compat: empty profile name");
    while (*p) {
        size_t len = strcspn(p, ",");
        int found = 0;
        for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
            if (strlen(words[i].name) == len && strncmp(words[i].name, p, len) == 0) {
                bits |= words[i].bits;
                found = 1;
            }
        if (!found)
            return lhq_error_set(err, LHQ_EVALUE,
                                 "compat: unknown profile '%.*s' (known: none, riemer1984, "
                                 "riemer1984:lr, riemer1984:round, riemer1984:kinematics, "
                                 "riemer1984:sensor, riemer1984:partials)",
                                 (int)lhq_utf8_prefix(p, len, 40), p);
        p += len;
        if (*p == ',')
            p++;
    }
    *out = bits;
    return LHQ_OK;
}

const char *lhq_compat_name(lhq_compat c)
{
    /* every combination of the five elements, in bit order */
    static const char *const names[32] = {
        "none",
        "riemer1984:lr",
        "riemer1984:round",
        "riemer1984:lr,riemer1984:round",
        "riemer1984:kinematics",
        "riemer1984:lr,riemer1984:kinematics",
        "riemer1984:round,riemer1984:kinematics",
        "riemer1984:lr,riemer1984:round,riemer1984:kinematics",
        "riemer1984:sensor",
        "riemer1984:lr,riemer1984:sensor",
        "riemer1984:round,riemer1984:sensor",
        "riemer1984:lr,riemer1984:round,riemer1984:sensor",
        "riemer1984:kinematics,riemer1984:sensor",
        "riemer1984:lr,riemer1984:kinematics,riemer1984:sensor",
        "riemer1984:round,riemer1984:kinematics,riemer1984:sensor",
        "riemer1984:lr,riemer1984:round,riemer1984:kinematics,riemer1984:sensor",
        "riemer1984:partials",
        "riemer1984:lr,riemer1984:partials",
        "riemer1984:round,riemer1984:partials",
        "riemer1984:lr,riemer1984:round,riemer1984:partials",
        "riemer1984:kinematics,riemer1984:partials",
        "riemer1984:lr,riemer1984:kinematics,riemer1984:partials",
        "riemer1984:round,riemer1984:kinematics,riemer1984:partials",
        "riemer1984:lr,riemer1984:round,riemer1984:kinematics,riemer1984:partials",
        "riemer1984:sensor,riemer1984:partials",
        "riemer1984:lr,riemer1984:sensor,riemer1984:partials",
        "riemer1984:round,riemer1984:sensor,riemer1984:partials",
        "riemer1984:lr,riemer1984:round,riemer1984:sensor,riemer1984:partials",
        "riemer1984:kinematics,riemer1984:sensor,riemer1984:partials",
        "riemer1984:lr,riemer1984:kinematics,riemer1984:sensor,riemer1984:partials",
        "riemer1984:round,riemer1984:kinematics,riemer1984:sensor,riemer1984:partials",
        "riemer1984",
    };
    return names[c & 31u];
}
