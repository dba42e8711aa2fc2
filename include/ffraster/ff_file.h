/*
** ff_file.h: reading whole files, and writing files whole or not at all.
**
** Output is never left half-written: ff_out_open creates a temporary file in
** the target's folder (so the final rename stays on one file system and is
** atomic), the caller writes through `fp`, and ff_out_commit flushes, closes
** and renames it over the target. Any failure, or ff_out_abort, removes the
** temporary file and leaves an existing target untouched.
**
** A target that exists and is not a regular file (a terminal, a pipe,
** /dev/stdout, /dev/full) cannot be replaced by a rename: it is written
** directly, and a failed write is still reported.
*/
#ifndef FF_FILE_H
#define FF_FILE_H

#include <stdio.h>
#include <stddef.h>
#include "ff_error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ff_out {
    FILE *fp;
    char target[4096];
    char temp[4096];    /* empty when writing the target directly */
} ff_out;

int ff_out_open(ff_out *out, const char *path, ff_error *err);
int ff_out_commit(ff_out *out, ff_error *err);
void ff_out_abort(ff_out *out);

/* Reads a whole file into a NUL-terminated buffer the caller frees. Files
** larger than max_size are refused before reading. */
int ff_read_file(const char *path, size_t max_size, char **data, size_t *size,
                 ff_error *err);

#ifdef __cplusplus
}
#endif

#endif
