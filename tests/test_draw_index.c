/*
** test_draw_index.c: small draw calls reduced to distinct vertices and
** remembered between draw calls (src/pipeline/draw_index.c).
**
** The index must describe the arrays exactly, be found again only for the
** same content (an array changed in place is a new one), and an entry a
** waiting draw call refers to must never be replaced; rendering checks the
** last two through the public interface with 0 and 3 threads.
*/
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ff.h"
#include "ff_mesh.h"
#include "ff_shapes.h"
#include "pipeline/context.h"
#include "pipeline/clip.h"
#include "pipeline/fragment.h"
#include "pipeline/raster.h"
#include "pipeline/setup.h"

static ff_mesh sphere;          /* 12 x 8: 168 triangles */

static int setup(void **state)
{
    (void)state;
    ff_mesh_init(&sphere, 1);
    return ff_shape_sphere(&sphere, 1, 12, 8, NULL);
}

static int teardown(void **state)
{
    (void)state;
    ff_mesh_free(&sphere);
    return 0;
}

static int same_vertex(const float *pa, const float *na, const float *ua, const float *pb,
                       const float *nb, const float *ub)
{
    return !memcmp(pa, pb, 3 * sizeof *pa) && !memcmp(na, nb, 3 * sizeof *na) &&
           !memcmp(ua, ub, 2 * sizeof *ua);
}

/* The number of distinct vertices, counted the slow way. */
static unsigned count_distinct(const float *pos, const float *nrm, const float *uv, size_t count)
{
    unsigned n = 0;
    for (size_t j = 0; j < count; j++) {
        size_t i = 0;
        while (i < j && !same_vertex(pos + 3 * i, nrm + 3 * i, uv + 2 * i, pos + 3 * j, nrm + 3 * j,
                                     uv + 2 * j))
            i++;
        n += i == j;
    }
    return n;
}

/* Every vertex is its distinct vertex, bit for bit, and no two distinct
** vertices are equal. */
static void test_index_describes_arrays(void **state)
{
    (void)state;
    ff_draw_index *di = calloc(1, sizeof *di);
    assert_non_null(di);
    const ff_indexed_draw *d =
        ff__draw_index_find(di, sphere.count, sphere.pos, sphere.nrm, sphere.uv, 0);
    assert_non_null(d);
    assert_int_equal(d->count, sphere.count);
    const unsigned distinct = count_distinct(sphere.pos, sphere.nrm, sphere.uv, sphere.count);
    assert_int_equal(d->distinct, distinct);
    assert_true(distinct > 100 && distinct <= 13 * 9);
    for (size_t j = 0; j < sphere.count; j++) {
        const unsigned s = d->index[j];
        assert_true(s < d->distinct);
        assert_true(same_vertex(sphere.pos + 3 * j, sphere.nrm + 3 * j, sphere.uv + 2 * j,
                                d->pos + 3 * s, d->nrm + 3 * s, d->uv + 2 * s));
    }
    for (unsigned a = 0; a < d->distinct; a++)
        for (unsigned b = a + 1; b < d->distinct; b++)
            assert_false(same_vertex(d->pos + 3 * a, d->nrm + 3 * a, d->uv + 2 * a,
                                     d->pos + 3 * b, d->nrm + 3 * b, d->uv + 2 * b));
    /* The same content at another address is the same entry. */
    float *copy[3] = { malloc(sphere.count * 12), malloc(sphere.count * 12), malloc(sphere.count * 8) };
    memcpy(copy[0], sphere.pos, sphere.count * 12);
    memcpy(copy[1], sphere.nrm, sphere.count * 12);
    memcpy(copy[2], sphere.uv, sphere.count * 8);
    assert_ptr_equal(ff__draw_index_find(di, sphere.count, copy[0], copy[1], copy[2], 0), d);
    /* One bit of one texture coordinate changed: another entry (with one
    ** more distinct vertex if that vertex had equals). */
    uint32_t bits;
    memcpy(&bits, &copy[2][7], sizeof bits);
    bits ^= 1;
    memcpy(&copy[2][7], &bits, sizeof bits);
    const ff_indexed_draw *e = ff__draw_index_find(di, sphere.count, copy[0], copy[1], copy[2], 0);
    assert_non_null(e);
    assert_ptr_not_equal(e, d);
    assert_int_equal(e->distinct, count_distinct(copy[0], copy[1], copy[2], sphere.count));
    assert_true(e->distinct == distinct || e->distinct == distinct + 1);
    /* Without normals and texture coordinates the positions alone decide. */
    const ff_indexed_draw *p = ff__draw_index_find(di, sphere.count, sphere.pos, NULL, NULL, 0);
    assert_non_null(p);
    assert_ptr_not_equal(p, d);
    assert_true(p->distinct < distinct);     /* the seam's copies merge */
    for (int k = 0; k < 3; k++) free(copy[k]);
    ff__draw_index_free(di);
    free(di);
}

