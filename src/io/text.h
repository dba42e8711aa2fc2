/*
** text.h: reading the text formats (internal to the library and its
** programs): lines, blank characters and numbers, one way for every reader:
** the .3d and .patch readers, the scene's attributes and the command lines.
**
** Numbers are read by the C library (strtof, strtod, strtoul), which
** follows the thread's LC_NUMERIC: the library's readers switch their
** thread to the "C" locale around a call (c_locale.h), so a host program's
** setlocale(LC_ALL, "de_DE.UTF-8") changes nothing (tests/test_locale.c);
** the programs never call setlocale.
*/
#ifndef FF_IO_TEXT_H
#define FF_IO_TEXT_H

#include <stddef.h>

/* ---- lines --------------------------------------------------------------------- */

/* A buffer read line by line; `line` is the number of the line last
** returned (1 for the first). */
typedef struct ff__lines {
    const char *p, *end;
    long line;
} ff__lines;

static inline ff__lines ff__lines_of(const char *data, size_t size)
{
    return (ff__lines){ data, data + size, 0 };
}

/* The next line [*b, *e) without its end of line (LF, or CR-LF as Windows
** writes it); 0 at the end of the buffer. */
int ff__line_next(ff__lines *r, const char **b, const char **e);
/* The same, passing over lines of blanks only (their numbers counted). */
int ff__line_next_filled(ff__lines *r, const char **b, const char **e);

/* The blanks that separate tokens: space, tab, CR, VT and FF. */
static inline int ff__is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/* ---- numbers ------------------------------------------------------------------- */

/* What a token or a string is, read as a number. */
typedef enum ff__number {
    FF__NUMBER_OK,
    FF__NUMBER_TOO_LONG,        /* a token of 64 characters or more */
    FF__NUMBER_NUL,             /* a NUL byte inside the token */
    FF__NUMBER_NOT,             /* not a number (or more than a number) */
    FF__NUMBER_INFINITE,        /* NaN or infinity, spelt out */
    FF__NUMBER_OVERFLOW,        /* a numeral beyond a float's range, or (integers) the
                                   range asked for; *out is set (to infinity if beyond a double) */
    FF__NUMBER_UNDERFLOW,       /* a numeral so small it read as 0 or denormal; *out is set */
} ff__number;

/* The token s[0..len) exactly: a float as strtof reads it (rounded once,
** from the text). */
ff__number ff__token_float(const char *s, size_t len, float *out);
/* The token s[0..len) exactly: a double, within a float's range. */
ff__number ff__token_double(const char *s, size_t len, double *out);
/* The token s[0..len) exactly: digits only, a whole number (at most
** ULONG_MAX: larger reads as ULONG_MAX, for the caller's limit to refuse). */
ff__number ff__token_whole(const char *s, size_t len, unsigned long *out);

/* A whole string (a command-line argument, an attribute's value), blanks
** after it allowed with trailing_blanks: a double within a float's range. */
ff__number ff__string_double(const char *s, int trailing_blanks, double *out);
/* A whole string: a decimal integer from lo to hi (FF__NUMBER_OVERFLOW when
** outside them). */
ff__number ff__string_long(const char *s, long lo, long hi, long *out);

/* A number's status after strtod or strtof returned v, with errno as the
** call left it: FF__NUMBER_OK, _INFINITE, _OVERFLOW or _UNDERFLOW. */
ff__number ff__number_class(double v, int range_error);

#endif
