/*
** clip.h: clipping triangles and segments against the view volume
** -w <= x, y, z <= w (clip.c; doc/pipeline.md §3).
*/
#ifndef FF_PIPELINE_CLIP_H
#define FF_PIPELINE_CLIP_H

#include "stages.h"

#define FF_CLIP_MAX_VERTS 9     /* a triangle cut by 6 planes */

/* Clips a triangle; returns the vertex count of the polygon left (0, or 3 to
** 9), in the triangle's winding. Returns FF_CLIP_INSIDE, with out untouched,
** when the triangle lies wholly inside and needs no clipping. */
#define FF_CLIP_INSIDE (-1)
int ff__clip_triangle(const ff_clipvert *in[3], ff_clipvert out[FF_CLIP_MAX_VERTS]);

/* A vertex's outcode: bit p set when it is outside plane p (Mesa's order),
** FF_CLIP_NAN when a distance is NaN. ff__clip_triangle_coded is
** ff__clip_triangle given the three outcodes already (the vertex cache keeps
** them with each vertex, so a shared vertex is tested once). */
#define FF_CLIP_NAN 0x40u
unsigned ff__clip_outcode(const float clip[4]);
int ff__clip_triangle_coded(const ff_clipvert *in[3], const unsigned code[3],
                           ff_clipvert out[FF_CLIP_MAX_VERTS]);

/* Clips a segment; returns 0 if nothing is left, else writes both ends. */
int ff__clip_line(const ff_clipvert *a, const ff_clipvert *b, ff_clipvert out[2]);

#endif
