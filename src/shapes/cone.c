/*
** cone.c: a cone with its base disc on y = 0 and its apex at y = h.
**
** Side: theta = 2 pi u from +z towards +x, v from the base (0) to the apex (1):
**     P = ((1-v) r sin theta, v h, (1-v) r cos theta).
** The outward normal of the slanted side is (h sin theta, r, h cos theta)
** normalised, the same all along a slice; the apex row collapses to a point,
** which takes the normal of its slice's middle.
** Base: the disc seen from below, u turning the same way (which faces -y),
** v from the centre (collapsed) to the rim; its texture is the disc's
** projection onto the unit square.
*/
#include <math.h>
#include "ff_shapes.h"
#include "grid.h"

typedef struct { double r, h; } cone_args;

static void cone_side_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const cone_args *a = ctx;
    double s, c;
    ff__shape_turn(u, &s, &c);
    double rad = (1 - v) * a->r;
    o->pos[0] = rad * s;
    o->pos[1] = v * a->h;
    o->pos[2] = rad * c;
    o->nrm[0] = a->h * s;
    o->nrm[1] = a->r;
    o->nrm[2] = a->h * c;
    ff__shape_normalize(o->nrm);
    o->uv[0] = u;
    o->uv[1] = v;
}

static void cone_base_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const cone_args *a = ctx;
    double s, c;
    ff__shape_turn(u, &s, &c);
    o->pos[0] = v * a->r * s;
    o->pos[1] = 0;
    o->pos[2] = v * a->r * c;
    o->nrm[0] = 0; o->nrm[1] = -1; o->nrm[2] = 0;
    o->uv[0] = 0.5 + 0.5 * v * s;
    o->uv[1] = 0.5 + 0.5 * v * c;
}

int ff_shape_cone(ff_mesh *m, double radius, double height, int slices, int stacks,
                  ff_error *err)
{
    if (ff__shape_check_size("cone radius", radius, err) ||
        ff__shape_check_size("cone height", height, err) ||
        ff__shape_check_divisions("cone slices", slices, 3, err) ||
        ff__shape_check_divisions("cone stacks", stacks, 1, err))
        return -1;
    cone_args a = { radius, height };
    size_t start = m->count;
    if (ff_mesh_reserve(m, ff__shape_grid_count(slices, 1, GRID_COLLAPSE_V0) +
                           ff__shape_grid_count(slices, stacks, GRID_COLLAPSE_V1), err) ||
        ff__shape_grid(m, slices, 1, GRID_COLLAPSE_V0, cone_base_eval, &a, err) ||
        ff__shape_grid(m, slices, stacks, GRID_COLLAPSE_V1, cone_side_eval, &a, err)) {
        m->count = start;
        return -1;
    }
    return 0;
}
