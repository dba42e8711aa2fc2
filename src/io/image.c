/*
** image.c: texture files in (stb_image), frames out (stb_image_write, PPM).
** See ff_image.h.
*/
#define _POSIX_C_SOURCE 200809L
#include "ff_image.h"
#include "ff_file.h"
#include "png.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <stb_image.h>
#include <stb_image_write.h>

/* The header's size against the limits, and against what the file could
** hold: no image format compresses pixels beyond about 1000:1 (deflate's
** limit is 1032:1), so RGBA data more than 2048 times the file, plus 16 MB,
** is a decompression bomb and is refused before anything is decoded. */
static int check_size(const char *path, int w, int h, size_t file_size, ff_error *err)
{
    if (w < 1 || h < 1 || w > FF_IMAGE_MAX_SIDE || h > FF_IMAGE_MAX_SIDE ||
        (uint64_t)w * (uint64_t)h > FF_IMAGE_MAX_PIXELS)
        return ff_fail(err, "%s: image size %dx%d is outside the limits (%d per side, %u "
                       "pixels)", path, w, h, FF_IMAGE_MAX_SIDE, FF_IMAGE_MAX_PIXELS);
    if ((uint64_t)w * (uint64_t)h * 4 > (uint64_t)file_size * 2048 + ((uint64_t)16 << 20))
        return ff_fail(err, "%s: a %dx%d image cannot come from a file of %zu bytes", path, w, h,
                       file_size);
    return 0;
}

static const uint8_t png_signature[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };

/* A big-endian 32-bit number, as PNG stores them. */
static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* stb_image refuses a PNG header it thinks too large with "too large", and
** then, trying the other formats, reports "unknown image type". The header
** itself says why: its size, read here (PNG signature, then IHDR's width and
** height, big-endian), is checked against our limits for a clear message. */
static int refuse_unreadable(const char *path, const uint8_t *head, size_t n, ff_error *err)
{
    if (n >= 24 && memcmp(head, png_signature, 8) == 0 && memcmp(head + 12, "IHDR", 4) == 0) {
        const uint32_t w = be32(head + 16), h = be32(head + 20);
        if (w > FF_IMAGE_MAX_SIDE || h > FF_IMAGE_MAX_SIDE ||
            (uint64_t)w * h > FF_IMAGE_MAX_PIXELS)
            return ff_fail(err, "%s: image size %ux%u is outside the limits (%d per side, %u "
                           "pixels)", path, (unsigned)w, (unsigned)h, FF_IMAGE_MAX_SIDE,
                           FF_IMAGE_MAX_PIXELS);
        if (check_size(path, (int)w, (int)h, n, err) != 0) return -1;
    }
    const char *why = stbi_failure_reason();
    return ff_fail(err, "%s: not an image stb_image can read (%s)", path,
                   why ? why : "unknown format");
}

/* A byte of the file, or 0 past its end (what stb's reader gives there). */
static unsigned byte_at(const uint8_t *p, size_t n, size_t i) { return i < n ? p[i] : 0; }

