/* The seed's figure list (data/riemer1984-figures.yaml, lhq_figure_list_load):
 * its 46 cases against the Appendix F captions as docs/figures.md tabulates
 * them (an independent transcription: pairs of figures, odd mechanical, even
 * full augmentation), and the reader's refusals. */
#include "ref.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* docs/figures.md, "The seed's Figures F1-F46": first figure of each pair,
 * load factor, output, pilot input */
static const struct {
    int first;
    double n;
    const char *out, *in;
} captions[] = {
    {1, 1, "alpha", "delta_ep"},  {3, 2, "alpha", "delta_ep"},  {5, 3, "alpha", "delta_ep"},
    {7, 1, "phi", "delta_rp"},    {11, 2, "phi", "delta_rp"},   {15, 3, "phi", "delta_rp"},
    {9, 1, "beta", "delta_rp"},   {13, 2, "beta", "delta_rp"},  {17, 3, "beta", "delta_rp"},
    {19, 1, "p", "delta_ap"},     {23, 2, "p", "delta_ap"},     {27, 3, "p", "delta_ap"},
    {21, 1, "beta", "delta_ap"},  {25, 2, "beta", "delta_ap"},  {29, 3, "beta", "delta_ap"},
    {31, 3, "alpha", "delta_ap"}, {33, 3, "alpha", "delta_rp"}, {35, 3, "q", "delta_ap"},
    {37, 3, "q", "delta_rp"},     {39, 3, "beta", "delta_ep"},  {41, 3, "p", "delta_ep"},
    {43, 3, "r", "delta_ep"},     {45, 3, "phi", "delta_ep"},
};

static char *data_path(const char *name)
{
    static char buf[LHQ_PATH_MAX];
    const char *a7d = LHQ_A7D;
    const char *slash = strrchr(a7d, '/');
    snprintf(buf, sizeof buf, "%.*s/%s", (int)(slash - a7d), a7d, name);
    return buf;
}

static void test_seed_figures(void **state)
{
    (void)state;
    lhq_figure_list *fl = malloc(sizeof *fl);
    lhq_error e;
    assert_non_null(fl);
    assert_int_equal(lhq_figure_list_load(data_path("riemer1984-figures.yaml"), fl, &e), LHQ_OK);
    assert_int_equal(fl->nfig, 46);
    assert_string_equal(fl->aircraft, LHQ_A7D); /* resolved against the list's folder */
    assert_true(fl->has_compat);
    assert_int_equal(fl->compat, LHQ_COMPAT_RIEMER1984);
    for (size_t k = 0; k < sizeof captions / sizeof captions[0]; k++)
        for (int pair = 0; pair < 2; pair++) {
            char id[8];
            snprintf(id, sizeof id, "F%d", captions[k].first + pair);
            const lhq_figure_case *f = lhq_figure_find(fl, id);
            if (!f)
                fail_msg("%s is not in the list", id);
            check_close(id, f->n, captions[k].n, 0.0);
            assert_string_equal(f->out, captions[k].out);
            assert_string_equal(f->in, captions[k].in);
            assert_string_equal(f->fcs, pair ? "full" : "mechanical");
        }
    assert_null(lhq_figure_find(fl, "F47"));
    free(fl);
}

/* a list written to a temporary file must be refused with `want` in the message */
static void refused(const char *text, const char *want)
{
    char path[] = "/tmp/lhq-figures-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    assert_int_equal(write(fd, text, strlen(text)), (ssize_t)strlen(text));
    close(fd);
    lhq_figure_list *fl = malloc(sizeof *fl);
    lhq_error e;
    assert_non_null(fl);
    assert_int_not_equal(lhq_figure_list_load(path, fl, &e), LHQ_OK);
    unlink(path);
    free(fl);
    if (!strstr(e.msg, want) || !strstr(e.msg, "/tmp/lhq-figures-"))
        fail_msg("got '%s', want '%s' and the file name", e.msg, want);
}

#define HEAD "name: t\naircraft: x.yaml\n"
static void test_refusals(void **state)
{
    (void)state;
    refused(HEAD "figures:\n  - {id: F1, n: 1, fcs: basic, out: p, in: delta_a}\n"
                 "  - {id: F1, n: 2, fcs: basic, out: p, in: delta_a}\n",
            "figures[1].id: 'F1' is given twice");
    refused(HEAD "figures:\n  - {id: F1, n: 0.5, fcs: basic, out: p, in: delta_a}\n",
            "figures[0].n: a load factor >= 1 is required (got 0.5)");
    refused(HEAD "figures:\n  - {id: F1, n: 1, fcs: basic, out: p}\n", "figures[0].in");
    refused(HEAD "figures:\n  - {id: F1, n: 1, fcs: basic, out: p, in: d, on: x}\n",
            "figures[0].on: unknown field");
    refused(HEAD "figures: F1\n", "figures: expected a list (got 'F1')");
    refused(HEAD "compat: riemer\nfigures: []\n", "compat: ");
    refused("name: t\nfigures: []\n", "aircraft");
    char *big = malloc(64 * (LHQ_FIGURES_MAX + 1) + 64);
    assert_non_null(big);
    int n = sprintf(big, HEAD "figures:\n");
    for (int i = 0; i <= LHQ_FIGURES_MAX; i++)
        n += sprintf(big + n, "  - {id: F%d, n: 1, fcs: basic, out: p, in: delta_a}\n", i);
    refused(big, "(LHQ_FIGURES_MAX)");
    free(big);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_seed_figures),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
