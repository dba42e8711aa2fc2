/*
** patch.c: the Bezier patch file reader (format in ff_patch.h).
**
** Strict like the `.3d` reader: every line must hold exactly the numbers the
** format puts there, each index must name an existing control point, and
** counts must fit in the bytes that follow before anything is allocated.
*/
#define _POSIX_C_SOURCE 200809L
#include "ff_patch.h"
#include "ff_file.h"
#include "c_locale.h"
#include "text.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A patch file read line by line (text.h), with its name for messages. */
typedef struct reader {
    ff__lines lines;
    const char *name;
} reader;

/* The next line that is not blank: several published copies of
** teapot.patch have blank lines. */
static int next_line(reader *r, const char **b, const char **e)
{
    return ff__line_next_filled(&r->lines, b, e);
}

/* Splits a line at commas and blanks into exactly `want` numbers. */
static int parse_line(reader *r, const char *b, const char *e, double *out, int want,
                      int integers, ff_error *err)
{
    const long line = r->lines.line;
    int n = 0;
    const char *p = b;
    for (;;) {
        while (p < e && ff__is_blank(*p)) p++;
        if (p >= e) break;
        if (n > 0) {
            if (*p != ',')
                return ff_fail_at(err, r->name, line, "expected ',' between numbers");
            p++;
            while (p < e && ff__is_blank(*p)) p++;
        }
        const char *s = p;
        while (p < e && *p != ',' && !ff__is_blank(*p)) p++;
        const size_t len = (size_t)(p - s);
        if (len == 0)
            return ff_fail_at(err, r->name, line, "missing number after ','");
        if (len >= 64)
            return ff_fail_at(err, r->name, line, "'%.20s...' is not a number", s);
        if (n == want)
            return ff_fail_at(err, r->name, line, "expected %d numbers, found more", want);
        double v = 0;
        unsigned long whole = 0;
        const ff__number got = integers ? ff__token_whole(s, len, &whole) : ff__token_double(s, len, &v);
        if (integers) v = (double)whole;
        switch (got) {
        case FF__NUMBER_OK:
        case FF__NUMBER_UNDERFLOW:
            break;
        case FF__NUMBER_NUL:
            return ff_fail_at(err, r->name, line, "a NUL byte inside a number");
        case FF__NUMBER_TOO_LONG:       /* (refused above, with the token's start) */
        case FF__NUMBER_NOT:
            return ff_fail_at(err, r->name, line, "'%.*s' is not a %s", (int)len, s,
                              integers ? "whole number" : "number");
        case FF__NUMBER_INFINITE:
        case FF__NUMBER_OVERFLOW:
            return ff_fail_at(err, r->name, line, "'%.*s' is not a finite number", (int)len, s);
        }
        out[n++] = v;
    }
    if (n != want)
        return ff_fail_at(err, r->name, line, "expected %d numbers, found %d", want, n);
    return 0;
}

static int read_count(reader *r, const char *what, double limit, size_t min_bytes_each,
                      size_t *out, ff_error *err)
{
    const char *b, *e;
    double v;
    if (!next_line(r, &b, &e))
        return ff_fail_at(err, r->name, r->lines.line + 1, "file ends early: expected the %s", what);
    if (parse_line(r, b, e, &v, 1, 1, err) != 0) return -1;
    if (v > limit)
        return ff_fail_at(err, r->name, r->lines.line, "%s %.0f exceeds the limit of %.0f",
                          what, v, limit);
    size_t rest = (size_t)(r->lines.end - r->lines.p);
    if (v > (double)(rest / min_bytes_each))
        return ff_fail_at(err, r->name, r->lines.line, "%s %.0f is more than the file can hold",
                          what, v);
    *out = (size_t)v;
    return 0;
}

void ff_patch_free(ff_patch_set *ps)
{
    free(ps->indices);
    free(ps->points);
    memset(ps, 0, sizeof *ps);
}

