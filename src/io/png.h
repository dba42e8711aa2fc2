/*
** png.h: PNG encoding fast enough for frame sequences (internal to the
** library): stb_image_write's PNG writer, given zlib as its compressor
** and one fixed row filter.
**
** stb_image_write's own deflate is slow (about 140 ms for a 1920x1080
** frame here, ten times the frame) and makes files about twice zlib's
** size; it lets a program supply its compressor, but only where the
** writer's implementation is compiled, so png.c compiles its own private
** copy of it (every function static: no clash with Debian's libstb). Its
** per-row filter search (each of five filters tried on every row) is
** replaced by the Up filter on every row: a third of the time for 4 %
** larger files on the Solar System. Level 1 (the default) is the run
** coder of deflate.h, whose bytes depend on the pixels only; levels 2 to
** 9 are zlib's, whose bytes depend on the zlib version too
** (doc/matching.md).
*/
#ifndef FF_IO_PNG_H
#define FF_IO_PNG_H

#include <stdint.h>

/* The compression levels: 1, the run coder (the fastest, and the
** default), 2 to 9 zlib's levels. */
#define FF__PNG_LEVEL_MIN 1
#define FF__PNG_LEVEL_MAX 9
#define FF__PNG_LEVEL_DEFAULT 1

/* Encodes a width x height RGB image, rows top to bottom, into a PNG in
** memory (*png, *size; free with free()). -1 when out of memory. Safe to
** call from several threads at once. */
int ff__png_encode(const uint8_t *rgb, int width, int height, int level, uint8_t **png,
                   int *size);

#endif
