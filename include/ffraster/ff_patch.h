/*
** ff_patch.h: bicubic Bezier patch files (the Utah teapot format).
**
** The format, as the assignment's statement gives it:
**     P                          number of patches
**     i0, i1, ..., i15           P lines: 16 control-point indices, row by row
**     C                          number of control points
**     x, y, z                    C lines
** Indices count from 0. Commas separate numbers; spaces around them are free.
*/
#ifndef FF_PATCH_H
#define FF_PATCH_H

#include <stddef.h>
#include "ff_error.h"
#include "ff_mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ff_patch_set {
    size_t patch_count;
    unsigned *indices;      /* 16 * patch_count, each < point_count */
    size_t point_count;
    float *points;          /* 3 * point_count */
} ff_patch_set;

/* Limits checked before allocating (a hostile header cannot force a large
** allocation: counts must also fit in the bytes that follow). */
#define FF_PATCH_MAX_PATCHES 1000000u
#define FF_PATCH_MAX_POINTS 16000000u
#define FF_PATCH_MAX_TESSELLATION 1024

int ff_patch_read_file(ff_patch_set *ps, const char *path, ff_error *err);
int ff_patch_read_buffer(ff_patch_set *ps, const char *data, size_t size, const char *name,
                         ff_error *err);
void ff_patch_free(ff_patch_set *ps);

/* Tessellates every patch into a t x t grid of cells, 6 t^2 vertices each.
** Texture coordinates are the patch's own (u, v); the normal is the
** normalised cross product of the partial derivatives, oriented so that the
** teapot's normals point outwards (see patch.c for the degenerate case). */
int ff_patch_tessellate(const ff_patch_set *ps, int t, ff_mesh *m, ff_error *err);

#ifdef __cplusplus
}
#endif

#endif
