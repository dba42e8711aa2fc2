/*
** ff_shapes.h: the generator's primitives, as triangle lists.
**
** Every shape is made counter-clockwise seen from outside (front = outside),
** with unit normals (analytic where the surface has them) and texture
** coordinates in [0,1] that wrap once around the shape; the seam column is
** duplicated so that u runs from 0 to 1 without a jump. Vertex counts:
**
**   plane  L d          6 d^2            xz plane, facing +y, centred
**   box    X Y Z d      36 d^2           axis-aligned, centred, each face d x d
**   sphere r sl st      6 sl (st - 1)    centred; st >= 2
**   cone   r h sl st    6 sl st          base disc on y = 0, apex at y = h
**   cylinder r h sl st  6 sl (st + 1)    base on y = 0, top at y = h
**   torus  R r sl st    6 sl st          in the xz plane; sl around y, st around the tube
**   ring   ri ro sl     12 sl            annulus in the xz plane, both sides
**
** Grid cells are split along one diagonal, the one the assignment's engine
** used (its tests show it): on a plane, from the (-x,-z) corner to the
** (+x,+z) corner (src/shapes/grid.h).
**
** Each function appends to `m`, which must have been initialised with
** attributes, and fails (leaving `m` unchanged) on a size out of range or
** too few or too many divisions, with a message naming the argument.
*/
#ifndef FF_SHAPES_H
#define FF_SHAPES_H

#include "ff_mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

int ff_shape_plane(ff_mesh *m, double length, int divisions, ff_error *err);
int ff_shape_box(ff_mesh *m, double sx, double sy, double sz, int divisions, ff_error *err);
int ff_shape_sphere(ff_mesh *m, double radius, int slices, int stacks, ff_error *err);
int ff_shape_cone(ff_mesh *m, double radius, double height, int slices, int stacks,
                  ff_error *err);
int ff_shape_cylinder(ff_mesh *m, double radius, double height, int slices, int stacks,
                      ff_error *err);
int ff_shape_torus(ff_mesh *m, double radius, double tube, int slices, int stacks,
                   ff_error *err);
int ff_shape_ring(ff_mesh *m, double inner, double outer, int slices, ff_error *err);

/* The most divisions of one kind any shape accepts: keeps counts in range. */
#define FF_SHAPE_MAX_DIVISIONS 4096
/* Sizes (radii, lengths, heights) from FF_SHAPE_MIN_SIZE to FF_SHAPE_MAX_SIZE:
** their coordinates, and the products of two of them, stay normal floats. */
#define FF_SHAPE_MIN_SIZE 1e-15
#define FF_SHAPE_MAX_SIZE 1e15

#ifdef __cplusplus
}
#endif

#endif
