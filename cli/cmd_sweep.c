/* loadhq sweep — envelope sweeps and Monte Carlo (docs/sweep.md).
 *
 * The verb parses its own options (an axis is a list or a range of any
 * length, not the 256 cases of --n elsewhere), opens the sweep (the library
 * checks the whole plan before any work: lhq_sweep_open), opens the output,
 * and streams the rows through cli_sweep_drive (sweep_drive.c) and
 * cli_sweep_emit_rows (sweep_out.c).  An output file is written as
 * FILE.partial and renamed to FILE once complete; --resume continues a
 * .partial from its last whole row, so that the result is byte for byte
 * the uninterrupted run's. */
#include "sweep.h"
#include "verb.h"

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <limits.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

static const char sweep_help[] =
    "usage: loadhq sweep FILE [--n AXIS | --bank AXIS | --turn-rate AXIS]\n"
    "                    [--condition LIST|all] [--vary PATH=AXIS]... [--fcs LIST]\n"
    "                    [--manoeuvre LIST] [--gamma-deg G] [--beta-deg B]\n"
    "                    [--trim linear|nonlinear] [--compat P] [--allow-extrapolation]\n"
    "                    [--class C] [--category K] [--samples N [--seed S] [--per-sample]]\n"
    "                    [--threads T] [--chunk N] [--format csv|jsonl] [--out FILE]\n"
    "                    [--resume]\n"
    "\n"
    "Trim, modes, handling-qualities parameters and MIL-F-8785C levels at every point\n"
    "of the product of the axes (outermost first: the --vary axes, the condition, the\n"
    "manoeuvre, the configuration, the load axis), one row per point, streamed as CSV\n"
    "or JSON Lines in that order whatever the threads (docs/sweep.md).\n"
    "  AXIS              a list 1,2,3 or a range LO:HI:COUNT (COUNT values, ends included)\n"
    "  --n AXIS          load factors (default 1); --bank AXIS deg; --turn-rate AXIS deg/s\n"
    "  --condition LIST  names or 1-based indices, or all (default: the first)\n"
    "  --vary PATH=AXIS  a condition move (weight_lb, weight_n, cg, altitude_ft,\n"
    "                    altitude_m, mach, speed_ft_s, speed_m_s) or any scalar of the\n"
    "                    package by its dotted path (derivatives.Cm_alpha); repeatable\n"
    "  --fcs LIST        configurations (default basic); --manoeuvre LIST level-turn,\n"
    "                    climbing-turn, pull-up, sideslip (default level-turn)\n"
    "  --samples N       Monte Carlo over the package's uncertainty: block: one row per\n"
    "                    point with P(level) per criterion and its standard error;\n"
    "                    --seed S (default 1); --per-sample: a row per sample instead\n"
    "  --threads T       threads (default 0: all cores); --chunk N units per chunk\n"
    "                    (default 1024)\n"
    "  --format F        csv or jsonl (default: from --out's extension .jsonl, else csv)\n"
    "  --out FILE        write FILE (through FILE.partial, renamed when complete)\n"
    "  --resume          continue FILE.partial of an interrupted run (needs --out)\n"
    "Angles print in degrees, thrust in lb (--units si: N).\n"
    "\n"
    "Examples:\n" /* tests/cli_help.sh runs each line */
    "  loadhq sweep data/a7d.yaml --n 1:3:21 --fcs mechanical,full --out a7d.csv\n"
    "  loadhq sweep data/a7d.yaml --n 2 --vary derivatives.Cm_alpha=-0.6:-0.3:4 --format jsonl\n"
    "  loadhq sweep data/a7d.yaml --n 1,2 --samples 20 --seed 7 --out mc.csv";

/* the condition overrides and --units, read by cli_parse_options */
static const char *const passthrough[] = {"--altitude-ft", "--altitude-m", "--mach",
                                          "--speed-ft-s", "--speed-m-s", "--weight-lb",
                                          "--weight-n", "--cg", "--units", NULL};

/* the options with a value, each once but --vary */
static const char *const valued[] = {"--n", "--bank", "--turn-rate", "--condition", "--vary",
                                     "--fcs", "--manoeuvre", "--gamma-deg", "--beta-deg",
                                     "--trim", "--compat", "--class", "--category",
                                     "--samples", "--seed", "--threads", "--format", "--out",
                                     "--chunk", NULL};
#define NVALUED (sizeof valued / sizeof valued[0] - 1)

