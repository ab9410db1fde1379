/* loadhq CLI — data strings in exported files, one escaping function per
 * format (docs/exit-status.md, "Names in exported files").  A data string is
 * anything that comes from a file or the command line: the aircraft name,
 * the file path, block and input names and units.  JSON strings are escaped
 * by the JSON writer and HTML by the report. */
#include "cli.h"

#include <string.h>

/* Octave/MATLAB comment text: a comment ends at the end of the line, so a
 * newline in a name would start a line of code; control characters are
 * written as visible \n, \r, \t, \xHH instead. */
void esc_m_comment(FILE *fp, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '\n')
            fputs("\\n", fp);
        else if (c == '\r')
            fputs("\\r", fp);
        else if (c == '\t')
            fputs("\\t", fp);
        else if (c < 0x20 || c == 0x7f)
            fprintf(fp, "\\x%02X", c);
        else
            fputc(c, fp);
    }
}

/* An Octave/MATLAB string literal: '...' with ' doubled.  A single-quoted
 * literal has no escapes and cannot hold a line break, so a control
 * character is spliced in as char(N): ['a' char(10) 'b'] is the same string
 * in both languages.  An ill-formed UTF-8 sequence is U+FFFD, as in CSV. */
void esc_m_string(FILE *fp, const char *str)
{
    const unsigned char *s = (const unsigned char *)str;
    int ctl = 0;
    for (const unsigned char *t = s; *t; t++)
        ctl |= *t < 0x20 || *t == 0x7f;
    fputs(ctl ? "['" : "'", fp);
    while (*s) {
        int n = cli_utf8_take(fp, &s);
        if (n == 0)
            continue; /* an ill-formed sequence, written as U+FFFD */
        if (*s < 0x20 || *s == 0x7f)
            fprintf(fp, "' char(%d) '", *s);
        else if (*s == '\'')
            fputs("''", fp);
        else
            fwrite(s, 1, (size_t)n, fp);
        s += n;
    }
    fputs(ctl ? "']" : "'", fp);
}

/* s with '"' doubled and each ill-formed UTF-8 sequence as U+FFFD, as the JSON
 * writer does (a file path or a message may carry any bytes; a CSV reader
 * decoding UTF-8 strictly must not fail on them). */
static void put_csv_text(FILE *fp, const char *str)
{
    const unsigned char *s = (const unsigned char *)str;
    while (*s) {
        int n = cli_utf8_take(fp, &s);
        if (n == 0)
            continue; /* an ill-formed sequence, written as U+FFFD */
        if (*s == '"')
            fputc('"', fp);
        fwrite(s, 1, (size_t)n, fp);
        s += n;
    }
}

/* A CSV field (RFC 4180 section 2): quoted, with '"' doubled, when it holds a
 * comma, a quote or a line break.  A field that begins with = + - @ (or a tab
 * or CR) would be read as a formula by a spreadsheet, so it gets a leading
 * apostrophe and is quoted (OWASP, "CSV Injection").  Numbers are not written
 * through here. */
void esc_csv(FILE *fp, const char *s)
{
    int formula = s[0] && strchr("=+-@\t\r", s[0]) != NULL;
    int quote = formula || strpbrk(s, ",\"\r\n") != NULL;
    if (!quote) {
        put_csv_text(fp, s);
        return;
    }
    fputc('"', fp);
    if (formula)
        fputc('\'', fp);
    put_csv_text(fp, s);
    fputc('"', fp);
}
