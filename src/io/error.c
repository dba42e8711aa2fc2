/*
** error.c: formatting of ff_error messages (see ff_error.h).
*/
#include "ff_error.h"

#include <stdio.h>

int ff_fail(ff_error *err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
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
    }
    return -1;
}
