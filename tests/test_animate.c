/*
** test_animate.c: the timed transforms (doc/scene-contract.md §4): the
** Catmull-Rom loop passes through its control points at segment boundaries,
** its derivative agrees with finite differences, the align frame is
** orthonormal and right-handed, and timed transforms repeat with their period.
*/
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "ff_scene.h"

static const float P[5 * 3] = { 0, 0, 4, 4, 0, 0, 0, 0, -4, -4, 10, 0, 1, 2, 3 };

static void test_through_control_points(void **state)
{
    (void)state;
    /* At gt = i / n the loop is at P[i]. */
    for (size_t n = 4; n <= 5; n++)
        for (size_t i = 0; i < n; i++) {
            double p[3], d[3];
            ff_catmull_rom(P, n, (double)i / (double)n, p, d);
            for (int k = 0; k < 3; k++) assert_true(fabs(p[k] - P[3 * i + k]) < 1e-12);
            /* The tangent there is (P[i+1] - P[i-1]) / 2 per segment. */
            for (int k = 0; k < 3; k++) {
                const double expect = 0.5 * (P[3 * ((i + 1) % n) + k] - P[3 * ((i + n - 1) % n) + k]);
                assert_true(fabs(d[k] - expect) < 1e-12);
            }
        }
}

static void test_derivative_and_loop(void **state)
{
    (void)state;
    const size_t n = 5;
    for (int s = 0; s < 40; s++) {
        const double gt = (s + 0.37) / 40.0, h = 1e-6;
        double p0[3], p1[3], d[3], dd[3];
        ff_catmull_rom(P, n, gt - h, p0, dd);
        ff_catmull_rom(P, n, gt + h, p1, dd);
        ff_catmull_rom(P, n, gt, dd, d);
        /* d is per unit of the local u; gt moves n times faster. */
        for (int k = 0; k < 3; k++) assert_true(fabs((p1[k] - p0[k]) / (2 * h) / n - d[k]) < 1e-4);
    }
    /* Closed: gt = 1 is gt = 0, and continuous across the seam. */
    double a[3], b[3], da[3], db[3];
    ff_catmull_rom(P, n, 0.0, a, da);
    ff_catmull_rom(P, n, 1.0 - 1e-9, b, db);
    for (int k = 0; k < 3; k++) {
        assert_true(fabs(a[k] - b[k]) < 1e-6);
        assert_true(fabs(da[k] - db[k]) < 1e-6);
    }
}

static void test_align_frame(void **state)
{
    (void)state;
    const double tangents[4][3] = { { 1, 0, 0 }, { 0.3, 0.4, -2 }, { -1, -5, 0.1 }, { 0, 0.2, 1 } };
    for (int i = 0; i < 4; i++) {
        float m[16];
        assert_int_equal(ff_align_matrix(tangents[i], m), 1);
        const float *X = m, *Y = m + 4, *Z = m + 8;
        /* Unit, orthogonal, right-handed (X x Y = Z), X along the tangent. */
        const double xx = X[0] * X[0] + X[1] * X[1] + X[2] * X[2];
        const double yy = Y[0] * Y[0] + Y[1] * Y[1] + Y[2] * Y[2];
        const double zz = Z[0] * Z[0] + Z[1] * Z[1] + Z[2] * Z[2];
        assert_true(fabs(xx - 1) < 1e-6 && fabs(yy - 1) < 1e-6 && fabs(zz - 1) < 1e-6);
        assert_true(fabs(X[0] * Y[0] + X[1] * Y[1] + X[2] * Y[2]) < 1e-6);
        assert_true(fabs(X[0] * Z[0] + X[1] * Z[1] + X[2] * Z[2]) < 1e-6);
        assert_true(fabs(X[1] * Y[2] - X[2] * Y[1] - Z[0]) < 1e-6);
        const double len = sqrt(tangents[i][0] * tangents[i][0] + tangents[i][1] * tangents[i][1] +
                                tangents[i][2] * tangents[i][2]);
        for (int k = 0; k < 3; k++) assert_true(fabs(X[k] - tangents[i][k] / len) < 1e-6);
        /* Y leans towards world up. */
        assert_true(Y[1] > 0);
        assert_true(m[15] == 1 && m[3] == 0 && m[12] == 0);
    }
    /* Straight up: no frame (identity), rather than NaNs. */
    const double up[3] = { 0, 3, 0 };
    float m[16];
    assert_int_equal(ff_align_matrix(up, m), 0);
    assert_true(m[0] == 1 && m[5] == 1 && m[10] == 1);
}

static void test_periods(void **state)
{
    (void)state;
    assert_true(fabs(ff_timed_angle(4, 1) - 90) < 1e-12);
    assert_true(fabs(ff_timed_angle(4, 5) - 90) < 1e-12);      /* t + T */
    assert_true(fabs(ff_timed_angle(10, 0)) < 1e-12);
    assert_true(fabs(ff_timed_angle(3, 7.5) - 180) < 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_through_control_points),
        cmocka_unit_test(test_derivative_and_loop),
        cmocka_unit_test(test_align_frame),
        cmocka_unit_test(test_periods),
    };
    return cmocka_run_group_tests_name("animate", tests, NULL, NULL);
}
