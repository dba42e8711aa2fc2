/*
** mesa_gl.c: the ff_gl table of real OpenGL, on whichever Mesa context is
** current (mesa_backend.h): every entry is the GL 1.x call of the same
** meaning. The context comes from OSMesa (osmesa_backend.c) or EGL
** (egl_backend.c), chosen when the tests are built.
*/
#include "mesa_gl.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static GLenum cap_of(ff_cap cap)
{
    switch (cap) {
    case FF_LIGHTING: return GL_LIGHTING;
    case FF_CULL_FACE: return GL_CULL_FACE;
    case FF_DEPTH_TEST: return GL_DEPTH_TEST;
    case FF_TEXTURE_2D: return GL_TEXTURE_2D;
    case FF_NORMALIZE: return GL_NORMALIZE;
    default: return GL_LIGHT0 + (GLenum)(cap - FF_LIGHT0);
    }
}

static GLenum param_of(ff_param p)
{
    switch (p) {
    case FF_AMBIENT: return GL_AMBIENT;
    case FF_DIFFUSE: return GL_DIFFUSE;
    case FF_SPECULAR: return GL_SPECULAR;
    case FF_EMISSION: return GL_EMISSION;
    case FF_SHININESS: return GL_SHININESS;
    case FF_POSITION: return GL_POSITION;
    case FF_SPOT_DIRECTION: return GL_SPOT_DIRECTION;
    case FF_SPOT_EXPONENT: return GL_SPOT_EXPONENT;
    case FF_SPOT_CUTOFF: return GL_SPOT_CUTOFF;
    case FF_CONSTANT_ATTENUATION: return GL_CONSTANT_ATTENUATION;
    case FF_LINEAR_ATTENUATION: return GL_LINEAR_ATTENUATION;
    default: return GL_QUADRATIC_ATTENUATION;
    }
}

static GLint filter_of(ff_filter f)
{
    static const GLint map[] = { GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                 GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                 GL_LINEAR_MIPMAP_LINEAR };
    return map[f];
}

static GLint wrap_of(ff_wrap w) { return w == FF_REPEAT ? GL_REPEAT : GL_CLAMP_TO_EDGE; }

