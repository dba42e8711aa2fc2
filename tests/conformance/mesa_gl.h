/*
** mesa_gl.h: what the two ways of making a Mesa context (osmesa_backend.c,
** egl_backend.c) share with the GL call table (mesa_gl.c).
*/
#ifndef FF_MESA_GL_H
#define FF_MESA_GL_H

#include <GL/gl.h>
#include <stdint.h>
#include "mesa_backend.h"

struct mesa_backend {
    int width, height;
    void (*generate_mipmap)(GLenum target);
    /* The finished frame's pixels as RGB, rows top to bottom. */
    void (*read_rgb)(mesa_backend *b, uint8_t *rgb);
    void *impl;                         /* the context maker's own */
};

/* Fills gl with the table of GL calls on b (whose context is current),
** and sets the viewport to b's size. */
void mesa_gl_fill(mesa_backend *b, ff_gl *gl);

#endif