/* Two faults of stb_image 2.27's JPEG decoder (stb 2.28 guards both):
** - it builds a Huffman table from its 16 code counts without checking that
**   they add up to at most 256 symbols, and writes past the table if not;
** - a scan may name a table no DHT segment defined, and stb then decodes
**   with uninitialised memory (wild reads).
** So the file is walked here first, segment by segment as stb walks it
** (lengths skipped, entropy-coded data scanned for the next marker, lost
** sync recovered at the next 0xFF, zeros past the end), keeping which tables
** are defined. Returns NULL if stb may decode it, else what is wrong. */
static const char *jpeg_fault(const uint8_t *p, size_t n)
{
    /* stb takes any run of 0xFF before SOI's D8 as fill bytes. */
    size_t i = 0;
    while (i < n && p[i] == 0xFF) i++;
    if (i == 0 || i >= n || p[i] != 0xD8) return NULL;     /* not a JPEG */
    i++;
    unsigned defined[2] = { 0, 0 };     /* bit th: DC (0) / AC (1) table th defined */
    int progressive = 0;
    while (i < n) {
        if (p[i] != 0xFF) { i++; continue; }        /* garbage: resynchronise */
        while (i < n && p[i] == 0xFF) i++;          /* fill bytes */
        if (i >= n) break;
        const unsigned marker = p[i++];
        if (marker == 0xD9) break;                  /* EOI */
        if (marker == 0x00 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;
        const size_t length = byte_at(p, n, i) << 8 | byte_at(p, n, i + 1);
        if (marker == 0xC2) progressive = 1;
        if (marker == 0xC4) {
            /* Tables while the segment's length lasts, as stb reads them. */
            long left = (long)length - 2;
            for (size_t t = i + 2; left > 0;) {
                const unsigned q = byte_at(p, n, t);
                unsigned symbols = 0;
                for (size_t k = 1; k <= 16; k++) symbols += byte_at(p, n, t + k);
                if (symbols > 256) return "a JPEG Huffman table with more than 256 codes";
                if ((q >> 4) <= 1) defined[q >> 4] |= 1u << (q & 15);
                t += 17 + symbols;
                left -= 17 + (long)symbols;
            }
        }
        if (marker == 0xDA) {
            /* A baseline scan decodes with both tables of each component; a
            ** progressive one with the DC table (Ss = 0) or the AC (Se > 0). */
            const unsigned components = byte_at(p, n, i + 2);
            const unsigned ss = byte_at(p, n, i + 3 + 2 * components);
            const unsigned se = byte_at(p, n, i + 4 + 2 * components);
            for (unsigned c = 0; c < components; c++) {
                const unsigned tables = byte_at(p, n, i + 4 + 2 * c);
                const int dc = !progressive || ss == 0, ac = !progressive || se > 0;
                if ((dc && !(defined[0] >> (tables >> 4) & 1)) ||
                    (ac && !(defined[1] >> (tables & 15) & 1)))
                    return "a JPEG scan uses a Huffman table that was never defined";
            }
        }
        i = length >= 2 ? i + length : i + 2;
        if (marker == 0xDA)                         /* SOS: skip the entropy-coded data */
            while (i + 1 < n && !(p[i] == 0xFF && p[i + 1] != 0x00 &&
                                  !(p[i + 1] >= 0xD0 && p[i + 1] <= 0xD7)))
                i++;
    }
    return NULL;
}

/* stb_image 2.27 grows its buffer for a PNG's IDAT chunk to the length the
** chunk claims before it reads a byte of it: a 40-byte file can make it ask
** for 2 GB. So the chunks are walked first (length, type, data, CRC, up to
** IEND) and a chunk longer than what is left of the file is refused. */
static const char *png_fault(const uint8_t *p, size_t n)
{
    if (n < 8 || memcmp(p, png_signature, 8) != 0) return NULL;    /* not a PNG */
    for (size_t i = 8; i + 8 <= n;) {
        const uint32_t length = be32(p + i);
        if ((uint64_t)length + 12 > n - i) return "a PNG chunk is longer than the file";
        if (memcmp(p + i + 4, "IEND", 4) == 0) break;
        i += (size_t)length + 12;
    }
    return NULL;
}

/* An uncompressed TGA (types 1, 2 and 3) must hold every pixel its header
** announces: stb_image 2.27 ignores a short read there and hands back rows
** it never wrote (so the frame would change from run to run). TGA has no
** magic number; stb_image takes a file as TGA when no other format claims
** it and the header passes its test, as here. The bytes it reads: the
** 18-byte header, the image ID, for a colour-mapped image the map (after
** skipping "first entry" bytes, as stb does), then the pixels. RLE images
** (types 9 to 11) fail cleanly when short, and are not checked. */
static int tga_fault(const uint8_t *p, size_t n, const char *name, ff_error *err)
{
    if (n < 18) return 0;                  /* not a TGA stb_image would take */
    const unsigned id_len = p[0], map_type = p[1], type = p[2];
    const unsigned map_first = p[3] | (unsigned)p[4] << 8, map_len = p[5] | (unsigned)p[6] << 8;
    const unsigned map_bits = p[7], w = p[12] | (unsigned)p[13] << 8, h = p[14] | (unsigned)p[15] << 8;
    const unsigned bits = p[16];
    if (map_type > 1 || (type != 1 && type != 2 && type != 3) || w == 0 || h == 0) return 0;
    if (bits != 8 && bits != 15 && bits != 16 && bits != 24 && bits != 32) return 0;
    uint64_t need = 18 + (uint64_t)id_len + (uint64_t)w * h * ((bits + 7) / 8);
    if (type == 1) need += map_first + (uint64_t)map_len * ((map_bits + 7) / 8);
    if ((uint64_t)n < need)
        return ff_fail(err, "%s: truncated: the TGA header announces %ux%u pixels (%llu bytes "
                       "in all) but the file has %zu", name, w, h, (unsigned long long)need, n);
    return 0;
}

/* The formats a texture may be in, and what stb_image 2.27 (Debian's) gets
** wrong, both checked before stb sees the bytes (fuzzing found both bugs):
** - PNG, JPEG, BMP, TGA and 8-bit PNM are read. GIF, PSD, HDR and Softimage
**   PIC are refused: no texture needs them, and they are the least tested of
**   stb's decoders.
** - A PNM header's numbers are read by stb into an int without an overflow
**   check (undefined behaviour); here they are read the way stb reads them
**   (blanks and #-comments between) and refused beyond 2^24, which stb
**   refuses anyway.
** - A 16-bit PNM (maximum value above 255) makes stb read past its buffer
**   when converting to 8 bits; refused.
** - JPEG Huffman tables of more than 256 codes, and scans that use tables
**   never defined (jpeg_fault); PNG chunks longer than the file (png_fault). */
static int check_format(const uint8_t *p, size_t n, const char *name, ff_error *err)
{
    static const struct { const char *magic; size_t len; const char *format; } refused[] = {
        { "GIF8", 4, "GIF" }, { "8BPS", 4, "PSD" }, { "#?RADIANCE", 10, "HDR" },
        { "#?RGBE", 6, "HDR" }, { "\x53\x80\xf6\x34", 4, "Softimage PIC" },
    };
    for (size_t k = 0; k < sizeof refused / sizeof refused[0]; k++)
        if (n >= refused[k].len && memcmp(p, refused[k].magic, refused[k].len) == 0)
            return ff_fail(err, "%s: %s images are not read as textures (PNG, JPEG, BMP, TGA "
                           "and 8-bit PNM are)", name, refused[k].format);
    const char *fault = jpeg_fault(p, n);
    if (!fault) fault = png_fault(p, n);
    if (fault) return ff_fail(err, "%s: %s", name, fault);
    if (n < 2 || p[0] != 'P' || (p[1] != '5' && p[1] != '6')) return tga_fault(p, n, name, err);
    size_t i = 2;
    uint32_t dims[3] = { 0, 0, 0 };
    uint32_t value = 0;                 /* width, then height, then maximum value */
    for (int number = 0; number < 3; number++) {
        for (;;) {
            while (i < n && (p[i] == ' ' || (p[i] >= '\t' && p[i] <= '\r'))) i++;
            if (i >= n || p[i] != '#') break;
            while (i < n && p[i] != '\n' && p[i] != '\r') i++;
        }
        value = 0;
        for (; i < n && p[i] >= '0' && p[i] <= '9'; i++) {
            value = value * 10 + (uint32_t)(p[i] - '0');
            if (value > (1u << 24))
                return ff_fail(err, "%s: a number in the PNM header is larger than 16777216",
                               name);
        }
        dims[number] = value;
    }
    if (value > 255)
        return ff_fail(err, "%s: 16-bit PNM (maximum value %u) is not read as a texture; "
                       "8-bit PNM is", name, (unsigned)value);
    /* One white-space byte ends the header; then every pixel must be there
    ** (stb_image 2.27 leaves the missing ones unwritten: any bytes at all). */
    const uint64_t need = (uint64_t)dims[0] * dims[1] * (p[1] == '6' ? 3u : 1u);
    const uint64_t have = i + 1 <= n ? (uint64_t)(n - i - 1) : 0;
    if (have < need)
        return ff_fail(err, "%s: truncated: the PNM header announces %ux%u pixels (%llu bytes) "
                       "but only %llu bytes follow it", name, (unsigned)dims[0], (unsigned)dims[1],
                       (unsigned long long)need, (unsigned long long)have);
    return 0;
}

/* Decodes an image file held in memory to `channels` channels (4: RGBA, 3:
** RGB), after checking the header's size against the limits. */
static int decode(const uint8_t *data, size_t size, const char *name, int channels, int *w,
                  int *h, uint8_t **out, ff_error *err)
{
    *out = NULL;
    if (size > (size_t)1 << 30) return ff_fail(err, "%s: image file too large", name);
    if (check_format(data, size, name, err) != 0) return -1;
    int comp;
    if (!stbi_info_from_memory(data, (int)size, w, h, &comp))
        return refuse_unreadable(name, data, size, err);
    /* A BMP stored top to bottom has a negative height in its header, and
    ** stb_image 2.27's info passes it on as it is (its decoder flips the
    ** rows and returns the height positive). */
    if (*h < 0 && *h > -FF_IMAGE_MAX_SIDE - 1 && size >= 2 && data[0] == 'B' && data[1] == 'M')
        *h = -*h;
    if (check_size(name, *w, *h, size, err) != 0) return -1;
    int w2, h2;
    uint8_t *px = stbi_load_from_memory(data, (int)size, &w2, &h2, &comp, channels);
    if (!px) {
        const char *why = stbi_failure_reason();
        return ff_fail(err, "%s: cannot decode image (%s)", name, why ? why : "corrupt");
    }
    if (w2 != *w || h2 != *h) {
        stbi_image_free(px);
        return ff_fail(err, "%s: the image's size changed while decoding", name);
    }
    *out = px;
    return 0;
}

/* Reads an image file whole, then decodes it. */
static int load(const char *path, int channels, int *w, int *h, uint8_t **out, ff_error *err)
{
    char *data;
    size_t size;
    *out = NULL;
    if (ff_read_file(path, (size_t)1 << 30, &data, &size, err) != 0) return -1;
    int rc = decode((const uint8_t *)data, size, path, channels, w, h, out, err);
    free(data);
    return rc;
}

/* Flips decoded RGBA rows so that the file's first row comes last (t = 1). */
static int flip_rows(const char *name, uint8_t *px, int width, int height, uint8_t **rgba,
                     ff_error *err)
{
    const size_t row = (size_t)width * 4;
    uint8_t *flipped = malloc(row * (size_t)height);
    if (!flipped) {
        stbi_image_free(px);
        return ff_fail(err, "%s: out of memory for a %dx%d texture", name, width, height);
    }
    for (int y = 0; y < height; y++)
        memcpy(flipped + row * (size_t)(height - 1 - y), px + row * (size_t)y, row);
    stbi_image_free(px);
    *rgba = flipped;
    return 0;
}

int ff_image_load_texture_buffer(const uint8_t *data, size_t size, const char *name, int *width,
                                 int *height, uint8_t **rgba, ff_error *err)
{
    uint8_t *px;
    *rgba = NULL;
    if (decode(data, size, name, 4, width, height, &px, err) != 0) return -1;
    return flip_rows(name, px, *width, *height, rgba, err);
}

int ff_image_load_texture(const char *path, int *width, int *height, uint8_t **rgba,
                          ff_error *err)
{
    uint8_t *px;
    if (load(path, 4, width, height, &px, err) != 0) return -1;
    return flip_rows(path, px, *width, *height, rgba, err);
}

int ff_image_load_rgb(const char *path, int *width, int *height, uint8_t **rgb, ff_error *err)
{
    uint8_t *px;
    if (load(path, 3, width, height, &px, err) != 0) return -1;
    const size_t n = (size_t)*width * (size_t)*height * 3;
    *rgb = malloc(n);
    if (!*rgb) {
        stbi_image_free(px);
        return ff_fail(err, "%s: out of memory", path);
    }
    memcpy(*rgb, px, n);
    stbi_image_free(px);
    return 0;
}

int ff_image_write_ppm_stream(FILE *fp, const uint8_t *rgb, int width, int height)
{
    if (fprintf(fp, "P6\n%d %d\n255\n", width, height) < 0) return -1;
    const size_t n = (size_t)width * (size_t)height * 3;
    return fwrite(rgb, 1, n, fp) == n ? 0 : -1;
}

int ff_image_write_y4m_header(FILE *fp, int width, int height, double fps)
{
    /* The rate as a fraction: thousandths of a frame a second are exact
    ** for 23.976, 29.97 and every whole rate. */
    long num = lround(fps * 1000), den = 1000;
    for (long a = num, b = den; b;) {
        const long t = a % b;
        a = b;
        b = t;
        if (!b) { num /= a; den /= a; }
    }
    return fprintf(fp, "YUV4MPEG2 W%d H%d F%ld:%ld Ip A1:1 C444\n", width, height, num, den) < 0 ? -1 : 0;
}

int ff_image_write_y4m_frame(FILE *fp, const uint8_t *rgb, int width, int height)
{
    /* BT.601 in the limited range, as y4m readers (ffmpeg) take it by
    ** default; integer arithmetic, so the bytes are the same everywhere. */
    const size_t n = (size_t)width * (size_t)height;
    uint8_t *planes = malloc(3 * n);
    if (!planes) return -1;
    for (size_t i = 0; i < n; i++) {
        const int r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
        planes[i] = (uint8_t)(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
        planes[n + i] = (uint8_t)(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128);
        planes[2 * n + i] = (uint8_t)(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128);
    }
    const int ok = fputs("FRAME\n", fp) >= 0 && fwrite(planes, 1, 3 * n, fp) == 3 * n;
    free(planes);
    return ok ? 0 : -1;
}

static void to_file(void *context, void *data, int size)
{
    fwrite(data, 1, (size_t)size, (FILE *)context);
}

int ff_image_format_of(const char *path)
{
    static const struct { const char *ext; ff_image_format format; } names[] = {
        { ".png", FF_IMAGE_PNG }, { ".ppm", FF_IMAGE_PPM }, { ".pnm", FF_IMAGE_PPM },
        { ".jpg", FF_IMAGE_JPEG }, { ".jpeg", FF_IMAGE_JPEG }, { ".bmp", FF_IMAGE_BMP },
        { ".tga", FF_IMAGE_TGA },
    };
    const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
    if (!dot || (slash && dot < slash) || dot == (slash ? slash + 1 : path)) return FF_IMAGE_PNG;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (!strcasecmp(dot, names[i].ext)) return (int)names[i].format;
    return -1;
}

int ff_image_write_with(const char *path, const uint8_t *rgb, int width, int height,
                        const ff_image_write_options *opt, ff_error *err)
{
    if (!strcmp(path, "-")) {
        if (ff_image_write_ppm_stream(stdout, rgb, width, height) != 0 || fflush(stdout) != 0)
            return ff_fail(err, "standard output: write error");
        return 0;
    }
    const int format = ff_image_format_of(path);
    if (format < 0)
        return ff_fail(err, "%s: unknown image type '%s' (names end in .png, .ppm, .pnm, .jpg, "
                       ".jpeg, .bmp or .tga)", path, strrchr(path, '.'));
    const int quality = opt && opt->jpeg_quality ? opt->jpeg_quality : FF_IMAGE_JPEG_QUALITY;
    ff_out out;
    if (ff_out_open(&out, path, err) != 0) return -1;
    int ok = 1;
    switch ((ff_image_format)format) {
    case FF_IMAGE_PPM: ff_image_write_ppm_stream(out.fp, rgb, width, height); break;
    case FF_IMAGE_PNG: {
        uint8_t *png;
        int n;
        ok = ff__png_encode(rgb, width, height, opt ? opt->png_level : 0, &png, &n) == 0;
        if (ok) {
            to_file(out.fp, png, n);
            free(png);
        }
        break;
    }
    case FF_IMAGE_JPEG: ok = stbi_write_jpg_to_func(to_file, out.fp, width, height, 3, rgb, quality); break;
    case FF_IMAGE_BMP: ok = stbi_write_bmp_to_func(to_file, out.fp, width, height, 3, rgb); break;
    case FF_IMAGE_TGA: ok = stbi_write_tga_to_func(to_file, out.fp, width, height, 3, rgb); break;
    }
    if (!ok) {
        ff_out_abort(&out);
        return ff_fail(err, "%s: cannot encode the image", path);
    }
    return ff_out_commit(&out, err);
}

int ff_image_write(const char *path, const uint8_t *rgb, int width, int height, ff_error *err)
{
    return ff_image_write_with(path, rgb, width, height, NULL, err);
}
