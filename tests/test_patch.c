/*
** test_patch.c: the Bezier patch reader and tessellator.
*/
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "ff_patch.h"
#include "testutil.h"

static int read_text(const char *text, ff_patch_set *ps, ff_error *err)
{
    return ff_patch_read_buffer(ps, text, strlen(text), "t.patch", err);
}

/* One patch whose control points are a regular 4x4 grid on z = 0: the
** surface is B(u,v) = (u, v, 0), so the tessellation is a flat regular grid. */
static const char flat_patch[] =
    "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16\n"
    "0, 0, 0\n0.333333333, 0, 0\n0.666666667, 0, 0\n1, 0, 0\n"
    "0, 0.333333333, 0\n0.333333333, 0.333333333, 0\n0.666666667, 0.333333333, 0\n1, 0.333333333, 0\n"
    "0, 0.666666667, 0\n0.333333333, 0.666666667, 0\n0.666666667, 0.666666667, 0\n1, 0.666666667, 0\n"
    "0, 1, 0\n0.333333333, 1, 0\n0.666666667, 1, 0\n1, 1, 0\n";

static void test_flat_patch(void **state)
{
    (void)state;
    ff_patch_set ps;
    ff_error err;
    ff_mesh m;
    assert_int_equal(read_text(flat_patch, &ps, &err), 0);
    assert_int_equal(ps.patch_count, 1);
    assert_int_equal(ps.point_count, 16);
    ff_mesh_init(&m, 1);
    const int t = 5;
    assert_int_equal(ff_patch_tessellate(&ps, t, &m, &err), 0);
    assert_int_equal(m.count, 6 * t * t);
    for (size_t v = 0; v < m.count; v++) {
        const float *p = m.pos + 3 * v, *n = m.nrm + 3 * v, *uv = m.uv + 2 * v;
        assert_true(p[2] == 0);
        /* On the grid: each coordinate a multiple of 1/t. */
        assert_true(fabs(p[0] * t - round(p[0] * t)) < 1e-5);
        assert_true(fabs(p[1] * t - round(p[1] * t)) < 1e-5);
        /* Texture coordinates are the patch parameters. */
        assert_true(fabs(uv[0] - p[0]) < 1e-5 && fabs(uv[1] - p[1]) < 1e-5);
        /* One normal for the whole patch, and the winding agrees with it. */
        assert_true(fabs(fabs(n[2]) - 1) < 1e-6);
        assert_true(n[2] == m.nrm[2]);
    }
    for (size_t i = 0; i < m.count / 3; i++) {
        double fn[3], a2;
        tu_face_normal(&m, i, fn, &a2);
        assert_true(fabs(a2 - 1.0 / (t * t)) < 1e-5);   /* every cell the same size */
        assert_true(fn[2] * m.nrm[2] > 0.999);
    }
    assert_int_equal(tu_edge_defects(&m, 1e-5, 0), 0);
    ff_mesh_free(&m);
    ff_patch_free(&ps);
}