/* the options without a value (parse_args reads them one by one) */
static const char *const sweep_flags[] = {"--allow-extrapolation", "--resume", "--per-sample",
                                          NULL};

typedef struct {
    const char *file;
    const char *val[NVALUED];          /* the value of each valued option */
    const char *vary[LHQ_SWEEP_MAX_VARY];
    int nvary;
    int allow_extrapolation, resume, per_sample, help;
    int64_t threads, chunk;
    int jsonl;
    cli_opts ov;                       /* the overrides and --units */
} sweep_args;

static int find(const char *const *list, const char *a)
{
    for (int i = 0; list[i]; i++)
        if (strcmp(list[i], a) == 0)
            return i;
    return -1;
}

static const char *val(const sweep_args *s, const char *name)
{
    return s->val[find(valued, name)];
}

static int usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int usage(const char *fmt, ...)
{
    va_list ap;
    fputs("loadhq sweep: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return CLI_EUSAGE;
}

/* a whole non-negative decimal integer in [lo, hi] */
static int parse_count(const char *s, int64_t lo, int64_t hi, int64_t *out)
{
    char *end;
    errno = 0;
    if (!(s[0] >= '0' && s[0] <= '9')) /* strtoull skips blanks and takes a sign */
        return -1;
    unsigned long long v = strtoull(s, &end, 10);
    if (*end || errno || v < (unsigned long long)lo || v > (unsigned long long)hi)
        return -1;
    *out = (int64_t)v;
    return 0;
}

/* The command line into s: unknown options, a missing value, an option
 * given twice are usage errors.  The overrides go through cli_parse_options
 * (the same checks and messages as every verb). */
static int parse_args(int argc, char **argv, sweep_args *s)
{
    char **pass = malloc(sizeof *pass * (size_t)(argc + 1));
    int np = 0;
    if (!pass)
        return CLI_EDATA;
    pass[np++] = argv[0];
    pass[np++] = argv[1];
    int rc = CLI_OK;
    for (int i = 2; i < argc && rc == CLI_OK; i++) {
        const char *a = argv[i];
        int k = -1;
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            s->help = 1;
            break;
        }
        if (a[0] != '-' || a[1] == '\0') {
            if (s->file)
                rc = usage("unexpected argument '%s' (one aircraft file only)", a);
            s->file = a;
        } else if (!strcmp(a, "--allow-extrapolation")) {
            s->allow_extrapolation = 1;
        } else if (!strcmp(a, "--resume")) {
            s->resume = 1;
        } else if (!strcmp(a, "--per-sample")) {
            s->per_sample = 1;
        } else if (find(passthrough, a) >= 0 || (k = find(valued, a)) >= 0) {
            if (i + 1 >= argc) {
                rc = usage("%s needs a value", a);
            } else if (find(passthrough, a) >= 0) {
                pass[np++] = argv[i];
                pass[np++] = argv[++i];
            } else if (!strcmp(a, "--vary")) {
                if (s->nvary >= LHQ_SWEEP_MAX_VARY)
                    rc = usage("--vary: more than %s axes exceed the limit "
                               "(LHQ_SWEEP_MAX_VARY)", "8");
                else
                    s->vary[s->nvary++] = argv[++i];
            } else if (k <= 2 && (s->val[0] || s->val[1] || s->val[2])) {
                rc = usage("give one of --n, --bank, --turn-rate, once");
            } else if (s->val[k]) {
                rc = usage("%s given twice", a);
            } else {
                s->val[k] = argv[++i];
            }
        } else {
            rc = usage("unknown option '%s' (see loadhq sweep --help)", a);
        }
    }
    if (rc == CLI_OK && !s->help &&
        cli_parse_options(np, pass, 2, "sweep", (const char *const[]){NULL}, &s->ov))
        rc = CLI_EUSAGE;
    free(pass);
    return rc;
}

/* "a,b,c" into up to max names of size len; 0, or a usage error */
/* names[] rows of LHQ_NAME_MAX bytes (LHQ_FCS_NAME is the same): one array of
 * rows, so that the compiler sees the whole object */
