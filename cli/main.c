/* loadhq — command-line entry point: dispatch to the verbs. */
#include "cli.h"

#include <errno.h>
#include <string.h>

static void usage(FILE *fp)
{
    fputs("usage: loadhq <verb> FILE [options]\n"
          "\n"
          "Stability and control of aircraft in steady level turns (loaded flight).\n"
          "\n"
          "verbs:\n"
          "  report     the whole analysis as report/index.html (default: the A-7D)\n"
          "  trim       steady level turn trim (Tables 2-2, 2-4)\n"
          "  linearize  coupled 8-state body-axis A and B (Tables 2-6..2-8)\n"
          "  modes      eigenvalues and named modes (Table 3-1)\n"
          "  eigvec     mode eigenvectors (Tables 3-2..3-6)\n"
          "  tf         poles, zeros and gains of a transfer function\n"
          "  hqparams   n/alpha, CAP, |phi/beta|, omega_phi/omega_d for MIL-F-8785C\n"
          "  hq         MIL-F-8785C levels of the modes\n"
          "  flighttest predictions beside flight-test measurements (Tables 4-2, 4-3)\n"
          "  sim        linear time response (exact ZOH), the seed's excitation presets\n"
          "  bode       frequency response, table, CSV or figure (seed Figures F1-F46)\n"
          "  gains      static pilot-input-to-surface gains of the flight control system\n"
          "  nltrim     steady level turn of the non-linear 6-DOF model\n"
          "  nllinearize  A and B of the non-linear model by central differences\n"
          "  nlsim      non-linear time response (step rolls, doublets) beside the linear\n"
          "\n"
          "A trim beyond the data (outside the derivative tables, above CL_max, beyond\n"
          "surface_limits) is flagged by trim and nltrim and refused by the verbs that\n"
          "analyse it unless --allow-extrapolation (docs/data-format.md).\n"
          "\n"
          "loadhq <verb> --help shows the options of a verb; loadhq --version the version.\n"
          "Example: loadhq modes data/a7d.yaml --n 1,2,3\n",
          fp);
}

static int dispatch(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return CLI_EUSAGE;
    }
    const char *verb = argv[1];
    if (strcmp(verb, "-h") == 0 || strcmp(verb, "--help") == 0 || strcmp(verb, "help") == 0) {
        usage(stdout);
        return CLI_OK;
    }
    if (strcmp(verb, "--version") == 0) {
        printf("loadhq %s\n", LOADHQ_VERSION);
        return CLI_OK;
    }
    if (strcmp(verb, "trim") == 0)
        return cmd_trim(argc, argv);
    if (strcmp(verb, "linearize") == 0)
        return cmd_linearize(argc, argv);
    if (strcmp(verb, "modes") == 0)
        return cmd_modes(argc, argv);
    if (strcmp(verb, "report") == 0)
        return cmd_report(argc, argv);
    if (strcmp(verb, "flighttest") == 0)
        return cmd_flighttest(argc, argv);
    if (strcmp(verb, "hq") == 0)
        return cmd_hq(argc, argv);
    if (strcmp(verb, "sim") == 0)
        return cmd_sim(argc, argv);
    if (strcmp(verb, "hqparams") == 0)
        return cmd_hqparams(argc, argv);
    if (strcmp(verb, "bode") == 0)
        return cmd_bode(argc, argv);
    if (strcmp(verb, "tf") == 0)
        return cmd_tf(argc, argv);
    if (strcmp(verb, "eigvec") == 0)
        return cmd_eigvec(argc, argv);
    if (strcmp(verb, "gains") == 0)
        return cmd_gains(argc, argv);
    if (strcmp(verb, "nltrim") == 0)
        return cmd_nltrim(argc, argv);
    if (strcmp(verb, "nllinearize") == 0)
        return cmd_nllinearize(argc, argv);
    if (strcmp(verb, "nlsim") == 0)
        return cmd_nlsim(argc, argv);
    fprintf(stderr, "loadhq: unknown verb '%s'\n", verb);
    usage(stderr);
    return CLI_EUSAGE;
}

/* Output that could not be written is an error (a full disk, a quota, an I/O
 * error): stdio reports it only through the stream's error flag and at the
 * final flush and close, so both are checked before the status is final. */
static int close_stdout(int rc)
{
    errno = 0;
    int bad = fflush(stdout) != 0 || ferror(stdout);
    int e = errno;
    if (fclose(stdout) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (!bad)
        return rc;
    fprintf(stderr, "loadhq: <standard output>: write error: %s\n", strerror(e ? e : EIO));
    return rc == CLI_OK ? CLI_EDATA : rc;
}

int main(int argc, char **argv)
{
    lhq_nl_init(); /* once, before anything else: docs/threads.md */
    return close_stdout(dispatch(argc, argv));
}
