/*
** ring.c: a flat annulus in the xz plane, seen from both sides (planet rings).
**
** Back-face culling is on, so "both sides" means two layers of triangles:
** the top one faces +y (u turning clockwise seen from above) and the bottom
** one -y. Texture: u around the ring, v from the inner (0) to the outer edge
** (1), so a ring texture is a radial strip.
*/
#include "ff_shapes.h"
#include "grid.h"

typedef struct { double inner, outer, ny; } ring_args;

static void ring_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const ring_args *a = ctx;
    double s, c;
    ff__shape_turn(a->ny > 0 ? -u : u, &s, &c);
    double rad = a->inner + v * (a->outer - a->inner);
    o->pos[0] = rad * s;
    o->pos[1] = 0;
    o->pos[2] = rad * c;
    o->nrm[0] = 0; o->nrm[1] = a->ny; o->nrm[2] = 0;
    o->uv[0] = u;
    o->uv[1] = v;
}

int ff_shape_ring(ff_mesh *m, double inner, double outer, int slices, ff_error *err)
{
    if (ff__shape_check_size("ring inner radius", inner, err) ||
        ff__shape_check_size("ring outer radius", outer, err) ||
        ff__shape_check_divisions("ring slices", slices, 3, err))
        return -1;
    if (outer <= inner)
        return ff_fail(err, "ring outer radius (%g) must be larger than the inner radius (%g)",
                       outer, inner);
    ring_args top = { inner, outer, 1 }, bottom = { inner, outer, -1 };
    size_t start = m->count;
    if (ff_mesh_reserve(m, 2 * ff__shape_grid_count(slices, 1, 0), err) ||
        ff__shape_grid(m, slices, 1, 0, ring_eval, &top, err) ||
        ff__shape_grid(m, slices, 1, 0, ring_eval, &bottom, err)) {
        m->count = start;
        return -1;
    }
    return 0;
}