static int split_names(const char *opt, const char *text, int max,
                       char (*names)[LHQ_NAME_MAX], int *n)
{
    const char *p = text;
    *n = 0;
    for (;;) {
        const char *e = strchr(p, ',');
        size_t l = e ? (size_t)(e - p) : strlen(p);
        if (l == 0)
            return usage("%s: empty name in '%s'", opt, text);
        if (*n >= max) {
            return usage("%s: more than %d names", opt, max);
        }
        if (l >= LHQ_NAME_MAX)
            return usage("%s: name too long in '%s'", opt, text);
        memcpy(names[*n], p, l);
        names[*n][l] = '\0';
        for (int j = 0; j < *n; j++) /* a name twice would only repeat rows */
            if (strcmp(names[j], names[*n]) == 0)
                return usage("%s: '%s' given twice", opt, names[*n]);
        (*n)++;
        if (!e)
            return CLI_OK;
        p = e + 1;
    }
}

static int axis(const char *opt, const char *text, double scale, lhq_sweep_axis *a)
{
    lhq_error e;
    if (lhq_sweep_axis_parse(opt, text, scale, a, &e) != LHQ_OK) {
        fprintf(stderr, "loadhq sweep: %s\n", e.msg);
        return CLI_EUSAGE;
    }
    return CLI_OK;
}

static int angle(const char *opt, const char *text, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || *end || errno || !(v > -90.0 && v < 90.0))
        return usage("%s: expected an angle inside +-90 deg (got '%s')", opt, text);
    *out = v * LHQ_DEG;
    return CLI_OK;
}

/* The options into the plan; usage errors only (the data are checked by
 * lhq_sweep_open). */
