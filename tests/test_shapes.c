/*
** test_shapes.c: geometric properties of every generator primitive.
**
** For each shape and several parameter sets: the vertex count formula, the
** winding of every triangle against the outward direction, unit outward
** normals close to the face normal, positions on the analytic surface,
** watertightness of closed shapes, and texture coordinates in [0,1] that
** change by at most one grid step inside a triangle (no seam jump).
*/
#define _DEFAULT_SOURCE  /* M_PI */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "ff_shapes.h"
#include "testutil.h"

typedef enum { PLANE, BOX, SPHERE, CONE, CYLINDER, TORUS, RING } shape_kind;

typedef struct shape_case {
    shape_kind kind;
    double a, b, c;     /* sizes */
    int n1, n2;         /* divisions */
} shape_case;

static int build(const shape_case *s, ff_mesh *m)
{
    ff_error err;
    ff_mesh_init(m, 1);
    switch (s->kind) {
    case PLANE: return ff_shape_plane(m, s->a, s->n1, &err);
    case BOX: return ff_shape_box(m, s->a, s->b, s->c, s->n1, &err);
    case SPHERE: return ff_shape_sphere(m, s->a, s->n1, s->n2, &err);
    case CONE: return ff_shape_cone(m, s->a, s->b, s->n1, s->n2, &err);
    case CYLINDER: return ff_shape_cylinder(m, s->a, s->b, s->n1, s->n2, &err);
    case TORUS: return ff_shape_torus(m, s->a, s->b, s->n1, s->n2, &err);
    case RING: return ff_shape_ring(m, s->a, s->b, s->n1, &err);
    }
    return -1;
}

static size_t expected_count(const shape_case *s)
{
    size_t a = (size_t)s->n1, b = (size_t)s->n2;
    switch (s->kind) {
    case PLANE: return 6 * a * a;
    case BOX: return 36 * a * a;
    case SPHERE: return 6 * a * (b - 1);
    case CONE: return 6 * a * b;
    case CYLINDER: return 6 * a * (b + 1);
    case TORUS: return 6 * a * b;
    case RING: return 12 * a;
    }
    return 0;
}

/* A direction that points out of the shape at p (not necessarily unit). */
static void outward(const shape_case *s, const float *p, double o[3])
{
    double x = p[0], y = p[1], z = p[2];
    double rad = sqrt(x * x + z * z);
    o[0] = x; o[1] = y; o[2] = z;
    switch (s->kind) {
    case PLANE: o[0] = 0; o[1] = 1; o[2] = 0; break;
    case BOX: break;   /* from the centre: positive on every point of a face */
    case SPHERE: break;
    case CONE:
    case CYLINDER:
        o[1] = y - s->b / 2;
        if (y < 1e-6 && rad < s->a - 1e-6) { o[0] = 0; o[1] = -1; o[2] = 0; }
        if (s->kind == CYLINDER && y > s->b - 1e-6 && rad < s->a - 1e-6) {
            o[0] = 0; o[1] = 1; o[2] = 0;
        }
        break;
    case TORUS:
        if (rad > 0) { o[0] = x - s->a * x / rad; o[2] = z - s->a * z / rad; }
        break;
    case RING: o[0] = 0; o[2] = 0; break;   /* the side is told by the normal */
    }
}

