/*
** plane.c: a square in the xz plane, centred at the origin, facing +y.
**
** u runs along +x and v along -z, so dP/du x dP/dv = x * -z = +y, and the
** texture reads upright seen from above with -z at the top. The whole
** texture covers the plane once.
*/
#include "ff_shapes.h"
#include "grid.h"

typedef struct { double length; } plane_args;

static void plane_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const plane_args *a = ctx;
    double h = a->length / 2;
    o->pos[0] = -h + u * a->length;
    o->pos[1] = 0;
    o->pos[2] = h - v * a->length;
    o->nrm[0] = 0; o->nrm[1] = 1; o->nrm[2] = 0;
    o->uv[0] = u;
    o->uv[1] = v;
}

int ff_shape_plane(ff_mesh *m, double length, int divisions, ff_error *err)
{
    if (ff__shape_check_size("plane length", length, err) ||
        ff__shape_check_divisions("plane divisions", divisions, 1, err))
        return -1;
    plane_args a = { length };
    /* The grid's diagonal, (u1,v0) to (u0,v1), runs from (+x,+z) to (-x,-z). */
    return ff__shape_grid(m, divisions, divisions, 0, plane_eval, &a, err);
}