/* Too many distinct vertices or too many vertices: not indexed. */
static void test_not_indexed(void **state)
{
    (void)state;
    ff_draw_index *di = calloc(1, sizeof *di);
    assert_non_null(di);
    /* One distinct vertex more than the cache has slots (3 of them the
    ** same, to make whole triangles): not indexed. */
    enum { N = 3 * (FF_VERTEX_CACHE_SIZE / 3 + 1) };
    static float pos[3 * N];
    for (int i = 0; i < 3 * N; i++) pos[i] = (float)i;
    for (int i = FF_VERTEX_CACHE_SIZE + 1; i < N; i++) memcpy(pos + 3 * i, pos, 3 * sizeof *pos);
    assert_null(ff__draw_index_find(di, N, pos, NULL, NULL, 0));
    assert_null(ff__draw_index_find(di, N, pos, NULL, NULL, 0));    /* known now, still not */
    /* One fewer distinct (the last made like the first): indexed, all slots used. */
    memcpy(pos + 3 * FF_VERTEX_CACHE_SIZE, pos, 3 * sizeof *pos);
    const ff_indexed_draw *e = ff__draw_index_find(di, N, pos, NULL, NULL, 0);
    assert_non_null(e);
    assert_int_equal(e->distinct, FF_VERTEX_CACHE_SIZE);
    const size_t big = FF_DRAW_INDEX_MAX_VERTICES + 3;
    float *many = calloc(3 * big, sizeof *many);                   /* all one vertex */
    assert_non_null(many);
    assert_null(ff__draw_index_find(di, big, many, NULL, NULL, 0));
    assert_non_null(ff__draw_index_find(di, big - 6, many, NULL, NULL, 0));
    free(many);
    ff__draw_index_free(di);
    free(di);
}

/* Held entries are never replaced: with all of them held, a new content is
** not indexed; released, it is, in the oldest entry. */
static void test_held_entries_kept(void **state)
{
    (void)state;
    ff_draw_index *di = calloc(1, sizeof *di);
    assert_non_null(di);
    float tri[FF_DRAW_INDEX_ENTRIES + 1][9];
    const ff_indexed_draw *held[FF_DRAW_INDEX_ENTRIES];
    for (int i = 0; i <= FF_DRAW_INDEX_ENTRIES; i++)
        for (int k = 0; k < 9; k++) tri[i][k] = (float)(i * 10 + k);
    for (int i = 0; i < FF_DRAW_INDEX_ENTRIES; i++) {
        held[i] = ff__draw_index_find(di, 3, tri[i], NULL, NULL, 1);
        assert_non_null(held[i]);
    }
    assert_null(ff__draw_index_find(di, 3, tri[FF_DRAW_INDEX_ENTRIES], NULL, NULL, 1));
    for (int i = 0; i < FF_DRAW_INDEX_ENTRIES; i++) {
        assert_ptr_equal(ff__draw_index_find(di, 3, tri[i], NULL, NULL, 1), held[i]);
        assert_memory_equal(held[i]->pos, tri[i], sizeof tri[i]);
    }
    ff__draw_index_release(di);
    /* held[0] was found least lately: it is the one replaced. */
    assert_ptr_equal(ff__draw_index_find(di, 3, tri[FF_DRAW_INDEX_ENTRIES], NULL, NULL, 0), held[0]);
    assert_memory_equal(held[0]->pos, tri[FF_DRAW_INDEX_ENTRIES], sizeof tri[0]);
    ff__draw_index_free(di);
    free(di);
}

/* An entry made again for a draw call with more vertices but fewer arrays
** (fewer floats in all): its index must grow too. Under ASan (make
** check-asan) a short index is a heap overflow; here the index is checked. */
static void test_entry_reused_for_more_vertices(void **state)
{
    (void)state;
    ff_draw_index *di = calloc(1, sizeof *di);
    assert_non_null(di);
    enum { SMALL = 300, LARGE = 700 };
    float *pos = calloc(3 * LARGE, sizeof *pos), *nrm = calloc(3 * SMALL, sizeof *nrm);
    float *uv = calloc(2 * SMALL, sizeof *uv);
    assert_true(pos && nrm && uv);
    /* Every entry made once with all three arrays of SMALL vertices ... */
    for (int i = 0; i < FF_DRAW_INDEX_ENTRIES; i++) {
        for (int j = 0; j < SMALL; j++) pos[3 * j] = (float)(i * 10 + j % 3);
        assert_non_null(ff__draw_index_find(di, SMALL, pos, nrm, uv, 0));
    }
    /* ... then made again, positions only, for LARGE vertices (2100 floats
    ** against 2400 before, but 700 index bytes against 300). */
    for (int j = 0; j < LARGE; j++) pos[3 * j] = (float)(j % 5), pos[3 * j + 1] = -1;
    const ff_indexed_draw *d = ff__draw_index_find(di, LARGE, pos, NULL, NULL, 0);
    assert_non_null(d);
    assert_int_equal(d->distinct, 5);
    for (int j = 0; j < LARGE; j++) assert_memory_equal(d->pos + 3 * d->index[j], pos + 3 * j, 12);
    free(pos);
    free(nrm);
    free(uv);
    ff__draw_index_free(di);
    free(di);
}

