/* loadhq — text copying helpers (see include/loadhq/text.h). */
#include "loadhq/text.h"

#include <string.h>

lhq_status lhq_strlcpy_checked(char *dst, size_t cap, const char *src, size_t len)
{
    if (cap == 0)
        return LHQ_ERANGE;
    if (len >= cap) {
        dst[0] = '\0';
        return LHQ_ERANGE;
    }
    memcpy(dst, src, len);
    dst[len] = '\0';
    return LHQ_OK;
}

size_t lhq_utf8_invalid_at(const char *str, size_t len)
{
    const unsigned char *s = (const unsigned char *)str;
    size_t i = 0;
    while (i < len) {
        unsigned c = s[i];
        size_t n;
        unsigned min;
        if (c == 0)
            return i;
        if (c < 0x80) {
            i++;
            continue;
        } else if (c >= 0xC2 && c <= 0xDF) {
            n = 1;
            min = 0x80;
        } else if (c >= 0xE0 && c <= 0xEF) {
            n = 2;
            min = 0x800;
        } else if (c >= 0xF0 && c <= 0xF4) {
            n = 3;
            min = 0x10000;
        } else {
            return i;
        }
        unsigned cp = c & (0x3Fu >> n);
        for (size_t k = 1; k <= n; k++) {
            if (i + k >= len || (s[i + k] & 0xC0) != 0x80)
                return i;
            cp = (cp << 6) | (s[i + k] & 0x3Fu);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
            return i;
        i += n + 1;
    }
    return len;
}

size_t lhq_utf8_prefix(const char *s, size_t len, size_t max)
{
    if (len <= max)
        return len;
    size_t k = max;
    /* s[k] is the first byte left out: never leave out a continuation */
    while (k > 0 && ((unsigned char)s[k] & 0xC0) == 0x80)
        k--;
    return k;
}

void lhq_utf8_fit(char *dst, size_t cap, const char *src)
{
    if (cap == 0)
        return;
    size_t k = lhq_utf8_prefix(src, strlen(src), cap - 1);
    memmove(dst, src, k);
    dst[k] = '\0';
}

void lhq_utf8_clip(char *s)
{
    size_t len = strlen(s);
    /* the last lead byte within the final four, and the length it announces */
    for (size_t back = 1; back <= 4 && back <= len; back++) {
        unsigned c = (unsigned char)s[len - back];
        if ((c & 0xC0) == 0x80)
            continue;
        size_t need = c < 0x80 ? 1 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
        if (need > back)
            s[len - back] = '\0';
        return;
    }
}
