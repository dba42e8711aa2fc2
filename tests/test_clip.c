/*
** test_clip.c: homogeneous clipping (GL 2.12, doc/pipeline.md §3).
*/
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "pipeline/clip.h"

static ff_clipvert vert(float x, float y, float z, float w, float r)
{
    ff_clipvert v;
    memset(&v, 0, sizeof v);
    v.clip[0] = x; v.clip[1] = y; v.clip[2] = z; v.clip[3] = w;
    v.color[0] = r;
    v.tex[0] = r * 2;
    return v;
}

static void test_inside_and_outside(void **state)
{
    (void)state;
    ff_clipvert a = vert(0, 0, 0, 1, 0), b = vert(0.5f, 0, 0, 1, 0), c = vert(0, 0.5f, 0, 1, 0);
    const ff_clipvert *in[3] = { &a, &b, &c };
    ff_clipvert out[FF_CLIP_MAX_VERTS];
    assert_int_equal(ff__clip_triangle(in, out), FF_CLIP_INSIDE);
    /* All three beyond x = w: dropped, though no single vertex is far out. */
    ff_clipvert d = vert(1.1f, -5, 0, 1, 0), e = vert(1.2f, 5, 0, 1, 0), f = vert(3, 0, 0, 1, 0);
    const ff_clipvert *out3[3] = { &d, &e, &f };
    assert_int_equal(ff__clip_triangle(out3, out), 0);
    /* Entirely behind the eye (w < 0): dropped by the near plane. */
    ff_clipvert g = vert(0, 0, 1, -1, 0), h = vert(1, 0, 1, -2, 0), i = vert(0, 1, 2, -1, 0);
    const ff_clipvert *behind[3] = { &g, &h, &i };
    assert_int_equal(ff__clip_triangle(behind, out), 0);
    /* A NaN drops the triangle. */
    ff_clipvert n = vert(NAN, 0, 0, 1, 0);
    const ff_clipvert *bad[3] = { &a, &n, &c };
    assert_int_equal(ff__clip_triangle(bad, out), 0);
}

static void test_near_plane_cut(void **state)
{
    (void)state;
    /* One vertex behind the near plane (z < -w): the triangle becomes a
    ** quadrilateral whose new vertices lie on z = -w, with colour
    ** interpolated linearly in clip space. */
    ff_clipvert a = vert(0, 0, -3, 1, 1), b = vert(0.5f, 0, 0, 1, 0), c = vert(0, 0.5f, 0, 1, 0);
    const ff_clipvert *in[3] = { &a, &b, &c };
    ff_clipvert out[FF_CLIP_MAX_VERTS];
    int n = ff__clip_triangle(in, out);
    assert_int_equal(n, 4);
    int on_plane = 0;
    for (int i = 0; i < n; i++) {
        const float dp = out[i].clip[3] + out[i].clip[2];
        assert_true(dp >= -1e-6f);
        if (fabsf(dp) < 1e-6f) {
            on_plane++;
            /* t = 2/3 of the way from a (dp = -2) to b or c (dp = 1). */
            assert_true(fabsf(out[i].color[0] - 1.0f / 3.0f) < 1e-6f);
            assert_true(fabsf(out[i].tex[0] - 2.0f / 3.0f) < 1e-6f);
        }
    }
    assert_int_equal(on_plane, 2);
    /* Order as Mesa's loop makes it, edges a->b, b->c, c->a: the crossing on
    ** a->b, then b, c, then the crossing on c->a; the winding is kept. */
    assert_true(fabsf(out[0].clip[0] - 0.5f * 2.0f / 3.0f) < 1e-6f && out[0].clip[1] == 0.0f);
    assert_true(out[1].clip[0] == 0.5f && out[1].clip[2] == 0.0f);
    assert_true(out[2].clip[1] == 0.5f && out[2].clip[2] == 0.0f);
    assert_true(out[3].clip[0] == 0.0f && fabsf(out[3].clip[1] - 0.5f * 2.0f / 3.0f) < 1e-6f);
}

