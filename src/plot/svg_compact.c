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
 * result is never longer than the token when it changes, else it is copied. */
static void round_token(char *s, size_t n, size_t *r, size_t *w)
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
    if (expo || fe - fb <= 2 || ie - ib > 40) {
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
                char prev = c;
                while (r < n && s[r] != c) {
                    char h = s[r];
                    int num = is_digit(h) || (h == '.' && r + 1 < n && is_digit(s[r + 1])) ||
                              ((h == '-' || h == '+') && r + 1 < n &&
                               (is_digit(s[r + 1]) ||
                                (s[r + 1] == '.' && r + 2 < n && is_digit(s[r + 2]))));
                    if (!plain && num && !is_word(prev)) {
                        round_token(s, n, &r, &w);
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
           (!a->tr || memcmp(a->tr, b->tr, a->tl) == 0) && !a->tr == !b->tr;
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

size_t lhq_svg_merge(const char *s, size_t n, char *out)
{
    size_t r = 0, o = 0;
    svg_path pend;
    int have = 0;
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

static size_t fmt_h(char *o, long long v)
{
    char b[32];
    size_t n = 0;
    unsigned long long a = v < 0 ? (unsigned long long)(-v) : (unsigned long long)v;
    if (v < 0)
        b[n++] = '-';
    char ib[24];
    size_t il = 0;
    unsigned long long ip = a / 100;
    do {
        ib[il++] = (char)('0' + ip % 10);
        ip /= 10;
    } while (ip);
    while (il)
        b[n++] = ib[--il];
    unsigned f = (unsigned)(a % 100);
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
    char *o;     /* where the next byte goes */
    char last;   /* the command letter written last (implicit repeats) */
    int num;     /* a number was written last */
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
    if (d->num && v >= 0)
        *d->o++ = ' ';
    d->o += fmt_h(d->o, v);
    d->num = 1;
}

static size_t h_len(long long v)
{
    char b[32];
    return fmt_h(b, v);
}

/* Rewrite the path data s[0..n) in place: M, L, C and Z (cairo writes no other)
 * each as the shorter of absolute and relative, numbers at their shortest.
 * `join`: every subpath is one segment with round caps, so a subpath that
 * starts where the last ended continues it (round joins, set by the caller,
 * cover the same).  The new length; n (unchanged) for anything else. */
static size_t rewrite_d(char *s, size_t n, int join)
{
    /* a dry run first: only M L C Z and numbers of 2 decimals */
    size_t i = 0;
    for (;;) {
        while (i < n && (is_space(s[i]) || s[i] == ','))
            i++;
        if (i >= n)
            break;
        char c = s[i++];
        int k = c == 'M' || c == 'L' ? 2 : c == 'C' ? 6 : c == 'Z' ? 0 : -1;
        if (k < 0)
            return n;
        long long v;
        for (int j = 0; j < k; j++)
            if (!hundredths(s, n, &i, &v))
                return n;
    }
    d_out d = {s, 0, 0};
    long long cx = 0, cy = 0, sx = 0, sy = 0;
    int first = 1, closed = 0;
    i = 0;
    for (;;) {
        while (i < n && (is_space(s[i]) || s[i] == ','))
            i++;
        if (i >= n)
            break;
        char c = s[i++];
        long long p[6];
        int k = c == 'C' ? 6 : c == 'Z' ? 0 : 2;
        for (int j = 0; j < k; j++)
            hundredths(s, n, &i, &p[j]);
        if (c == 'Z') {
            d_cmd(&d, 'z');
            cx = sx, cy = sy;
            closed = 1;
            continue;
        }
        if (c == 'M' && join && !first && !closed && p[0] == cx && p[1] == cy)
            continue; /* the next segment starts where this one ends */
        if (c == 'M' && first) {
            d_cmd(&d, 'M');
            d_num(&d, p[0]);
            d_num(&d, p[1]);
        } else {
            long long r[6];
            size_t la = 0, lr = 0;
            for (int j = 0; j < k; j++) {
                r[j] = p[j] - (j % 2 ? cy : cx);
                la += h_len(p[j]) + 1;
                lr += h_len(r[j]) + 1;
            }
            int rel = lr < la;
            char cmd = (char)(rel ? c + ('a' - 'A') : c);
            /* a moveto's implicit repeats are linetos: always write its letter */
            if (c == 'M')
                d.last = 0;
            d_cmd(&d, cmd);
            for (int j = 0; j < k; j++)
                d_num(&d, rel ? r[j] : p[j]);
            if (c == 'M')
                d.last = rel ? 'l' : 'L';
        }
        first = 0;
        closed = 0;
        cx = p[k - 2], cy = p[k - 1];
        if (c == 'M')
            sx = cx, sy = cy;
    }
    return (size_t)(d.o - s);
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

size_t lhq_svg_paths(char *s, size_t n)
{
    size_t r = 0, w = 0;
    while (r < n) {
        if (!(s[r] == '<' && r + 5 < n && memcmp(s + r, "<path", 5) == 0 && is_space(s[r + 5]))) {
            s[w++] = s[r++];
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
            s[w++] = s[r++];
            continue;
        }
        const char *st = NULL;
        size_t stl = 0, db = 0, dl = 0;
        for (size_t k = r; k + 2 < e; k++) {
            if (is_space(s[k]) && (memcmp(s + k + 1, "d=\"", 3) == 0) && !db)
                db = k + 4;
            if (is_space(s[k]) && k + 8 < e && memcmp(s + k + 1, "style=\"", 7) == 0 && !st)
                st = s + k + 8;
        }
        if (st)
            while (st + stl < s + e && st[stl] != '"')
                stl++;
        if (db)
            while (db + dl < e && s[db + dl] != '"')
                dl++;
        if (!db || db + dl >= e) {
            memmove(s + w, s + r, e + 1 - r);
            w += e + 1 - r;
            r = e + 1;
            continue;
        }
        int join = st && contains(st, stl, "fill:none;") &&
                   contains(st, stl, "stroke-linecap:round;") &&
                   contains(st, stl, "stroke-linejoin:bevel;") &&
                   one_segment_subpaths(s + db, dl);
        if (join) { /* bevel -> round: the same length, written where it is */
            char *b = strstr(s + (st - s), "stroke-linejoin:bevel;");
            if (b && b < st + stl)
                memcpy(b + 16, "round", 5);
        }
        size_t nl = rewrite_d(s + db, dl, join);
        /* the tag up to d's value, the new value, the rest of the tag */
        memmove(s + w, s + r, db - r);
        w += db - r;
        memmove(s + w, s + db, nl);
        w += nl;
        memmove(s + w, s + db + dl, e + 1 - (db + dl));
        w += e + 1 - (db + dl);
        r = e + 1;
    }
    return w;
}