static void m_clear_color(void *s, float r, float g, float b, float a) { (void)s; glClearColor(r, g, b, a); }
static void m_clear(void *s) { (void)s; glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); }
static void m_matrix_mode(void *s, ff_matrix_mode m)
{
    (void)s;
    glMatrixMode(m == FF_PROJECTION ? GL_PROJECTION : GL_MODELVIEW);
}
static void m_load_identity(void *s) { (void)s; glLoadIdentity(); }
static void m_push_matrix(void *s) { (void)s; glPushMatrix(); }
static void m_pop_matrix(void *s) { (void)s; glPopMatrix(); }
static void m_mult_matrix(void *s, const float m[16]) { (void)s; glMultMatrixf(m); }
static void m_translate(void *s, float x, float y, float z) { (void)s; glTranslatef(x, y, z); }
static void m_rotate(void *s, float a, float x, float y, float z) { (void)s; glRotatef(a, x, y, z); }
static void m_scale(void *s, float x, float y, float z) { (void)s; glScalef(x, y, z); }
static void m_perspective(void *s, double f, double a, double n, double far)
{
    (void)s;
    gluPerspective(f, a, n, far);
}
static void m_look_at(void *s, double ex, double ey, double ez, double cx, double cy, double cz,
                      double ux, double uy, double uz)
{
    (void)s;
    gluLookAt(ex, ey, ez, cx, cy, cz, ux, uy, uz);
}
static void m_enable(void *s, ff_cap c, int on)
{
    (void)s;
    if (on) glEnable(cap_of(c)); else glDisable(cap_of(c));
}
static void m_light(void *s, int i, ff_param p, const float *v)
{
    (void)s;
    glLightfv(GL_LIGHT0 + (GLenum)i, param_of(p), v);
}
static void m_light_model_ambient(void *s, const float c[4])
{
    (void)s;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, c);
}
static void m_material(void *s, ff_param p, const float *v)
{
    (void)s;
    glMaterialfv(GL_FRONT_AND_BACK, param_of(p), v);
}
static void m_color(void *s, float r, float g, float b, float a) { (void)s; glColor4f(r, g, b, a); }
static void m_polygon_mode(void *s, ff_polygon_mode m)
{
    (void)s;
    glPolygonMode(GL_FRONT_AND_BACK, m == FF_LINE ? GL_LINE : GL_FILL);
}
static unsigned m_texture_create(void *s, int w, int h, const uint8_t *rgba)
{
    mesa_backend *b = s;
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    b->generate_mipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, (GLuint)previous);
    return id;
}
static void m_bind_texture(void *s, unsigned id) { (void)s; glBindTexture(GL_TEXTURE_2D, id); }
static void m_tex_wrap(void *s, ff_wrap ws, ff_wrap wt)
{
    (void)s;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap_of(ws));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap_of(wt));
}
static void m_tex_filter(void *s, ff_filter mn, ff_filter mg)
{
    (void)s;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter_of(mn));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter_of(mg));
}
static void m_tex_env_mode(void *s, ff_tex_env m)
{
    (void)s;
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, m == FF_REPLACE ? GL_REPLACE : GL_MODULATE);
}
static void m_draw_triangles(void *s, size_t n, const float *p, const float *nr, const float *uv)
{
    (void)s;
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, p);
    if (nr) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, nr);
    } else {
        glDisableClientState(GL_NORMAL_ARRAY);
        glNormal3f(0, 0, 1);
    }
    if (uv) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, uv);
    } else {
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoord2f(0, 0);
    }
    glDrawArrays(GL_TRIANGLES, 0, (GLsizei)(n - n % 3));
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}
static void m_draw_lines(void *s, size_t n, const float *p, int loop)
{
    (void)s;
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, p);
    glNormal3f(0, 0, 1);
    glDrawArrays(loop ? GL_LINE_LOOP : GL_LINES, 0, (GLsizei)n);
    glDisableClientState(GL_VERTEX_ARRAY);
}
static void m_read_rgb(void *s, uint8_t *rgb)
{
    mesa_backend *b = s;
    glFinish();
    b->read_rgb(b, rgb);
}

void mesa_gl_flip_rgb(const mesa_backend *b, const uint8_t *rgba, uint8_t *rgb)
{
    for (int y = 0; y < b->height; y++) {
        const uint8_t *src = rgba + 4 * (size_t)(b->height - 1 - y) * (size_t)b->width;
        uint8_t *dst = rgb + 3 * (size_t)y * (size_t)b->width;
        for (int x = 0; x < b->width; x++) {
            dst[3 * x] = src[4 * x];
            dst[3 * x + 1] = src[4 * x + 1];
            dst[3 * x + 2] = src[4 * x + 2];
        }
    }
}

void mesa_gl_fill(mesa_backend *b, ff_gl *gl)
{
    const int width = b->width, height = b->height;
    glViewport(0, 0, width, height);
    *gl = (ff_gl){
        .self = b, .name = "mesa", .width = width, .height = height,
        .clear_color = m_clear_color, .clear = m_clear, .matrix_mode = m_matrix_mode,
        .load_identity = m_load_identity, .push_matrix = m_push_matrix,
        .pop_matrix = m_pop_matrix, .mult_matrix = m_mult_matrix, .translate = m_translate,
        .rotate = m_rotate, .scale = m_scale, .perspective = m_perspective,
        .look_at = m_look_at, .enable = m_enable, .light = m_light,
        .light_model_ambient = m_light_model_ambient, .material = m_material,
        .color = m_color, .polygon_mode = m_polygon_mode,
        .texture_create = m_texture_create, .bind_texture = m_bind_texture,
        .tex_wrap = m_tex_wrap, .tex_filter = m_tex_filter, .tex_env_mode = m_tex_env_mode,
        .draw_triangles = m_draw_triangles, .draw_lines = m_draw_lines, .read_rgb = m_read_rgb,
    };
}

const char *mesa_backend_renderer(void) { return (const char *)glGetString(GL_RENDERER); }
const char *mesa_backend_version(void) { return (const char *)glGetString(GL_VERSION); }
