/*
** views.h: views of the stages (ff_set_view; views.c): what the reference
** pipeline writes instead of a fragment's colour, and the pass that turns
** recorded values (depth, overdraw) into colours at the read-back.
*/
#ifndef FF_REFERENCE_VIEWS_H
#define FF_REFERENCE_VIEWS_H

#include <pthread.h>
#include "ff.h"
#include "../pipeline/stages.h"
#include "../pipeline/vertex.h"

typedef struct ff__views {
    ff_view view;
    float *value;               /* per pixel: eye distance, or fragments (depth, overdraw) */
    int width, height;
    unsigned long draw_call;    /* this draw call's number, for the triangles view */
    float lo, hi;               /* after ff__views_finish: the range shown */
    pthread_t caller;           /* the tiles view: the thread that set it, shown first */
} ff__views;

/* What a view needs of one fragment. */
typedef struct ff__view_fragment {
    int fx, fy, passed;         /* passed the depth test (or none) */
    float w;                    /* eye distance: 1 / plane(q) */
    float s, t;                 /* texture coordinates (when textured) */
    int level_a, level_b, blend;    /* the mipmap levels sampled (when textured) */
    size_t triangle;
} ff__view_fragment;

/* The lighting of vs with every term but the view's one taken out (the
** lighting views), or vs as it is. */
ff_vertex_state ff__views_vertex_state(const ff__views *v, const ff_vertex_state *vs);
/* The normals view: the vertex's eye-space normal as its colour. */
void ff__views_vertex(const ff__views *v, const ff_vertex_state *vs, const float *nrm,
                      ff_clipvert *out);
/* A fragment's colour under the view (rgb in, the view's out), recording
** what the read-back pass needs. */
void ff__views_fragment(ff__views *v, const ff__view_fragment *f, float rgb[3]);
/* At the read-back: the recorded values into colours (depth, overdraw). */
void ff__views_finish(ff__views *v, uint8_t *rgb);

#endif
