/* loadhq CLI — where the shipped data packages are.
 *
 * No path is compiled in, so that a build tree or an installed tree works
 * wherever it is put: the folder is found from the running program
 * (/proc/self/exe), as PREFIX/bin/../share/loadhq/data when installed, or as
 * BUILD/data when run from a build tree (CMake links BUILD/data to the
 * source tree's data/).  LOADHQ_DATA_DIR overrides both.
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "datadir.h"
#include "cli.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

static int is_file(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

const char *cli_data_file(const char *verb, const char *name)
{
    /* A few results can be held at once (a verb may default both an
     * aircraft and a flight-test file); each call takes the next slot. */
    static char slot[4][LHQ_PATH_MAX];
    static unsigned next;
    char *out = slot[next++ % 4];
    const char *env = getenv("LOADHQ_DATA_DIR");
    if (env && *env) {
        if (!is_dir(env)) {
            cli_error(verb, "LOADHQ_DATA_DIR: '%s' is not a folder", env);
            exit(CLI_EDATA);
        }
        if (snprintf(out, LHQ_PATH_MAX, "%s/%s", env, name) >= LHQ_PATH_MAX) {
            cli_error(verb, "LOADHQ_DATA_DIR: the path is longer than %d bytes", LHQ_PATH_MAX - 1);
            exit(CLI_EDATA);
        }
        return out;
    }
    char exe[LHQ_PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    exe[n > 0 ? n : 0] = '\0';
    char *slash = strrchr(exe, '/');
    if (!slash) {
        cli_error(verb, "cannot find the data folder (/proc/self/exe names no program); set LOADHQ_DATA_DIR");
        exit(CLI_EDATA);
    }
    *slash = '\0';
    static const char *const where[] = {"../share/loadhq/data", "data"};
    for (size_t i = 0; i < sizeof where / sizeof where[0]; i++) {
        char cand[LHQ_PATH_MAX];
        if (snprintf(cand, sizeof cand, "%s/%s/%s", exe, where[i], name) < (int)sizeof cand
            && is_file(cand) && realpath(cand, out))
            return out;
    }
    cli_error(verb, "cannot find %s in %s/../share/loadhq/data or %s/data; set LOADHQ_DATA_DIR",
              name, exe, exe);
    exit(CLI_EDATA);
}
