/* loadhq — copying text into fixed buffers without losing it silently.
 *
 * Data strings (names, units, numbers, options) are copied with
 * lhq_strlcpy_checked, which refuses what does not fit instead of cutting
 * it; display-only text (titles, quoted values in messages) is cut with the
 * lhq_utf8_* helpers, which never split a UTF-8 character.
 */
#ifndef LOADHQ_TEXT_H
#define LOADHQ_TEXT_H

#include <stddef.h>
#include <string.h>
#include "loadhq/error.h"

#include "loadhq/export.h"
LHQ_BEGIN_DECLS

/* Copy src[0..len) and a NUL into dst (cap bytes).  LHQ_ERANGE, and dst
 * empty, when len + 1 > cap: the caller names the field and the limit. */
lhq_status lhq_strlcpy_checked(char *dst, size_t cap, const char *src, size_t len);

/* Offset of the first byte of s[0..len) that is not well-formed UTF-8
 * (overlong forms, surrogates and code points above U+10FFFF included) or
 * is a NUL; len when there is none. */
size_t lhq_utf8_invalid_at(const char *s, size_t len);

/* Length of the longest prefix of the UTF-8 text s[0..len) of at most max
 * bytes that ends on a character boundary (for "%.*s"). */
size_t lhq_utf8_prefix(const char *s, size_t len, size_t max);

/* "%.*s" arguments: at most max bytes of s, cut at a character boundary. */
#define LHQ_UTF8_ARG(s, max) (int)lhq_utf8_prefix((s), strlen(s), (max)), (s)

/* Display only: as much of src as fits in dst (cap bytes), cut at a
 * character boundary. */
void lhq_utf8_fit(char *dst, size_t cap, const char *src);

/* Drop an incomplete character at the end of s, as left by a snprintf that
 * ran out of room. */
void lhq_utf8_clip(char *s);

LHQ_END_DECLS
#endif
