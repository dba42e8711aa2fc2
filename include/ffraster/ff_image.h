/*
** ff_image.h: images in and out.
**
** In: any file stb_image reads (PNG, JPEG, BMP, TGA, ...), as 8-bit RGBA.
** The header is read first and sizes over FF_IMAGE_MAX_SIDE per side or
** FF_IMAGE_MAX_PIXELS in all are refused before decoding.
** Out: 8-bit RGB as PNG, binary PPM (P6), JPEG, BMP or TGA, chosen by the
** file name's extension; "-" writes PPM to standard output. Files are
** written whole or not at all (ff_file.h).
*/
#ifndef FF_IMAGE_H
#define FF_IMAGE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "ff_error.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FF_IMAGE_MAX_SIDE 16384
#define FF_IMAGE_MAX_PIXELS (64u * 1024u * 1024u)

/* Loads an image as RGBA with its rows bottom to top: the first row of the
** file (the top of the picture) ends up last, at t = 1, as glTexImage2D
** wants it (doc/scene-contract.md §5). Free *rgba with free(). */
int ff_image_load_texture(const char *path, int *width, int *height, uint8_t **rgba,
                          ff_error *err);

/* The same from an encoded image in memory (name is used in messages). */
int ff_image_load_texture_buffer(const uint8_t *data, size_t size, const char *name, int *width,
                                 int *height, uint8_t **rgba, ff_error *err);

/* Reads an image as RGB, rows top to bottom, as in the file (for tests and
** comparisons). */
int ff_image_load_rgb(const char *path, int *width, int *height, uint8_t **rgb, ff_error *err);

/* The output formats, by the file name's extension in any case: .png,
** .ppm or .pnm (binary P6), .jpg or .jpeg, .bmp, .tga (run-length coded).
** A name without an extension is PNG. */
typedef enum ff_image_format {
    FF_IMAGE_PNG, FF_IMAGE_PPM, FF_IMAGE_JPEG, FF_IMAGE_BMP, FF_IMAGE_TGA
} ff_image_format;

/* The format a file name asks for, or -1 for an extension that is none of
** them. */
int ff_image_format_of(const char *path);

#define FF_IMAGE_JPEG_QUALITY 90

#define FF_IMAGE_PNG_LEVEL 1

typedef struct ff_image_write_options {
    int jpeg_quality;               /* 1 to 100; 0: FF_IMAGE_JPEG_QUALITY */
    int png_level;                  /* 1 (fastest: run lengths) to 9 (smallest); 0: FF_IMAGE_PNG_LEVEL */
} ff_image_write_options;

/* Writes rows top to bottom, in the format of the name (an unknown
** extension is an error); opt may be NULL. */
int ff_image_write_with(const char *path, const uint8_t *rgb, int width, int height,
                        const ff_image_write_options *opt, ff_error *err);
int ff_image_write(const char *path, const uint8_t *rgb, int width, int height, ff_error *err);
/* Appends one binary PPM to an open stream (a frame of a "-o -" sequence). */
int ff_image_write_ppm_stream(FILE *fp, const uint8_t *rgb, int width, int height);

/* A YUV4MPEG2 stream (4:4:4, BT.601 limited range, progressive, square
** pixels) that carries its frame rate, for ffmpeg and other video tools:
** the header once, then each frame. */
int ff_image_write_y4m_header(FILE *fp, int width, int height, double fps);
int ff_image_write_y4m_frame(FILE *fp, const uint8_t *rgb, int width, int height);

#ifdef __cplusplus
}
#endif

#endif
