/*
** test_generator_cli.c: the generator command line: exit codes, messages,
** and that a failing run creates no file and leaves an existing one alone.
*/
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <cmocka.h>

#include "ff_mesh.h"
#include "testutil.h"

static char dir[64];
static char out_path[128];

/* Runs the generator with `args` (output file appended), capturing stderr.
** Returns the exit status. */
static int run(const char *args, char *stderr_text, size_t size)
{
    char cmd[1024], errfile[160];
    snprintf(errfile, sizeof errfile, "%s/stderr.txt", dir);
    snprintf(cmd, sizeof cmd, "%s %s %s 2>%s >/dev/null", tu_build("generator"), args, out_path,
             errfile);
    int st = system(cmd);
    FILE *fp = fopen(errfile, "r");
    size_t n = fp ? fread(stderr_text, 1, size - 1, fp) : 0;
    if (fp) fclose(fp);
    stderr_text[n] = '\0';
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int setup(void **state)
{
    (void)state;
    tu_tmpdir(dir, sizeof dir);
    snprintf(out_path, sizeof out_path, "%s/out.3d", dir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    tu_rmdir(dir);
    return 0;
}

static void test_good_runs(void **state)
{
    (void)state;
    static const struct { const char *args; size_t count; } ok[] = {
        { "plane 2 3", 54 }, { "box 2 3", 324 }, { "box 1 2 3", 36 }, { "box 1 2 3 2", 144 },
        { "sphere 1 8 8", 336 }, { "cone 1 2 4 3", 72 }, { "cylinder 1 2 8 2", 144 },
        { "torus 4 3 100 2", 1200 }, { "ring 1 2 10", 120 },
        { "sphere 8 8 1", 336 },    /* the 2021/22 order: slices stacks radius */
    };
    char text[2048];
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        assert_int_equal(run(ok[i].args, text, sizeof text), 0);
        if (strcmp(ok[i].args, "sphere 8 8 1") != 0) assert_string_equal(text, "");
        ff_mesh m;
        ff_error err;
        assert_int_equal(ff_mesh_read_file(&m, out_path, &err), 0);
        assert_int_equal(m.count, ok[i].count);
        ff_mesh_free(&m);
    }
    /* "sphere 8 8 1" is the same sphere as "sphere 1 8 8", and says so. */
    assert_int_equal(run("sphere 8 8 1", text, sizeof text), 0);
    assert_string_equal(text, "generator: note: sphere 8 8 1 read as 8 slices, 8 stacks, "
                              "radius 1 (the 2021/22 order)\n");
    ff_mesh a, b;
    ff_error err;
    assert_int_equal(ff_mesh_read_file(&a, out_path, &err), 0);
    assert_int_equal(run("sphere 1 8 8", text, sizeof text), 0);
    assert_int_equal(ff_mesh_read_file(&b, out_path, &err), 0);
    assert_memory_equal(a.pos, b.pos, a.count * 3 * sizeof(float));
    ff_mesh_free(&a);
    ff_mesh_free(&b);
    /* The teapot, with the older "bezier" spelling too. */
    assert_int_equal(run("bezier scenes/teapot.patch 10", text, sizeof text), 0);
}

static void test_bad_runs(void **state)
{
    (void)state;
    static const struct { const char *args; int status; const char *message; } bad[] = {
        { "sphere 1 x 8", 1, "generator: sphere: slices 'x' is not a whole number\n" },
        { "sphere -1 8 8", 1, "generator: sphere: radius must be positive, got -1\n" },
        { "sphere 1 8 1", 1, "generator: sphere stacks must be a whole number from 2 to 4096, "
                             "got 1\n" },
        { "sphere 1e999 8 8", 1, "generator: sphere: radius 1e999 is out of range (sizes are "
                                 "from 1e-15 to 1e+15)\n" },
        { "sphere 1e300 8 8", 1, "generator: sphere: radius 1e300 is out of range (sizes are "
                                 "from 1e-15 to 1e+15)\n" },
        { "sphere 1e-300 8 8", 1, "generator: sphere: radius 1e-300 is out of range (sizes are "
                                  "from 1e-15 to 1e+15)\n" },
        { "torus 3e38 0.5 8 8", 1, "generator: torus: radius 3e38 is out of range (sizes are "
                                   "from 1e-15 to 1e+15)\n" },
        { "plane 2 0", 1, "generator: plane: divisions must be from 1 to 4096, got 0\n" },
        { "patch scenes/teapot.patch 2000", 1, "generator: patch: tessellation must be from 1 to "
                                               "1024, got 2000\n" },
        { "cone 1 2 4", 2, "generator: cone: 4 arguments given; cone takes\n"
                           "    generator cone RADIUS HEIGHT SLICES STACKS OUTPUT.3d\n" },
        { "cube 1 2", 2, "generator: unknown shape 'cube'; did you mean 'box'? (shapes: plane, "
                         "box, sphere, cone, cylinder, torus, ring, patch)\n" },
        { "sphre 1 8 8", 2, "generator: unknown shape 'sphre'; did you mean 'sphere'? (shapes: "
                            "plane, box, sphere, cone, cylinder, torus, ring, patch)\n" },
        { "patch /nonexistent.patch 10", 1,
          "generator: /nonexistent.patch: cannot open: No such file or directory\n" },
        { "ring 2 1 8", 1, "generator: ring outer radius (1) must be larger than the inner "
                           "radius (2)\n" },
    };
    char text[2048];
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        remove(out_path);
        print_message("generator %s\n", bad[i].args);
        assert_int_equal(run(bad[i].args, text, sizeof text), bad[i].status);
        assert_string_equal(text, bad[i].message);
        assert_false(tu_file_exists(out_path));
    }
    /* A failing run leaves an existing output file as it was. */
    FILE *fp = fopen(out_path, "w");
    fputs("keep me\n", fp);
    fclose(fp);
    assert_int_equal(run("sphere 1 8 0", text, sizeof text), 1);
    fp = fopen(out_path, "r");
    char line[32] = "";
    assert_non_null(fgets(line, sizeof line, fp));
    fclose(fp);
    assert_string_equal(line, "keep me\n");
}