/* A w x h context on `threads` threads, looking down -z from (0, 0, eye_z)
** with a 60-degree perspective. */
static ff_context *camera(int w, int h, int threads, double eye_z)
{
    ff_context *c;
    ff_error err;
    assert_int_equal(ff_context_create(&c, w, h, &err), 0);
    ff_set_threads(c, threads);
    ff_matrix_mode_set(c, FF_PROJECTION);
    ff_perspective(c, 60, (double)w / h, 1, 100);
    ff_matrix_mode_set(c, FF_MODELVIEW);
    ff_look_at(c, 0, 0, eye_z, 0, 0, 0, 0, 1, 0);
    return c;
}

enum { W = 192, H = 128 };

/* The lit sphere drawn from `pos` at each of `n` places in one frame. */
static void render(int threads, int n, float *const pos[], uint8_t *rgb)
{
    ff_context *c = camera(W, H, threads, 12);
    ff_enable(c, FF_DEPTH_TEST, 1);
    ff_enable(c, FF_CULL_FACE, 1);
    ff_enable(c, FF_LIGHTING, 1);
    ff_enable(c, FF_LIGHT0, 1);
    for (int i = 0; i < n; i++) {
        assert_int_equal(ff_push_matrix(c, NULL), 0);
        ff_translate(c, (float)(i % 5) * 2.5f - 5, (float)(i / 5) * 2.5f - 2.5f, 0);
        ff_draw_triangles(c, sphere.count, pos[i], sphere.nrm, sphere.uv);
        assert_int_equal(ff_pop_matrix(c, NULL), 0);
    }
    ff_read_rgb(c, rgb);
    ff_context_destroy(c);
}

/* A caller's array changed in place between two draw calls is drawn as it
** now is, whether the first draw call has run yet or not. */
static void test_array_changed_in_place(void **state)
{
    (void)state;
    static uint8_t changed[W * H * 3], expected[W * H * 3];
    float *pos = malloc(sphere.count * 12), *flat = malloc(sphere.count * 12);
    memcpy(pos, sphere.pos, sphere.count * 12);
    memcpy(flat, sphere.pos, sphere.count * 12);
    for (size_t j = 0; j < sphere.count; j++) flat[3 * j + 1] *= 0.25f;     /* squashed */
    for (int threads = 0; threads <= 3; threads += 3) {
        ff_context *c = camera(W, H, threads, 12);
        ff_translate(c, -3, 0, 0);
        ff_draw_triangles(c, sphere.count, pos, sphere.nrm, sphere.uv);
        memcpy(pos, flat, sphere.count * 12);                   /* no flush between */
        ff_translate(c, 6, 0, 0);
        ff_draw_triangles(c, sphere.count, pos, sphere.nrm, sphere.uv);
        ff_read_rgb(c, changed);
        ff_context_destroy(c);
        memcpy(pos, sphere.pos, sphere.count * 12);
        /* The same two from distinct arrays in a fresh context. */
        float *const two[2] = { sphere.pos, flat };
        c = camera(W, H, 0, 12);
        ff_translate(c, -3, 0, 0);
        ff_draw_triangles(c, sphere.count, two[0], sphere.nrm, sphere.uv);
        ff_translate(c, 6, 0, 0);
        ff_draw_triangles(c, sphere.count, two[1], sphere.nrm, sphere.uv);
        ff_read_rgb(c, expected);
        ff_context_destroy(c);
        assert_memory_equal(changed, expected, sizeof expected);
        /* And the two shapes differ on screen, so the test can fail. */
        int white_left = 0, white_right = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (expected[3 * (y * W + x)]) {
                    if (x < W / 2) white_left++;
                    else white_right++;
                }
        assert_true(white_left > white_right + 50);
    }
    free(pos);
    free(flat);
}

