/*
** ff.h: the drawing interface, a small fixed-function OpenGL 1.x.
**
** A render context owns a framebuffer (8-bit RGBA colour, 24-bit depth),
** the modelview and projection matrix stacks, 8 lights, the material, the
** current colour, texture objects and a few switches. Calls mean what the
** GL calls of the same name mean (OpenGL 2.1, compatibility features), for
** the subset that doc/scene-contract.md fixes; the maths of every stage is
** in doc/pipeline.md, cited as "doc/pipeline.md §n" in the sources.
**
** The pipeline, one file per stage under src/pipeline/:
**   vertex.c   transform to eye and clip space, per-vertex lighting (light.c)
**   clip.c     homogeneous clipping against the six view-volume planes
**   setup.c    divide, viewport, 1/256-pixel snapping, edge functions, planes
**   bin.c      set-up triangles sorted into 64x64 tiles, in submission order
**   raster.c   the pixels a set-up triangle covers in a rectangle, as 8x8
**              blocks of 2x2 quads
**   fragment.c depth test, interpolation, texturing (texture.c), 8-bit colour
**   line.c     line segments (axes, wireframe)
**
** There is no global state: everything lives in the context, and two
** contexts never share anything. Drawing is deferred: triangles wait in
** tiles until a few thousand have gathered, or ff_read_rgb, ff_clear or a
** line needs the pixels, and are then rasterised on the context's threads
** (ff_set_threads), behind the caller when it has any; a clear waits too:
** a tile is cleared when it is next drawn in, or read back as the clear
** colour if it never is. The same bytes come
** out for any thread count. Calls that can fail return -1 and fill an
** ff_error; the others cannot fail (bad enum values are ignored, as GL
** ignores a call that raises GL_INVALID_ENUM).
*/
#ifndef FF_H
#define FF_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "ff_error.h"
#include "ff_math.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The one version number of the library and its programs (NEWS). */
#define FF_VERSION_MAJOR 0
#define FF_VERSION_MINOR 2
#define FF_VERSION_PATCH 0
#define FF_VERSION_STRING "0.2.0"
/* The version of the library linked, "MAJOR.MINOR.PATCH". */
const char *ff_version(void);

typedef struct ff_context ff_context;

#define FF_MAX_LIGHTS 8
#define FF_MAX_SIZE 16384        /* largest framebuffer side, in pixels */
#define FF_MAX_TEXTURE_SIZE 16384
#define FF_MATRIX_STACK_DEPTH 256
#define FF_MAX_PIXELS (64 * 1024 * 1024)   /* largest framebuffer, in pixels */

typedef enum { FF_MODELVIEW, FF_PROJECTION } ff_matrix_mode;

typedef enum {
    FF_LIGHTING, FF_CULL_FACE, FF_DEPTH_TEST, FF_TEXTURE_2D, FF_NORMALIZE,
    FF_LIGHT0 /* FF_LIGHT0 + i for light i */
} ff_cap;

typedef enum {
    FF_AMBIENT, FF_DIFFUSE, FF_SPECULAR, FF_EMISSION, FF_SHININESS,   /* material */
    FF_POSITION, FF_SPOT_DIRECTION, FF_SPOT_EXPONENT, FF_SPOT_CUTOFF,  /* light */
    FF_CONSTANT_ATTENUATION, FF_LINEAR_ATTENUATION, FF_QUADRATIC_ATTENUATION
} ff_param;

typedef enum {
    FF_NEAREST, FF_LINEAR,
    FF_NEAREST_MIPMAP_NEAREST, FF_LINEAR_MIPMAP_NEAREST,
    FF_NEAREST_MIPMAP_LINEAR, FF_LINEAR_MIPMAP_LINEAR
} ff_filter;

typedef enum { FF_REPEAT, FF_CLAMP_TO_EDGE } ff_wrap;
typedef enum { FF_MODULATE, FF_REPLACE } ff_tex_env;
typedef enum { FF_FILL, FF_LINE } ff_polygon_mode;

