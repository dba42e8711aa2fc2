/*
** test_lighting.c: the lighting equation (GL 2.1 section 2.14.1) against
** values worked out by hand, one light type and one edge case at a time.
*/
#define _DEFAULT_SOURCE
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "pipeline/context.h"
#include "pipeline/clip.h"
#include "pipeline/fragment.h"
#include "pipeline/raster.h"
#include "pipeline/setup.h"

#define assert_near(a, b) assert_true(fabs((double)(a) - (double)(b)) <= 1e-6)

static ff_context *ctx;

static int setup(void **state)
{
    (void)state;
    ff_error err;
    if (ff_context_create(&ctx, 4, 4, &err) != 0) return -1;
    /* Only the terms under test: no ambient anywhere, white diffuse 0.5. */
    const float zero[4] = { 0, 0, 0, 1 }, half[4] = { 0.5f, 0.5f, 0.5f, 1 };
    ff_light_model_ambient(ctx, zero);
    ff_material(ctx, FF_AMBIENT, zero);
    ff_material(ctx, FF_DIFFUSE, half);
    ff_enable(ctx, FF_LIGHTING, 1);
    ff_enable(ctx, FF_LIGHT0, 1);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    ff_context_destroy(ctx);
    return 0;
}

static void shade(const float V[3], const float n[3], float out[4])
{
    ff_vertex_state vs;
    ff__state_snapshot(ctx, &vs);
    ff__light_vertex(&vs.lit, V, n, out);
}

static const float up[3] = { 0, 0, 1 }, origin[3] = { 0, 0, 0 };

static void test_directional(void **state)
{
    (void)state;
    /* L = (0, 0.6, 0.8): n.L = 0.8, diffuse 0.5 * 0.8 = 0.4. */
    const float dir[4] = { 0, 3, 4, 0 };
    ff_light(ctx, 0, FF_POSITION, dir);
    float c[4];
    shade(origin, up, c);
    assert_near(c[0], 0.4);
    assert_near(c[3], 1.0);             /* alpha is the diffuse alpha */
}

static void test_light_behind(void **state)
{
    (void)state;
    /* Light behind the surface: no diffuse, and no specular even though
    ** n.h > 0 would allow it (the f_i factor). */
    const float dir[4] = { 0, 1, -0.2f, 0 }, spec[4] = { 1, 1, 1, 1 }, sh = 1;
    ff_light(ctx, 0, FF_POSITION, dir);
    ff_material(ctx, FF_SPECULAR, spec);
    ff_material(ctx, FF_SHININESS, &sh);
    float c[4];
    shade(origin, up, c);
    assert_near(c[0], 0);
    const float none[4] = { 0, 0, 0, 1 };
    ff_material(ctx, FF_SPECULAR, none);
}

static void test_specular_and_shininess_zero(void **state)
{
    (void)state;
    /* Light straight above, eye straight above (local viewer off):
    ** h = norm(L + (0,0,1)) = (0,0,1), n.h = 1. */
    const float dir[4] = { 0, 0, 1, 0 }, spec[4] = { 0.25f, 0.25f, 0.25f, 1 };
    ff_light(ctx, 0, FF_POSITION, dir);
    ff_material(ctx, FF_SPECULAR, spec);
    float sh = 50, c[4];
    ff_material(ctx, FF_SHININESS, &sh);
    shade(origin, up, c);
    assert_near(c[0], 0.5 + 0.25);
    /* A tilted normal: n.L = n.h = cos 60 = 0.5; 0.5^2 = 0.25 with sh = 2. */
    const float tilt[3] = { 0, (float)sin(M_PI / 3), 0.5f };
    sh = 2;
    ff_material(ctx, FF_SHININESS, &sh);
    shade(origin, tilt, c);
    /* h = (0,0,1): n.h = 0.5, so specular 0.25 * 0.25; diffuse 0.5 * 0.5. */
    assert_near(c[0], 0.25 + 0.0625);
    /* Shininess 0: 0^0 = 1 wherever n.L > 0, as the spec says. */
    sh = 0;
    ff_material(ctx, FF_SHININESS, &sh);
    shade(origin, tilt, c);
    assert_near(c[0], 0.25 + 0.25);
    const float none[4] = { 0, 0, 0, 1 };
    ff_material(ctx, FF_SPECULAR, none);
}

static void test_point_attenuation(void **state)
{
    (void)state;
    /* Light 2 units above: d = 2, att = 1 / (1 + 0.5 * 2 + 0.25 * 4) = 1/3. */
    const float pos[4] = { 0, 0, 2, 1 }, k1 = 0.5f, k2 = 0.25f;
    ff_light(ctx, 0, FF_POSITION, pos);
    ff_light(ctx, 0, FF_LINEAR_ATTENUATION, &k1);
    ff_light(ctx, 0, FF_QUADRATIC_ATTENUATION, &k2);
    float c[4];
    shade(origin, up, c);
    assert_near(c[0], 0.5 / 3);
    const float zero = 0;
    ff_light(ctx, 0, FF_LINEAR_ATTENUATION, &zero);
    ff_light(ctx, 0, FF_QUADRATIC_ATTENUATION, &zero);
}

