/*
** mesh3d.c: the triangle-list container and the `.3d` reader and writer
** (doc/scene-contract.md §7).
**
** The reader works line by line over a buffer and is strict on purpose: a
** model that loads at all loads exactly as written, and anything else is
** refused with the line it went wrong on.
*/
#define _POSIX_C_SOURCE 200809L
#include "ff_mesh.h"
#include "ff_file.h"
#include "c_locale.h"
#include "text.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

void ff_mesh_init(ff_mesh *m, int with_attributes)
{
    memset(m, 0, sizeof *m);
    m->has_attributes = with_attributes != 0;
}

static int has_attributes(const ff_mesh *m) { return m->has_attributes; }

void ff_mesh_free(ff_mesh *m)
{
    int attrs = has_attributes(m);
    free(m->pos);
    free(m->nrm);
    free(m->uv);
    ff_mesh_init(m, attrs);
}

int ff_mesh_reserve(ff_mesh *m, size_t n, ff_error *err)
{
    if (n > FF_MESH_MAX_VERTICES || m->count > FF_MESH_MAX_VERTICES - n)
        return ff_fail(err, "mesh too large: %zu vertices (limit %u)",
                       m->count + n, FF_MESH_MAX_VERTICES);
    size_t need = m->count + n;
    if (need <= m->cap)
        return 0;
    size_t cap = m->cap ? m->cap : 64;
    while (cap < need) cap *= 2;
    int attrs = has_attributes(m);
    float *pos = realloc(m->pos, cap * 3 * sizeof(float));
    if (!pos) return ff_fail(err, "out of memory for %zu vertices", cap);
    m->pos = pos;
    if (attrs) {
        float *nrm = realloc(m->nrm, cap * 3 * sizeof(float));
        if (!nrm) return ff_fail(err, "out of memory for %zu vertices", cap);
        m->nrm = nrm;
        float *uv = realloc(m->uv, cap * 2 * sizeof(float));
        if (!uv) return ff_fail(err, "out of memory for %zu vertices", cap);
        m->uv = uv;
    }
    m->cap = cap;
    return 0;
}

void ff_mesh_push(ff_mesh *m, const float pos[3], const float nrm[3], const float uv[2])
{
    size_t i = m->count++;
    memcpy(m->pos + 3 * i, pos, 3 * sizeof(float));
    if (has_attributes(m)) {
        memcpy(m->nrm + 3 * i, nrm, 3 * sizeof(float));
        memcpy(m->uv + 2 * i, uv, 2 * sizeof(float));
    }
}

/* ---- reading ---------------------------------------------------------- */

/* A .3d file read line by line (text.h), with its name for messages. */
typedef struct line_reader {
    ff__lines lines;
    const char *name;
} line_reader;

static int next_line(line_reader *r, const char **b, const char **e)
{
    return ff__line_next(&r->lines, b, e);
}