/* Views of the stages (ff_set_view): what a pixel shows instead of its
** colour. */
typedef enum {
    FF_VIEW_NONE,
    FF_VIEW_DEPTH,              /* eye distance, linear: white nearest to black farthest */
    FF_VIEW_NORMALS,            /* the eye-space normal, (n + 1) / 2 as RGB */
    FF_VIEW_UV,                 /* the texture coordinates' fractions as red and green */
    FF_VIEW_MIP,                /* the mipmap level sampled, a colour a level */
    FF_VIEW_OVERDRAW,           /* fragments a pixel, depth test passed or not */
    FF_VIEW_TRIANGLES,          /* each triangle a colour of its own */
    FF_VIEW_AMBIENT,            /* one term of the lighting equation alone */
    FF_VIEW_DIFFUSE,
    FF_VIEW_SPECULAR,
    FF_VIEW_EMISSION,
    FF_VIEW_TILES,              /* the fast pipeline's screen tiles, coloured by the thread that drew each */
} ff_view;

/* ---- context and framebuffer ------------------------------------------ */

/* A context with a width x height framebuffer, in the GL default state plus
** glViewport(0, 0, width, height). */
int ff_context_create(ff_context **ctx, int width, int height, ff_error *err);
void ff_context_destroy(ff_context *ctx);
int ff_context_width(const ff_context *ctx);
int ff_context_height(const ff_context *ctx);

/* How many threads draw besides the caller's (default 0: everything on the
** caller's). With N >= 1, a flush is drawn on those N in the background,
** while the caller goes on with the vertex stage and binning (llvmpipe's
** model: its LP_NUM_THREADS counts the same threads); the caller also
** takes part when it would otherwise wait. No more of them and the caller
** are at work at once than the machine has processors online: a larger pool
** takes turns. Output bytes do not depend on it. */
void ff_set_threads(ff_context *ctx, int threads);

/* Draws filled triangles from now on with the reference pipeline (on != 0,
** src/reference/reference.c: one triangle and one pixel at a time, plain
** scalar C, on the calling thread) or the fast one (0, the default). The
** two give the same bytes; the reference one is for reading and for
** checking the other. */
void ff_set_reference(ff_context *ctx, int on);

/* A pixel's history: from now on filled triangles are drawn by the
** reference pipeline, and every fragment it makes at pixel (x, y) (columns
** from the left, rows from the top) is described on out as it is made:
** the triangle, its vertices in each space, the barycentric weights, the
** depth test, the colour, the texture lookup, what is written. out NULL:
** no more. */
void ff_explain_pixel(ff_context *ctx, int x, int y, FILE *out);
/* Names what the draw calls that follow draw (a model's file), for a
** pixel's history. */
void ff_label(ff_context *ctx, const char *what);

/* Classic mistakes (ff_set_mistake), each as an engine that makes it would
** draw: so that a frame that looks wrong can be recognised. */
typedef enum {
    FF_MISTAKE_NONE,
    FF_MISTAKE_AFFINE,                      /* attributes interpolated linearly in the window */
    FF_MISTAKE_NORMALS_NO_INVERSE_TRANSPOSE,/* normals by the modelview, not its inverse transpose */
    FF_MISTAKE_NORMALS_NOT_RENORMALISED,    /* no renormalisation after the modelview */
    FF_MISTAKE_WRONG_WINDING,               /* front faces culled (triangles wound clockwise) */
    FF_MISTAKE_NO_DEPTH_TEST,               /* the last triangle drawn wins */
    FF_MISTAKE_TEXTURE_NOT_FLIPPED,         /* image rows not flipped on loading */
    FF_MISTAKE_NO_MIPMAPS,                  /* minified textures sampled from level 0 */
} ff_mistake;

/* Draws filled triangles from now on with the reference pipeline making
** that mistake (FF_MISTAKE_NONE: none). */
void ff_set_mistake(ff_context *ctx, ff_mistake mistake);
/* The mistakes' names ("affine-texturing", ...); ff_mistake_of returns
** FF_MISTAKE_NONE for an unknown name. */
const char *ff_mistake_name(ff_mistake mistake);
ff_mistake ff_mistake_of(const char *name);

