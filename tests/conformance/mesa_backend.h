/*
** mesa_backend.h: an ff_gl that draws with real OpenGL on Mesa, offscreen.
** Used by the conformance program and the benchmark only.
**
** Two ways to make the context, chosen when the tests are built (make
** MESA=osmesa or MESA=egl; doc/conformance.md): OSMesa, which Mesa 25.1
** removed, and EGL without a window system (EGL_MESA_platform_surfaceless,
** a pbuffer), which newer distributions need. Either way Mesa picks its
** driver from GALLIUM_DRIVER when the first context is made: llvmpipe
** (the default, the pixel reference) or softpipe.
*/
#ifndef FF_MESA_BACKEND_H
#define FF_MESA_BACKEND_H

#include "ff_gl.h"

typedef struct mesa_backend mesa_backend;

/* Makes a width x height RGBA context with a 24-bit depth buffer, current on
** this thread, and fills gl. Returns NULL (with a message on stderr) on
** failure. */
mesa_backend *mesa_backend_create(int width, int height, ff_gl *gl);
void mesa_backend_destroy(mesa_backend *b);
/* Makes b's context current again (one is current at a time). */
void mesa_backend_make_current(mesa_backend *b);
/* glGetString(GL_RENDERER) and glGetString(GL_VERSION); and how the
** context was made ("OSMesa" or "EGL"). */
const char *mesa_backend_renderer(void);
const char *mesa_backend_version(void);
const char *mesa_backend_kind(void);

#endif
