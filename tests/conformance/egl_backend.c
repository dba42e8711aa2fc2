/*
** egl_backend.c: a Mesa context through EGL with no window system
** (mesa_backend.h): the surfaceless platform (EGL_MESA_platform_surfaceless),
** a pbuffer of RGBA8 and 24-bit depth, the desktop OpenGL API (Mesa gives a
** compatibility profile, with the whole fixed-function pipeline). This is
** what a distribution whose Mesa no longer has OSMesa (25.1 and later)
** needs. Software rendering is asked for (LIBGL_ALWAYS_SOFTWARE), so the
** driver is llvmpipe or softpipe as GALLIUM_DRIVER says, as with OSMesa.
*/
#define _POSIX_C_SOURCE 200809L
#include "mesa_gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct egl_impl {
    EGLDisplay display;
    EGLSurface surface;
    EGLContext context;
    uint8_t *rgba;                      /* glReadPixels' rows, bottom to top */
} egl_impl;

/* The pbuffer's pixels through glReadPixels, flipped to rows top to bottom. */
static void egl_read_rgb(mesa_backend *b, uint8_t *rgb)
{
    const egl_impl *e = b->impl;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, b->width, b->height, GL_RGBA, GL_UNSIGNED_BYTE, e->rgba);
    mesa_gl_flip_rgb(b, e->rgba, rgb);
}

static mesa_backend *fail(mesa_backend *b, const char *what)
{
    fprintf(stderr, "egl: %s (EGL error 0x%x)\n", what, (unsigned)eglGetError());
    mesa_backend_destroy(b);
    return NULL;
}

mesa_backend *mesa_backend_create(int width, int height, ff_gl *gl)
{
    mesa_backend *b = calloc(1, sizeof *b);
    egl_impl *e = calloc(1, sizeof *e);
    if (!b || !e) {
        free(b);
        free(e);
        return NULL;
    }
    b->width = width;
    b->height = height;
    b->impl = e;
    b->read_rgb = egl_read_rgb;
    e->display = EGL_NO_DISPLAY;
    e->surface = EGL_NO_SURFACE;
    e->context = EGL_NO_CONTEXT;
    e->rgba = malloc((size_t)width * (size_t)height * 4);
    if (!e->rgba) return fail(b, "out of memory");
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    PFNEGLGETPLATFORMDISPLAYEXTPROC platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (platform_display)
        e->display = platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (e->display == EGL_NO_DISPLAY) return fail(b, "no surfaceless display");
    EGLint major, minor;
    if (!eglInitialize(e->display, &major, &minor)) return fail(b, "cannot initialise EGL");
    const EGLint want[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                            EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                            EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
    EGLConfig config;
    EGLint n = 0;
    if (!eglChooseConfig(e->display, want, &config, 1, &n) || n < 1)
        return fail(b, "no RGBA8 and 24-bit depth pbuffer configuration");
    const EGLint size[] = { EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE };
    e->surface = eglCreatePbufferSurface(e->display, config, size);
    if (e->surface == EGL_NO_SURFACE) return fail(b, "cannot create a pbuffer");
    if (!eglBindAPI(EGL_OPENGL_API)) return fail(b, "no desktop OpenGL");
    e->context = eglCreateContext(e->display, config, EGL_NO_CONTEXT, NULL);
    if (e->context == EGL_NO_CONTEXT) return fail(b, "cannot create a context");
    mesa_backend_make_current(b);
    b->generate_mipmap = (void (*)(GLenum))eglGetProcAddress("glGenerateMipmap");
    if (!b->generate_mipmap) return fail(b, "no glGenerateMipmap");
    mesa_gl_fill(b, gl);
    return b;
}

void mesa_backend_make_current(mesa_backend *b)
{
    egl_impl *e = b->impl;
    eglMakeCurrent(e->display, e->surface, e->surface, e->context);
}

void mesa_backend_destroy(mesa_backend *b)
{
    if (!b) return;
    egl_impl *e = b->impl;
    if (e->display != EGL_NO_DISPLAY) {
        eglMakeCurrent(e->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (e->context != EGL_NO_CONTEXT) eglDestroyContext(e->display, e->context);
        if (e->surface != EGL_NO_SURFACE) eglDestroySurface(e->display, e->surface);
        /* The display is not terminated: it is shared by every context of
        ** the process, and terminating it would end the others. */
    }
    free(e->rgba);
    free(e);
    free(b);
}

const char *mesa_backend_kind(void) { return "EGL"; }