static int make_plan(sweep_args *s, lhq_sweep_plan *p)
{
    int rc;
    lhq_error e;
    memset(p, 0, sizeof *p);
    p->kind = val(s, "--bank") ? LHQ_TURN_BANK
              : val(s, "--turn-rate") ? LHQ_TURN_RATE : LHQ_TURN_LOAD_FACTOR;
    const char *lopt = p->kind == LHQ_TURN_BANK ? "--bank"
                       : p->kind == LHQ_TURN_RATE ? "--turn-rate" : "--n";
    const char *load = val(s, lopt) ? val(s, lopt) : "1";
    if ((rc = axis(lopt, load, p->kind == LHQ_TURN_LOAD_FACTOR ? 1.0 : LHQ_DEG, &p->load)))
        return rc;
    const char *cond = val(s, "--condition");
    if (cond && (rc = split_names("--condition", cond, LHQ_CONDITIONS_MAX, p->cond,
                                  &p->ncond)))
        return rc;
    const char *fcs = val(s, "--fcs");
    if (fcs && (rc = split_names("--fcs", fcs, LHQ_CLI_MAX_FCS, p->fcs, &p->nfcs)))
        return rc;
    const char *man = val(s, "--manoeuvre");
    if (man) {
        char names[LHQ_MANOEUVRE_COUNT][LHQ_NAME_MAX];
        if ((rc = split_names("--manoeuvre", man, LHQ_MANOEUVRE_COUNT, names, &p->nman)))
            return rc;
        for (int i = 0; i < p->nman; i++)
            if (lhq_manoeuvre_parse(names[i], &p->man[i], &e) != LHQ_OK)
                return usage("--manoeuvre: expected level-turn, climbing-turn, pull-up or "
                             "sideslip (got '%s')", names[i]);
    }
    if (val(s, "--gamma-deg") && (rc = angle("--gamma-deg", val(s, "--gamma-deg"), &p->gamma)))
        return rc;
    if (val(s, "--beta-deg") && (rc = angle("--beta-deg", val(s, "--beta-deg"), &p->beta)))
        return rc;
    for (int k = 0; k < s->nvary; k++) {
        const char *eq = strchr(s->vary[k], '=');
        size_t l = eq ? (size_t)(eq - s->vary[k]) : 0;
        if (!eq || l == 0)
            return usage("--vary: expected PATH=AXIS (got '%s')", s->vary[k]);
        if (l >= LHQ_SWEEP_PATH_MAX)
            return usage("--vary: the path of '%s' exceeds the limit of %d bytes "
                         "(LHQ_SWEEP_PATH_MAX)", s->vary[k], LHQ_SWEEP_PATH_MAX - 1);
        memcpy(p->vary[k].path, s->vary[k], l);
        p->vary[k].path[l] = '\0';
        for (int j = 0; j < k; j++)
            if (!strcmp(p->vary[j].path, p->vary[k].path))
                return usage("--vary %s given twice", p->vary[k].path);
        if ((rc = axis("--vary", eq + 1, 1.0, &p->vary[k].values)))
            return rc;
    }
    p->nvary = s->nvary;
    const lhq_condition_override *ov = &s->ov.ov;
    p->ov = *ov;
    p->has_override = ov->has_altitude || ov->has_mach || ov->has_V || ov->has_weight ||
                      ov->has_cg;
    const char *compat = val(s, "--compat");
    if (compat) {
        if (lhq_compat_parse(compat, &p->compat, &e) != LHQ_OK)
            return usage("--compat: %s", e.msg);
        p->compat_given = 1;
    }
    const char *trim = val(s, "--trim");
    if (trim && strcmp(trim, "linear") && strcmp(trim, "nonlinear"))
        return usage("--trim: expected linear or nonlinear (got '%s')", trim);
    p->trim_nonlinear = !trim ? 0 : trim[0] == 'n' ? 1 : -1;
    p->allow_extrapolation = s->allow_extrapolation;
    lhq_ac_class cl;
    lhq_category ca;
    const char *cls = val(s, "--class"), *cat = val(s, "--category");
    if ((cls && lhq_class_parse(cls, &cl, &e) != LHQ_OK) ||
        (cat && lhq_category_parse(cat, &ca, &e) != LHQ_OK))
        return usage("%s", e.msg);
    snprintf(p->cls, sizeof p->cls, "%s", cls ? cls : "");
    snprintf(p->cat, sizeof p->cat, "%s", cat ? cat : "");
    int64_t v;
    const char *smp = val(s, "--samples"), *seed = val(s, "--seed");
    if (smp) {
        if (parse_count(smp, 1, LHQ_SWEEP_MAX_SAMPLES, &v))
            return usage("--samples: expected a count from 1 to 10^8 (got '%s')", smp);
        p->samples = v;
    }
    if (seed && !smp)
        return usage("--seed applies to a Monte Carlo run (--samples N)");
    if (s->per_sample && !smp)
        return usage("--per-sample applies to a Monte Carlo run (--samples N)");
    p->seed = 1; /* the documented default (docs/sweep.md) */
    if (seed) {
        char *end;
        errno = 0;
        unsigned long long u = strtoull(seed, &end, 10);
        if (!(seed[0] >= '0' && seed[0] <= '9') || *end || errno)
            return usage("--seed: expected an integer from 0 to 2^64-1 (got '%s')", seed);
        p->seed = (uint64_t)u;
    }
    s->threads = 0;
    s->chunk = 1024; /* ~1 MB of results: small against memory, large against a chunk's overhead */
    const char *th = val(s, "--threads"), *ch = val(s, "--chunk");
    if (th && parse_count(th, 0, INT_MAX, &s->threads))
        return usage("--threads: expected a count, 0 for all cores (got '%s')", th);
    if (ch && parse_count(ch, 1, LHQ_SWEEP_CHUNK_MAX, &s->chunk))
        return usage("--chunk: expected a count of units from 1 to %d (LHQ_SWEEP_CHUNK_MAX; "
                     "got '%s')", LHQ_SWEEP_CHUNK_MAX, ch);
    const char *fmt = val(s, "--format"), *out = val(s, "--out");
    if (fmt && strcmp(fmt, "csv") && strcmp(fmt, "jsonl"))
        return usage("--format: expected csv or jsonl (got '%s')", fmt);
    size_t ol = out ? strlen(out) : 0;
    s->jsonl = fmt ? fmt[0] == 'j' : ol > 6 && !strcmp(out + ol - 6, ".jsonl");
    if (s->resume && !out)
        return usage("--resume needs --out FILE (the output to continue)");
    if (out && !out[0])
        return usage("--out: empty file name");
    return CLI_OK;
}

/* ---- the output file ---------------------------------------------------- */

static int io_fail(const char *path, const char *what)
{
    fprintf(stderr, "loadhq sweep: %s: %s%s%s\n", path, what, errno ? ": " : "",
            errno ? strerror(errno) : "");
    return CLI_EDATA;
}

/* FILE must not be a symbolic link (the rename would replace the link, not
 * write where it points: refused rather than guessed) nor a directory. */
static int check_target(const char *out)
{
    struct stat st;
    if (lstat(out, &st) != 0)
        return errno == ENOENT ? CLI_OK : io_fail(out, "cannot stat");
    errno = 0;
    if (S_ISLNK(st.st_mode))
        return io_fail(out, "is a symbolic link (not followed; give the file itself)");
    if (!S_ISREG(st.st_mode))
        return io_fail(out, "is not a regular file");
    return CLI_OK;
}