static int read_buffer(ff_patch_set *ps, const char *data, size_t size, const char *name,
                         ff_error *err)
{
    memset(ps, 0, sizeof *ps);
    reader r = { ff__lines_of(data, size), name };
    const char *b, *e;
    double v[16];
    long first_patch_line = 0;

    /* A first line that is not number-like is not quoted: the file is not
    ** a patch file at all, and a message must not repeat its first line. */
    reader peek = r;
    if (next_line(&peek, &b, &e)) {
        while (b < e && (*b == ' ' || *b == '\t')) b++;
        while (e > b && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) e--;
        size_t k = 0;
        while (b + k < e && strchr("0123456789+-.eE", b[k]) && b[k]) k++;
        if (b + k != e || k > 24)
            return ff_fail_at(err, name, 1, "does not start like a .patch file (its first line "
                              "must be the patch count, a whole number)");
    }
    /* 16 indices take at least 31 bytes ("0,0,...,0\n"); a point at least 6. */
    if (read_count(&r, "patch count", FF_PATCH_MAX_PATCHES, 31, &ps->patch_count, err))
        return -1;
    if (ps->patch_count == 0)
        return ff_fail_at(err, name, r.lines.line, "the file has no patches");
    ps->indices = malloc(ps->patch_count * 16 * sizeof *ps->indices);
    if (!ps->indices) goto oom;
    for (size_t i = 0; i < ps->patch_count; i++) {
        if (!next_line(&r, &b, &e)) {
            ff_fail_at(err, name, r.lines.line + 1, "file ends early: expected patch %zu of %zu",
                       i + 1, ps->patch_count);
            goto fail;
        }
        if (i == 0) first_patch_line = r.lines.line;
        if (parse_line(&r, b, e, v, 16, 1, err)) goto fail;
        for (int k = 0; k < 16; k++) ps->indices[16 * i + k] = v[k] > 4e9 ? 4000000000u
                                                                          : (unsigned)v[k];
    }
    if (read_count(&r, "control point count", FF_PATCH_MAX_POINTS, 6, &ps->point_count, err))
        goto fail;
    ps->points = malloc((ps->point_count ? ps->point_count : 1) * 3 * sizeof *ps->points);
    if (!ps->points) goto oom;
    for (size_t i = 0; i < ps->point_count; i++) {
        if (!next_line(&r, &b, &e)) {
            ff_fail_at(err, name, r.lines.line + 1,
                       "file ends early: expected control point %zu of %zu", i + 1,
                       ps->point_count);
            goto fail;
        }
        if (parse_line(&r, b, e, v, 3, 0, err)) goto fail;
        for (int k = 0; k < 3; k++) ps->points[3 * i + k] = (float)v[k];
    }
    if (next_line(&r, &b, &e)) {
        ff_fail_at(err, name, r.lines.line, "unexpected data after the last control point");
        goto fail;
    }
    for (size_t i = 0; i < 16 * ps->patch_count; i++)
        if (ps->indices[i] >= ps->point_count) {
            ff_fail_at(err, name, first_patch_line + (long)(i / 16),
                       "control point index %u is out of range (the file has %zu points)",
                       ps->indices[i], ps->point_count);
            goto fail;
        }
    return 0;
oom:
    ff_fail(err, "%s: out of memory", name);
fail:
    ff_patch_free(ps);
    return -1;
}

int ff_patch_read_buffer(ff_patch_set *ps, const char *data, size_t size, const char *name,
                         ff_error *err)
{
    /* Numbers as the format spells them, whatever the program's locale. */
    ff__c_locale loc;
    ff__c_locale_enter(&loc);
    const int rc = read_buffer(ps, data, size, name, err);
    ff__c_locale_leave(&loc);
    return rc;
}

int ff_patch_read_file(ff_patch_set *ps, const char *path, ff_error *err)
{
    char *data;
    size_t size;
    memset(ps, 0, sizeof *ps);
    if (ff_read_file(path, (size_t)1 << 30, &data, &size, err) != 0)
        return -1;
    int rc = ff_patch_read_buffer(ps, data, size, path, err);
    free(data);
    return rc;
}