/* More different contents waiting at once than there are entries: those
** past the entries are drawn unindexed, and the picture is the same at 1
** and 3 threads (an entry replaced while a draw call waits for it would
** put another sphere's vertices in its place). */
static void test_more_contents_than_entries(void **state)
{
    (void)state;
    enum { N = 2 * FF_DRAW_INDEX_ENTRIES };
    float *pos[N];
    for (int i = 0; i < N; i++) {
        pos[i] = malloc(sphere.count * 12);
        for (size_t k = 0; k < 3 * sphere.count; k++)
            pos[i][k] = sphere.pos[k] * (0.5f + 0.03f * (float)i);     /* N sizes */
    }
    static uint8_t one[W * H * 3], three[W * H * 3];
    render(1, N, pos, one);
    render(3, N, pos, three);
    assert_memory_equal(one, three, sizeof one);
    /* Drawn twice in a row with the same arrays (now all known): the same. */
    float *again[N];
    for (int i = 0; i < N; i++) again[i] = pos[i / 2 * 2];
    render(3, N, again, three);
    render(1, N, again, one);
    assert_memory_equal(one, three, sizeof one);
    for (int i = 0; i < N; i++) free(pos[i]);
}

/* Random small draw calls (sizes from one triangle to past the limit,
** normals and texture coordinates present or not, arrays reused, changed in
** place or new), drawn with 0 and with 3 threads: the same picture. Under ASan
** (make check-asan) this also walks the entries' growing and replacing. */
static void test_random_draws(void **state)
{
    (void)state;
    enum { RW = 64, RH = 48, DRAWS = 160, POOL = 12 };
    static uint8_t one[RW * RH * 3], three[RW * RH * 3];
    /* A pool of arrays, each a sphere's vertices scaled and cut to a length. */
    float *pos[POOL], *nrm[POOL], *uv[POOL], *start[POOL];
    size_t count[POOL];
    uint32_t seed = 99;
    for (int i = 0; i < POOL; i++) {
        seed = seed * 1664525u + 1013904223u;
        count[i] = 3 * (1 + (seed >> 8) % (sphere.count / 3));
        if (i == 0) count[i] = 3 * (FF_DRAW_INDEX_MAX_VERTICES / 3 + 1);     /* past the limit */
        pos[i] = malloc(count[i] * 12), nrm[i] = malloc(count[i] * 12), uv[i] = malloc(count[i] * 8);
        assert_true(pos[i] && nrm[i] && uv[i]);
        for (size_t j = 0; j < count[i]; j++) {
            const size_t k = j % sphere.count;
            for (int c = 0; c < 3; c++) pos[i][3 * j + c] = sphere.pos[3 * k + c] * (0.3f + 0.05f * (float)i);
            memcpy(nrm[i] + 3 * j, sphere.nrm + 3 * k, 12);
            memcpy(uv[i] + 2 * j, sphere.uv + 2 * k, 8);
        }
        start[i] = malloc(count[i] * 12);
        assert_non_null(start[i]);
        memcpy(start[i], pos[i], count[i] * 12);
    }
    for (int threads = 0; threads <= 3; threads += 3) {
        ff_context *c = camera(RW, RH, threads, 6);
        ff_enable(c, FF_DEPTH_TEST, 1);
        ff_enable(c, FF_LIGHTING, 1);
        ff_enable(c, FF_LIGHT0, 1);
        uint32_t r = 7;
        for (int d = 0; d < DRAWS; d++) {
            r = r * 1664525u + 1013904223u;
            const int i = (int)((r >> 8) % POOL), what = (int)((r >> 20) % 8);
            if (what == 0) {            /* change a vertex in place (the same for both runs) */
                pos[i][(r >> 4) % (3 * count[i])] += 0.01f;
                continue;
            }
            assert_int_equal(ff_push_matrix(c, NULL), 0);
            ff_translate(c, (float)((r >> 12) % 7) - 3, (float)((r >> 16) % 5) - 2, 0);
            ff_draw_triangles(c, count[i], pos[i], what & 1 ? nrm[i] : NULL, what & 2 ? uv[i] : NULL);
            assert_int_equal(ff_pop_matrix(c, NULL), 0);
        }
        ff_read_rgb(c, threads == 0 ? one : three);
        ff_context_destroy(c);
        for (int i = 0; i < POOL; i++) memcpy(pos[i], start[i], count[i] * 12);   /* as they were */
    }
    assert_memory_equal(one, three, sizeof one);
    int lit = 0;
    for (int i = 0; i < RW * RH * 3; i++) lit += one[i] != 0;
    assert_true(lit > RW * RH / 4);
    for (int i = 0; i < POOL; i++) free(pos[i]), free(nrm[i]), free(uv[i]), free(start[i]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_index_describes_arrays),
        cmocka_unit_test(test_not_indexed),
        cmocka_unit_test(test_held_entries_kept),
        cmocka_unit_test(test_entry_reused_for_more_vertices),
        cmocka_unit_test(test_array_changed_in_place),
        cmocka_unit_test(test_more_contents_than_entries),
        cmocka_unit_test(test_random_draws),
    };
    return cmocka_run_group_tests_name("draw_index", tests, setup, teardown);
}
