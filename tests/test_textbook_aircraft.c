/* The shipped textbook aircraft (data/nt33a.yaml, data/f104a.yaml) at each of
 * their flight conditions against the modal characteristics their source
 * publishes (tests/data/<aircraft>-published.csv).
 *
 * Reference: the source's printed modes (NASA CR-2144's transfer-function
 * denominators), never loadhq's own output.  Tolerance, per quantity: half a
 * unit of the published value's last printed digit, plus the spread that the
 * rounding of the inputs allows -- each number of the package that the
 * source prints (derivatives, inertias, weight, V, trim alpha) is moved by
 * half a unit of its last printed digit, one at a time, in the package's
 * text, and the largest move of the quantity is summed over them (a
 * worst-case linear bound).  So the tolerance is a property of the source's
 * digits, not a chosen percentage.  A row marked source-inconsistent (the
 * source's printed derivatives do not give its printed mode) or known-issue
 * (a loadhq limitation, docs/validation.md) is asserted to stay outside, so
 * that a change that moved it is looked at and the row revisited.
 *
 * The (condition, quantity, published, loadhq, diff) table of
 * docs/validation.md is checked against what this test computes; the test
 * prints the block to paste when they differ. */
#include "ref.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ROWS 256
#define MAX_CANDS 96

typedef struct {
    char package[64], condition[32], mode[32], quantity[16], status[32], source[96];
    double published;
    int decimals;
    int held; /* 1: must agree; 0: source-inconsistent or known-issue, must not (yet) */
} pub_row;

static pub_row rows[MAX_ROWS];
static int nrows;

/* decimals of a number as written ("0.0948" -> 4, "2.20" -> 2, "12700" -> 0) */
static int decimals_of(const char *s, size_t n)
{
    const char *dot = memchr(s, '.', n);
    if (!dot)
        return 0;
    int d = 0;
    for (const char *c = dot + 1; c < s + n && isdigit((unsigned char)*c); c++)
        d++;
    return d;
}

static void read_published(const char *path)
{
    char *text = ref_slurp(path, NULL);
    int header = 0;
    for (char *line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
        if (line[0] == '#' || line[0] == 0)
            continue;
        if (!header) {
            header = 1; /* the column names */
            continue;
        }
        if (nrows == MAX_ROWS)
            fail_msg("%s: more than %d rows", path, MAX_ROWS);
        pub_row *r = &rows[nrows];
        char num[32];
        if (sscanf(line, "%63[^,],%31[^,],%31[^,],%15[^,],%31[^,],%31[^,],%95[^\n]",
                   r->package, r->condition, r->mode, r->quantity, num, r->status,
                   r->source) != 7)
            fail_msg("%s: malformed row '%s'", path, line);
        if (!strcmp(r->status, "held"))
            r->held = 1;
        else if (!strcmp(r->status, "source-inconsistent") || !strcmp(r->status, "known-issue"))
            r->held = 0;
        else
            fail_msg("%s: status '%s' is not held, source-inconsistent or known-issue", path,
                     r->status);
        r->published = strtod(num, NULL);
        r->decimals = decimals_of(num, strlen(num));
        nrows++;
    }
    free(text);
}

static lhq_mode_kind mode_kind(const char *name)
{
    static const struct {
        const char *name;
        lhq_mode_kind kind;
    } k[] = {{"phugoid", LHQ_MODE_PHUGOID}, {"short_period", LHQ_MODE_SHORT_PERIOD},
             {"dutch_roll", LHQ_MODE_DUTCH_ROLL}, {"spiral", LHQ_MODE_SPIRAL},
             {"roll", LHQ_MODE_ROLL}};
    for (size_t i = 0; i < sizeof k / sizeof k[0]; i++)
        if (!strcmp(k[i].name, name))
            return k[i].kind;
    fail_msg("unknown mode '%s'", name);
    return LHQ_MODE_OTHER;
}

/* The 1 g modes of condition `cond` of a package held in memory; 0 when it
 * does not load or trim. */
