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
#include "fuzz/scene_harness.h"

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

/* Loads as the fuzz target does (fuzz/scene_harness.h: models and textures
** from a folder of stand-ins, what loads drawn at three times with axes and
** wireframe), without and with --lenient. */
static char assets[64], scene_path[128];

static void feed_scene(const char *data, size_t size)
{
    for (int lenient = 0; lenient < 2; lenient++)
        assert_true(harness_scene(data, size, scene_path, lenient) >= 0);
}

static int setup(void **state)
{
    (void)state;
    snprintf(assets, sizeof assets, "/tmp/ff-regress-XXXXXX");
    return harness_make_assets(assets, scene_path, sizeof scene_path);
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
