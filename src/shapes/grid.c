/*
** grid.c: parametric surfaces to triangle lists (see grid.h).
*/
#include "grid.h"
#include "ff_math.h"

#include <math.h>
#include "ff_shapes.h"

size_t ff__shape_grid_count(int nu, int nv, int flags)
{
    size_t cells = (size_t)nu * (size_t)nv;
    size_t n = 6 * cells;
    if (flags & GRID_COLLAPSE_V0) n -= 3 * (size_t)nu;
    if (flags & GRID_COLLAPSE_V1) n -= 3 * (size_t)nu;
    return n;
}

static void push(ff_mesh *m, const shape_vertex *v)
{
    float p[3] = { (float)v->pos[0], (float)v->pos[1], (float)v->pos[2] };
    float n[3] = { (float)v->nrm[0], (float)v->nrm[1], (float)v->nrm[2] };
    float t[2] = { (float)v->uv[0], (float)v->uv[1] };
    ff_mesh_push(m, p, n, t);
}

static void tri(ff_mesh *m, const shape_vertex *a, const shape_vertex *b, const shape_vertex *c)
{
    push(m, a);
    push(m, b);
    push(m, c);
}

int ff__shape_grid(ff_mesh *m, int nu, int nv, int flags, shape_eval_fn eval,
               const void *ctx, ff_error *err)
{
    if (ff_mesh_reserve(m, ff__shape_grid_count(nu, nv, flags), err) != 0)
        return -1;
    for (int j = 0; j < nv; j++) {
        double v0 = (double)j / nv, v1 = (double)(j + 1) / nv;
        int bottom_is_point = j == 0 && (flags & GRID_COLLAPSE_V0);
        int top_is_point = j == nv - 1 && (flags & GRID_COLLAPSE_V1);
        for (int i = 0; i < nu; i++) {
            double u0 = (double)i / nu, u1 = (double)(i + 1) / nu, um = (i + 0.5) / nu;
            shape_vertex a, b, c, d;   /* (u0,v0) (u1,v0) (u1,v1) (u0,v1) */
            if (bottom_is_point) {
                eval(ctx, um, v0, &a);
                b = a;
            } else {
                eval(ctx, u0, v0, &a);
                eval(ctx, u1, v0, &b);
            }
            if (top_is_point) {
                eval(ctx, um, v1, &c);
                d = c;
            } else {
                eval(ctx, u1, v1, &c);
                eval(ctx, u0, v1, &d);
            }
            if (bottom_is_point) {
                tri(m, &a, &c, &d);
            } else if (top_is_point) {
                tri(m, &a, &b, &c);
            } else {
                tri(m, &a, &b, &d);     /* split from (u1,v0) to (u0,v1) */
                tri(m, &b, &c, &d);
            }
        }
    }
    return 0;
}

void ff__shape_turn(double turns, double *s, double *c)
{
    double f = turns - floor(turns);
    double q = f * 4.0;
    if (q == floor(q)) {
        static const double qs[4] = { 0, 1, 0, -1 }, qc[4] = { 1, 0, -1, 0 };
        int k = (int)q & 3;
        *s = qs[k];
        *c = qc[k];
        return;
    }
    double a = 2.0 * FF_PI * f;
    *s = sin(a);
    *c = cos(a);
}

void ff__shape_normalize(double v[3])
{
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 0) {
        v[0] /= len;
        v[1] /= len;
        v[2] /= len;
    }
}

int ff__shape_check_size(const char *what, double value, ff_error *err)
{
    if (!isfinite(value) || value <= 0)
        return ff_fail(err, "%s must be a positive number, got %g", what, value);
    /* Beyond these, a float coordinate (or a product of two in a normal)
    ** overflows to infinity or underflows to 0. */
    if (value < FF_SHAPE_MIN_SIZE || value > FF_SHAPE_MAX_SIZE)
        return ff_fail(err, "%s must be from %g to %g, got %g", what, FF_SHAPE_MIN_SIZE,
                       FF_SHAPE_MAX_SIZE, value);
    return 0;
}

int ff__shape_check_divisions(const char *what, int value, int min, ff_error *err)
{
    if (value < min || value > FF_SHAPE_MAX_DIVISIONS)
        return ff_fail(err, "%s must be a whole number from %d to %d, got %d",
                       what, min, FF_SHAPE_MAX_DIVISIONS, value);
    return 0;
}