static void test_help(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s --help | grep -q 'usage: generator \\[options\\] SHAPE'",
             tu_build("generator"));
    assert_int_equal(system(cmd), 0);
    snprintf(cmd, sizeof cmd, "%s --version | grep -qx 'generator [0-9]*\\.[0-9]*\\.[0-9]*'",
             tu_build("generator"));
    assert_int_equal(system(cmd), 0);
}

/* The output file missing, or named with -o before the shape. */
static void test_output_forms(void **state)
{
    (void)state;
    char text[2048], cmd[1024];
    snprintf(cmd, sizeof cmd, "%s sphere 1 8 8 2>%s.err; test $? -eq 2", tu_build("generator"),
             out_path);
    assert_int_equal(system(cmd), 0);
    FILE *fp = fopen(strcat(strcpy(text, out_path), ".err"), "r");
    assert_non_null(fp);
    size_t n = fread(text, 1, sizeof text - 1, fp);
    text[n] = '\0';
    fclose(fp);
    assert_string_equal(text, "generator: sphere: the output file is missing; sphere takes\n"
                              "    generator sphere RADIUS SLICES STACKS OUTPUT.3d\n");
    remove(out_path);
    snprintf(cmd, sizeof cmd, "%s -o %s sphere 1 8 8", tu_build("generator"), out_path);
    assert_int_equal(system(cmd), 0);
    ff_mesh m;
    ff_error err;
    assert_int_equal(ff_mesh_read_file(&m, out_path, &err), 0);
    assert_int_equal(m.count, 6 * 8 * 7);
    ff_mesh_free(&m);
    /* The patch file itself is never the output. */
    snprintf(cmd, sizeof cmd, "cp scenes/teapot.patch %s.patch && %s patch %s.patch 3 %s.patch "
             "2>/dev/null; test $? -eq 1 && cmp -s scenes/teapot.patch %s.patch",
             out_path, tu_build("generator"), out_path, out_path, out_path);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_runs),
        cmocka_unit_test(test_bad_runs),
        cmocka_unit_test(test_help),
        cmocka_unit_test(test_output_forms),
    };
    return cmocka_run_group_tests_name("generator_cli", tests, setup, teardown);
}
