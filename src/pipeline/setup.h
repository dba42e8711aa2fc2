/*
** setup.h: triangle set-up: from three clipped vertices to a
** self-contained ff_tri (setup.c; doc/pipeline.md §4, §5).
*/
#ifndef FF_PIPELINE_SETUP_H
#define FF_PIPELINE_SETUP_H

#include "stages.h"

/* Divides, maps to the window, snaps, culls, and fills `tri`. Returns 0 if
** nothing is to be drawn (zero area after snapping, culled, or outside). */
int ff__setup_triangle(const ff_raster_state *rs, const ff_clipvert *v0, const ff_clipvert *v1,
                      const ff_clipvert *v2, ff_tri *tri);

/* ff__setup_triangle in two halves. The first looks at the window positions
** only (ff__setup_vertex): it decides whether anything is drawn and fills all
** of `tri` but the colour and texture planes, which the second adds from
** the vertices' colours and texture coordinates. So the vertex stage can
** leave lighting out for the many triangles that are culled or cover no
** pixel centre (vertex_cache.c); the result is the same record. */
typedef struct ff_setup_geometry {
    float geo[7];               /* dx01, dy01, dx20, dy20, x0c, y0c, 1/area */
    float q[3];                 /* 1/w of the vertices, in drawing order */
    int order[3];               /* the drawing order (the winding of a back face swapped) */
} ff_setup_geometry;

/* A vertex as set-up's first half needs it: its framebuffer position (x,
** y down from the top row, depth), q = 1/w, and x and y snapped to 1/256
** pixel (doc/pipeline.md §4); ok = 0 when it cannot be snapped (NaN, or far outside,
** which clipping rules out). A function of the clip position alone, so the
** vertex cache keeps it too. */
typedef struct ff_window_vertex {
    float win[3];
    float q;
    int64_t X, Y;
    int ok;
} ff_window_vertex;

void ff__setup_vertex(const ff_raster_state *rs, const ff_clipvert *v, ff_window_vertex *out);
int ff__setup_coverage(const ff_raster_state *rs, const ff_window_vertex *w0,
                      const ff_window_vertex *w1, const ff_window_vertex *w2, ff_tri *tri,
                      ff_setup_geometry *g);
void ff__setup_attributes(const ff_setup_geometry *g, const ff_clipvert *v0, const ff_clipvert *v1,
                         const ff_clipvert *v2, ff_tri *tri);

/* Window-space (GL orientation) position of a clipped vertex in a
** width x height viewport: doc/pipeline.md §4. */
void ff__window_position(int width, int height, const ff_clipvert *v, float out[3]);
/* The same with y counted down from the top row (the framebuffer's rows). */
void ff__framebuffer_position(int width, int height, const ff_clipvert *v, float out[3]);

#endif
