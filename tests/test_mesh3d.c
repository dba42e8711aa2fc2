/*
** test_mesh3d.c: the `.3d` reader and writer (doc/scene-contract.md §7).
*/
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "ff_mesh.h"
#include "ff_shapes.h"
#include "testutil.h"

static int read_text(const char *text, ff_mesh *m, ff_error *err)
{
    return ff_mesh_read_buffer(m, text, strlen(text), "t.3d", err);
}

static void test_round_trip(void **state)
{
    (void)state;
    char dir[64], path[128];
    tu_tmpdir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/s.3d", dir);
    ff_mesh a, b;
    ff_error err;
    ff_mesh_init(&a, 1);
    assert_int_equal(ff_shape_torus(&a, 1, 0.3, 17, 9, &err), 0);
    assert_int_equal(ff_mesh_write_file(&a, path, &err), 0);
    assert_int_equal(ff_mesh_read_file(&b, path, &err), 0);
    assert_int_equal(b.count, a.count);
    assert_true(b.has_attributes);
    /* Nine significant digits give back the same floats, bit for bit. */
    assert_memory_equal(a.pos, b.pos, a.count * 3 * sizeof(float));
    assert_memory_equal(a.nrm, b.nrm, a.count * 3 * sizeof(float));
    assert_memory_equal(a.uv, b.uv, a.count * 2 * sizeof(float));
    ff_mesh_free(&a);
    ff_mesh_free(&b);
    tu_rmdir(dir);
}

static void test_positions_only(void **state)
{
    (void)state;
    ff_mesh m;
    ff_error err;
    assert_int_equal(read_text("3\n0 0 0\n1 0 0\n0 1 0\n", &m, &err), 0);
    assert_int_equal(m.count, 3);
    assert_false(m.has_attributes);
    assert_true(m.pos[3] == 1.0f && m.pos[7] == 1.0f);
    ff_mesh_free(&m);
    /* Windows line endings and trailing blank lines read the same. */
    assert_int_equal(read_text("3\r\n0 0 0\r\n1 0 0\r\n0 1 -2.5e-1\r\n\r\n", &m, &err), 0);
    assert_true(m.pos[8] == -0.25f);
    ff_mesh_free(&m);
    assert_int_equal(read_text("0\n", &m, &err), 0);
    assert_int_equal(m.count, 0);
    ff_mesh_free(&m);
}

static void test_full_layout(void **state)
{
    (void)state;
    ff_mesh m;
    ff_error err;
    const char *t = "3\n0 0 0\n0 0 1\n0 0\n1 0 0\n0 0 1\n1 0\n0 1 0\n0 0 1\n0 1\n";
    assert_int_equal(read_text(t, &m, &err), 0);
    assert_true(m.has_attributes);
    assert_true(m.nrm[2] == 1.0f && m.uv[5] == 1.0f);
    ff_mesh_free(&m);
}

typedef struct bad_case {
    const char *text;
    const char *message;
} bad_case;

static void test_malformed(void **state)
{
    (void)state;
    static const bad_case cases[] = {
        { "", "t.3d:1: empty file: expected the vertex count" },
        { "abc\n", "t.3d:1: does not start like a .3d model (its first line must be the vertex "
                   "count, a whole number)" },
        { "root:x:0:0:root:/root:/bin/bash\n", "t.3d:1: does not start like a .3d model (its first "
                                               "line must be the vertex count, a whole number)" },
        { "-3\n", "t.3d:1: vertex count '-3' is not a whole number" },
        { "3.0\n", "t.3d:1: vertex count '3.0' is not a whole number" },
        { "4\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n", "t.3d:1: vertex count 4 is not a multiple of 3" },
        { "999999\n0 0 0\n", "t.3d:1: vertex count 999999 is more than the file can hold "
                             "(6 bytes follow)" },
        { "6\n0 0 0\n", "t.3d:1: vertex count 6 is more than the file can hold "
                        "(6 bytes follow)" },
        { "1000000000000\n", "t.3d:1: vertex count 1000000000000 exceeds the limit of 100000000" },
        { "3\n0.5 0 0\n1 0 0.25\n", "t.3d:4: file ends early: the header announced 3 vertices" },
        { "3\n0 0 0\n1 0 0 7\n0 1 0\n", "t.3d:3: expected 3 numbers, found more" },
        { "3\n0 0 0\n1 0\n0 1 0\n0 0 1\n", "t.3d:3: expected 3 numbers, found 2" },
        { "3\n0 0 0\n1 x 0\n0 1 0\n", "t.3d:3: 'x' is not a number" },
        { "3\n0 0 0\n1 0 0\n0 1 1,5\n", "t.3d:4: '1,5' is not a number" },
        { "3\n0 0 0\nnan 0 0\n0 1 0\n", "t.3d:3: 'nan' is not a finite number" },
        { "3\n0 0 0\n1 0 0\n0 inf 0\n", "t.3d:4: 'inf' is not a finite number" },
        { "3\n0 0 0\n1e39 0 0\n0 1 0\n", "t.3d:3: '1e39' is not a finite number" },
        { "3\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n", "t.3d:5: unexpected data after the 3 vertices "
                                            "the header announced" },
        { "3\n0 0 0\n0 0 1\n0 0\n1 0 0\n0 0 1\n1\n0 1 0\n0 0 1\n0 1\n",
          "t.3d:7: expected 2 numbers, found 1" },
        { "3\n0 0 0\n0 0 1\n0 0\n1 0 0\n0 0 1\n1 0\n", "t.3d:8: file ends early: the header "
                                                     "announced 3 vertices" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        ff_mesh m;
        ff_error err = { "" };
        print_message("case %zu: %s\n", i, cases[i].message);
        assert_int_equal(read_text(cases[i].text, &m, &err), -1);
        assert_string_equal(err.msg, cases[i].message);
        assert_int_equal(m.count, 0);
        ff_mesh_free(&m);
    }
}

static void test_missing_file(void **state)
{
    (void)state;
    ff_mesh m;
    ff_error err;
    assert_int_equal(ff_mesh_read_file(&m, "/nonexistent/x.3d", &err), -1);
    assert_string_equal(err.msg, "/nonexistent/x.3d: cannot open: No such file or directory");
}

static void test_write_is_atomic(void **state)
{
    (void)state;
    ff_mesh m;
    ff_error err;
    ff_mesh_init(&m, 1);
    assert_int_equal(ff_shape_plane(&m, 1, 1, &err), 0);
    /* A full disk: the write fails and names the file (and /dev/full stays
    ** a device: special files are written in place, not replaced). */
    assert_int_equal(ff_mesh_write_file(&m, "/dev/full", &err), -1);
    assert_string_equal(err.msg, "/dev/full: cannot write output file: No space left on device");
    /* A folder that does not exist: nothing is created. */
    assert_int_equal(ff_mesh_write_file(&m, "/nonexistent/dir/p.3d", &err), -1);
    assert_false(tu_file_exists("/nonexistent/dir/p.3d"));
    ff_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_positions_only),
        cmocka_unit_test(test_full_layout),
        cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_write_is_atomic),
    };
    return cmocka_run_group_tests_name("mesh3d", tests, NULL, NULL);
}
