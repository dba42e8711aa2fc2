/*
** context.h: the render context, what ff.h's ff_context is (state.c
** holds its GL state, context.c makes it, draw.c and readback.c use it).
*/
#ifndef FF_PIPELINE_CONTEXT_H
#define FF_PIPELINE_CONTEXT_H

#include "batch.h"
#include "bin.h"
#include "draw_index.h"
#include "light.h"
#include "stages.h"
#include "texture.h"
#include "vertex.h"
#include "../reference/explain.h"
#include "../reference/views.h"

typedef struct ff_matrix_stack {
    int depth;                  /* index of the current matrix */
    ff_mat4 m[FF_MATRIX_STACK_DEPTH];
} ff_matrix_stack;

struct ff_workers;

struct ff_context {
    ff_framebuffer fb;          /* owned */
    int threads;                /* besides the caller's (ff_set_threads) */
    struct ff_workers *workers; /* NULL with none */
    ff_draw_index draw_index;   /* small draw calls seen lately, as distinct vertices */
    ff_batch batch;             /* draw calls on the threads */
    ff_bins bins;
    int wide;                   /* the fragment stage's two-quad path (fragment.h) */
    int reference;              /* filled triangles by the reference pipeline (ff_set_reference) */
    ff__probe probe;            /* a pixel's history (ff_explain_pixel): probe.fn non-NULL */
    ff__explainer explainer;
    ff__views views;            /* a view of a stage (ff_set_view): views.view != FF_VIEW_NONE */
    ff_mistake mistake;         /* a classic mistake made on purpose (ff_set_mistake) */

    /* GL state (state.c). */
    float clear_color[4];
    ff_matrix_stack stack[2];   /* FF_MODELVIEW, FF_PROJECTION */
    ff_matrix_mode matrix_mode;
    int lighting, cull_face, depth_test, texture_2d, normalize;
    ff_light_state light[FF_MAX_LIGHTS];
    float light_model_ambient[4];
    ff_material_state material;
    float current_color[4];
    ff_polygon_mode polygon_mode;
    ff_texture **textures;      /* id i is textures[i - 1] */
    unsigned texture_count, texture_cap;
    unsigned bound_texture;     /* 0: none */
    ff_tex_env tex_env;
};

/* GL's initial state (state.c). */
void ff__state_defaults(ff_context *ctx);
/* Everything a draw call made now needs, from the context's state
** (state.c): the only place the pipeline reads it. */
void ff__state_snapshot(const ff_context *ctx, ff_vertex_state *vs);

#endif
