/*
** reference.h: the reference pipeline (reference.c): filled triangles
** drawn one at a time, pixel by pixel, in plain scalar C, giving the same
** bytes as the fast pipeline of src/pipeline/ (make test compares every
** golden frame and conformance case). `render-frame --reference` and
** ff_set_reference draw with it.
*/
#ifndef FF_REFERENCE_H
#define FF_REFERENCE_H

#include <stddef.h>
#include "../pipeline/stages.h"
#include "../pipeline/vertex.h"

/* Draws count / 3 triangles (pos, and nrm and uv when not NULL, as
** ff_draw_triangles takes them) with the state vs into fb, which must hold
** every pixel's colour and depth (no lazy clear pending). */
void ff__reference_triangles(const ff_framebuffer *fb, const ff_vertex_state *vs, size_t count,
                             const float *pos, const float *nrm, const float *uv);

#endif
