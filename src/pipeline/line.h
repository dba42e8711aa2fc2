/*
** line.h: width-1 line segments, drawn straight into the framebuffer
** (line.c): the wireframe and axes overlays.
*/
#ifndef FF_PIPELINE_LINE_H
#define FF_PIPELINE_LINE_H

#include "stages.h"

/* Draws the clipped segment a-b into fb, depth-tested (GL_LESS) when
** depth_test is set. The framebuffer must hold every pixel's colour and
** depth (ff__bins_settle). */
void ff__line_draw(const ff_framebuffer *fb, int depth_test, const ff_clipvert *a,
                  const ff_clipvert *b);

#endif
