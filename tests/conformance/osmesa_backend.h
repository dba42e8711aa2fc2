/*
** osmesa_backend.h: an ff_gl that draws with real OpenGL on Mesa, offscreen
** through OSMesa. Used by the conformance program and the benchmark only.
**
** Mesa picks its driver from GALLIUM_DRIVER when the first context is made:
** llvmpipe (the default, the pixel reference) or softpipe.
*/
#ifndef FF_OSMESA_BACKEND_H
#define FF_OSMESA_BACKEND_H

#include "ff_gl.h"

typedef struct osmesa_backend osmesa_backend;

/* Makes a width x height RGBA context with a 24-bit depth buffer, current on
** this thread, and fills gl. Returns NULL (with a message on stderr) on
** failure. */
osmesa_backend *osmesa_backend_create(int width, int height, ff_gl *gl);
void osmesa_backend_destroy(osmesa_backend *b);
/* Makes b's context current again (one OSMesa context is current at a time). */
void osmesa_backend_make_current(osmesa_backend *b);
/* glGetString(GL_RENDERER) and glGetString(GL_VERSION). */
const char *osmesa_backend_renderer(void);
const char *osmesa_backend_version(void);

#endif