static int modes_of(const char *yaml, size_t len, const char *name, const char *cond,
                    lhq_point *p, lhq_aircraft *ac, lhq_error *e)
{
    lhq_package pkg;
    int i;
    if (lhq_package_load_buffer(yaml, len, name, &pkg, e) != LHQ_OK)
        return 0;
    lhq_status st = lhq_package_find(&pkg, cond, &i, e);
    if (st == LHQ_OK)
        st = lhq_package_condition(&pkg, i, NULL, ac, e);
    lhq_package_free(&pkg);
    if (st != LHQ_OK)
        return 0;
    lhq_turn_spec s = {LHQ_TURN_LOAD_FACTOR, 1.0};
    return lhq_point_run(ac, &s, LHQ_COMPAT_NONE, LHQ_FCS_BASIC, p, e) == LHQ_OK;
}

/* omega_n, zeta, or 1/T (= -lambda of a real root, CR-2144's (s + 1/T)) */
static double quantity(const lhq_point *p, const pub_row *r)
{
    const lhq_mode *m = lhq_modes_find(&p->modal, mode_kind(r->mode));
    if (!m)
        fail_msg("%s condition %s: loadhq names no %s", r->package, r->condition, r->mode);
    if (!strcmp(r->quantity, "omega_n"))
        return m->omega_n;
    if (!strcmp(r->quantity, "zeta"))
        return m->zeta;
    if (!strcmp(r->quantity, "inv_T")) {
        if (m->oscillatory)
            fail_msg("%s: %s is oscillatory, the source prints a real root", r->package,
                     r->mode);
        return -m->re;
    }
    fail_msg("unknown quantity '%s'", r->quantity);
    return NAN;
}

/* A number of the package the source prints: where it is in the text. */
typedef struct {
    size_t at, len;
    int decimals;
    char what[64];
} cand;

/* One line of the package: its indentation, key (klen bytes) and value. */
typedef struct {
    const char *line, *key, *val;
    size_t len, klen, vlen;
    int indent;
} yline;

/* The next non-blank, non-comment line at or after *pos; 0 at the end. */
static int next_line(const char *text, size_t *pos, yline *y)
{
    while (text[*pos]) {
        const char *line = text + *pos;
        const char *end = strchr(line, '\n');
        size_t ll = end ? (size_t)(end - line) : strlen(line);
        *pos += ll + (end != NULL);
        const char *s = line;
        while (*s == ' ')
            s++;
        if (s >= line + ll || *s == '#')
            continue;
        y->line = line;
        y->len = ll;
        y->indent = (int)(s - line);
        if (s[0] == '-' && s[1] == ' ') /* a list item: its first key */
            s += 2;
        y->key = s;
        y->klen = strcspn(s, ":\n");
        const char *v = s + y->klen + (s[y->klen] == ':');
        while (*v == ' ')
            v++;
        y->val = v;
        y->vlen = strcspn(v, " #\n");
        return 1;
    }
    return 0;
}

/* 1 when the line (its comment) holds `w` */
static int line_has(const yline *y, const char *w)
{
    size_t n = strlen(w);
    for (size_t i = 0; i + n <= y->len; i++)
        if (!strncmp(y->line + i, w, n))
            return 1;
    return 0;
}

static int key_is(const yline *y, const char *k)
{
    return y->klen == strlen(k) && !strncmp(y->key, k, y->klen);
}

/* The numbers the source prints that condition `cond` of the package is made
 * of: those in its own block of conditions:, and those of the top-level
 * sections it does not replace.  Left out: what is assumed or only
 * informational (density, gravity, altitude, Mach, the checked dynamic
 * pressure, the cg, the trim elevator), what the package marks ASSUMED, and
 * the zeros that stand for terms the source omits. */