/* Distance of p from the analytic surface. */
static double surface_error(const shape_case *s, const float *p)
{
    double x = p[0], y = p[1], z = p[2];
    double rad = sqrt(x * x + z * z);
    switch (s->kind) {
    case PLANE: return fabs(y) + fmax(0, fmax(fabs(x), fabs(z)) - s->a / 2);
    case BOX: {
        double m = fmax(fabs(x) / (s->a / 2), fmax(fabs(y) / (s->b / 2), fabs(z) / (s->c / 2)));
        return fabs(m - 1);
    }
    case SPHERE: return fabs(sqrt(x * x + y * y + z * z) - s->a);
    case CONE:
        if (fabs(y) < 1e-7) return fmax(0, rad - s->a);                 /* base */
        return fabs(rad - s->a * (1 - y / s->b));                        /* slope */
    case CYLINDER:
        if (fabs(y) < 1e-7 || fabs(y - s->b) < 1e-6) return fmax(0, rad - s->a);
        return fabs(rad - s->a) + fmax(0, -y) + fmax(0, y - s->b);
    case TORUS: return fabs(sqrt((rad - s->a) * (rad - s->a) + y * y) - s->b);
    case RING: return fabs(y) + fmax(0, s->a - rad) + fmax(0, rad - s->b);
    }
    return 1;
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void check_shape(const shape_case *s)
{
    ff_mesh m;
    assert_int_equal(build(s, &m), 0);
    assert_int_equal(m.count, expected_count(s));
    assert_true(m.has_attributes);

    /* A vertex normal is at most one grid step (in angle) from the normal of
    ** a facet it belongs to; flat shapes have exactly the facet normal. */
    double step_angle = 2 * M_PI / s->n1;
    if (s->kind == SPHERE) step_angle = fmax(step_angle, M_PI / s->n2);
    if (s->kind == TORUS) step_angle = fmax(step_angle, 2 * M_PI / s->n2);
    double close_to_facet = fmax(0, cos(step_angle));
    if (s->kind == PLANE || s->kind == BOX || s->kind == RING) close_to_facet = 0.999999;
    double step_u = 1.0 / s->n1, step_v = s->kind == RING ? 1.0 : 1.0 / (s->n2 ? s->n2 : s->n1);
    for (size_t t = 0; t < m.count / 3; t++) {
        double fn[3], area2;
        tu_face_normal(&m, t, fn, &area2);
        assert_true(area2 > 0);   /* the builders emit no degenerate triangles */
        float centroid[3];
        for (int k = 0; k < 3; k++)
            centroid[k] = (m.pos[9 * t + k] + m.pos[9 * t + 3 + k] + m.pos[9 * t + 6 + k]) / 3;
        double out[3];
        outward(s, centroid, out);
        if (s->kind == RING) {
            /* Each layer faces the way its normals say, up or down. */
            double vn[3] = { m.nrm[9 * t], m.nrm[9 * t + 1], m.nrm[9 * t + 2] };
            assert_true(dot3(fn, vn) > 0.999);
        } else {
            assert_true(dot3(fn, out) > 0);
        }
        double umin = 2, umax = -1, vmin = 2, vmax = -1;
        for (int c = 0; c < 3; c++) {
            size_t v = 3 * t + (size_t)c;
            const float *n = m.nrm + 3 * v, *p = m.pos + 3 * v, *uv = m.uv + 2 * v;
            double nd[3] = { n[0], n[1], n[2] }, od[3];
            assert_true(fabs(sqrt(dot3(nd, nd)) - 1) < 1e-6);
            outward(s, p, od);
            if (s->kind != RING) assert_true(dot3(nd, od) > 0 || dot3(od, od) < 1e-12);
            assert_true(dot3(nd, fn) > close_to_facet);   /* near its facet's normal */
            assert_true(surface_error(s, p) < 1e-5 * (1 + s->a));
            assert_true(uv[0] >= 0 && uv[0] <= 1 && uv[1] >= 0 && uv[1] <= 1);
            umin = fmin(umin, uv[0]); umax = fmax(umax, uv[0]);
            vmin = fmin(vmin, uv[1]); vmax = fmax(vmax, uv[1]);
        }
        /* No triangle jumps across the seam: texture coordinates change by at
        ** most one grid step. The discs of cones and cylinders are projected
        ** instead: there a texture distance is the position distance over
        ** the disc's diameter. */
        int on_disc = (s->kind == CONE || s->kind == CYLINDER) && fabs(fn[1]) > 0.9999;
        if (on_disc) {
            for (int c = 0; c < 3; c++) {
                size_t i = 3 * t + (size_t)c, j = 3 * t + (size_t)(c + 1) % 3;
                double dp = hypot(m.pos[3 * i] - m.pos[3 * j], m.pos[3 * i + 2] - m.pos[3 * j + 2]);
                double duv = hypot(m.uv[2 * i] - m.uv[2 * j], m.uv[2 * i + 1] - m.uv[2 * j + 1]);
                assert_true(fabs(duv - dp / (2 * s->a)) < 1e-5);
            }
        } else {
            assert_true(umax - umin <= step_u + 1e-6);
            assert_true(vmax - vmin <= step_v + 1e-6);
        }
    }
    if (s->kind == RING) {
        /* Two layers on the same vertices: each is an open oriented surface
        ** (together they share every radial edge four ways). */
        ff_mesh half = m;
        half.count = m.count / 2;
        assert_int_equal(tu_edge_defects(&half, 1e-5, 0), 0);
        half.pos = m.pos + 3 * half.count;
        assert_int_equal(tu_edge_defects(&half, 1e-5, 0), 0);
    } else {
        assert_int_equal(tu_edge_defects(&m, 1e-5, s->kind != PLANE), 0);
    }
    ff_mesh_free(&m);
}

static const shape_case cases[] = {
    { PLANE, 1, 0, 0, 1, 0 }, { PLANE, 2, 0, 0, 3, 0 }, { PLANE, 10, 0, 0, 17, 0 },
    { BOX, 2, 2, 2, 3, 0 }, { BOX, 1, 1, 1, 1, 0 }, { BOX, 1, 2, 3, 4, 0 },
    { SPHERE, 1, 0, 0, 8, 8 }, { SPHERE, 1, 0, 0, 10, 10 }, { SPHERE, 10, 0, 0, 20, 20 },
    { SPHERE, 0.5, 0, 0, 3, 2 }, { SPHERE, 2, 0, 0, 37, 23 },
    { CONE, 1, 2, 0, 4, 3 }, { CONE, 1, 2, 0, 10, 10 }, { CONE, 3, 0.5, 0, 5, 1 },
    { CYLINDER, 1, 2, 0, 16, 4 }, { CYLINDER, 0.5, 3, 0, 3, 1 },
    { TORUS, 1, 0.3, 0, 24, 12 }, { TORUS, 15, 14, 0, 20, 20 }, { TORUS, 4, 1, 0, 6, 3 },
    { RING, 1.2, 2, 0, 64, 0 }, { RING, 0.1, 0.2, 0, 3, 0 },
};

static void test_all_shapes(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        print_message("shape case %zu (kind %d, %g %g %g, %d %d)\n", i, cases[i].kind,
                      cases[i].a, cases[i].b, cases[i].c, cases[i].n1, cases[i].n2);
        check_shape(&cases[i]);
    }
}