/* The header as this command writes it, and the row of output row `row`
 * computed afresh (for --resume's check): malloc'd, NUL-terminated. */
static char *expected_header(const cli_sweep_out *o)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    if (!fp)
        return NULL;
    cli_sweep_header(o, fp);
    if (fclose(fp) != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}

static char *expected_row(const cli_sweep_out *o, int64_t row, lhq_error *e, lhq_status *st)
{
    const lhq_sweep *sw = o->sw;
    const int mc = cli_sweep_out_mc(o);
    const int64_t per = mc ? lhq_sweep_get_plan(sw)->samples : 1;
    lhq_sweep_work *w = lhq_sweep_work_new(sw);
    lhq_sweep_result *r = malloc(sizeof *r);
    lhq_sweep_stats *s = malloc(sizeof *s);
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = NULL;
    *st = LHQ_ENOMEM;
    if (w && r && s && (fp = open_memstream(&buf, &len))) {
        *st = LHQ_OK;
        lhq_sweep_stats_init(s, row);
        for (int64_t k = 0; k < per && *st == LHQ_OK; k++) {
            *st = lhq_sweep_eval(sw, row * per + k, w, r, e);
            if (*st == LHQ_OK && mc)
                lhq_sweep_stats_add(s, r);
        }
        if (*st == LHQ_OK) {
            if (mc)
                cli_sweep_stats_row(o, fp, s);
            else
                cli_sweep_row(o, fp, r);
        }
        if (fclose(fp) != 0 && *st == LHQ_OK)
            *st = LHQ_ENOMEM;
    }
    if (*st == LHQ_ENOMEM)
        lhq_error_set(e, LHQ_ENOMEM, "sweep: out of memory");
    if (*st != LHQ_OK) {
        free(buf);
        buf = NULL;
    }
    free(s);
    free(r);
    lhq_sweep_work_free(w);
    return buf;
}

/* Read [off, off + len) of fd into buf (len bytes, NUL added). */
static int read_at(int fd, off_t off, char *buf, size_t len)
{
    size_t got = 0;
    while (got < len) {
        ssize_t k = pread(fd, buf + got, len - got, off + (off_t)got);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0) {
            if (k == 0)
                errno = EIO;
            return -1;
        }
        got += (size_t)k;
    }
    buf[len] = '\0';
    return 0;
}

/* Scan fd: the number of '\n', the offset just past the last one and the
 * offset where the last complete line starts. */
static int scan_lines(int fd, int64_t *lines, off_t *end, off_t *last_start)
{
    char buf[65536];
    off_t pos = 0, prev_nl = -1, last_nl = -1;
    *lines = 0;
    for (;;) {
        ssize_t k = pread(fd, buf, sizeof buf, pos);
        if (k < 0 && errno == EINTR)
            continue;
        if (k < 0)
            return -1;
        if (k == 0)
            break;
        for (ssize_t i = 0; i < k; i++)
            if (buf[i] == '\n') {
                prev_nl = last_nl;
                last_nl = pos + i;
                (*lines)++;
            }
        pos += k;
    }
    *end = last_nl + 1;
    *last_start = prev_nl + 1;
    return 0;
}

/* --resume: open FILE.partial, check that this command wrote it, cut a torn
 * last line, and find the unit to continue from.  *done: FILE is complete. */
/* Two sweeps on one FILE.partial (a --resume while the first still runs) would
 * cut each other's rows: the writer holds an advisory lock on it (flock), and
 * another sweep that finds it held is refused. */
static int lock_partial(int fd, const char *name)
{
    if (flock(fd, LOCK_EX | LOCK_NB) == 0)
        return CLI_OK;
    if (errno == EWOULDBLOCK) {
        errno = 0;
        return io_fail(name, "is being written by another sweep (it holds its lock)");
    }
    return io_fail(name, "cannot lock");
}

