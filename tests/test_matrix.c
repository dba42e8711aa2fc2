/*
** test_matrix.c: the GL matrix builders against results worked out by hand
** (doc/pipeline.md §1).
*/
#define _DEFAULT_SOURCE
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "ff_math.h"

static void apply3(const ff_mat4 *m, float x, float y, float z, float out[4])
{
    const float in[4] = { x, y, z, 1 };
    ff_mat4_apply(m, in, out);
}

#define assert_near(a, b, tol) assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static void test_post_multiply_order(void **state)
{
    (void)state;
    /* translate; rotate; scale: the scale acts first on the vertex. */
    ff_mat4 m;
    ff_mat4_identity(&m);
    ff_mat4_translate(&m, 10, 0, 0);
    ff_mat4_rotate(&m, 90, 0, 0, 1);
    ff_mat4_scale(&m, 2, 2, 2);
    float p[4];
    apply3(&m, 1, 0, 0, p);          /* scale -> (2,0,0), rotate -> (0,2,0), translate */
    assert_near(p[0], 10, 1e-6);
    assert_near(p[1], 2, 1e-6);
    assert_near(p[2], 0, 1e-6);
}

static void test_rotate_axes(void **state)
{
    (void)state;
    ff_mat4 m;
    float p[4];
    /* Counter-clockwise seen from the tip of the axis: x -> y about +z. */
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 90, 0, 0, 1);
    apply3(&m, 1, 0, 0, p);
    assert_near(p[0], 0, 1e-7);
    assert_near(p[1], 1, 1e-7);
    /* A negative axis turns the other way (Mesa's axis special case). */
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 90, 0, 0, -1);
    apply3(&m, 1, 0, 0, p);
    assert_near(p[1], -1, 1e-7);
    /* About +y: z -> x. About +x: y -> z. */
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 90, 0, 1, 0);
    apply3(&m, 0, 0, 1, p);
    assert_near(p[0], 1, 1e-7);
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 90, 1, 0, 0);
    apply3(&m, 0, 1, 0, p);
    assert_near(p[2], 1, 1e-7);
    /* 120 degrees about (1,1,1) permutes the axes: x -> y -> z -> x. */
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 120, 1, 1, 1);
    apply3(&m, 1, 0, 0, p);
    assert_near(p[0], 0, 1e-6);
    assert_near(p[1], 1, 1e-6);
    assert_near(p[2], 0, 1e-6);
    /* An axis shorter than 1e-4 is a no-op, as in Mesa. */
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 90, 1e-5f, 1e-5f, 0);
    ff_mat4 id;
    ff_mat4_identity(&id);
    assert_memory_equal(m.m, id.m, sizeof m.m);
}

static void test_rotate_exact_values(void **state)
{
    (void)state;
    /* Mesa: s = sinf(angle * M_PI / 180) with the argument rounded to float
    ** first; cos(90 degrees) is then -4.37113883e-08, not 0. */
    ff_mat4 m;
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 90, 0, 0, 1);
    assert_true(m.m[0] == -4.37113883e-08f);
    assert_true(m.m[1] == 1.0f);
    assert_true(m.m[4] == -1.0f);
}

static void test_perspective(void **state)
{
    (void)state;
    ff_mat4 m;
    ff_mat4_identity(&m);
    ff_mat4_perspective(&m, 90, 2, 1, 3);
    /* g = cot(45) = 1: [[1/2,0,0,0],[0,1,0,0],[0,0,-2,-3],[0,0,-1,0]] */
    assert_near(m.m[0], 0.5, 1e-7);
    assert_near(m.m[5], 1, 1e-7);
    assert_true(m.m[10] == -2.0f);
    assert_true(m.m[14] == -3.0f);
    assert_true(m.m[11] == -1.0f);
    assert_true(m.m[15] == 0.0f);
    /* A point on the near plane maps to z_ndc = -1, on the far plane to +1. */
    float p[4];
    apply3(&m, 0, 0, -1, p);
    assert_near(p[2] / p[3], -1, 1e-6);
    apply3(&m, 0, 0, -3, p);
    assert_near(p[2] / p[3], 1, 1e-6);
}