/* Shows one stage instead of the colour (FF_VIEW_NONE: the colour again):
** filled triangles from now on are drawn by the reference pipeline, and
** ff_read_rgb gives the view. -1 when out of memory. */
int ff_set_view(ff_context *ctx, ff_view view, ff_error *err);
/* The names of the views, for a command line: "depth", "normals", ...;
** ff_view_of returns FF_VIEW_NONE for an unknown name. */
const char *ff_view_name(ff_view view);
ff_view ff_view_of(const char *name);
/* After ff_read_rgb: what the view's colours mean, one line (its legend). */
void ff_view_legend(const ff_context *ctx, char *buf, size_t size);

void ff_clear_color(ff_context *ctx, float r, float g, float b, float a);
/* Clears colour and depth (to 1.0). */
void ff_clear(ff_context *ctx);

/* Copies the colour buffer out as 8-bit RGB, rows top to bottom (the first
** row is the top of the picture, as in an image file). */
void ff_read_rgb(ff_context *ctx, uint8_t *rgb);

/* ---- matrices (post-multiplying, as GL) -------------------------------- */

void ff_matrix_mode_set(ff_context *ctx, ff_matrix_mode mode);
void ff_load_identity(ff_context *ctx);
int ff_push_matrix(ff_context *ctx, ff_error *err);   /* fails when the stack is full */
int ff_pop_matrix(ff_context *ctx, ff_error *err);    /* fails when it is empty */
void ff_mult_matrix(ff_context *ctx, const float m[16]);
void ff_translate(ff_context *ctx, float x, float y, float z);
void ff_rotate(ff_context *ctx, float degrees, float x, float y, float z);
void ff_scale(ff_context *ctx, float x, float y, float z);
void ff_perspective(ff_context *ctx, double fovy, double aspect, double znear, double zfar);
void ff_look_at(ff_context *ctx, double ex, double ey, double ez, double cx, double cy,
                double cz, double ux, double uy, double uz);
/* The current matrix of a stack (for tests and the scene walk). */
const ff_mat4 *ff_get_matrix(const ff_context *ctx, ff_matrix_mode mode);

/* ---- state ------------------------------------------------------------- */

void ff_enable(ff_context *ctx, ff_cap cap, int on);
/* glLightfv: POSITION and SPOT_DIRECTION are taken through the modelview
** matrix current at the time of the call. */
void ff_light(ff_context *ctx, int light, ff_param pname, const float *values);
void ff_light_model_ambient(ff_context *ctx, const float rgba[4]);
/* glMaterialfv on GL_FRONT_AND_BACK. */
void ff_material(ff_context *ctx, ff_param pname, const float *values);
void ff_color(ff_context *ctx, float r, float g, float b, float a);
void ff_polygon_mode_set(ff_context *ctx, ff_polygon_mode mode);

/* ---- textures ---------------------------------------------------------- */

/* Makes a texture from 8-bit RGBA texels, rows bottom (t = 0) to top, as
** glTexImage2D takes them, and its full mipmap chain as Mesa's
** glGenerateMipmap makes it. Any size from 1 x 1 up. Returns its id (> 0) in
** *id. Defaults: REPEAT, LINEAR_MIPMAP_LINEAR, LINEAR (the contract's). */
int ff_texture_create(ff_context *ctx, int width, int height, const uint8_t *rgba,
                      unsigned *id, ff_error *err);
/* 0 unbinds. */
void ff_bind_texture(ff_context *ctx, unsigned id);
void ff_tex_wrap(ff_context *ctx, ff_wrap s, ff_wrap t);
void ff_tex_filter(ff_context *ctx, ff_filter min, ff_filter mag);
void ff_tex_env_mode(ff_context *ctx, ff_tex_env mode);

/* ---- drawing ----------------------------------------------------------- */

/* GL_TRIANGLES: count vertices (a multiple of 3; a remainder is ignored),
** positions xyz, and optionally normals xyz and texture coordinates st
** (NULL: the current normal (0,0,1) and texture coordinate (0,0)). */
void ff_draw_triangles(ff_context *ctx, size_t count, const float *pos, const float *nrm,
                       const float *uv);
/* GL_LINES (pairs) or GL_LINE_LOOP, width 1. Lines pass through the same
** vertex stage as triangles (lit if lighting is on, with the current normal). */
void ff_draw_lines(ff_context *ctx, size_t count, const float *pos, int loop);

#ifdef __cplusplus
}
#endif

#endif
