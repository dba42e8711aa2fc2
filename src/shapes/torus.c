/*
** torus.c: a torus lying in the xz plane, centred at the origin.
**
** theta = 2 pi u turns around +y (from +z towards +x), phi = 2 pi v turns
** around the tube, starting at its outer equator and going up:
**     P = ((R + r cos phi) sin theta, r sin phi, (R + r cos phi) cos theta)
**     N = (cos phi sin theta, sin phi, cos phi cos theta).
** At u = v = 0, dP/du is +x and dP/dv is +y: the cross product +z is outwards.
** A tube radius of R or more makes a self-intersecting (spindle) torus; it is
** allowed, as the assignment's scenes use flat ones such as "torus 4 3 100 2".
*/
#include "ff_shapes.h"
#include "grid.h"

typedef struct { double R, r; } torus_args;

static void torus_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const torus_args *a = ctx;
    double st, ct, sp, cp;
    ff__shape_turn(u, &st, &ct);
    ff__shape_turn(v, &sp, &cp);
    double rad = a->R + a->r * cp;
    o->pos[0] = rad * st;
    o->pos[1] = a->r * sp;
    o->pos[2] = rad * ct;
    o->nrm[0] = cp * st;
    o->nrm[1] = sp;
    o->nrm[2] = cp * ct;
    o->uv[0] = u;
    o->uv[1] = v;
}

int ff_shape_torus(ff_mesh *m, double radius, double tube, int slices, int stacks,
                   ff_error *err)
{
    if (ff__shape_check_size("torus radius", radius, err) ||
        ff__shape_check_size("torus tube radius", tube, err) ||
        ff__shape_check_divisions("torus slices", slices, 3, err) ||
        ff__shape_check_divisions("torus stacks", stacks, 2, err))
        return -1;
    torus_args a = { radius, tube };
    return ff__shape_grid(m, slices, stacks, 0, torus_eval, &a, err);
}