static void test_look_at(void **state)
{
    (void)state;
    ff_mat4 m;
    float p[4];
    /* Eye on +z looking at the origin: the identity with a translate. */
    ff_mat4_identity(&m);
    ff_mat4_look_at(&m, 0, 0, 5, 0, 0, 0, 0, 1, 0);
    apply3(&m, 0, 0, 0, p);
    assert_near(p[2], -5, 1e-6);
    apply3(&m, 1, 2, 0, p);
    assert_near(p[0], 1, 1e-6);
    assert_near(p[1], 2, 1e-6);
    /* Eye on +x: world -z is to the camera's right (eye x = +1). */
    ff_mat4_identity(&m);
    ff_mat4_look_at(&m, 3, 0, 0, 0, 0, 0, 0, 1, 0);
    apply3(&m, 0, 0, -1, p);
    assert_near(p[0], 1, 1e-6);
    assert_near(p[2], -3, 1e-6);
    /* The eye itself goes to the origin, the target onto -z. */
    ff_mat4_identity(&m);
    ff_mat4_look_at(&m, 5, -2, 3, 0, 0, 0, 0, 1, 0);
    apply3(&m, 5, -2, 3, p);
    assert_near(p[0], 0, 1e-6);
    assert_near(p[1], 0, 1e-6);
    assert_near(p[2], 0, 1e-6);
    apply3(&m, 0, 0, 0, p);
    assert_near(p[0], 0, 1e-6);
    assert_near(p[1], 0, 1e-6);
    assert_near(p[2], -sqrt(38), 1e-5);
}

static void test_normal_matrix(void **state)
{
    (void)state;
    /* Under scale (2, 4, 8) normals scale by (1/2, 1/4, 1/8). */
    ff_mat4 m;
    float n[9];
    ff_mat4_identity(&m);
    ff_mat4_scale(&m, 2, 4, 8);
    assert_int_equal(ff_mat4_normal_matrix(&m, n), 1);
    assert_near(n[0], 0.5, 1e-7);
    assert_near(n[4], 0.25, 1e-7);
    assert_near(n[8], 0.125, 1e-7);
    /* Under a rotation the normal matrix is the rotation itself. */
    ff_mat4_identity(&m);
    ff_mat4_rotate(&m, 37, 1, 2, 3);
    assert_int_equal(ff_mat4_normal_matrix(&m, n), 1);
    for (int c = 0; c < 3; c++)
        for (int r = 0; r < 3; r++) assert_near(n[3 * c + r], m.m[4 * c + r], 1e-6);
    /* A shear: n stays perpendicular to the transformed tangents. */
    ff_mat4_identity(&m);
    m.m[4] = 1.5f;      /* x += 1.5 y */
    assert_int_equal(ff_mat4_normal_matrix(&m, n), 1);
    /* The plane y = 0 (normal +y) contains the tangent x; after the shear
    ** the tangent (1,0,0) stays, and the new normal is N (0,1,0). */
    const float ny[3] = { n[3], n[4], n[5] };
    assert_near(ny[0] * 1 + ny[1] * 0 + ny[2] * 0, 0, 1e-7);
    /* The tangent z stays too. */
    assert_near(ny[2], 0, 1e-7);
    /* Singular: zero normals. */
    ff_mat4_identity(&m);
    ff_mat4_scale(&m, 0, 1, 1);
    assert_int_equal(ff_mat4_normal_matrix(&m, n), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_post_multiply_order),
        cmocka_unit_test(test_rotate_axes),
        cmocka_unit_test(test_rotate_exact_values),
        cmocka_unit_test(test_perspective),
        cmocka_unit_test(test_look_at),
        cmocka_unit_test(test_normal_matrix),
    };
    return cmocka_run_group_tests_name("matrix", tests, NULL, NULL);
}