static int printed_numbers(const char *text, const char *cond, cand *c)
{
    static const char *const keep[] = {"derivatives", "inertia", "reference_trim", "mass",
                                       "flight_condition"};
    static const char *const skip[] = {"density", "gravity", "altitude", "mach",
                                       "dynamic_pressure", "cg_pct_mac", "delta_e_deg"};
    char replaced[8][32];
    int nrep = 0, n = 0;
    for (int pass = 0; pass < 2; pass++) {
        size_t pos = 0;
        yline y;
        char top[32] = "", sec[32] = "";
        int mine = 0; /* inside the block of `cond` */
        while (next_line(text, &pos, &y)) {
            if (y.indent == 0) {
                snprintf(top, sizeof top, "%.*s", (int)y.klen, y.key);
                mine = 0;
                continue;
            }
            int in_conditions = !strcmp(top, "conditions");
            if (in_conditions && y.indent == 2 && key_is(&y, "name")) {
                mine = y.vlen == strlen(cond) && !strncmp(y.val, cond, y.vlen);
                sec[0] = 0;
                continue;
            }
            if (in_conditions) {
                if (!mine)
                    continue;
                if (y.indent == 4) { /* a section the condition gives */
                    snprintf(sec, sizeof sec, "%.*s", (int)y.klen, y.key);
                    if (pass == 0 && nrep < 8)
                        snprintf(replaced[nrep++], sizeof replaced[0], "%s", sec);
                    continue;
                }
            } else {
                snprintf(sec, sizeof sec, "%s", top);
                int gone = 0;
                for (int i = 0; i < nrep; i++)
                    gone |= !strcmp(replaced[i], sec);
                if (gone)
                    continue;
            }
            if (pass == 0)
                continue;
            size_t num = strspn(y.val, "+-.0123456789eE");
            if (num == 0 || num != y.vlen)
                continue;
            int kept = 0;
            for (size_t i = 0; i < sizeof keep / sizeof keep[0]; i++)
                kept |= !strcmp(sec, keep[i]);
            for (size_t i = 0; i < sizeof skip / sizeof skip[0]; i++)
                if (key_is(&y, skip[i]))
                    kept = 0;
            if (!kept || strtod(y.val, NULL) == 0 || line_has(&y, "ASSUMED"))
                continue;
            if (n == MAX_CANDS)
                fail_msg("more than %d printed numbers", MAX_CANDS);
            c[n].at = (size_t)(y.val - text);
            c[n].len = num;
            c[n].decimals = decimals_of(y.val, num);
            snprintf(c[n].what, sizeof c[n].what, "%s.%.*s", sec, (int)y.klen, y.key);
            n++;
        }
    }
    return n;
}

/* The package text with one number moved by `delta`. */
static char *moved(const char *text, size_t len, const cand *c, double delta, size_t *outlen)
{
    char num[64];
    snprintf(num, sizeof num, "%.*s", (int)c->len, text + c->at);
    char rep[64];
    snprintf(rep, sizeof rep, "%.17g", strtod(num, NULL) + delta);
    size_t rl = strlen(rep);
    char *out = malloc(len - c->len + rl + 1);
    memcpy(out, text, c->at);
    memcpy(out + c->at, rep, rl);
    memcpy(out + c->at + rl, text + c->at + c->len, len - c->at - c->len);
    *outlen = len - c->len + rl;
    out[*outlen] = 0;
    return out;
}

#define DOC_BEGIN "<!-- BEGIN checked: textbook-aircraft (tests/test_textbook_aircraft.c) -->"
#define DOC_END "<!-- END checked: textbook-aircraft -->"

