/*
** test_locale.c: the library reads and writes numbers as the file formats
** spell them whatever locale its host program chose (src/io/c_locale.h),
** and a frame is the same bytes under it (doc/matching.md).
**
** The host's locale here is de_DE.UTF-8, whose decimal separator is a
** comma; `make test` makes it with localedef in build/locale (LOCPATH).
** Where it cannot be had, the tests say so and are skipped.
*/
#define _POSIX_C_SOURCE 200809L
#include <locale.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ff.h"
#include "ff_gl.h"
#include "ff_image.h"
#include "ff_mesh.h"
#include "ff_patch.h"
#include "ff_scene.h"
#include "testutil.h"

#define COMMA_LOCALE "de_DE.UTF-8"

/* The group's state: non-NULL when the host's locale is the comma one. */
static int comma_locale(void **state)
{
    static int have = 1;
    *state = NULL;
    if (!setlocale(LC_ALL, COMMA_LOCALE)) {
        print_message("skipped: no %s locale (LOCPATH=%s); make test makes one with localedef\n",
                      COMMA_LOCALE, getenv("LOCPATH") ? getenv("LOCPATH") : "unset");
        return 0;
    }
    /* The host really reads a comma now: strtod stops at a point. */
    char *end;
    (void)strtod("1.5", &end);
    if (*end == '.') *state = &have;
    return 0;
}

#define NEED_COMMA_LOCALE() do { if (!*state) skip(); } while (0)

static int c_locale(void **state)
{
    (void)state;
    setlocale(LC_ALL, "C");
    return 0;
}

static void test_mesh_numbers(void **state)
{
    NEED_COMMA_LOCALE();
    ff_mesh m;
    ff_error err;
    const char *text = "3\n0.015625 -1.5 2e-3\n1 0 0\n0 1 0\n";
    assert_int_equal(ff_mesh_read_buffer(&m, text, strlen(text), "t.3d", &err), 0);
    assert_true(m.pos[0] == 0.015625f && m.pos[1] == -1.5f && m.pos[2] == 0.002f);
    char dir[64], path[128];
    tu_tmpdir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/t.3d", dir);
    assert_int_equal(ff_mesh_write_file(&m, path, &err), 0);
    FILE *fp = fopen(path, "r");
    char line[256] = "", first[256] = "";
    assert_non_null(fp);
    assert_non_null(fgets(first, sizeof first, fp));
    assert_non_null(fgets(line, sizeof line, fp));
    fclose(fp);
    assert_string_equal(line, "0.015625 -1.5 0.00200000009\n");
    ff_mesh_free(&m);
    tu_rmdir(dir);
    /* The host's own spelling is not the format's. */
    const char *comma = "3\n0,5 0 0\n1 0 0\n0 1 0\n";
    assert_int_equal(ff_mesh_read_buffer(&m, comma, strlen(comma), "t.3d", &err), -1);
    assert_string_equal(err.msg, "t.3d:2: '0,5' is not a number");
}

static void test_patch_numbers(void **state)
{
    NEED_COMMA_LOCALE();
    char text[1024] = "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16\n";
    for (int i = 0; i < 16; i++) {
        char pt[64];
        snprintf(pt, sizeof pt, "%d.25, 0.5, -1.75\n", i);
        strcat(text, pt);
    }
    ff_patch_set ps;
    ff_error err;
    assert_int_equal(ff_patch_read_buffer(&ps, text, strlen(text), "t.patch", &err), 0);
    assert_true(ps.points[0] == 0.25f && ps.points[1] == 0.5f && ps.points[2] == -1.75f);
    ff_patch_free(&ps);
}

/* A golden frame drawn by a host in the comma locale: the same pixels. */
static void test_frame_bytes(void **state)
{
    NEED_COMMA_LOCALE();
    ff_scene scene;
    ff_error err;
    ff_load_options lo = { .lenient = 0 };
    if (ff_scene_load(&scene, "scenes/lights.xml", &lo, &err) != 0) fail_msg("%s", err.msg);
    const int w = 320, h = 200;
    ff_context *ctx;
    assert_int_equal(ff_context_create(&ctx, w, h, &err), 0);
    ff_gl gl;
    ff_gl_ours(&gl, ctx);
    ff_scene_textures tex;
    assert_int_equal(ff_scene_upload(&scene, &gl, &tex, &err), 0);
    ff_frame f;
    memset(&f, 0, sizeof f);
    f.width = w;
    f.height = h;
    f.axes = scene.axes > 0;
    ff_scene_default_camera(&scene, 0, (double)w / h, &f.camera);
    ff_scene_draw(&scene, &gl, &tex, &f);
    uint8_t *ours = malloc((size_t)w * h * 3), *golden;
    assert_non_null(ours);
    ff_read_rgb(ctx, ours);
    int gw, gh;
    assert_int_equal(ff_image_load_rgb("golden/lights.png", &gw, &gh, &golden, &err), 0);
    assert_int_equal(gw, w);
    assert_int_equal(gh, h);
    assert_memory_equal(ours, golden, (size_t)w * h * 3);
    free(ours);
    free(golden);
    ff_scene_textures_free(&tex);
    ff_context_destroy(ctx);
    ff_scene_free(&scene);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mesh_numbers),
        cmocka_unit_test(test_patch_numbers),
        cmocka_unit_test(test_frame_bytes),
    };
    return cmocka_run_group_tests(tests, comma_locale, c_locale);
}