static void test_spot(void **state)
{
    (void)state;
    /* Spot 1 unit above shining down; a vertex at angle a off the axis. */
    const float pos[4] = { 0, 0, 1, 1 }, down[3] = { 0, 0, -1 };
    float cutoff = 45, expo = 2;
    ff_light(ctx, 0, FF_POSITION, pos);
    ff_light(ctx, 0, FF_SPOT_DIRECTION, down);
    ff_light(ctx, 0, FF_SPOT_CUTOFF, &cutoff);
    ff_light(ctx, 0, FF_SPOT_EXPONENT, &expo);
    float c[4];
    /* On the axis: spot = 1. */
    shade(origin, up, c);
    assert_near(c[0], 0.5);
    /* At 30 degrees: spot = cos(30)^2 = 0.75; n.L = cos 30. */
    const float V30[3] = { (float)tan(M_PI / 6), 0, 0 };
    shade(V30, up, c);
    assert_true(fabs(c[0] - 0.75 * 0.5 * cos(M_PI / 6)) < 1e-6);
    /* Outside the cone (60 degrees): nothing at all, ambient included. */
    const float amb[4] = { 1, 1, 1, 1 }, mamb[4] = { 0.5f, 0.5f, 0.5f, 1 };
    ff_light(ctx, 0, FF_AMBIENT, amb);
    ff_material(ctx, FF_AMBIENT, mamb);
    const float V60[3] = { (float)tan(M_PI / 3), 0, 0 };
    shade(V60, up, c);
    assert_near(c[0], 0);
    /* Exactly at the cutoff: lit (the spec's >=; Mesa tests > strictly).
    ** Cutoff 60 has cosine exactly 0.5f; the light at (x, 0, 1) from the
    ** vertex with x = sqrtf(3) gives |d| = 2 and t = L_z = 0.5f exactly, as
    ** the precondition checks. Exponent 0: spot = 1. */
    cutoff = 60;
    expo = 0;
    ff_light(ctx, 0, FF_SPOT_CUTOFF, &cutoff);
    ff_light(ctx, 0, FF_SPOT_EXPONENT, &expo);
    assert_true((float)cos(60.0 * 3.14159265358979323846 / 180.0) == 0.5f);
    const float x = sqrtf(3.0f);
    assert_true(1.0f * (1.0f / sqrtf(x * x + 1.0f)) == 0.5f);
    const float Vcut[3] = { -x, 0, 0 };
    shade(Vcut, up, c);
    /* ambient 1 * 0.5 + diffuse 0.5 * n.L (0.5) */
    assert_near(c[0], 0.5 + 0.25);
    const float black[4] = { 0, 0, 0, 1 };
    ff_light(ctx, 0, FF_AMBIENT, black);
    ff_material(ctx, FF_AMBIENT, black);
    cutoff = 180;
    ff_light(ctx, 0, FF_SPOT_CUTOFF, &cutoff);
}

static void test_emission_and_model_ambient_clamp(void **state)
{
    (void)state;
    /* c = e + a_m a_lm + ..., clamped to 1 per channel. */
    const float em[4] = { 0.3f, 0, 0, 1 }, lma[4] = { 1, 1, 1, 1 }, amb[4] = { 0.9f, 0.2f, 0, 1 };
    ff_material(ctx, FF_EMISSION, em);
    ff_light_model_ambient(ctx, lma);
    ff_material(ctx, FF_AMBIENT, amb);
    ff_enable(ctx, FF_LIGHT0, 0);
    float c[4];
    shade(origin, up, c);
    assert_near(c[0], 1.0);             /* 0.3 + 0.9 clamped */
    assert_near(c[1], 0.2);
    assert_near(c[2], 0.0);
    ff_enable(ctx, FF_LIGHT0, 1);
}

static void test_light_position_through_modelview(void **state)
{
    (void)state;
    /* The position is stored as MV * P when it is set: a later change of
    ** the modelview does not move the light. */
    ff_context *c2;
    ff_error err;
    assert_int_equal(ff_context_create(&c2, 2, 2, &err), 0);
    ff_translate(c2, 1, 2, 3);
    const float p[4] = { 1, 1, 1, 1 };
    ff_light(c2, 0, FF_POSITION, p);
    ff_load_identity(c2);
    assert_near(c2->light[0].position[0], 2);
    assert_near(c2->light[0].position[1], 3);
    assert_near(c2->light[0].position[2], 4);
    ff_context_destroy(c2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_directional),
        cmocka_unit_test(test_light_behind),
        cmocka_unit_test(test_specular_and_shininess_zero),
        cmocka_unit_test(test_point_attenuation),
        cmocka_unit_test(test_spot),
        cmocka_unit_test(test_emission_and_model_ambient_clamp),
        cmocka_unit_test(test_light_position_through_modelview),
    };
    return cmocka_run_group_tests_name("lighting", tests, setup, teardown);
}
