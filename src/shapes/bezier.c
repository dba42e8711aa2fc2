/*
** bezier.c: tessellation of bicubic Bezier patches (see ff_patch.h).
**
** A patch is B(u,v) = sum_i sum_j b_i(v) b_j(u) P[4i + j], with the cubic
** Bernstein polynomials b_k. The teapot's patches are laid out so that
** dB/du x dB/dv points out of the pot, so u is the grid's first parameter
** and v its second, which makes the triangles counter-clockwise seen from
** outside.
**
** Where a row of control points collapses to one point (the teapot's lid knob
** and bottom), one partial derivative vanishes there and the cross product is
** zero, or, through rounding, a tiny vector pointing anywhere: "tiny" is
** judged against the patch's own size, not against the derivatives. The normal is then the limit of the normals approaching that point
** from inside the patch, taken by evaluating a little way inwards; a patch
** that is degenerate everywhere gets the normal of its corner quad, and if
** even that is zero, +z.
*/
#include <math.h>
#include "ff_patch.h"
#include "grid.h"

typedef struct {
    double p[16][3];
    double size2;   /* squared diagonal of the control points' bounding box */
} patch_points;

static void bernstein(double t, double b[4], double d[4])
{
    double s = 1 - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

/* Position and the two partial derivatives at (u, v). */
static void patch_eval_raw(const patch_points *pp, double u, double v, double pos[3],
                           double du[3], double dv[3])
{
    double bu[4], dbu[4], bv[4], dbv[4];
    bernstein(u, bu, dbu);
    bernstein(v, bv, dbv);
    for (int k = 0; k < 3; k++) pos[k] = du[k] = dv[k] = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            const double *p = pp->p[4 * i + j];
            for (int k = 0; k < 3; k++) {
                pos[k] += bv[i] * bu[j] * p[k];
                du[k] += bv[i] * dbu[j] * p[k];
                dv[k] += dbv[i] * bu[j] * p[k];
            }
        }
}

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static double length(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* Outward normal: dB/du x dB/dv (see the comment at the top). Returns 0 if
** the cross product is too small against the patch's size to trust. */
static int normal_at(const patch_points *pp, double u, double v, double n[3])
{
    double pos[3], du[3], dv[3];
    patch_eval_raw(pp, u, v, pos, du, dv);
    cross(du, dv, n);
    double len = length(n);
    if (!(len > 1e-8 * pp->size2))
        return 0;
    for (int k = 0; k < 3; k++) n[k] /= len;
    return 1;
}

static void patch_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const patch_points *pp = ctx;
    double du[3], dv[3];
    patch_eval_raw(pp, u, v, o->pos, du, dv);
    o->uv[0] = u;
    o->uv[1] = v;
    if (normal_at(pp, u, v, o->nrm)) return;
    /* Degenerate point: step towards the patch centre, a little then more. */
    for (double step = 1e-4; step < 0.5; step *= 10) {
        double uu = u + (u < 0.5 ? step : -step), vv = v + (v < 0.5 ? step : -step);
        if (normal_at(pp, uu, vv, o->nrm)) return;
    }
    double a[3], b[3];
    for (int k = 0; k < 3; k++) {
        a[k] = pp->p[15][k] - pp->p[0][k];
        b[k] = pp->p[12][k] - pp->p[3][k];
    }
    cross(a, b, o->nrm);
    if (length(o->nrm) > 0) {
        ff__shape_normalize(o->nrm);
    } else {
        o->nrm[0] = 0; o->nrm[1] = 0; o->nrm[2] = 1;
    }
}

int ff_patch_tessellate(const ff_patch_set *ps, int t, ff_mesh *m, ff_error *err)
{
    if (t < 1 || t > FF_PATCH_MAX_TESSELLATION)
        return ff_fail(err, "tessellation must be a whole number from 1 to %d, got %d",
                       FF_PATCH_MAX_TESSELLATION, t);
    size_t per = ff__shape_grid_count(t, t, 0);
    if (ps->patch_count > FF_MESH_MAX_VERTICES / per)
        return ff_fail(err, "%zu patches at tessellation %d make more than %u vertices",
                       ps->patch_count, t, FF_MESH_MAX_VERTICES);
    size_t start = m->count;
    if (ff_mesh_reserve(m, per * ps->patch_count, err) != 0)
        return -1;
    for (size_t i = 0; i < ps->patch_count; i++) {
        patch_points pp;
        for (int k = 0; k < 16; k++) {
            const float *p = ps->points + 3 * ps->indices[16 * i + k];
            for (int c = 0; c < 3; c++) pp.p[k][c] = p[c];
        }
        double lo[3], hi[3];
        for (int c = 0; c < 3; c++) lo[c] = hi[c] = pp.p[0][c];
        for (int k = 1; k < 16; k++)
            for (int c = 0; c < 3; c++) {
                if (pp.p[k][c] < lo[c]) lo[c] = pp.p[k][c];
                if (pp.p[k][c] > hi[c]) hi[c] = pp.p[k][c];
            }
        double d[3] = { hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] };
        pp.size2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (ff__shape_grid(m, t, t, 0, patch_eval, &pp, err) != 0) {
            m->count = start;
            return -1;
        }
    }
    return 0;
}
