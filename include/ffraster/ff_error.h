/*
** ff_error.h: how the library reports failure.
**
** Every function that can fail takes an `ff_error *` as its last argument and
** returns 0 on success, -1 on failure. On failure the error holds one line of
** text naming what went wrong and, where there is one, the file and line:
**     "models/box.3d:12: expected 3 numbers, found 2"
** A message is always one line: control characters in what it quotes (a
** file name with a newline, bytes of a file) are written as \n, \t or \xNN.
** The library never prints and never calls exit(); the command-line tools print
** the message and choose the exit status. Passing NULL for the error is allowed
** when the caller does not want the text.
*/
#ifndef FF_ERROR_H
#define FF_ERROR_H

#include <stdarg.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ff_error {
    char msg[1024];
} ff_error;

/* Formats a message into err (if err is not NULL) and returns -1, so that a
** failing function can end with `return ff_fail(err, "...", ...);`. */
int ff_fail(ff_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Like ff_fail, but prefixes "file:line: " (line 0 is left out). */
int ff_fail_at(ff_error *err, const char *file, long line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

#ifdef __cplusplus
}
#endif

#endif
