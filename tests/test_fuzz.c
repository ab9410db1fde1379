/* Deterministic mutation fuzzing of the YAML reader: thousands of damaged
 * copies of data/a7d.yaml must each load or be refused with one line, and
 * whatever loads must trim, linearize and analyse or be refused likewise.
 * Run under ASan+UBSan in CI; a coverage-guided harness for libFuzzer is
 * tests/fuzz/fuzz_aircraft.c. */
#include "ref.h"

#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

static unsigned long long rng = 0x9E3779B97F4A7C15ull;

static unsigned rnd(unsigned n)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (unsigned)(rng % n);
}

static const char *const tokens[] = {":",     "\n",     "[",   "]",      "{",    "}",   "- ",
                                     ".nan",  "-.inf",  "&a ", "*a",     "!!str ", "'",  "\"",
                                     "1e999", "-0",     "  ",  "\t",     "#",    ",",   "~",
                                     "alpha_deg: [1]", "values: [1, 2]", "CL: 1", "0x10",
                                     "?", "|", ">", "%YAML 1.2\n---\n", "\xff\xfe", "null"};

static size_t mutate(char *buf, size_t len, size_t cap)
{
    int edits = 1 + (int)rnd(6);
    for (int k = 0; k < edits; k++) {
        unsigned op = rnd(5);
        size_t pos = len ? rnd((unsigned)len) : 0;
        if (op == 0 && len) { /* flip a byte */
            buf[pos] = (char)(rnd(256));
        } else if (op == 1 && len) { /* delete a run */
            size_t n = 1 + rnd(40);
            if (pos + n > len)
                n = len - pos;
            memmove(buf + pos, buf + pos + n, len - pos - n);
            len -= n;
        } else if (op == 2) { /* insert a token */
            const char *t = tokens[rnd(sizeof tokens / sizeof tokens[0])];
            size_t n = strlen(t);
            if (len + n < cap) {
                memmove(buf + pos + n, buf + pos, len - pos);
                memcpy(buf + pos, t, n);
                len += n;
            }
        } else if (op == 3 && len) { /* duplicate a run */
            size_t n = 1 + rnd(80);
            if (pos + n > len)
                n = len - pos;
            if (len + n < cap) {
                memmove(buf + pos + n, buf + pos, len - pos);
                len += n;
            }
        } else { /* truncate */
            len = pos;
        }
    }
    return len;
}

static void test_mutations(void **state)
{
    (void)state;
    FILE *f = fopen(LHQ_A7D, "rb");
    assert_non_null(f);
    static char orig[1 << 16];
    size_t olen = fread(orig, 1, sizeof orig, f);
    fclose(f);
    size_t cap = sizeof orig * 2;
    char *buf = malloc(cap);
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *pt = malloc(sizeof *pt);
    int accepted = 0, refused = 0;
    const int iterations = 4000;
    for (int i = 0; i < iterations; i++) {
        memcpy(buf, orig, olen);
        size_t len = mutate(buf, olen, cap);
        lhq_error e = {0};
        lhq_status st = lhq_aircraft_load_buffer(buf, len, "fuzz.yaml", ac, &e);
        if (st != LHQ_OK) {
            refused++;
            if (strncmp(e.msg, "fuzz.yaml", 9) != 0 || strchr(e.msg, '\n'))
                fail_msg("iteration %d: bad message '%s'", i, e.msg);
            continue;
        }
        accepted++;
        lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0 + rnd(5) * 0.5};
        int cfg = ac->fcs.present ? (int)rnd((unsigned)ac->fcs.nconfigs + 1) - 1 : LHQ_FCS_BASIC;
        st = lhq_point_run(ac, &s, (lhq_compat)rnd(16), cfg, pt, &e);
        if (st != LHQ_OK && (e.msg[0] == '\0' || strchr(e.msg, '\n')))
            fail_msg("iteration %d: analysis failed without a one-line message", i);
    }
    printf("  %d mutated files: %d accepted, %d refused with a message\n", iterations, accepted,
           refused);
    free(buf);
    free(ac);
    free(pt);
}

/* The same mutations of an input time history for `sim --input-csv`: each
 * copy is read or refused with one line naming the file; what is read is
 * finite at every sample. */
static void test_csv_mutations(void **state)
{
    (void)state;
    static const char orig[] = "# doublet\nt_s,delta_ep,delta_e\n0,5,1\n0.99,5,1\n1.0,-5,-1\n"
                               "1.99,-5,-1\n2.0,0,0\n";
    const size_t olen = sizeof orig - 1, cap = 4096;
    char *buf = malloc(cap);
    lhq_ss *ss = calloc(1, sizeof *ss);
    ss->nx = 1;
    ss->nu = 2;
    strcpy(ss->u[0].name, "delta_ep");
    strcpy(ss->u[0].unit, "lb");
    strcpy(ss->u[1].name, "delta_e");
    strcpy(ss->u[1].unit, "rad");
    char path[] = "/tmp/loadhq-fuzz-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    enum { NS = 50 };
    double tab[(NS + 1) * 2];
    int accepted = 0, refused = 0;
    for (int i = 0; i < 2000; i++) {
        memcpy(buf, orig, olen);
        size_t len = mutate(buf, olen, cap);
        FILE *f = fopen(path, "wb");
        assert_non_null(f);
        fwrite(buf, 1, len, f);
        fclose(f);
        lhq_error e = {0};
        if (lhq_input_csv(path, ss, 0.05, NS, tab, &e) != LHQ_OK) {
            refused++;
            if (strncmp(e.msg, path, strlen(path)) != 0 || strchr(e.msg, '\n'))
                fail_msg("csv iteration %d: bad message '%s'", i, e.msg);
            continue;
        }
        accepted++;
        for (int k = 0; k < (NS + 1) * 2; k++)
            if (!isfinite(tab[k]))
                fail_msg("csv iteration %d: non-finite sample", i);
    }
    remove(path);
    printf("  %d mutated CSV files: %d accepted, %d refused with a message\n", 2000, accepted,
           refused);
    free(buf);
    free(ss);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_mutations),
                                       cmocka_unit_test(test_csv_mutations)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
