/*
** sphere.c: a sphere centred at the origin.
**
** u turns around +y starting at +z (theta = 2 pi u, towards +x), v climbs
** from the south pole to the north pole (phi = pi v - pi/2):
**     P = r (cos phi sin theta, sin phi, cos phi cos theta),  N = P / r.
** dP/du points along +x at u = 0 and dP/dv along +y, so dP/du x dP/dv = +z
** there: outwards. Both pole rows collapse to a point.
*/
#include "ff_shapes.h"
#include "grid.h"

typedef struct { double r; } sphere_args;

static void sphere_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const sphere_args *a = ctx;
    double st, ct, sp, cp;
    ff__shape_turn(u, &st, &ct);
    ff__shape_turn(v / 2 - 0.25, &sp, &cp);   /* phi = pi v - pi/2, exact at the poles */
    o->nrm[0] = cp * st;
    o->nrm[1] = sp;
    o->nrm[2] = cp * ct;
    for (int k = 0; k < 3; k++) o->pos[k] = a->r * o->nrm[k];
    o->uv[0] = u;
    o->uv[1] = v;
}

int ff_shape_sphere(ff_mesh *m, double radius, int slices, int stacks, ff_error *err)
{
    if (ff__shape_check_size("sphere radius", radius, err) ||
        ff__shape_check_divisions("sphere slices", slices, 3, err) ||
        ff__shape_check_divisions("sphere stacks", stacks, 2, err))
        return -1;
    sphere_args a = { radius };
    return ff__shape_grid(m, slices, stacks, GRID_COLLAPSE_V0 | GRID_COLLAPSE_V1, sphere_eval,
                      &a, err);
}
