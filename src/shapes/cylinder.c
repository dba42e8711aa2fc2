/*
** cylinder.c: a cylinder with its base on y = 0 and its top at y = h.
**
** Side: theta = 2 pi u from +z towards +x, v up: P = (r sin theta, v h,
** r cos theta), N = (sin theta, 0, cos theta). Bottom disc: u turning the same
** way faces -y; top disc: u turning the other way faces +y. Each disc's centre
** row collapses to a point; disc textures are the disc's projection.
*/
#include "ff_shapes.h"
#include "grid.h"

typedef struct { double r, h; } cyl_args;

static void cyl_side_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const cyl_args *a = ctx;
    double s, c;
    ff__shape_turn(u, &s, &c);
    o->pos[0] = a->r * s;
    o->pos[1] = v * a->h;
    o->pos[2] = a->r * c;
    o->nrm[0] = s; o->nrm[1] = 0; o->nrm[2] = c;
    o->uv[0] = u;
    o->uv[1] = v;
}

static void disc(const cyl_args *a, double s, double c, double v, double y, double ny,
                 shape_vertex *o)
{
    o->pos[0] = v * a->r * s;
    o->pos[1] = y;
    o->pos[2] = v * a->r * c;
    o->nrm[0] = 0; o->nrm[1] = ny; o->nrm[2] = 0;
    o->uv[0] = 0.5 + 0.5 * v * s;
    o->uv[1] = 0.5 + 0.5 * v * c;
}

static void cyl_bottom_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    double s, c;
    ff__shape_turn(u, &s, &c);
    disc(ctx, s, c, v, 0, -1, o);
}

static void cyl_top_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const cyl_args *a = ctx;
    double s, c;
    ff__shape_turn(-u, &s, &c);
    disc(a, s, c, v, a->h, 1, o);
}

int ff_shape_cylinder(ff_mesh *m, double radius, double height, int slices, int stacks,
                      ff_error *err)
{
    if (ff__shape_check_size("cylinder radius", radius, err) ||
        ff__shape_check_size("cylinder height", height, err) ||
        ff__shape_check_divisions("cylinder slices", slices, 3, err) ||
        ff__shape_check_divisions("cylinder stacks", stacks, 1, err))
        return -1;
    cyl_args a = { radius, height };
    size_t start = m->count;
    size_t cap = ff__shape_grid_count(slices, 1, GRID_COLLAPSE_V0);
    if (ff_mesh_reserve(m, 2 * cap + ff__shape_grid_count(slices, stacks, 0), err) ||
        ff__shape_grid(m, slices, 1, GRID_COLLAPSE_V0, cyl_bottom_eval, &a, err) ||
        ff__shape_grid(m, slices, stacks, 0, cyl_side_eval, &a, err) ||
        ff__shape_grid(m, slices, 1, GRID_COLLAPSE_V0, cyl_top_eval, &a, err)) {
        m->count = start;
        return -1;
    }
    return 0;
}
