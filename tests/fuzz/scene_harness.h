/*
** scene_harness.h: what the scene fuzz target does with an input, shared
** with test_fuzz_regressions, so that a pinned input is replayed exactly as
** it was found. A folder of stand-in assets (m.3d, a small sphere; t.png, a
** 4x4 texture, and link.png a symbolic link to it; u.tga another texture;
** short.tga a TGA cut short; any other name is a missing file), and one input loaded from
** a buffer and, if it loads, drawn at three times (axes at the second,
** wireframe at the third) on a 24x16 framebuffer, then read back on the
** calling thread alone. One input in four is also drawn on a 160x96
** framebuffer (3 x 2 tiles, the right column and the bottom row partly
** outside it) twice: on the calling thread alone and with two threads
** drawing behind it, so tiles are drawn in different orders on different
** threads; the two must give the same bytes.
*/
#ifndef FF_SCENE_HARNESS_H
#define FF_SCENE_HARNESS_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ff.h"
#include "ff_gl.h"
#include "ff_image.h"
#include "ff_scene.h"
#include "ff_shapes.h"

/* Makes the folder from the mkdtemp template dir (changed in place) and
** writes the scene's own path in it to scene_path. Returns 0, or -1. */
static int harness_make_assets(char *dir, char *scene_path, size_t n)
{
    if (!mkdtemp(dir)) return -1;
    char path[512];
    ff_mesh m;
    ff_error err;
    ff_mesh_init(&m, 1);
    ff_shape_sphere(&m, 1, 6, 4, &err);
    snprintf(path, sizeof path, "%s/m.3d", dir);
    const int mesh_ok = ff_mesh_write_file(&m, path, &err) == 0;
    ff_mesh_free(&m);
    if (!mesh_ok) return -1;
    uint8_t rgb[4 * 4 * 3];
    for (int i = 0; i < 48; i++) rgb[i] = (uint8_t)(i * 5);
    snprintf(path, sizeof path, "%s/t.png", dir);
    if (ff_image_write(path, rgb, 4, 4, &err) != 0) return -1;
    /* The same texture by another name (a link: one file, read once), a
    ** second texture (the budget below counts both), and an uncompressed
    ** TGA cut short (refused: its pixels are not all there). */
    char target[512];
    snprintf(target, sizeof target, "%s/t.png", dir);
    snprintf(path, sizeof path, "%s/link.png", dir);
    if (symlink(target, path) != 0) return -1;
    snprintf(path, sizeof path, "%s/u.tga", dir);
    if (ff_image_write(path, rgb, 4, 4, &err) != 0) return -1;
    static const uint8_t short_tga[18 + 20] = { 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 4, 0, 24, 0 };
    snprintf(path, sizeof path, "%s/short.tga", dir);
    FILE *fp = fopen(path, "wb");
    if (!fp || fwrite(short_tga, 1, sizeof short_tga, fp) != sizeof short_tga) {
        if (fp) fclose(fp);
        return -1;
    }
    fclose(fp);
    snprintf(scene_path, n, "%s/s.xml", dir);
    return 0;
}

/* The two framebuffer sizes: the small one every input is drawn on, and
** one of several tiles for the second drawing. */
enum { HARNESS_W = 24, HARNESS_H = 16, HARNESS_TILED_W = 160, HARNESS_TILED_H = 96 };

/* Draws the loaded scene s at three times (axes at the second, wireframe
** at the third) on a width x height framebuffer with `threads` drawing
** threads besides this one, and reads it back into rgb. Returns 0, or -1
** if no context could be made. */
static int harness_draw(const ff_scene *s, int width, int height, int threads, uint8_t *rgb)
{
    ff_context *ctx;
    ff_error err;
    if (ff_context_create(&ctx, width, height, &err) != 0) return -1;
    ff_set_threads(ctx, threads);
    ff_gl gl;
    ff_gl_ours(&gl, ctx);
    ff_scene_textures tex;
    if (ff_scene_upload(s, &gl, &tex, &err) == 0) {
        static const double times[3] = { 0, 1.7, 1234.5 };
        for (int i = 0; i < 3; i++) {
            ff_frame f;
            memset(&f, 0, sizeof f);
            f.time = times[i];
            f.width = width;
            f.height = height;
            f.axes = i == 1;
            f.wireframe = i == 2;
            ff_scene_default_camera(s, f.time, (double)width / height, &f.camera);
            ff_scene_draw(s, &gl, &tex, &f);
        }
        ff_scene_textures_free(&tex);
    }
    ff_read_rgb(ctx, rgb);
    ff_context_destroy(ctx);
    return 0;
}

/* Returns 1 if the input loaded (and was drawn), 0 if it was refused with
** a message, -1 if it was refused without one (a bug), no context could
** be made, or the tiled frame drawn on the calling thread alone and the
** one drawn with two threads behind it differ (a bug: the bytes never
** depend on the threads). */
static int harness_scene(const char *data, size_t size, const char *scene_path, int lenient)
{
    /* Chosen by the input's size, so a replay does the same: one input in
    ** three loaded with --sandbox, one in five with room for 40 texels
    ** (two of the 4x4 textures, not three). */
    ff_load_options opt = { .lenient = lenient, .sandbox = size % 3 == 0,
                            .max_texels = size % 5 == 0 ? 40 : 0 };
    ff_scene s;
    ff_error err;
    err.msg[0] = '\0';
    if (ff_scene_load_buffer(&s, data, size, scene_path, &opt, &err) != 0)
        return err.msg[0] ? 0 : -1;
    uint8_t small[HARNESS_W * HARNESS_H * 3];
    uint8_t alone[HARNESS_TILED_W * HARNESS_TILED_H * 3];
    uint8_t behind[HARNESS_TILED_W * HARNESS_TILED_H * 3];
    int ok = harness_draw(&s, HARNESS_W, HARNESS_H, 0, small) == 0;
    /* The tiled drawings (threads per input, several times the cost) for
    ** one input in four, chosen by its size so a replay does the same. */
    if (ok && size % 4 == 0)
        ok = harness_draw(&s, HARNESS_TILED_W, HARNESS_TILED_H, 0, alone) == 0 &&
             harness_draw(&s, HARNESS_TILED_W, HARNESS_TILED_H, 2, behind) == 0 &&
             memcmp(alone, behind, sizeof alone) == 0;
    ff_scene_free(&s);
    return ok ? 1 : -1;
}

#endif
