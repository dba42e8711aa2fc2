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

/* RGBA rows bottom to top (as GL keeps them) to RGB rows top to bottom. */
void mesa_gl_flip_rgb(const mesa_backend *b, const uint8_t *rgba, uint8_t *rgb);

/* Fills gl with the table of GL calls on b (whose context is current),
** and sets the viewport to b's size. */
void mesa_gl_fill(mesa_backend *b, ff_gl *gl);

#endif
