/*
** ff_gl.h: the drawing interface as a table of functions, so that the same
** calls can drive more than one renderer.
**
** The scene walk and the conformance cases issue their calls through an
** ff_gl. ff_gl_ours() makes one that forwards to an ff_context (ff.h); the
** tests' Mesa backend (tests/conformance/osmesa_backend.c) makes one that
** forwards to real OpenGL on Mesa through OSMesa. Comparing their images
** compares two renderers fed the very same calls.
*/
#ifndef FF_GL_H
#define FF_GL_H

#include "ff.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ff_gl {
    void *self;
    const char *name;
    int width, height;
    void (*clear_color)(void *self, float r, float g, float b, float a);
    void (*clear)(void *self);
    void (*matrix_mode)(void *self, ff_matrix_mode mode);
    void (*load_identity)(void *self);
    void (*push_matrix)(void *self);
    void (*pop_matrix)(void *self);
    void (*mult_matrix)(void *self, const float m[16]);
    void (*translate)(void *self, float x, float y, float z);
    void (*rotate)(void *self, float degrees, float x, float y, float z);
    void (*scale)(void *self, float x, float y, float z);
    void (*perspective)(void *self, double fovy, double aspect, double znear, double zfar);
    void (*look_at)(void *self, double ex, double ey, double ez, double cx, double cy,
                    double cz, double ux, double uy, double uz);
    void (*enable)(void *self, ff_cap cap, int on);
    void (*light)(void *self, int light, ff_param pname, const float *values);
    void (*light_model_ambient)(void *self, const float rgba[4]);
    void (*material)(void *self, ff_param pname, const float *values);
    void (*color)(void *self, float r, float g, float b, float a);
    void (*polygon_mode)(void *self, ff_polygon_mode mode);
    /* Returns the new texture's id, 0 on failure. */
    unsigned (*texture_create)(void *self, int width, int height, const uint8_t *rgba);
    void (*bind_texture)(void *self, unsigned id);
    void (*tex_wrap)(void *self, ff_wrap s, ff_wrap t);
    void (*tex_filter)(void *self, ff_filter min, ff_filter mag);
    void (*tex_env_mode)(void *self, ff_tex_env mode);
    void (*draw_triangles)(void *self, size_t count, const float *pos, const float *nrm,
                           const float *uv);
    void (*draw_lines)(void *self, size_t count, const float *pos, int loop);
    /* The frame as 8-bit RGB, rows top to bottom. */
    void (*read_rgb)(void *self, uint8_t *rgb);
    /* Names what the next draw calls draw (a model's file), for a pixel's
    ** history (ff_label); NULL when the renderer keeps no such thing. */
    void (*label)(void *self, const char *what);
} ff_gl;

/* A table that forwards to ctx. As in GL, a push onto a full stack or a pop
** from an empty one is ignored; callers that care use ff.h directly. */
void ff_gl_ours(ff_gl *gl, ff_context *ctx);

#ifdef __cplusplus
}
#endif

#endif
