/* loadhq — the SVG that cairo writes, made smaller before it is put in place
 * (fig_internal.h).  cairo prints every coordinate with 6 decimals, about
 * 1e-6 pt on a 900 pt canvas, and gives every stroked piece its own <path>
 * with a 200-byte style: PLplot's dashes and hatching come out as thousands
 * of one-segment paths.  Two passes over the whole document, each only
 * shrinking it:
 *   - numbers in attribute values (colours' percentages aside) rounded to 0.01 pt (half away from zero on
 *     the decimal digits, so no binary round-off), trailing zeros dropped;
 *     text content, comments, processing instructions and the attributes
 *     that are names (id, href, version, ...) untouched;
 *   - consecutive stroke-only, opaque, undashed <path>s with the same style
 *     and transform joined into one path of several subpaths: SVG 1.1 11.3
 *     strokes each subpath on its own (its caps, its joins), so the picture
 *     is the same. */
#include "plot/fig_internal.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static int is_digit(char c) { return c >= '0' && c <= '9'; }
static int is_word(char c)
{
    return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
           c == '.';
}
static int is_space(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r'; }

/* Round the number at s[*r] (sign, digits, '.', digits; the caller saw it is one)
 * to 2 decimals into s[*w]; *r and *w moved past it.  w <= r throughout: the
 * result is never longer than the token when it changes, else it is copied.
 * keep_small: a number below 1 in magnitude is copied (a transform's scale
 * factor, where 0.004 is not 0). */
static void round_token(char *s, size_t n, size_t *r, size_t *w, int keep_small)
{
    size_t i = *r, start = i;
    int neg = 0;
    if (s[i] == '-' || s[i] == '+')
        neg = s[i++] == '-';
    size_t ib = i;
    while (i < n && is_digit(s[i]))
        i++;
    size_t ie = i, fb = i, fe = i;
    if (i < n && s[i] == '.') {
        fb = ++i;
        while (i < n && is_digit(s[i]))
            i++;
        fe = i;
    }
    /* an exponent (cairo writes none), a colour's percentage (rgb(12.156863%,...):
     * not a coordinate, and its digits are how readers match a colour), or 2
     * decimals or fewer: as it is */
    int expo = i < n && (s[i] == 'e' || s[i] == 'E' || s[i] == '%');
    for (size_t k = ib; keep_small && k < ie; k++)
        keep_small = s[k] == '0';
    if (expo || keep_small || fe - fb <= 2 || ie - ib > 40) {
        memmove(s + *w, s + start, i - start);
        *w += i - start;
        *r = i;
        return;
    }
    char d[48]; /* 1 carry digit, the integer digits, 2 decimals */
    size_t nd = 0;
    d[nd++] = '0';
    for (size_t k = ib; k < ie; k++)
        d[nd++] = s[k];
    d[nd++] = s[fb];
    d[nd++] = s[fb + 1];
    if (s[fb + 2] >= '5') {
        size_t k = nd;
        while (k-- > 0) {
            if (d[k] == '9') {
                d[k] = '0';
            } else {
                d[k]++;
                break;
            }
        }
    }
    size_t intb = 0, inte = nd - 2; /* the integer digits of d, leading zeros dropped */
    while (intb + 1 < inte && d[intb] == '0')
        intb++;
    size_t frace = nd;
    while (frace > inte && d[frace - 1] == '0')
        frace--;
    int zero = 1;
    for (size_t k = intb; k < frace; k++)
        zero &= d[k] == '0';
    size_t o = *w;
    if (neg && !zero)
        s[o++] = '-';
    for (size_t k = intb; k < inte; k++)
        s[o++] = d[k];
    if (frace > inte) {
        s[o++] = '.';
        for (size_t k = inte; k < frace; k++)
            s[o++] = d[k];
    }
    *w = o;
    *r = i;
}

/* Whether the attribute named s[0..len) holds a name, not numbers. */
static int names_attr(const char *s, size_t len)
{
    static const char *const names[] = {"id", "href", "xlink:href", "version", "encoding",
                                        "class", "xmlns", "font-family", "standalone"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++)
        if (strlen(names[k]) == len && memcmp(names[k], s, len) == 0)
            return 1;
    return len > 6 && memcmp(s, "xmlns:", 6) == 0;
}

/* Copy s[*r..] up to and including `end` to s[*w..] (or to the end of s). */
static void copy_through(char *s, size_t n, size_t *r, size_t *w, const char *end)
{
    size_t el = strlen(end), i = *r;
    while (i < n && !(i + el <= n && memcmp(s + i, end, el) == 0))
        i++;
    i = i + el <= n ? i + el : n;
    memmove(s + *w, s + *r, i - *r);
    *w += i - *r;
    *r = i;
}

size_t lhq_svg_round(char *s, size_t n)
{
    size_t r = 0, w = 0;
    while (r < n) {
        if (s[r] != '<') {
            s[w++] = s[r++];
            continue;
        }
        if (r + 1 < n && (s[r + 1] == '?' || s[r + 1] == '!')) {
            const char *end = r + 3 < n && memcmp(s + r, "<!--", 4) == 0 ? "-->"
                              : r + 8 < n && memcmp(s + r, "<![CDATA[", 9) == 0 ? "]]>"
                              : s[r + 1] == '?' ? "?>" : ">";
            copy_through(s, n, &r, &w, end);
            continue;
        }
        /* an element's tag: copy it, rounding in the values of its attributes */
        size_t name = 0, namelen = 0;
        s[w++] = s[r++];
        while (r < n && s[r] != '>') {
            char c = s[r];
            if (c == '"' || c == '\'') {
                int plain = names_attr(s + name, namelen);
                s[w++] = s[r++];
                /* cairo's glyph names, glyphF-G, as gF-G: in the id and in each
                 * reference (no other id of cairo's begins with g) */
                if (plain && r + 6 < n && memcmp(s + r, "glyph", 5) == 0 && is_digit(s[r + 5]) &&
                    namelen == 2 && memcmp(s + name, "id", 2) == 0) {
                    s[w++] = 'g';
                    r += 5;
                } else if (plain && r + 7 < n && memcmp(s + r, "#glyph", 6) == 0 &&
                           is_digit(s[r + 6]) && namelen >= 4 &&
                           memcmp(s + name + namelen - 4, "href", 4) == 0) {
                    s[w++] = '#';
                    s[w++] = 'g';
                    r += 6;
                }
                /* in path data a number may follow its command letter ("M1.5") */
                int isd = namelen == 1 && s[name] == 'd';
                int istr = namelen == 9 && memcmp(s + name, "transform", 9) == 0;
                char prev = c;
                while (r < n && s[r] != c) {
                    char h = s[r];
                    int num = is_digit(h) || (h == '.' && r + 1 < n && is_digit(s[r + 1])) ||
                              ((h == '-' || h == '+') && r + 1 < n &&
                               (is_digit(s[r + 1]) ||
                                (s[r + 1] == '.' && r + 2 < n && is_digit(s[r + 2]))));
                    int after = !is_word(prev) || (isd && prev != '.' && prev != '_' &&
                                                   !is_digit(prev));
                    if (!plain && num && after) {
                        round_token(s, n, &r, &w, istr);
                        prev = s[w - 1];
                    } else {
                        prev = s[w++] = s[r++];
                    }
                }
                if (r < n)
                    s[w++] = s[r++];
                continue;
            }
            if (is_word(c) || c == ':' || c == '-') {
                if (w == 0 || !(is_word(s[w - 1]) || s[w - 1] == ':' || s[w - 1] == '-'))
                    name = w, namelen = 0;
                namelen++;
            }
            s[w++] = s[r++];
        }
        if (r < n)
            s[w++] = s[r++];
    }
    return w;
}

/* A <path .../> of only style, d and transform, stroked, opaque, not dashed. */
typedef struct {
    const char *style, *d, *tr;
    size_t sl, dl, tl, len; /* len: the whole element */
} svg_path;

static int attr_value(const char *s, size_t n, size_t *i, const char **v, size_t *vl)
{
    if (*i >= n || (s[*i] != '"' && s[*i] != '\''))
        return 0;
    char q = s[(*i)++];
    *v = s + *i;
    while (*i < n && s[*i] != q)
        (*i)++;
    if (*i >= n)
        return 0;
    *vl = (size_t)(s + *i - *v);
    (*i)++;
    return 1;
}

static int contains(const char *s, size_t n, const char *what)
{
    size_t wl = strlen(what);
    for (size_t i = 0; i + wl <= n; i++)
        if (memcmp(s + i, what, wl) == 0)
            return 1;
    return 0;
}

static int mergeable_path(const char *s, size_t n, svg_path *p)
{
    memset(p, 0, sizeof *p);
    if (n < 6 || memcmp(s, "<path", 5) != 0 || !is_space(s[5]))
        return 0;
    size_t i = 5;
    for (;;) {
        while (i < n && is_space(s[i]))
            i++;
        if (i + 1 < n && s[i] == '/' && s[i + 1] == '>') {
            p->len = i + 2;
            break;
        }
        size_t nb = i;
        while (i < n && s[i] != '=' && !is_space(s[i]) && s[i] != '>' && s[i] != '/')
            i++;
        size_t nl = i - nb;
        if (i >= n || s[i] != '=' || nl == 0)
            return 0;
        i++;
        const char *v;
        size_t vl;
        if (!attr_value(s, n, &i, &v, &vl))
            return 0;
        if (nl == 5 && memcmp(s + nb, "style", 5) == 0 && !p->style)
            p->style = v, p->sl = vl;
        else if (nl == 1 && s[nb] == 'd' && !p->d)
            p->d = v, p->dl = vl;
        else if (nl == 9 && memcmp(s + nb, "transform", 9) == 0 && !p->tr)
            p->tr = v, p->tl = vl;
        else
            return 0;
    }
    if (!p->style || !p->d || p->dl == 0)
        return 0;
    return contains(p->style, p->sl, "fill:none;") &&
           contains(p->style, p->sl, "stroke-opacity:1;") &&
           !contains(p->style, p->sl, "dasharray") && !contains(p->d, p->dl, "\"");
}

static int same_key(const svg_path *a, const svg_path *b)
{
    return a->sl == b->sl && memcmp(a->style, b->style, a->sl) == 0 && a->tl == b->tl &&
           !a->tr == !b->tr && (!a->tr || memcmp(a->tr, b->tr, a->tl) == 0);
}

static size_t put(char *out, size_t o, const char *s, size_t n)
{
    memcpy(out + o, s, n);
    return o + n;
}

static size_t close_path(char *out, size_t o, const svg_path *p)
{
    o = put(out, o, "\"", 1);
    if (p->tr) {
        o = put(out, o, " transform=\"", 12);
        o = put(out, o, p->tr, p->tl);
        o = put(out, o, "\"", 1);
    }
    return put(out, o, "/>", 2);
}

/* The group of glyphs open: its style, and whether it holds only <use>s. */
typedef struct {
    const char *style;
    size_t sl;
    int uses_only;
} svg_group;

/* The tag at s[*r] (not a mergeable path) copied to out[o]; a glyph group
 * closed and the next opened with the same style ("</g><g style=S>", cairo's
 * one group per label) run on as one group: the same glyphs, the same fill.
 * The new o. */
static size_t group_tag(const char *s, size_t n, size_t *r, char *out, size_t o, svg_group *g)
{
    size_t i = *r;
    if (i + 4 <= n && memcmp(s + i, "</g>", 4) == 0 && g->uses_only && g->style) {
        size_t k = i + 4;
        while (k < n && is_space(s[k]))
            k++;
        if (k + 10 + g->sl < n && memcmp(s + k, "<g style=\"", 10) == 0 &&
            memcmp(s + k + 10, g->style, g->sl) == 0 && s[k + 10 + g->sl] == '"' &&
            s[k + 11 + g->sl] == '>') {
            *r = k + 12 + g->sl;
            return o;
        }
    }
    if (i + 10 < n && memcmp(s + i, "<g style=\"", 10) == 0) {
        /* only <g style="S"> itself: a group that also clips or moves its
         * content (clip-path, transform) is never run on with another */
        const char *v = s + i + 10, *q = memchr(v, '"', n - (i + 10));
        int plain = q && (size_t)(q + 1 - s) < n && q[1] == '>';
        g->style = plain ? v : NULL;
        g->sl = plain ? (size_t)(q - v) : 0;
        g->uses_only = 1;
    } else if (!(i + 4 < n && memcmp(s + i, "<use", 4) == 0 && is_space(s[i + 4]))) {
        g->uses_only = 0;
        if (i + 2 < n && s[i + 1] != '/')
            g->style = NULL;
    }
    out[o++] = s[(*r)++];
    return o;
}

size_t lhq_svg_merge(const char *s, size_t n, char *out)
{
    size_t r = 0, o = 0;
    svg_path pend = {NULL, NULL, NULL, 0, 0, 0, 0};
    int have = 0;
    svg_group g = {NULL, 0, 0};
    while (r < n) {
        svg_path p;
        if (s[r] == '<' && mergeable_path(s + r, n - r, &p)) {
            if (have && same_key(&pend, &p)) {
                if (out[o - 1] != ' ')
                    out[o++] = ' ';
                o = put(out, o, p.d, p.dl);
            } else {
                if (have)
                    o = close_path(out, o, &pend);
                o = put(out, o, "<path style=\"", 13);
                o = put(out, o, p.style, p.sl);
                o = put(out, o, "\" d=\"", 5);
                o = put(out, o, p.d, p.dl);
                pend = p;
                have = 1;
            }
            r += p.len;
            /* white space before the next path of the same key is dropped with the join */
            size_t k = r;
            while (k < n && is_space(s[k]))
                k++;
            svg_path q;
            if (k < n && s[k] == '<' && mergeable_path(s + k, n - k, &q) && same_key(&pend, &q))
                r = k;
            continue;
        }
        if (have) {
            o = close_path(out, o, &pend);
            have = 0;
        }
        if (s[r] == '<')
            o = group_tag(s, n, &r, out, o, &g);
        else
            out[o++] = s[r++];
    }
    if (have)
        o = close_path(out, o, &pend);
    return o;
}

/* --- path data: relative where shorter, separators only where needed --- */

/* A number of at most 2 decimals at s[*i] as hundredths; 0 if it is not one. */
static int hundredths(const char *s, size_t n, size_t *i, long long *v)
{
    size_t k = *i;
    while (k < n && (is_space(s[k]) || s[k] == ','))
        k++;
    int neg = 0;
    if (k < n && (s[k] == '-' || s[k] == '+'))
        neg = s[k++] == '-';
    long long a = 0;
    int nd = 0, nf = 0;
    while (k < n && is_digit(s[k]) && nd < 12)
        a = a * 10 + (s[k++] - '0'), nd++;
    if (k < n && s[k] == '.') {
        k++;
        while (k < n && is_digit(s[k]) && nf < 2)
            a = a * 10 + (s[k++] - '0'), nf++;
    }
    if ((nd == 0 && nf == 0) || (k < n && (is_digit(s[k]) || s[k] == '.' || s[k] == 'e' ||
                                           s[k] == 'E')))
        return 0;
    for (; nf < 2; nf++)
        a *= 10;
    *v = neg ? -a : a;
    *i = k;
    return 1;
}

/* v in units of `unit` hundredths (1: hundredths, 10: tenths) at its shortest:
 * trailing zeros and a leading zero dropped ("-.5"). */
static size_t fmt_h(char *o, long long v, int unit)
{
    char b[32];
    size_t n = 0;
    unsigned long long a = v < 0 ? (unsigned long long)(-v) : (unsigned long long)v;
    if (v < 0)
        b[n++] = '-';
    unsigned long long ip = unit == 1 ? a / 100 : a;
    unsigned f = unit == 1 ? (unsigned)(a % 100) : 0;
    if (ip || !f) {
        char ib[24];
        size_t il = 0;
        do {
            ib[il++] = (char)('0' + ip % 10);
            ip /= 10;
        } while (ip);
        while (il)
            b[n++] = ib[--il];
    }
    if (f) {
        b[n++] = '.';
        b[n++] = (char)('0' + f / 10);
        if (f % 10)
            b[n++] = (char)('0' + f % 10);
    }
    memcpy(o, b, n);
    return n;
}

typedef struct {
    char *o;   /* where the next byte goes */
    char last; /* the command letter written last (implicit repeats) */
    int num;   /* a number was written last */
    int dot;   /* ... and it has a '.' */
    int unit;
} d_out;

static void d_cmd(d_out *d, char c)
{
    if (d->last != c) {
        *d->o++ = c;
        d->last = c;
        d->num = 0;
    }
}

static void d_num(d_out *d, long long v)
{
    char b[32];
    size_t l = fmt_h(b, v, d->unit);
    /* a separator unless the sign or a second '.' ends the last number */
    if (d->num && b[0] != '-' && !(b[0] == '.' && d->dot))
        *d->o++ = ' ';
    memcpy(d->o, b, l);
    d->o += l;
    d->num = 1;
    d->dot = memchr(b, '.', l) != NULL;
}

static size_t h_len(long long v, int unit)
{
    char b[32];
    return fmt_h(b, v, unit) + 1;
}

/* hundredths to tenths, half away from zero */
static long long tenths(long long h)
{
    return h >= 0 ? (h + 5) / 10 : -((-h + 5) / 10);
}

/* Whether (px, py) lies within eps of the segment a-b (all in hundredths). */
static int near_segment(const long long *a, const long long *b, long long px, long long py,
                        double eps)
{
    double dx = (double)(b[0] - a[0]), dy = (double)(b[1] - a[1]);
    double ex = (double)(px - a[0]), ey = (double)(py - a[1]);
    double l2 = dx * dx + dy * dy, t = l2 > 0 ? (ex * dx + ey * dy) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    double fx = ex - t * dx, fy = ey - t * dy;
    return fx * fx + fy * fy <= eps * eps;
}

/* In each run of linetos, drop a vertex when every vertex skipped lies within
 * 0.02 pt of the segment that replaces them (greedy, from the run's start):
 * the stroke moves by no more than that, a fiftieth of a pixel, and a peak
 * stays where it is to that. */
enum { SIMPLIFY_EPS_H = 2 }; /* hundredths of a pt */

static void simplify_runs(const char *cmd, long long (*p)[6], unsigned char *drop, size_t nc)
{
    size_t i = 0;
    while (i < nc) {
        if (!(cmd[i] == 'M' || cmd[i] == 'L')) {
            i++;
            continue;
        }
        size_t a = i, j = i + 1; /* a: the anchor, kept */
        while (j < nc && cmd[j] == 'L')
            j++;
        /* the run a .. j-1 (its first a moveto or a lineto) */
        size_t anchor = a;
        for (size_t k = a + 2; k < j; k++) {
            int ok = 1;
            for (size_t m = anchor + 1; m < k && ok; m++)
                ok = near_segment(p[anchor], p[k], p[m][0], p[m][1], SIMPLIFY_EPS_H);
            if (ok)
                drop[k - 1] = 1;
            else
                anchor = k - 1;
        }
        i = j;
    }
}

/* The path data s[0..n) rewritten into o: M, L, C and Z (cairo writes no other)
 * each as the shorter of absolute and relative, numbers at their shortest.
 * `join`: every subpath is one segment with round caps, so a subpath that
 * starts where the last ended continues it (round joins, set by the caller,
 * cover the same).  `simplify`: a stroked path's nearly straight runs
 * (simplify_runs).  `unit` 10: in tenths (the caller scales by 0.1).  The
 * length written, 0 for data of other commands (o untouched). */
static size_t rewrite_d(const char *s, size_t n, char *o, int join, int simplify, int unit)
{
    /* a dry run first: only M L C Z and numbers of 2 decimals */
    size_t i = 0, nc = 0;
    for (;;) {
        while (i < n && (is_space(s[i]) || s[i] == ','))
            i++;
        if (i >= n)
            break;
        char c = s[i++];
        int k = c == 'M' || c == 'L' ? 2 : c == 'C' ? 6 : c == 'Z' ? 0 : -1;
        if (k < 0)
            return 0;
        long long v;
        for (int j = 0; j < k; j++)
            if (!hundredths(s, n, &i, &v))
                return 0;
        nc++;
    }
    char *cmd = malloc(nc + 1);
    long long (*p)[6] = malloc(sizeof *p * (nc + 1));
    unsigned char *drop = calloc(nc + 1, 1);
    if (!cmd || !p || !drop) { /* out of memory: the data as it is */
        free(cmd);
        free(p);
        free(drop);
        return 0;
    }
    i = 0;
    for (size_t c = 0; c < nc; c++) {
        while (i < n && (is_space(s[i]) || s[i] == ','))
            i++;
        cmd[c] = s[i++];
        int k = cmd[c] == 'C' ? 6 : cmd[c] == 'Z' ? 0 : 2;
        for (int j = 0; j < k; j++)
            hundredths(s, n, &i, &p[c][j]);
    }
    /* a moveto where the last segment ended, in a joined path, is a lineto */
    for (size_t c = 1; join && c < nc; c++)
        if (cmd[c] == 'M' && cmd[c - 1] == 'L' && p[c][0] == p[c - 1][0] &&
            p[c][1] == p[c - 1][1])
            drop[c] = 2;
    if (join) { /* drop the repeated points: the run then reads M L L ... */
        size_t m = 0;
        for (size_t c = 0; c < nc; c++)
            if (drop[c] != 2) {
                cmd[m] = cmd[c];
                memcpy(p[m], p[c], sizeof p[c]);
                drop[m] = 0;
                m++;
            }
        nc = m;
    }
    if (simplify)
        simplify_runs(cmd, p, drop, nc);
    d_out d = {o, 0, 0, 0, unit};
    long long cx = 0, cy = 0, sx = 0, sy = 0;
    int first = 1;
    for (size_t c = 0; c < nc; c++) {
        if (drop[c])
            continue;
        char cc = cmd[c];
        int k = cc == 'C' ? 6 : cc == 'Z' ? 0 : 2;
        long long q[6];
        for (int j = 0; j < k; j++)
            q[j] = unit == 10 ? tenths(p[c][j]) : p[c][j];
        if (cc == 'Z') {
            d_cmd(&d, 'z');
            cx = sx, cy = sy;
            continue;
        }
        if (cc == 'M' && first) {
            d_cmd(&d, 'M');
            d_num(&d, q[0]);
            d_num(&d, q[1]);
        } else {
            long long r[6];
            size_t la = 0, lr = 0;
            for (int j = 0; j < k; j++) {
                r[j] = q[j] - (j % 2 ? cy : cx);
                la += h_len(q[j], unit);
                lr += h_len(r[j], unit);
            }
            int rel = lr < la;
            char w = (char)(rel ? cc + ('a' - 'A') : cc);
            /* a moveto's implicit repeats are linetos: always write its letter */
            if (cc == 'M')
                d.last = 0;
            d_cmd(&d, w);
            for (int j = 0; j < k; j++)
                d_num(&d, rel ? r[j] : q[j]);
            if (cc == 'M')
                d.last = rel ? 'l' : 'L';
        }
        first = 0;
        cx = q[k - 2], cy = q[k - 1];
        if (cc == 'M')
            sx = cx, sy = cy;
    }
    free(cmd);
    free(p);
    free(drop);
    return (size_t)(d.o - o);
}

/* Whether path data is only one-segment subpaths: M x y L x y, repeated. */
static int one_segment_subpaths(const char *s, size_t n)
{
    size_t i = 0;
    int want = 'M';
    for (;;) {
        while (i < n && (is_space(s[i]) || s[i] == ','))
            i++;
        if (i >= n)
            return want == 'M';
        if (s[i++] != want)
            return 0;
        long long v;
        if (!hundredths(s, n, &i, &v) || !hundredths(s, n, &i, &v))
            return 0;
        want = want == 'M' ? 'L' : 'M';
    }
}

/* The value of attribute `name` in the tag s[0..e): its start and length. */
static int tag_attr(const char *s, size_t e, const char *name, size_t *vb, size_t *vl)
{
    size_t nl = strlen(name);
    for (size_t k = 0; k + nl + 3 <= e; k++)
        if (is_space(s[k]) && memcmp(s + k + 1, name, nl) == 0 && s[k + 1 + nl] == '=' &&
            s[k + 2 + nl] == '"') {
            size_t b = k + nl + 3, l = 0;
            while (b + l < e && s[b + l] != '"')
                l++;
            if (b + l >= e)
                return 0;
            *vb = b;
            *vl = l;
            return 1;
        }
    return 0;
}

/* A drawn path of cairo's (style, d, and no transform or the page's flip
 * matrix(1,0,0,-1,0,H)) written in tenths of a pt under a scale of 0.1, its
 * stroke width scaled up to match: one digit less a number, 0.1 pt (a
 * seventh of a pixel) the precision of a line on a 900 pt page.  The length
 * written to o; 0 for any other path (o untouched). */
static size_t tenths_path(const char *t, size_t tl, char *o, int join, int stroked)
{
    size_t sb, sl, db, dl, tb = 0, tlen = 0;
    if (!tag_attr(t, tl, "style", &sb, &sl) || !tag_attr(t, tl, "d", &db, &dl) || dl == 0)
        return 0;
    int has_tr = tag_attr(t, tl, "transform", &tb, &tlen);
    /* nothing else in the tag: <path style="S" d="D"[ transform="T"]/> */
    size_t want = 6 + 7 + sl + 1 + 4 + dl + 1 + (has_tr ? 12 + tlen + 1 : 0) + 2;
    if (tl != want || memcmp(t, "<path style=\"", 13) != 0 || db != 13 + sl + 5 ||
        memcmp(t + tl - 2, "/>", 2) != 0)
        return 0;
    const char *st = t + sb, *tr = t + tb;
    if (contains(st, sl, "dasharray") ||
        !(contains(st, sl, "stroke-width:") || contains(st, sl, "stroke:none;")))
        return 0;
    const char flip[] = "matrix(1,0,0,-1,0,";
    if (has_tr && !(tlen > sizeof flip && memcmp(tr, flip, sizeof flip - 1) == 0 &&
                    tr[tlen - 1] == ')'))
        return 0;
    size_t w = 0;
    memcpy(o + w, "<path style=\"", 13);
    w += 13;
    for (size_t k = 0; k < sl;) { /* the style, its stroke width times 10 */
        if (k + 13 <= sl && memcmp(st + k, "stroke-width:", 13) == 0) {
            size_t i = k + 13;
            long long v;
            if (!hundredths(st, sl, &i, &v) || v < 0)
                return 0;
            memcpy(o + w, st + k, 13);
            w += 13;
            w += fmt_h(o + w, 10 * v, 1);
            k = i;
            continue;
        }
        o[w++] = st[k++];
    }
    size_t style_end = w;
    memcpy(o + w, "\" d=\"", 5);
    w += 5;
    size_t nl = rewrite_d(t + db, dl, o + w, join, stroked, 10);
    if (nl == 0)
        return 0;
    w += nl;
    if (has_tr) {
        size_t hb = sizeof flip - 1; /* H, as it is */
        static const char m[] = "\" transform=\"matrix(.1,0,0,-.1,0,";
        memcpy(o + w, m, sizeof m - 1);
        w += sizeof m - 1;
        memcpy(o + w, tr + hb, tlen - hb);
        w += tlen - hb;
    } else {
        static const char sc[] = "\" transform=\"scale(.1)";
        memcpy(o + w, sc, sizeof sc - 1);
        w += sizeof sc - 1;
    }
    memcpy(o + w, "\"/>", 3);
    w += 3;
    if (join) /* bevel -> round (rewrite_d joined the segments) */
        for (size_t k = 13; k + 22 <= style_end; k++)
            if (memcmp(o + k, "stroke-linejoin:bevel;", 22) == 0) {
                memcpy(o + k + 16, "round", 5);
                break;
            }
    return w;
}

size_t lhq_svg_paths(const char *s, size_t n, char *out)
{
    size_t r = 0, w = 0;
    int in_symbol = 0, in_text = 0;
    while (r < n) {
        if (s[r] != '<') {
            /* white space between tags is nothing in SVG outside text (cairo writes none) */
            size_t k = r;
            while (k < n && is_space(s[k]))
                k++;
            if (!in_text && (k == n || s[k] == '<') && w > 0 && out[w - 1] == '>') {
                r = k;
                continue;
            }
            out[w++] = s[r++];
            continue;
        }
        size_t e = r; /* the end of the tag */
        char q = 0;
        while (e < n && (q || s[e] != '>')) {
            if (q && s[e] == q)
                q = 0;
            else if (!q && (s[e] == '"' || s[e] == '\''))
                q = s[e];
            e++;
        }
        if (e >= n) {
            memcpy(out + w, s + r, n - r);
            w += n - r;
            break;
        }
        const char *t = s + r;
        size_t tl = e + 1 - r;
        if (tl > 7 && memcmp(t, "<symbol", 7) == 0)
            in_symbol = 1;
        else if (tl > 8 && memcmp(t, "</symbol", 8) == 0)
            in_symbol = 0;
        else if (tl > 5 && memcmp(t, "<text", 5) == 0 && t[tl - 2] != '/')
            in_text = 1;
        else if (tl > 6 && memcmp(t, "</text", 6) == 0)
            in_text = 0;
        size_t db, dl, sb = 0, sl = 0;
        if (!(tl > 6 && memcmp(t, "<path", 5) == 0 && is_space(t[5])) ||
            !tag_attr(t, tl, "d", &db, &dl) || dl == 0) {
            memcpy(out + w, t, tl);
            w += tl;
            r = e + 1;
            continue;
        }
        int have_style = tag_attr(t, tl, "style", &sb, &sl);
        const char *st = t + sb;
        size_t tb, tlen;
        int join = have_style && contains(st, sl, "fill:none;") &&
                   contains(st, sl, "stroke-linecap:round;") &&
                   contains(st, sl, "stroke-linejoin:bevel;") &&
                   one_segment_subpaths(t + db, dl);
        /* a glyph's outline (filled, unstroked, in its symbol) in tenths, scaled back:
         * 0.1 pt on a glyph of 14 pt, one digit less a number */
        int glyph = in_symbol && have_style && sl == 12 && memcmp(st, "stroke:none;", 12) == 0 &&
                    !tag_attr(t, tl, "transform", &tb, &tlen);
        int stroked = have_style && contains(st, sl, "fill:none;");
        size_t tw = tenths_path(t, tl, out + w, join, stroked);
        if (!glyph && tw) {
            w += tw;
            r = e + 1;
            continue;
        }
        size_t o0 = w;
        memcpy(out + w, t, db);
        w += db;
        size_t nl = rewrite_d(t + db, dl, out + w, join, stroked, glyph ? 10 : 1);
        if (nl == 0) { /* data of other commands: as it is */
            memcpy(out + o0, t, tl);
            w = o0 + tl;
            r = e + 1;
            continue;
        }
        if (join) { /* bevel -> round: the same length, where it is in the style */
            for (size_t k = sb; k + 22 <= sb + sl; k++)
                if (memcmp(out + o0 + k, "stroke-linejoin:bevel;", 22) == 0) {
                    memcpy(out + o0 + k + 16, "round", 5);
                    break;
                }
        }
        w += nl;
        if (glyph) {
            static const char sc[] = "\" transform=\"scale(.1)";
            memcpy(out + w, sc, sizeof sc - 1);
            w += sizeof sc - 1;
        }
        memcpy(out + w, t + db + dl, tl - (db + dl));
        w += tl - (db + dl);
        r = e + 1;
    }
    return w;
}

/* A glyph of cairo's, <symbol overflow="visible" id="I"><path .../></symbol>,
 * as the path alone with the symbol's id: a <use> may reference any element,
 * and a symbol without viewBox and with visible overflow only translates by
 * the use's x, y, as a path does (SVG 1.1 5.6, 5.5).  In place; the new
 * length.  About 35 bytes a glyph, a third of a figure's definitions. */
size_t lhq_svg_glyphs(char *s, size_t n)
{
    static const char sym[] = "<symbol overflow=\"visible\" id=\"", end[] = "</symbol>";
    const size_t ls = sizeof sym - 1, le = sizeof end - 1;
    size_t r = 0, w = 0;
    while (r < n) {
        const char *p = r + ls <= n ? memchr(s + r, '<', n - r) : NULL;
        size_t at = p ? (size_t)(p - s) : n;
        memmove(s + w, s + r, at - r);
        w += at - r;
        r = at;
        if (r >= n)
            break;
        /* <symbol overflow="visible" id="I"><path X/></symbol>, I without quotes */
        size_t id = r + ls, q = id, pe = 0;
        if (r + ls <= n && memcmp(s + r, sym, ls) == 0) {
            while (q < n && s[q] != '"' && s[q] != '>')
                q++;
            if (q + 8 < n && memcmp(s + q, "\"><path ", 8) == 0) {
                pe = q + 8;
                while (pe < n && s[pe] != '>' && s[pe] != '<')
                    pe++;
            }
        }
        if (!pe || pe >= n || s[pe] != '>' || s[pe - 1] != '/' || pe + 1 + le > n ||
            memcmp(s + pe + 1, end, le) != 0) {
            s[w++] = s[r++]; /* anything else: as it is */
            continue;
        }
        /* <path id="I" X/>: "<path id=\"" + I + "\" " + X + "/>" */
        size_t il = q - id, xl = pe - (q + 8); /* X with its closing '/' */
        char idb[64];
        if (il >= sizeof idb) {
            s[w++] = s[r++];
            continue;
        }
        memcpy(idb, s + id, il);
        size_t x0 = q + 8;
        memcpy(s + w, "<path id=\"", 10);
        w += 10;
        memcpy(s + w, idb, il);
        w += il;
        s[w++] = '"';
        s[w++] = ' ';
        memmove(s + w, s + x0, xl + 1); /* X, "/>" */
        w += xl + 1;
        r = pe + 1 + le;
    }
    return w;
}