static int resume_open(cli_sweep_out *o, const char *out, const char *partial, int *fd,
                       int64_t *start, int *done)
{
    const lhq_sweep *sw = o->sw;
    const int mc = cli_sweep_out_mc(o);
    const int64_t rows_total = mc ? lhq_sweep_points(sw) : lhq_sweep_units(sw);
    const char *name = partial;
    *fd = open(partial, O_RDWR | O_NOFOLLOW | O_CLOEXEC);
    *done = 0;
    if (*fd < 0 && errno == ENOENT) {
        /* no .partial: FILE complete, or nothing begun (then from the start) */
        *fd = open(out, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
        if (*fd < 0 && errno == ENOENT)
            return CLI_OK;
        name = out;
        *done = 1;
    }
    if (*fd < 0)
        return io_fail(name, errno == ELOOP ? "is a symbolic link (not followed)" : "cannot open");
    if (!*done && lock_partial(*fd, name) != CLI_OK)
        return CLI_EDATA;
    struct stat st;
    if (fstat(*fd, &st) != 0)
        return io_fail(name, "cannot stat");
    errno = 0;
    if (!S_ISREG(st.st_mode))
        return io_fail(name, "is not a regular file");
    int64_t lines;
    off_t end, last;
    if (scan_lines(*fd, &lines, &end, &last))
        return io_fail(name, "read error");
    char *hdr = expected_header(o);
    if (!hdr)
        return io_fail(name, "out of memory");
    const size_t hl = strlen(hdr);
    int64_t rows = lines - (hl ? 1 : 0);
    int rc = CLI_OK;
    char *got = NULL, *want = NULL;
    if (rows < 0) { /* not even the header line: start again */
        rows = 0;
        end = 0;
    } else if (hl) {
        got = malloc(hl + 1);
        errno = 0;
        if (got && (off_t)hl > st.st_size)
            rc = io_fail(name, "was written by another sweep (its columns differ); not resumed");
        else if (!got || read_at(*fd, 0, got, hl))
            rc = io_fail(name, "read error");
        else if (memcmp(got, hdr, hl) != 0)
            rc = io_fail(name, "was written by another sweep (its columns differ); not resumed");
        free(got);
        got = NULL;
    }
    if (rc == CLI_OK && rows > rows_total) {
        errno = 0;
        rc = io_fail(name, "was written by another sweep (more rows than this one has); "
                     "not resumed");
    }
    if (rc == CLI_OK && rows > 0) {
        /* the last whole row must be this sweep's row rows-1, byte for byte */
        size_t ll = (size_t)(end - last);
        lhq_error e;
        lhq_status s;
        got = malloc(ll + 1);
        if (!got || read_at(*fd, last, got, ll)) {
            rc = io_fail(name, "read error");
        } else if (!(want = expected_row(o, rows - 1, &e, &s))) {
            rc = cli_fail(&e);
        } else if (strcmp(got, want) != 0) {
            char m[96];
            snprintf(m, sizeof m, "was written by another sweep (row %" PRId64
                     " differs); not resumed", rows - 1);
            errno = 0;
            rc = io_fail(name, m);
        }
    }
    free(got);
    free(want);
    free(hdr);
    if (rc != CLI_OK)
        return rc;
    if (*done) {
        if (rows != rows_total || end != st.st_size) {
            errno = 0;
            return io_fail(name, "is incomplete but has no .partial; not resumed");
        }
        fprintf(stderr, "loadhq sweep: %s is complete (%" PRId64 " rows): nothing to do\n",
                out, rows);
        return CLI_OK;
    }
    if (end != st.st_size && ftruncate(*fd, end) != 0) /* the torn last line */
        return io_fail(name, "cannot truncate the torn last line");
    if (lseek(*fd, end, SEEK_SET) < 0)
        return io_fail(name, "cannot seek");
    o->rows = rows;
    *start = rows * (mc ? lhq_sweep_get_plan(sw)->samples : 1);
    return CLI_OK;
}

static int write_header(cli_sweep_out *o)
{
    char *hdr = expected_header(o);
    if (!hdr) {
        errno = ENOMEM;
        return io_fail(o->path, "out of memory");
    }
    int rc = cli_write_all(o->fd, hdr, strlen(hdr)) ? io_fail(o->path, "write error") : CLI_OK;
    free(hdr);
    return rc;
}

/* Open the output, run, and finish it (fsync and rename for a file). */
static int run(const sweep_args *s, const cli_par *par, const lhq_sweep *sw)
{
    const char *out = val(s, "--out");
    cli_sweep_out *o = calloc(1, sizeof *o);
    char *partial = out ? malloc(strlen(out) + sizeof ".partial") : NULL;
    if (!o || (out && !partial)) {
        free(o);
        fprintf(stderr, "loadhq: out of memory\n");
        return CLI_EDATA;
    }
    o->sw = sw;
    o->jsonl = s->jsonl;
    o->per_sample = s->per_sample;
    o->fd = out ? -1 : 1;
    o->path = "<standard output>";
    int64_t start = 0;
    int rc = CLI_OK, done = 0, fresh = 1;
    if (out) {
        strcpy(partial, out);
        strcat(partial, ".partial");
        o->path = partial;
        rc = check_target(out);
        if (rc == CLI_OK && s->resume) {
            rc = resume_open(o, out, partial, &o->fd, &start, &done);
            fresh = o->fd < 0 || (o->rows == 0 && lseek(o->fd, 0, SEEK_CUR) == 0);
        }
        if (rc == CLI_OK && !done && o->fd < 0) {
            o->fd = open(partial, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
            if (o->fd < 0)
                rc = errno == EEXIST
                         ? (errno = 0, io_fail(partial, "exists (an interrupted sweep: "
                                                        "continue it with --resume, or remove "
                                                        "it)"))
                         : io_fail(partial, "cannot create");
            else
                rc = lock_partial(o->fd, partial);
        }
    }
    if (rc == CLI_OK && !done && fresh)
        rc = write_header(o);
    /* a chunk is at most the sweep: its results are allocated whole */
    const int64_t chunk = s->chunk < lhq_sweep_units(sw) ? s->chunk : lhq_sweep_units(sw);
    if (rc == CLI_OK && !done)
        rc = cli_sweep_drive(par, sw, start, (int)s->threads, chunk, cli_sweep_emit_rows, o);
    else if (par->size > 1) /* the other ranks wait in the driver for rank 0's start: none left */
        cli_sweep_drive(par, sw, lhq_sweep_units(sw), (int)s->threads, chunk,
                        cli_sweep_emit_rows, o);
    if (out && o->fd >= 0) {
        if (rc == CLI_OK && !done && fsync(o->fd) != 0)
            rc = io_fail(partial, "cannot sync");
        if (close(o->fd) != 0 && rc == CLI_OK)
            rc = io_fail(partial, "cannot close");
        if (rc == CLI_OK && !done && (rc = check_target(out)) == CLI_OK &&
            rename(partial, out) != 0)
            rc = io_fail(out, "cannot rename the finished output into place");
    }
    free(partial);
    free(o);
    return rc;
}

static int sweep_main(int argc, char **argv, const cli_par *par)
{
    sweep_args *s = calloc(1, sizeof *s);
    lhq_sweep_plan *plan = calloc(1, sizeof *plan);
    int rc = s && plan ? parse_args(argc, argv, s) : CLI_EDATA;
    if (rc == CLI_OK && s->help) {
        puts(sweep_help);
        printf("\n%s\n", cli_common_help);
    } else if (rc == CLI_OK && !s->file) {
        cli_missing_file_error("sweep");
        rc = CLI_EUSAGE;
    } else if (rc == CLI_OK && (rc = make_plan(s, plan)) == CLI_OK) {
        cli_units_select(s->ov.units_given ? s->ov.units : LHQ_UNITS_ENGLISH);
        lhq_sweep *sw = NULL;
        lhq_error e;
        if (lhq_sweep_open(s->file, plan, &sw, &e) != LHQ_OK)
            rc = par->rank == 0 ? cli_fail(&e) : CLI_EDATA; /* said once, by rank 0 */
        else if (par->rank == 0)
            rc = run(s, par, sw);
        else /* the other ranks compute and hand over; rank 0 says where to start and the
              * chunk (sweep_drive.c) */
            rc = cli_sweep_drive(par, sw, 0, (int)s->threads,
                                 s->chunk < lhq_sweep_units(sw) ? s->chunk : lhq_sweep_units(sw),
                                 cli_sweep_emit_rows, NULL);
        lhq_sweep_close(sw);
    }
    free(plan);
    free(s);
    return rc;
}

int cmd_sweep(int argc, char **argv)
{
    if (cli_list_options_asked(argc, argv)) { /* the completion's list (cli.h): parse_args's */
        for (const char *const *q = valued; *q; q++)
            printf("%s VALUE\n", *q);
        for (const char *const *q = passthrough; *q; q++)
            printf("%s VALUE\n", *q);
        for (const char *const *q = sweep_flags; *q; q++)
            puts(*q);
        puts("--help");
        return CLI_OK;
    }
    cli_par par;
    if (cli_par_init(&argc, &argv, &par) != 0)
        return CLI_EDATA;
    return cli_par_finish(&par, sweep_main(argc, argv, &par));
}
