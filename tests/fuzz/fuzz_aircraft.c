/* libFuzzer harness for the data-package reader and the analysis behind it.
 *
 *   CC=clang cmake -S . -B build-fuzz -DLOADHQ_FUZZ=ON -DLOADHQ_TESTS=OFF
 *   cmake --build build-fuzz --target fuzz_aircraft
 *   build-fuzz/fuzz_aircraft -max_total_time=60 tests/fuzz/corpus
 *
 * Any input must either be refused with a one-line message naming the
 * input, or load, trim, linearize and analyse (or be refused likewise). */
#include "loadhq/loadhq.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static lhq_aircraft ac;
    static lhq_point pt;
    lhq_error e;
    if (lhq_aircraft_load_buffer((const char *)data, size, "fuzz", &ac, &e) != LHQ_OK) {
        if (strncmp(e.msg, "fuzz", 4) != 0 || strchr(e.msg, '\n'))
            abort();
        return 0;
    }
    for (int k = 0; k < 3; k++) {
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0 + k};
        int cfg = ac.fcs.present ? k % (ac.fcs.nconfigs + 1) - 1 : LHQ_FCS_BASIC;
        if (lhq_point_run(&ac, &s, (lhq_compat)(k * 5), cfg, &pt, &e) != LHQ_OK &&
            (e.msg[0] == '\0' || strchr(e.msg, '\n')))
            abort();
    }
    return 0;
}
