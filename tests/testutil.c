/*
** testutil.c: helpers shared by the cmocka tests (see testutil.h).
*/
#define _POSIX_C_SOURCE 200809L
#include "testutil.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

const char *tu_build(const char *rel)
{
    static char buf[4096];
    const char *root = getenv("FF_BUILD");
    snprintf(buf, sizeof buf, "%s/%s", root ? root : "build", rel);
    return buf;
}

void tu_tmpdir(char *out, size_t size)
{
    snprintf(out, size, "/tmp/fftest-XXXXXX");
    if (!mkdtemp(out)) { perror("mkdtemp"); abort(); }
}

void tu_rmdir(const char *dir)
{
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0) perror("rm");
}

int tu_file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

void tu_face_normal(const ff_mesh *m, size_t tri, double n[3], double *area2)
{
    const float *a = m->pos + 9 * tri, *b = a + 3, *c = a + 6;
    double e1[3], e2[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = (double)b[k] - a[k];
        e2[k] = (double)c[k] - a[k];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    *area2 = len;
    if (len > 0)
        for (int k = 0; k < 3; k++) n[k] /= len;
}

/* ---- watertightness ---------------------------------------------------- */

typedef struct { int64_t q[3]; size_t id; } keyed;

static int cmp_key(const void *pa, const void *pb)
{
    const keyed *a = pa, *b = pb;
    for (int k = 0; k < 3; k++)
        if (a->q[k] != b->q[k]) return a->q[k] < b->q[k] ? -1 : 1;
    return 0;
}

typedef struct { size_t a, b; } edge;

static int cmp_edge(const void *pa, const void *pb)
{
    const edge *x = pa, *y = pb;
    if (x->a != y->a) return x->a < y->a ? -1 : 1;
    if (x->b != y->b) return x->b < y->b ? -1 : 1;
    return 0;
}

static size_t count_edge(const edge *edges, size_t n, size_t a, size_t b)
{
    edge key = { a, b };
    const edge *hit = bsearch(&key, edges, n, sizeof *edges, cmp_edge);
    if (!hit) return 0;
    const edge *lo = hit, *hi = hit;
    while (lo > edges && cmp_edge(lo - 1, &key) == 0) lo--;
    while (hi + 1 < edges + n && cmp_edge(hi + 1, &key) == 0) hi++;
    return (size_t)(hi - lo) + 1;
}

size_t tu_edge_defects(const ff_mesh *m, double tol, int closed)
{
    size_t n = m->count;
    keyed *k = malloc(n * sizeof *k);
    size_t *id = malloc(n * sizeof *id);
    for (size_t i = 0; i < n; i++) {
        for (int c = 0; c < 3; c++) k[i].q[c] = (int64_t)llround(m->pos[3 * i + c] / tol);
        k[i].id = i;
    }
    qsort(k, n, sizeof *k, cmp_key);
    size_t next = 0;
    for (size_t i = 0; i < n; i++) {
        if (i > 0 && cmp_key(&k[i - 1], &k[i]) != 0) next++;
        id[k[i].id] = next;
    }
    edge *e = malloc(n * sizeof *e);
    size_t ne = 0;
    for (size_t t = 0; t < n / 3; t++) {
        size_t v[3] = { id[3 * t], id[3 * t + 1], id[3 * t + 2] };
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;   /* degenerate */
        for (int c = 0; c < 3; c++) e[ne++] = (edge){ v[c], v[(c + 1) % 3] };
    }
    qsort(e, ne, sizeof *e, cmp_edge);
    size_t bad = 0;
    for (size_t i = 0; i < ne; i++) {
        if (i > 0 && cmp_edge(&e[i - 1], &e[i]) == 0) { bad++; continue; }   /* doubled */
        size_t rev = count_edge(e, ne, e[i].b, e[i].a);
        if (closed ? rev != 1 : rev > 1) bad++;
    }
    free(k);
    free(id);
    free(e);
    return bad;
}
