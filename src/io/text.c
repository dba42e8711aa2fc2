/*
** text.c: lines, blanks and numbers of the text formats (see text.h).
*/
#include "text.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int ff__line_next(ff__lines *r, const char **b, const char **e)
{
    if (r->p >= r->end) return 0;
    const char *s = r->p;
    const char *nl = memchr(s, '\n', (size_t)(r->end - s));
    const char *t = nl ? nl : r->end;
    r->p = nl ? nl + 1 : r->end;
    if (t > s && t[-1] == '\r') t--;
    r->line++;
    *b = s;
    *e = t;
    return 1;
}

int ff__line_next_filled(ff__lines *r, const char **b, const char **e)
{
    while (ff__line_next(r, b, e)) {
        const char *q = *b;
        while (q < *e && ff__is_blank(*q)) q++;
        if (q < *e) return 1;
    }
    return 0;
}

/* The token as a C string in buf (64 bytes), or why it cannot be one. */
enum { TOKEN_MAX = 64 };

static ff__number token_copy(const char *s, size_t len, char buf[TOKEN_MAX])
{
    if (len >= TOKEN_MAX) return FF__NUMBER_TOO_LONG;
    if (memchr(s, '\0', len)) return FF__NUMBER_NUL;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return FF__NUMBER_OK;
}

ff__number ff__number_class(double v, int range_error)
{
    if (isnan(v) || (isinf(v) && !range_error)) return FF__NUMBER_INFINITE;
    if (!isfinite(v) || !isfinite((float)v)) return FF__NUMBER_OVERFLOW;
    return range_error ? FF__NUMBER_UNDERFLOW : FF__NUMBER_OK;
}

/* The token read by strtof (single) or strtod: a float is read from the
** text once, never rounded from a double. */
static ff__number token_number(const char *s, size_t len, int single, double *out)
{
    char tok[TOKEN_MAX];
    const ff__number copied = token_copy(s, len, tok);
    if (copied != FF__NUMBER_OK) return copied;
    char *stop;
    errno = 0;
    const double v = single ? (double)strtof(tok, &stop) : strtod(tok, &stop);
    if (len == 0 || stop != tok + len) return FF__NUMBER_NOT;
    *out = v;
    return ff__number_class(v, errno == ERANGE);
}

ff__number ff__token_float(const char *s, size_t len, float *out)
{
    double v = 0;
    const ff__number got = token_number(s, len, 1, &v);
    *out = (float)v;            /* exact: v is a float's value */
    return got;
}

ff__number ff__token_double(const char *s, size_t len, double *out)
{
    return token_number(s, len, 0, out);
}

ff__number ff__token_whole(const char *s, size_t len, unsigned long *out)
{
    char tok[TOKEN_MAX];
    const ff__number copied = token_copy(s, len, tok);
    if (copied != FF__NUMBER_OK) return copied;
    char *stop;
    const unsigned long v = strtoul(tok, &stop, 10);
    if (len == 0 || stop != tok + len || tok[0] < '0' || tok[0] > '9') return FF__NUMBER_NOT;
    *out = v;
    return FF__NUMBER_OK;
}

ff__number ff__string_double(const char *s, int trailing_blanks, double *out)
{
    char *end;
    errno = 0;
    const double v = strtod(s, &end);
    const int range_error = errno == ERANGE;
    if (trailing_blanks)
        while (*end == ' ' || *end == '\t') end++;
    if (end == s || *end != '\0') return FF__NUMBER_NOT;
    *out = v;
    return ff__number_class(v, range_error);
}

ff__number ff__string_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    const long v = strtol(s, &end, 10);
    if (end == s || *end != '\0') return FF__NUMBER_NOT;
    *out = v;
    return errno == ERANGE || v < lo || v > hi ? FF__NUMBER_OVERFLOW : FF__NUMBER_OK;
}
