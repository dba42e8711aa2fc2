/*
** error.c: formatting of ff_error messages (see ff_error.h).
*/
#include "ff_error.h"

#include <stdio.h>
#include <string.h>

/* A message is one line of text, whatever it quotes: a file name with a
** newline in it, or bytes of a file, must not make it look like two lines
** (one of which could read like a success) or drive a terminal with escape
** sequences. Control characters become \n, \r, \t or \xNN. */
static void one_line(ff_error *err)
{
    char out[sizeof err->msg];
    size_t o = 0;
    for (const unsigned char *c = (const unsigned char *)err->msg; *c && o + 5 < sizeof out; c++) {
        if (*c >= 0x20 && *c != 0x7f) {
            out[o++] = (char)*c;
        } else {
            const char *esc = *c == '\n' ? "\\n" : *c == '\r' ? "\\r" : *c == '\t' ? "\\t" : NULL;
            o += (size_t)(esc ? snprintf(out + o, sizeof out - o, "%s", esc)
                              : snprintf(out + o, sizeof out - o, "\\x%02x", *c));
        }
    }
    out[o] = '\0';
    memcpy(err->msg, out, o + 1);
}

int ff_fail(ff_error *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        one_line(err);
    }
    return -1;
}

int ff_fail_at(ff_error *err, const char *file, long line, const char *fmt, ...)
{
    if (err) {
        int n = line > 0 ? snprintf(err->msg, sizeof err->msg, "%s:%ld: ", file, line)
                         : snprintf(err->msg, sizeof err->msg, "%s: ", file);
        if (n < 0) n = 0;
        if ((size_t)n < sizeof err->msg) {
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(err->msg + n, sizeof err->msg - (size_t)n, fmt, ap);
            va_end(ap);
        }
        one_line(err);
    }
    return -1;
}
