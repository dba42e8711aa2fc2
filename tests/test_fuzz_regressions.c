/*
** test_fuzz_regressions: every input the fuzzers ever crashed on, under
** tests/fuzz/regressions/<target>/, fed again to the same reader (scenes
** also drawn, as the fuzz target draws them). Under `make check-asan` a
** return of the bug is caught as the crash it was.
*/
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ff.h"
#include "ff_file.h"
#include "ff_gl.h"
#include "ff_shapes.h"
#include "ff_image.h"
#include "ff_mesh.h"
#include "ff_patch.h"
#include "ff_scene.h"

typedef void (*feed_fn)(const char *data, size_t size);

static void feed_mesh(const char *data, size_t size)
{
    ff_mesh m;
    ff_error err;
    if (ff_mesh_read_buffer(&m, data, size, "r.3d", &err) == 0) ff_mesh_free(&m);
}

static void feed_patch(const char *data, size_t size)
{
    ff_patch_set ps;
    ff_error err;
    if (ff_patch_read_buffer(&ps, data, size, "r.patch", &err) == 0) ff_patch_free(&ps);
}

/* Loads as the fuzz target does (models and textures from a folder of
** stand-ins) and draws what loaded at three times, with axes and wireframe. */
static char assets[64];

static void feed_scene(const char *data, size_t size)
{
    char path[128];
    snprintf(path, sizeof path, "%s/s.xml", assets);
    for (int lenient = 0; lenient < 2; lenient++) {
        ff_load_options lo = { lenient, NULL };
        ff_scene s;
        ff_error err;
        if (ff_scene_load_buffer(&s, data, size, path, &lo, &err) != 0) continue;
        ff_context *ctx;
        assert_int_equal(ff_context_create(&ctx, 24, 16, &err), 0);
        ff_gl gl;
        ff_gl_ours(&gl, ctx);
        ff_scene_textures tex;
        if (ff_scene_upload(&s, &gl, &tex, &err) == 0) {
            static const double times[3] = { 0, 1.7, 1234.5 };
            for (int i = 0; i < 3; i++) {
                ff_frame f;
                memset(&f, 0, sizeof f);
                f.time = times[i];
                f.width = 24;
                f.height = 16;
                f.axes = i == 1;
                f.wireframe = i == 2;
                ff_scene_default_camera(&s, f.time, 1.5, &f.camera);
                ff_scene_draw(&s, &gl, &tex, &f);
            }
            ff_scene_textures_free(&tex);
        }
        ff_context_destroy(ctx);
        ff_scene_free(&s);
    }
}

static int setup(void **state)
{
    (void)state;
    snprintf(assets, sizeof assets, "/tmp/ff-regress-XXXXXX");
    if (!mkdtemp(assets)) return -1;
    char path[128];
    ff_mesh m;
    ff_error err;
    ff_mesh_init(&m, 1);
    ff_shape_sphere(&m, 1, 6, 4, &err);
    snprintf(path, sizeof path, "%s/m.3d", assets);
    if (ff_mesh_write_file(&m, path, &err) != 0) return -1;
    ff_mesh_free(&m);
    uint8_t rgb[4 * 4 * 3];
    for (int i = 0; i < 48; i++) rgb[i] = (uint8_t)(i * 5);
    snprintf(path, sizeof path, "%s/t.png", assets);
    return ff_image_write(path, rgb, 4, 4, &err);
}

static int teardown(void **state)
{
    (void)state;
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", assets);
    return system(cmd) == 0 ? 0 : -1;
}

static void feed_texture(const char *data, size_t size)
{
    int w, h;
    uint8_t *rgba;
    ff_error err;
    if (ff_image_load_texture_buffer((const uint8_t *)data, size, "r.img", &w, &h, &rgba, &err) == 0)
        free(rgba);
}

static int replay(const char *target, feed_fn feed)
{
    char dir[256];
    snprintf(dir, sizeof dir, "tests/fuzz/regressions/%s", target);
    DIR *d = opendir(dir);
    if (!d) return 0;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.') continue;
        char path[600], *data;
        size_t size;
        ff_error err;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        assert_int_equal(ff_read_file(path, 1 << 24, &data, &size, &err), 0);
        /* An exact-size copy: the readers must not rely on a final NUL. */
        char *exact = malloc(size ? size : 1);
        memcpy(exact, data, size);
        free(data);
        print_message("%s\n", path);
        feed(exact, size);
        free(exact);
        n++;
    }
    closedir(d);
    return n;
}

static void test_replay_all(void **state)
{
    (void)state;
    int n = replay("mesh3d", feed_mesh) + replay("patch", feed_patch) + replay("scene", feed_scene) +
            replay("texture", feed_texture);
    assert_true(n >= 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = { cmocka_unit_test(test_replay_all) };
    return cmocka_run_group_tests_name("fuzz_regressions", tests, setup, teardown);
}