static void test_published_modes(void **state)
{
    (void)state;
    read_published(LHQ_TEST_DATA "/nt33a-published.csv");
    read_published(LHQ_TEST_DATA "/f104a-published.csv");
    lhq_aircraft *ac = malloc(sizeof *ac);
    lhq_point *p0 = malloc(sizeof *p0), *p1 = malloc(sizeof *p1);
    cand *c = malloc(MAX_CANDS * sizeof *c);
    double *got = calloc(MAX_ROWS, sizeof *got), *band = calloc(MAX_ROWS, sizeof *band);
    lhq_error e;

    for (int i = 0; i < nrows; i++) {
        if (i > 0 && !strcmp(rows[i].package, rows[i - 1].package) &&
            !strcmp(rows[i].condition, rows[i - 1].condition))
            continue; /* done with the first row of this package and condition */
        static char path[LHQ_PATH_MAX];
        int pl = snprintf(path, sizeof path, "%s/%s", LHQ_TEST_PKGDIR, rows[i].package);
        if (pl < 0 || (size_t)pl >= sizeof path)
            fail_msg("%s: path too long", rows[i].package);
        size_t len;
        char *text = ref_slurp(path, &len);
        const char *cond = rows[i].condition;
        if (!modes_of(text, len, path, cond, p0, ac, &e))
            fail_msg("%s", e.msg);
        int j1 = i;
        while (j1 < nrows && !strcmp(rows[j1].package, rows[i].package) &&
               !strcmp(rows[j1].condition, rows[i].condition))
            j1++;
        for (int j = i; j < j1; j++)
            got[j] = quantity(p0, &rows[j]);
        int nc = printed_numbers(text, cond, c);
        assert_true(nc >= 20); /* a whole set of derivatives and the mass data */
            printf("  %s %s: %d printed inputs moved:", rows[i].package, cond, nc);
        for (int k = 0; k < nc; k++)
            printf(" %s", c[k].what);
        printf("\n");
        for (int k = 0; k < nc; k++) {
            double h = 0.5 * pow(10.0, -c[k].decimals);
            double worst[MAX_ROWS] = {0};
            for (int sgn = -1; sgn <= 1; sgn += 2) {
                size_t ml;
                char *m = moved(text, len, &c[k], sgn * h, &ml);
                if (!modes_of(m, ml, path, cond, p1, ac, &e))
                    fail_msg("%s moved by %g: %s", c[k].what, sgn * h, e.msg);
                for (int j = i; j < j1; j++)
                    worst[j] = fmax(worst[j], fabs(quantity(p1, &rows[j]) - got[j]));
                free(m);
            }
            for (int j = i; j < j1; j++)
                band[j] += worst[j];
        }
        free(text);
    }

    /* the table, as docs/validation.md must hold it */
    static char table[65536];
    size_t tl = 0;
    tl += (size_t)snprintf(table + tl, sizeof table - tl,
                           "| package | condition | mode | quantity | published | loadhq | "
                           "diff | allowed | status |\n|---|---|---|---|---|---|---|---|---|\n");
    int bad = 0;
    for (int j = 0; j < nrows; j++) {
        const pub_row *r = &rows[j];
        double tol = band[j] + 0.5 * pow(10.0, -r->decimals);
        double diff = got[j] - r->published;
        int inside = fabs(diff) <= tol;
        int ok = inside == r->held;
        bad += !ok;
        printf("  %-10s %-15s %-12s %-7s published %-9.*f loadhq %-9.5g diff %+.2e allowed "
               "%.2e (inputs %.2e) %s%s\n",
               r->package, r->condition, r->mode, r->quantity, r->decimals, r->published,
               got[j], diff, tol, band[j], r->status,
               ok ? "" : inside ? "  NOW INSIDE" : "  OUTSIDE");
        if (tl < sizeof table)
            tl += (size_t)snprintf(table + tl, sizeof table - tl,
                                   "| %s | %s | %s | %s | %.*f | %.4g | %+.2f %% | %.2f %% | %s |\n",
                                   r->package, r->condition, r->mode, r->quantity, r->decimals,
                                   r->published, got[j], 100 * diff / fabs(r->published),
                                   100 * tol / fabs(r->published),
                                   r->held ? "held" : r->status);
    }
    assert_true(tl < sizeof table);
    char *doc = ref_slurp(LHQ_TEST_DOCS "/validation.md", NULL);
    const char *b = strstr(doc, DOC_BEGIN), *en = b ? strstr(b, DOC_END) : NULL;
    size_t bl = strlen(DOC_BEGIN);
    int same = b && en && (size_t)(en - b) == bl + 2 + tl + 1 && b[bl] == '\n' &&
               b[bl + 1] == '\n' && !strncmp(b + bl + 2, table, tl);
    if (!same)
        printf("docs/validation.md: the block between the markers should read:\n%s\n\n%s\n%s\n",
               DOC_BEGIN, table, DOC_END);
    free(doc);
    free(ac);
    free(p0);
    free(p1);
    free(c);
    free(got);
    free(band);
    if (bad)
        fail_msg("%d published quantities: a held one outside its tolerance, or a "
                 "source-inconsistent one inside", bad);
    if (!same)
        fail_msg("docs/validation.md: the textbook-aircraft table is stale");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_published_modes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