static void test_teapot(void **state)
{
    (void)state;
    ff_patch_set ps;
    ff_error err;
    ff_mesh m;
    if (ff_patch_read_file(&ps, "scenes/teapot.patch", &err) != 0)
        fail_msg("%s", err.msg);
    assert_int_equal(ps.patch_count, 32);
    assert_int_equal(ps.point_count, 290);
    ff_mesh_init(&m, 1);
    assert_int_equal(ff_patch_tessellate(&ps, 10, &m, &err), 0);
    assert_int_equal(m.count, 32 * 600);

    /* The teapot is z-up with the spout on +x. Take the lid's top (max z),
    ** the bottom (min z) and the body's extremes along y: their normals point
    ** outwards, including at the poles where a derivative vanishes. */
    size_t top = 0, bottom = 0, side = 0;
    for (size_t v = 0; v < m.count; v++) {
        const float *p = m.pos + 3 * v;
        if (p[2] > m.pos[3 * top + 2]) top = v;
        if (p[2] < m.pos[3 * bottom + 2]) bottom = v;
        if (fabsf(p[1]) > fabsf(m.pos[3 * side + 1])) side = v;
    }
    for (size_t v = 0; v < m.count; v++) {
        const float *n = m.nrm + 3 * v;
        assert_true(isfinite(n[0]) && isfinite(n[1]) && isfinite(n[2]));
        assert_true(fabs(sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1) < 1e-5);
    }
    assert_true(m.nrm[3 * top + 2] > 0.99);
    assert_true(m.nrm[3 * bottom + 2] < -0.99);
    assert_true(m.nrm[3 * side + 1] * m.pos[3 * side + 1] > 0);
    assert_true(fabsf(m.nrm[3 * side + 1]) > 0.9);

    /* Every non-degenerate triangle winds the way its vertex normals point. */
    size_t agree = 0, total = 0;
    for (size_t i = 0; i < m.count / 3; i++) {
        double fn[3], a2;
        tu_face_normal(&m, i, fn, &a2);
        if (a2 < 1e-10) continue;
        total++;
        const float *n = m.nrm + 9 * i;
        double d = fn[0] * (n[0] + n[3] + n[6]) + fn[1] * (n[1] + n[4] + n[7]) +
                   fn[2] * (n[2] + n[5] + n[8]);
        if (d > 0) agree++;
    }
    print_message("teapot: %zu of %zu triangles agree with their normals\n", agree, total);
    assert_int_equal(agree, total);
    ff_mesh_free(&m);
    ff_patch_free(&ps);
}

static void test_malformed(void **state)
{
    (void)state;
    static const struct { const char *text, *message; } cases[] = {
        { "", "t.patch:1: file ends early: expected the patch count" },
        { "x\n", "t.patch:1: does not start like a .patch file (its first line must be the patch "
                 "count, a whole number)" },
        { "0\n", "t.patch:1: the file has no patches" },
        { "1000000000\n", "t.patch:1: patch count 1000000000 exceeds the limit of 1000000" },
        { "1000\n1, 2\n", "t.patch:1: patch count 1000 is more than the file can hold" },
        { "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14\n1\n0, 0, 0\n",
          "t.patch:2: expected 16 numbers, found 15" },
        { "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14 15\n1\n0, 0, 0\n",
          "t.patch:2: expected ',' between numbers" },
        { "1\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,-1\n1\n0, 0, 0\n",
          "t.patch:2: '-1' is not a whole number" },
        { "1\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1\n1\n0, 0, 0\n",
          "t.patch:2: control point index 1 is out of range (the file has 1 points)" },
        { "1\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n2\n0, 0, 0\n0, nan, 0\n",
          "t.patch:5: 'nan' is not a finite number" },
        { "1\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n2\n0, 0, 0\n0, 0,\n",
          "t.patch:5: missing number after ','" },
        { "1\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n3\n0, 0, 0\n1, 1, 1\n",
          "t.patch:3: control point count 3 is more than the file can hold" },
        { "1\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n1\n0, 0, 0\n5\n",
          "t.patch:5: unexpected data after the last control point" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        ff_patch_set ps;
        ff_error err = { "" };
        print_message("case %zu: %s\n", i, cases[i].message);
        assert_int_equal(read_text(cases[i].text, &ps, &err), -1);
        assert_string_equal(err.msg, cases[i].message);
        assert_null(ps.indices);
        assert_null(ps.points);
    }
}

static void test_bad_tessellation(void **state)
{
    (void)state;
    ff_patch_set ps;
    ff_error err;
    ff_mesh m;
    assert_int_equal(read_text(flat_patch, &ps, &err), 0);
    ff_mesh_init(&m, 1);
    assert_int_equal(ff_patch_tessellate(&ps, 0, &m, &err), -1);
    assert_string_equal(err.msg, "tessellation must be a whole number from 1 to 1024, got 0");
    ff_mesh_free(&m);
    ff_patch_free(&ps);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flat_patch),
        cmocka_unit_test(test_teapot),
        cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_bad_tessellation),
    };
    return cmocka_run_group_tests_name("patch", tests, NULL, NULL);
}
