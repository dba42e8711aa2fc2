/*
** vertex.h: the vertex stage: object space to clip space, normals to eye
** space, the vertex's colour and texture coordinates (vertex.c; doc/pipeline.md §1, §2).
*/
#ifndef FF_PIPELINE_VERTEX_H
#define FF_PIPELINE_VERTEX_H

#include "ff_math.h"
#include "light.h"
#include "stages.h"

/* Everything the vertex stage and set-up need for one draw call, computed
** once (state.c, ff__state_snapshot): nothing refers back to the context, so
** a draw call can be processed later, on any thread. */
typedef struct ff_vertex_state {
    ff_raster_state raster;
    ff_mat4 modelview, mvp;     /* mvp = projection * modelview, in float */
    float normal_matrix[9];
    int lighting, normalize;
    float current_color[4];
    ff_lighting lit;            /* when lighting */
} ff_vertex_state;

/* The matrices of vs from the two current ones: modelview, and the product
** projection * modelview (in float, as Mesa forms it); with lighting, the
** normal matrix too. */
void ff__vertex_prepare(ff_vertex_state *vs, const ff_mat4 *modelview, const ff_mat4 *projection);

void ff__vertex_run(const ff_vertex_state *vs, const float pos[3], const float *nrm,
                   const float *uv, ff_clipvert *out);
/* ff__vertex_run in two parts: the clip position, and the rest of the
** ff_clipvert (colour, lit or not, and texture coordinates). */
void ff__vertex_position(const ff_vertex_state *vs, const float pos[3], float clip[4]);
void ff__vertex_shade(const ff_vertex_state *vs, const float pos[3], const float *nrm,
                     const float *uv, ff_clipvert *out);

#endif