/* Parses exactly `want` finite numbers from one line. */
static int parse_numbers(line_reader *r, const char *b, const char *e, float *out,
                         int want, ff_error *err)
{
    const long line = r->lines.line;
    int n = 0;
    const char *p = b;
    for (;;) {
        while (p < e && ff__is_blank(*p)) p++;
        if (p >= e) break;
        const char *s = p;
        while (p < e && !ff__is_blank(*p)) p++;
        const size_t len = (size_t)(p - s);
        if (n == want)
            return ff_fail_at(err, r->name, line, "expected %d numbers, found more", want);
        float v;
        switch (ff__token_float(s, len, &v)) {
        case FF__NUMBER_OK:
        case FF__NUMBER_UNDERFLOW:
            break;
        case FF__NUMBER_TOO_LONG:
            return ff_fail_at(err, r->name, line, "'%.20s...' is not a number", s);
        case FF__NUMBER_NUL:
            return ff_fail_at(err, r->name, line, "a NUL byte inside a number");
        case FF__NUMBER_NOT:
            return ff_fail_at(err, r->name, line, "'%.*s' is not a number", (int)len, s);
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

static int count_tokens(const char *b, const char *e)
{
    int n = 0;
    while (b < e) {
        while (b < e && ff__is_blank(*b)) b++;
        if (b >= e) break;
        n++;
        while (b < e && !ff__is_blank(*b)) b++;
    }
    return n;
}

static int read_buffer(ff_mesh *m, const char *data, size_t size,
                        const char *name, ff_error *err)
{
    ff_mesh_init(m, 0);
    line_reader r = { ff__lines_of(data, size), name };
    const char *b, *e;
    if (!next_line(&r, &b, &e))
        return ff_fail_at(err, name, 1, "empty file: expected the vertex count");

    /* Header: one non-negative integer. */
    char tok[32];
    size_t len = (size_t)(e - b);
    while (len && ff__is_blank(b[len - 1])) len--;
    while (len && ff__is_blank(*b)) { b++; len--; }
    if (len == 0)
        return ff_fail_at(err, name, 1, "expected the vertex count");
    if (len >= sizeof tok)
        return ff_fail_at(err, name, 1, "does not start like a .3d model (its first line must "
                          "be the vertex count, a whole number)");
    memcpy(tok, b, len);
    tok[len] = '\0';
    /* A first line that is not even number-like is not quoted: the file is
    ** not a model at all, and its first line may be anything (a password
    ** file's, say), which a message must not repeat. */
    if (strspn(tok, "0123456789+-.eE") != len)
        return ff_fail_at(err, name, 1, "does not start like a .3d model (its first line must "
                          "be the vertex count, a whole number)");
    for (size_t i = 0; i < len; i++)
        if (tok[i] < '0' || tok[i] > '9')
            return ff_fail_at(err, name, 1, "vertex count '%s' is not a whole number", tok);
    errno = 0;
    unsigned long long n = strtoull(tok, NULL, 10);
    if (errno || n > FF_MESH_MAX_VERTICES)
        return ff_fail_at(err, name, 1, "vertex count %s exceeds the limit of %u",
                          tok, FF_MESH_MAX_VERTICES);
    if (n % 3 != 0)
        return ff_fail_at(err, name, 1, "vertex count %llu is not a multiple of 3", n);
    /* Each vertex needs at least "0 0 0\n" (the last one perhaps without its
    ** newline): refuse a count the file cannot hold before allocating. */
    size_t rest = (size_t)(r.lines.end - r.lines.p);
    if (n > (rest + 1) / 6)
        return ff_fail_at(err, name, 1, "vertex count %llu is more than the file can hold "
                          "(%zu bytes follow)", n, rest);

    /* Layout: the third data line has 2 numbers in the full layout (it is the
    ** first vertex's texture coordinate) and 3 in the positions-only one. */
    int full = 0;
    if (n > 0) {
        line_reader peek = r;
        const char *pb, *pe;
        int k = 0;
        while (k < 3 && next_line(&peek, &pb, &pe)) k++;
        full = (k == 3 && count_tokens(pb, pe) == 2);
    }
    ff_mesh_init(m, full);
    if (ff_mesh_reserve(m, (size_t)n, err) != 0) {
        ff_mesh_free(m);
        return -1;
    }
    for (unsigned long long i = 0; i < n; i++) {
        float pos[3], nrm[3] = { 0, 0, 0 }, uv[2] = { 0, 0 };
        if (!next_line(&r, &b, &e))
            goto truncated;
        if (parse_numbers(&r, b, e, pos, 3, err)) goto fail;
        if (full) {
            if (!next_line(&r, &b, &e)) goto truncated;
            if (parse_numbers(&r, b, e, nrm, 3, err)) goto fail;
            if (!next_line(&r, &b, &e)) goto truncated;
            if (parse_numbers(&r, b, e, uv, 2, err)) goto fail;
        }
        ff_mesh_push(m, pos, nrm, uv);
    }
    /* Only blank lines may follow the last vertex. */
    while (next_line(&r, &b, &e))
        if (count_tokens(b, e) != 0) {
            ff_fail_at(err, name, r.lines.line, "unexpected data after the %llu vertices the header "
                       "announced", n);
            goto fail;
        }
    return 0;

truncated:
    ff_fail_at(err, name, r.lines.line + 1, "file ends early: the header announced %llu vertices", n);
fail:
    ff_mesh_free(m);
    ff_mesh_init(m, 0);
    return -1;
}

int ff_mesh_read_buffer(ff_mesh *m, const char *data, size_t size,
                        const char *name, ff_error *err)
{
    /* Numbers as the format spells them, whatever the program's locale. */
    ff__c_locale loc;
    ff__c_locale_enter(&loc);
    const int rc = read_buffer(m, data, size, name, err);
    ff__c_locale_leave(&loc);
    return rc;
}

int ff_mesh_read_file(ff_mesh *m, const char *path, ff_error *err)
{
    char *data;
    size_t size;
    ff_mesh_init(m, 0);
    /* The vertex limit bounds a sensible file: 3 lines of ~40 bytes each. */
    if (ff_read_file(path, (size_t)FF_MESH_MAX_VERTICES * 128, &data, &size, err) != 0)
        return -1;
    int rc = ff_mesh_read_buffer(m, data, size, path, err);
    free(data);
    return rc;
}

/* ---- writing ---------------------------------------------------------- */

static int write_file(const ff_mesh *m, const char *path, ff_error *err)
{
    ff_out out;
    if (ff_out_open(&out, path, err) != 0)
        return -1;
    FILE *fp = out.fp;
    fprintf(fp, "%zu\n", m->count);
    for (size_t i = 0; i < m->count; i++) {
        const float *p = m->pos + 3 * i;
        fprintf(fp, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
        if (has_attributes(m)) {
            const float *q = m->nrm + 3 * i, *t = m->uv + 2 * i;
            fprintf(fp, "%.9g %.9g %.9g\n%.9g %.9g\n", q[0], q[1], q[2], t[0], t[1]);
        }
    }
    return ff_out_commit(&out, err);
}

int ff_mesh_write_file(const ff_mesh *m, const char *path, ff_error *err)
{
    /* Numbers as the format spells them, whatever the program's locale. */
    ff__c_locale loc;
    ff__c_locale_enter(&loc);
    const int rc = write_file(m, path, err);
    ff__c_locale_leave(&loc);
    return rc;
}
