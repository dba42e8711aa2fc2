/*
** grid.h: the one routine every shape is built with (internal).
**
** A shape is a surface P(u,v) over the unit square, sampled on an nu x nv grid
** of cells. `eval` gives position, normal and texture coordinate at (u,v).
** Each cell becomes two triangles. Their corners are listed counter-clockwise
** in (u,v), so they face outwards exactly when dP/du x dP/dv points outwards:
** each shape chooses its parametrisation to make that so.
**
** Every cell is split along its diagonal from (u1,v0) to (u0,v1). That is how
** the assignment's own engine split them: it shows in the wireframes of its
** tests (1_3 and 1_5 sphere, 3_2 teapot) and in the lighting of 4_4's plane,
** and with per-vertex lighting the split shows in every lit frame.
**
** A row of the grid may collapse to a single point (a sphere's pole, a cone's
** apex, the centre of a disc). Its cells then give one triangle instead of
** two degenerate-plus-one, and the point is evaluated at the middle of the
** cell in u, so that a pole's texture coordinate sits between its neighbours.
*/
#ifndef FF_SHAPES_GRID_H
#define FF_SHAPES_GRID_H

#include "ff_mesh.h"

typedef struct shape_vertex {
    double pos[3];
    double nrm[3];
    double uv[2];
} shape_vertex;

typedef void (*shape_eval_fn)(const void *ctx, double u, double v, shape_vertex *out);

enum {
    GRID_COLLAPSE_V0 = 1,    /* the row v = 0 is one point */
    GRID_COLLAPSE_V1 = 2     /* the row v = 1 is one point */
};

/* How many vertices ff__shape_grid appends for these arguments. */
size_t ff__shape_grid_count(int nu, int nv, int flags);

/* Appends the grid's triangles to m (reserving first). */
int ff__shape_grid(ff_mesh *m, int nu, int nv, int flags, shape_eval_fn eval,
               const void *ctx, ff_error *err);

/* sin and cos of 2*pi*turns, exact at multiples of a quarter turn, so that a
** seam (turns = 1) lands on exactly the same point as turns = 0 and four
** slices sit exactly on the axes. */
void ff__shape_turn(double turns, double *s, double *c);

/* Normalises v in place (left as is if it has zero length). */
void ff__shape_normalize(double v[3]);

/* Checks a size argument (> 0 and finite) and a division count. */
int ff__shape_check_size(const char *what, double value, ff_error *err);
int ff__shape_check_divisions(const char *what, int value, int min, ff_error *err);

#endif
