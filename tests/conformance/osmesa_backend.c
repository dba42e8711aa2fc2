/*
** osmesa_backend.c: a Mesa context through OSMesa, drawing into a buffer
** of ours (mesa_backend.h). Mesa 25.1 removed OSMesa: egl_backend.c is the
** other way.
*/
#include "mesa_gl.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct osmesa_impl {
    OSMesaContext ctx;
    uint8_t *buffer;                    /* RGBA, rows bottom to top */
} osmesa_impl;

/* The pixels are in our buffer already: converted and flipped, no copy
** through GL. */
static void osmesa_read_rgb(mesa_backend *b, uint8_t *rgb)
{
    const osmesa_impl *o = b->impl;
    mesa_gl_flip_rgb(b, o->buffer, rgb);
}

mesa_backend *mesa_backend_create(int width, int height, ff_gl *gl)
{
    mesa_backend *b = calloc(1, sizeof *b);
    osmesa_impl *o = calloc(1, sizeof *o);
    if (!b || !o) {
        free(b);
        free(o);
        return NULL;
    }
    b->width = width;
    b->height = height;
    b->impl = o;
    b->read_rgb = osmesa_read_rgb;
    o->buffer = malloc((size_t)width * (size_t)height * 4);
    o->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!o->buffer || !o->ctx) {
        fprintf(stderr, "osmesa: cannot create a context\n");
        mesa_backend_destroy(b);
        return NULL;
    }
    mesa_backend_make_current(b);
    b->generate_mipmap = (void (*)(GLenum))OSMesaGetProcAddress("glGenerateMipmap");
    if (!b->generate_mipmap) {
        fprintf(stderr, "osmesa: no glGenerateMipmap\n");
        mesa_backend_destroy(b);
        return NULL;
    }
    mesa_gl_fill(b, gl);
    return b;
}

void mesa_backend_make_current(mesa_backend *b)
{
    osmesa_impl *o = b->impl;
    OSMesaMakeCurrent(o->ctx, o->buffer, GL_UNSIGNED_BYTE, b->width, b->height);
}

void mesa_backend_destroy(mesa_backend *b)
{
    if (!b) return;
    osmesa_impl *o = b->impl;
    if (o->ctx) OSMesaDestroyContext(o->ctx);
    free(o->buffer);
    free(o);
    free(b);
}

const char *mesa_backend_kind(void) { return "OSMesa"; }
