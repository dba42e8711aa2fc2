/*
** png.c: PNG encoding (see png.h).
*/
#define _POSIX_C_SOURCE 200809L
#include "png.h"

#include "deflate.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

/* The level of the encoding this thread is doing: stb passes the
** compressor its own global level, which is one for the whole program. */
static _Thread_local int deflate_level = FF__PNG_LEVEL_DEFAULT;

/* stb_image_write's compressor hook: a zlib stream of data, malloc'd.
** Level 1 is the run coder of deflate.h: a rendered frame's rows, Up
** filtered, are mostly runs of zeros (98 % of the Solar System's bytes),
** which it codes at memory speed; 2 to 9 are zlib's levels. */
static unsigned char *deflate_zlib(unsigned char *data, int n, int *out_len, int quality)
{
    (void)quality;
    *out_len = 0;
    const int level = deflate_level;
    if (level == 1) {
        unsigned char *out = malloc(FF__DEFLATE_RUNS_BOUND((size_t)n));
        if (!out) return NULL;
        *out_len = (int)ff__deflate_runs(data, (size_t)n, out);
        return out;
    }
    z_stream z;
    memset(&z, 0, sizeof z);
    if (deflateInit2(&z, level, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        return NULL;
    const uLong bound = deflateBound(&z, (uLong)n);
    unsigned char *out = malloc(bound);
    if (!out) {
        deflateEnd(&z);
        return NULL;
    }
    z.next_in = data;
    z.avail_in = (uInt)n;
    z.next_out = out;
    z.avail_out = (uInt)bound;
    const int rc = deflate(&z, Z_FINISH);
    *out_len = (int)z.total_out;
    deflateEnd(&z);
    if (rc != Z_STREAM_END) {
        free(out);
        *out_len = 0;
        return NULL;
    }
    return out;
}

/* The chunks' CRC-32 from zlib, several bytes a step (stb's own takes
** one); the same polynomial, so the same value. */
static unsigned int chunk_crc(unsigned char *data, int n)
{
    return (unsigned int)crc32(crc32(0, Z_NULL, 0), data, (uInt)n);
}

#define STBIW_ZLIB_COMPRESS deflate_zlib
#define STBIW_CRC32 chunk_crc
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
/* For the rest of this file: the copy's functions this file does not call
** are static and unused (the warning comes at the end of the file). */
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image_write.h>

/* The private copy's one setting that has no argument, set once before
** any encoding (pthread_once orders it before every thread's read). */
static pthread_once_t settings_once = PTHREAD_ONCE_INIT;
static void settings(void)
{
    stbi_write_force_png_filter = 2;    /* Up */
}

int ff__png_encode(const uint8_t *rgb, int width, int height, int level, uint8_t **png, int *size)
{
    pthread_once(&settings_once, settings);
    deflate_level = level < FF__PNG_LEVEL_MIN ? FF__PNG_LEVEL_DEFAULT
                  : level > FF__PNG_LEVEL_MAX ? FF__PNG_LEVEL_MAX : level;
    int len = 0;
    unsigned char *out = stbi_write_png_to_mem(rgb, width * 3, width, height, 3, &len);
    if (!out) return -1;
    *png = out;
    *size = len;
    return 0;
}
