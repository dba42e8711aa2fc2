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

/* Everything the reference pipeline computed for one fragment, for a
** pixel's history (explain.c). */
typedef struct ff__fragment_trace {
    size_t triangle;            /* in its draw call, from 0 */
    int piece, pieces;          /* the fan triangle of the clipped polygon, of how many */
    float object[3][3];         /* the input triangle: object space, */
    float eye[3][4];            /* eye space (MV v) */
    ff_clipvert clip[3];        /* clip space, with its lit colour and s t */
    ff_clipvert drawn[3];       /* the triangle drawn (a piece of the clipped polygon) */
    float window[3][3];         /* its window positions (x, y in framebuffer rows, z) */
    int64_t snapped[3][2];      /* X, Y in 1/256 pixel, GL rows */
    float weights[3];           /* barycentric weights at the pixel, screen space */
    float z;                    /* interpolated depth, */
    uint32_t z_value, z_stored; /* as stored, against what the buffer held */
    int depth_tested, passed;
    float q, rgb[3];            /* 1/w and the colour before texturing */
    int textured;
    float s[4], t[4];           /* at the quad's four pixels (top-left first) */
    float rho2, lambda;
    int level_a, level_b, blend, linear;
    int texel_i[2], texel_j[2]; /* the (lower-left) texel fetched on each level, wrapped */
    unsigned weight_u[2], weight_v[2];
    uint32_t texel;             /* the filtered texel (R in the low byte) */
    uint32_t written;           /* the colour stored (R in the low byte), if passed */
} ff__fragment_trace;

/* Where fragments are reported: every fragment at pixel (x, y) goes to
** fn, as the pipeline makes it. */
typedef struct ff__probe {
    int x, y;
    void (*fn)(void *user, const ff__fragment_trace *trace);
    void *user;
} ff__probe;

struct ff__views;
/* How the reference pipeline draws, besides the state: a pixel's history
** (probe), a view of a stage instead of the colour (views, views.h), a
** classic mistake made on purpose (mistake). All off: NULL, NULL, 0. */
typedef struct ff__reference_options {
    const ff__probe *probe;
    struct ff__views *views;
    ff_mistake mistake;
} ff__reference_options;

/* Draws count / 3 triangles (pos, and nrm and uv when not NULL, as
** ff_draw_triangles takes them) with the state vs into fb, which must hold
** every pixel's colour and depth (no lazy clear pending). */
void ff__reference_triangles(const ff_framebuffer *fb, const ff_vertex_state *vs, size_t count,
                             const float *pos, const float *nrm, const float *uv,
                             const ff__reference_options *options);

/* The vertex state an engine making the mistake would have (the normal
** matrix, renormalisation, the depth test). */
ff_vertex_state ff__mistake_vertex_state(ff_mistake mistake, const ff_vertex_state *vs);

#endif
