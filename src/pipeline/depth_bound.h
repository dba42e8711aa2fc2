/*
** depth_bound.h: skipping triangles hidden in a tile (depth_bound.c).
*/
#ifndef FF_PIPELINE_DEPTH_BOUND_H
#define FF_PIPELINE_DEPTH_BOUND_H

#include "stages.h"

/* A value no pixel (x, y) with x0 <= x < x1, y0 <= y < y1 gets below as its
** stored depth (24 bits) from the depth plane z. With GL_LESS, a triangle
** whose bound is at or above every stored depth there draws nothing. */
uint32_t ff__depth_lower_bound(const ff_plane *z, int x0, int y0, int x1, int y1);
/* The largest stored depth in the rectangle r of a buffer `width` wide. */
uint32_t ff__depth_max(const uint32_t *depth, int width, const ff_rect *r);

#endif