static void test_shared_edge_cut_identically(void **state)
{
    (void)state;
    /* Two triangles sharing the edge p-q, walking it in opposite directions:
    ** the clipped vertex on that edge must be bit-identical in both, or the
    ** mesh would crack. */
    ff_clipvert p = vert(-0.3f, 0.1f, -2.7f, 1.3f, 0.25f), q = vert(0.4f, -0.2f, 0.5f, 1.1f, 0.75f);
    ff_clipvert r = vert(0.9f, 0.8f, 0.1f, 1.0f, 0), s = vert(-0.8f, -0.9f, 0.2f, 1.2f, 0);
    const ff_clipvert *t1[3] = { &p, &q, &r }, *t2[3] = { &q, &p, &s };
    ff_clipvert o1[FF_CLIP_MAX_VERTS], o2[FF_CLIP_MAX_VERTS];
    int n1 = ff__clip_triangle(t1, o1), n2 = ff__clip_triangle(t2, o2);
    assert_true(n1 >= 3 && n2 >= 3);
    int found = 0;
    for (int i = 0; i < n1; i++)
        for (int j = 0; j < n2; j++)
            if (fabsf(o1[i].clip[3] + o1[i].clip[2]) < 1e-6f &&
                memcmp(o1[i].clip, o2[j].clip, sizeof o1[i].clip) == 0 &&
                memcmp(o1[i].color, o2[j].color, sizeof o1[i].color) == 0)
                found++;
    assert_int_equal(found, 1);
}

static void test_all_six_planes(void **state)
{
    (void)state;
    /* A huge triangle around the view volume is cut to the volume's
    ** cross-section: every output vertex inside all planes. */
    ff_clipvert a = vert(-10, -10, 0, 1, 0), b = vert(10, -10, 0, 1, 0), c = vert(0, 10, 0, 1, 0);
    const ff_clipvert *in[3] = { &a, &b, &c };
    ff_clipvert out[FF_CLIP_MAX_VERTS];
    int n = ff__clip_triangle(in, out);
    assert_true(n >= 4 && n <= FF_CLIP_MAX_VERTS);
    for (int i = 0; i < n; i++) {
        const float *v = out[i].clip;
        for (int k = 0; k < 3; k++) assert_true(fabsf(v[k]) <= v[3] * (1 + 1e-6f));
    }
}

static void test_line_clip(void **state)
{
    (void)state;
    ff_clipvert a = vert(-3, 0, 0, 1, 0), b = vert(3, 0, 0, 1, 1), out[2];
    assert_int_equal(ff__clip_line(&a, &b, out), 1);
    assert_true(fabsf(out[0].clip[0] + 1) < 1e-6f && fabsf(out[1].clip[0] - 1) < 1e-6f);
    assert_true(fabsf(out[0].color[0] - 1.0f / 3.0f) < 1e-6f);
    ff_clipvert c = vert(2, 0, 0, 1, 0), d = vert(3, 0, 0, 1, 0);
    assert_int_equal(ff__clip_line(&c, &d, out), 0);
}

/* ff__clip_outcode against the definition, plane by plane: bit p set iff
** the distance to plane p (w - x, w + x, w - y, w + y, w + z, w - z) is not
** >= 0, FF_CLIP_NAN if any distance is NaN. Boundaries, signed zeros,
** infinities, NaN in each coordinate. */
static unsigned outcode_reference(const float c[4])
{
    const float d[6] = { c[3] - c[0], c[3] + c[0], c[3] - c[1], c[3] + c[1],
                         c[3] + c[2], c[3] - c[2] };
    unsigned mask = 0;
    for (int p = 0; p < 6; p++) {
        if (isnan(d[p])) return FF_CLIP_NAN;
        if (!(d[p] >= 0)) mask |= 1u << p;
    }
    return mask;
}

static void test_outcodes(void **state)
{
    (void)state;
    static const float v[] = { 0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, -2.0f,
                               1.00000012f, 0.99999994f, INFINITY, -INFINITY, NAN };
    enum { N = sizeof v / sizeof v[0] };
    int checked = 0, nan = 0, inside = 0;
    for (int a = 0; a < N; a++)
        for (int b = 0; b < N; b++)
            for (int c = 0; c < N; c++)
                for (int w = 0; w < N; w++) {
                    const float clip[4] = { v[a], v[b], v[c], v[w] };
                    const unsigned want = outcode_reference(clip), got = ff__clip_outcode(clip);
                    if (got != want)
                        fail_msg("outcode(%g %g %g %g) = %#x, want %#x", (double)clip[0],
                                 (double)clip[1], (double)clip[2], (double)clip[3], got, want);
                    checked++;
                    nan += want == FF_CLIP_NAN;
                    inside += want == 0;
                }
    assert_int_equal(checked, N * N * N * N);
    assert_true(nan > 0 && inside > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_inside_and_outside),
        cmocka_unit_test(test_near_plane_cut),
        cmocka_unit_test(test_shared_edge_cut_identically),
        cmocka_unit_test(test_all_six_planes),
        cmocka_unit_test(test_line_clip),
        cmocka_unit_test(test_outcodes),
    };
    return cmocka_run_group_tests_name("clip", tests, NULL, NULL);
}
