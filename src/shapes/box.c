/*
** box.c: an axis-aligned box centred at the origin, each face a grid.
**
** A face is the plane of plane.c turned to face outwards: origin corner c,
** edge vectors U and V with U x V along the outward normal, so each face's
** texture reads upright seen from outside (V is +y on the four sides).
*/
#include "ff_shapes.h"
#include "grid.h"

typedef struct {
    double corner[3], U[3], V[3], n[3];
} box_face;

static void face_eval(const void *ctx, double u, double v, shape_vertex *o)
{
    const box_face *f = ctx;
    for (int k = 0; k < 3; k++) {
        o->pos[k] = f->corner[k] + u * f->U[k] + v * f->V[k];
        o->nrm[k] = f->n[k];
    }
    o->uv[0] = u;
    o->uv[1] = v;
}

int ff_shape_box(ff_mesh *m, double sx, double sy, double sz, int divisions, ff_error *err)
{
    if (ff__shape_check_size("box size x", sx, err) || ff__shape_check_size("box size y", sy, err) ||
        ff__shape_check_size("box size z", sz, err) ||
        ff__shape_check_divisions("box divisions", divisions, 1, err))
        return -1;
    double x = sx / 2, y = sy / 2, z = sz / 2;
    const box_face faces[6] = {
        /* corner          U              V              outward normal */
        { { -x, -y,  z }, {  sx, 0, 0 }, { 0, sy, 0 }, {  0,  0,  1 } },   /* front  +z */
        { {  x, -y, -z }, { -sx, 0, 0 }, { 0, sy, 0 }, {  0,  0, -1 } },   /* back   -z */
        { {  x, -y,  z }, { 0, 0, -sz }, { 0, sy, 0 }, {  1,  0,  0 } },   /* right  +x */
        { { -x, -y, -z }, { 0, 0,  sz }, { 0, sy, 0 }, { -1,  0,  0 } },   /* left   -x */
        { { -x,  y,  z }, {  sx, 0, 0 }, { 0, 0, -sz }, {  0,  1,  0 } },  /* top    +y */
        { { -x, -y, -z }, {  sx, 0, 0 }, { 0, 0,  sz }, {  0, -1,  0 } },  /* bottom -y */
    };
    size_t start = m->count;
    if (ff_mesh_reserve(m, 6 * ff__shape_grid_count(divisions, divisions, 0), err) != 0)
        return -1;
    for (int i = 0; i < 6; i++)
        if (ff__shape_grid(m, divisions, divisions, 0, face_eval, &faces[i], err)) {
            m->count = start;
            return -1;
        }
    return 0;
}