/* The teachers' engine split plane cells from the (-x,-z) to the (+x,+z)
** corner (peers/NOTES.md, test 4_4): every triangle of a 1-division plane
** holds both of those corners. */
static void test_plane_diagonal(void **state)
{
    (void)state;
    ff_mesh m;
    ff_error err;
    ff_mesh_init(&m, 1);
    assert_int_equal(ff_shape_plane(&m, 2, 1, &err), 0);
    for (size_t t = 0; t < 2; t++) {
        int has_mm = 0, has_pp = 0;
        for (int c = 0; c < 3; c++) {
            const float *p = m.pos + 9 * t + 3 * c;
            has_mm |= p[0] == -1 && p[2] == -1;
            has_pp |= p[0] == 1 && p[2] == 1;
        }
        assert_true(has_mm && has_pp);
    }
    ff_mesh_free(&m);
}

/* With 4 slices the cone's base vertices lie exactly on the axes (NOTES.md). */
static void test_cone_on_axes(void **state)
{
    (void)state;
    ff_mesh m;
    ff_error err;
    ff_mesh_init(&m, 1);
    assert_int_equal(ff_shape_cone(&m, 1, 2, 4, 3, &err), 0);
    for (size_t v = 0; v < m.count; v++) {
        const float *p = m.pos + 3 * v;
        if (p[1] == 0 && (p[0] != 0 || p[2] != 0))
            assert_true((p[0] == 0 && fabsf(p[2]) == 1) || (p[2] == 0 && fabsf(p[0]) == 1));
    }
    ff_mesh_free(&m);
}

static void test_bad_arguments(void **state)
{
    (void)state;
    ff_mesh m;
    ff_error err;
    ff_mesh_init(&m, 1);
    assert_int_equal(ff_shape_sphere(&m, -1, 8, 8, &err), -1);
    assert_string_equal(err.msg, "sphere radius must be a positive number, got -1");
    assert_int_equal(ff_shape_sphere(&m, 1, 8, 1, &err), -1);
    assert_string_equal(err.msg, "sphere stacks must be a whole number from 2 to 4096, got 1");
    assert_int_equal(ff_shape_plane(&m, 1, 0, &err), -1);
    assert_int_equal(ff_shape_box(&m, 1, NAN, 1, 1, &err), -1);
    assert_string_equal(err.msg, "box size y must be a positive number, got nan");
    assert_int_equal(ff_shape_ring(&m, 2, 1, 8, &err), -1);
    assert_string_equal(err.msg,
                        "ring outer radius (1) must be larger than the inner radius (2)");
    assert_int_equal(ff_shape_torus(&m, 1, 0.5, 2, 8, &err), -1);
    assert_int_equal(m.count, 0);   /* nothing was appended */
    ff_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_all_shapes),
        cmocka_unit_test(test_plane_diagonal),
        cmocka_unit_test(test_cone_on_axes),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests_name("shapes", tests, NULL, NULL);
}
