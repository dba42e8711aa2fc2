/*
** test_render_frame_cli.c: the render-frame command: exit codes and
** messages, no output on error, default and numbered file names, the PPM
** stream, and that a frame of a sequence is the frame rendered alone.
*/
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cmocka.h>

#include "ff_image.h"
#include "testutil.h"

static char dir[64], cwd[4096];

/* Runs render-frame with args from the project folder; captures stderr. */
static int run(const char *args, char *err_text, size_t size)
{
    char cmd[16384], errfile[160];
    snprintf(errfile, sizeof errfile, "%s/stderr.txt", dir);
    /* timeout: a run that hangs fails (status 124) instead of holding the test. */
    snprintf(cmd, sizeof cmd, "cd '%s' && timeout 120 %s/%s %s 2>%s", cwd, cwd, tu_build("render-frame"),
             args, errfile);
    const int st = system(cmd);
    FILE *fp = fopen(errfile, "r");
    size_t n = fp ? fread(err_text, 1, size - 1, fp) : 0;
    if (fp) fclose(fp);
    err_text[n] = '\0';
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int setup(void **state)
{
    (void)state;
    tu_tmpdir(dir, sizeof dir);
    return getcwd(cwd, sizeof cwd) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    tu_rmdir(dir);
    return 0;
}

/* The whole number a shell command wrote into path (an exit status), or -1. */
static int read_number(const char *path)
{
    FILE *fp = fopen(path, "r");
    int n = -1;
    if (fp) {
        if (fscanf(fp, "%d", &n) != 1) n = -1;
        fclose(fp);
    }
    return n;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static void test_usage(void **state)
{
    (void)state;
    char e[4096], args[512];
    assert_int_equal(run("--help >/dev/null", e, sizeof e), 0);
    assert_int_equal(run("", e, sizeof e), 2);
    assert_non_null(strstr(e, "usage: render-frame [options] SCENE.xml"));
    assert_int_equal(run("scenes/lights.xml --size 10x", e, sizeof e), 2);
    assert_string_equal(e, "render-frame: --size '10x' must be WxH, each from 1 to 16384\n");
    assert_int_equal(run("scenes/lights.xml --size 100000x100000", e, sizeof e), 2);
    assert_int_equal(run("scenes/lights.xml --frames 1000000000000", e, sizeof e), 2);
    assert_string_equal(e, "render-frame: --frames '1000000000000' must be a whole number from 1 to 1000000\n");
    assert_int_equal(run("scenes/lights.xml --bogus", e, sizeof e), 2);
    assert_string_equal(e, "render-frame: unknown option '--bogus' (try --help)\n");
    snprintf(args, sizeof args, "scenes/animation.xml --frames 3 -o %s/plain.png", dir);
    assert_int_equal(run(args, e, sizeof e), 2);
    assert_non_null(strstr(e, "needs a numbered name, e.g. frame-%04d.png or frame-####.png"));
    assert_int_equal(run("scenes/lights.xml --eye 1,2", e, sizeof e), 2);
    assert_int_equal(run("scenes/lights.xml --threads 257", e, sizeof e), 2);
    assert_string_equal(e, "render-frame: --threads '257' must be a whole number from 0 to 256 (try --help)\n");
    assert_int_equal(run("scenes/lights.xml --threads ''", e, sizeof e), 2);
    assert_string_equal(e, "render-frame: --threads '' must be a whole number from 0 to 256 (try --help)\n");
    /* 0 is all on one thread; it draws the same bytes as 2. */
    char a0[512], a2[512], p0[128], p2[128];
    snprintf(p0, sizeof p0, "%s/t0.ppm", dir);
    snprintf(p2, sizeof p2, "%s/t2.ppm", dir);
    snprintf(a0, sizeof a0, "scenes/solar_system.xml --size 96x64 --threads 0 -q -o %s", p0);
    snprintf(a2, sizeof a2, "scenes/solar_system.xml --size 96x64 --threads 2 -q -o %s", p2);
    assert_int_equal(run(a0, e, sizeof e), 0);
    assert_int_equal(run(a2, e, sizeof e), 0);
    snprintf(args, sizeof args, "cmp -s %s %s", p0, p2);
    assert_int_equal(system(args), 0);
}

static void test_errors_leave_no_file(void **state)
{
    (void)state;
    char e[4096], args[512], out[128], bad[128];
    snprintf(out, sizeof out, "%s/out.png", dir);
    snprintf(bad, sizeof bad, "%s/bad.xml", dir);
    FILE *fp = fopen(bad, "w");
    fputs("<world>\n  <group><transform><rotate angle='x' y='1'/></transform></group>\n</world>\n", fp);
    fclose(fp);
    snprintf(args, sizeof args, "%s -o %s", bad, out);
    assert_int_equal(run(args, e, sizeof e), 1);
    char expect[512];
    snprintf(expect, sizeof expect, "render-frame: %s:2: <rotate>: attribute 'angle' is not a number: 'x'\n", bad);
    assert_string_equal(e, expect);
    assert_false(tu_file_exists(out));
    /* An existing output stays as it was. */
    fp = fopen(out, "w");
    fputs("keep", fp);
    fclose(fp);
    assert_int_equal(run(args, e, sizeof e), 1);
    assert_int_equal(file_size(out), 4);
    /* A missing scene. */
    snprintf(args, sizeof args, "%s/none.xml -o %s/x.png", dir, dir);
    assert_int_equal(run(args, e, sizeof e), 1);
    snprintf(expect, sizeof expect, "render-frame: %s/none.xml: cannot open: No such file or directory\n", dir);
    assert_string_equal(e, expect);
    /* An output folder that does not exist is made. */
    snprintf(args, sizeof args, "scenes/lights.xml --size 8x8 -o %s/no/such/dir/x.png", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(args, sizeof args, "%s/no/such/dir/x.png", dir);
    assert_true(tu_file_exists(args));
    /* A folder that cannot be made: a file stands where it would go. */
    snprintf(args, sizeof args, "scenes/lights.xml --size 8x8 -o %s/out.png/x.png", dir);
    assert_int_equal(run(args, e, sizeof e), 1);
    assert_non_null(strstr(e, "cannot make its folder"));
    /* Nothing but the files we made is left in the folder: no temporaries. */
    char cmd[256];
    snprintf(cmd, sizeof cmd, "test $(ls -A '%s' | grep -c tmp) -eq 0", dir);
    assert_int_equal(system(cmd), 0);
}

static void test_outputs(void **state)
{
    (void)state;
    char e[4096], args[1024], path[256];
    /* Default name: the scene's, in the current folder. */
    snprintf(args, sizeof args, "--size 40x30 scenes/lights.xml -o %s/lights.ppm", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(path, sizeof path, "%s/lights.ppm", dir);
    assert_int_equal(file_size(path), (long)strlen("P6\n40 30\n255\n") + 40 * 30 * 3);
    char cmd[16384];
    snprintf(cmd, sizeof cmd, "cd '%s' && %s/%s %s/scenes/materials.xml --size 20x10 -q", dir, cwd,
             tu_build("render-frame"), cwd);
    assert_int_equal(system(cmd), 0);
    snprintf(path, sizeof path, "%s/materials.png", dir);
    int w, h;
    uint8_t *rgb;
    ff_error err;
    assert_int_equal(ff_image_load_rgb(path, &w, &h, &rgb, &err), 0);
    assert_true(w == 20 && h == 10);
    free(rgb);
    /* -o - streams PPM frames. */
    snprintf(args, sizeof args, "scenes/animation.xml --size 16x8 --frames 3 -q -o - > %s/stream.ppm", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(path, sizeof path, "%s/stream.ppm", dir);
    assert_int_equal(file_size(path), 3 * ((long)strlen("P6\n16 8\n255\n") + 16 * 8 * 3));
}

static void test_sequence_frames_are_pure(void **state)
{
    (void)state;
    char e[4096], args[1024], a[256], b[256];
    /* Frame numbers are global: at 25 fps, the third frame from t = 1 is
    ** frame 27, at t = 1.08. */
    snprintf(args, sizeof args, "scenes/animation.xml --size 64x48 --time 1 --frames 3 --fps 25 -v -o %s/f-%%03d.png", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    assert_non_null(strstr(e, "frame 27: t = 1.0800 s, 2 models, 2412 triangles, 64x48"));
    snprintf(args, sizeof args, "scenes/animation.xml --size 64x48 --time 1.08 -o %s/single.png", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(a, sizeof a, "%s/f-027.png", dir);
    snprintf(b, sizeof b, "%s/single.png", dir);
    int w1, h1, w2, h2;
    uint8_t *p1, *p2;
    ff_error err;
    assert_int_equal(ff_image_load_rgb(a, &w1, &h1, &p1, &err), 0);
    assert_int_equal(ff_image_load_rgb(b, &w2, &h2, &p2, &err), 0);
    assert_memory_equal(p1, p2, (size_t)w1 * (size_t)h1 * 3);
    free(p1);
    free(p2);
    /* --range gives the same times: frame N at N * 0.04 s. */
    snprintf(args, sizeof args, "scenes/animation.xml --size 64x48 --range 1:1.08:0.04 -o %s/r-%%d.png", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(a, sizeof a, "%s/r-27.png", dir);
    assert_true(tu_file_exists(a));
    snprintf(args, sizeof args, "cmp -s %s/r-27.png %s/single.png", dir, dir);
    assert_int_equal(system(args), 0);
}

static void test_camera_override(void **state)
{
    (void)state;
    char e[4096], args[1024];
    snprintf(args, sizeof args, "scenes/lights.xml --size 32x20 -o %s/c1.png", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(args, sizeof args, "scenes/lights.xml --size 32x20 --eye 5,5,5 --fov 30 -o %s/c2.png", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(args, sizeof args, "cmp -s %s/c1.png %s/c2.png", dir, dir);
    assert_int_not_equal(system(args), 0);
    snprintf(args, sizeof args, "scenes/lights.xml --near 5 --far 2 -o %s/c3.png", dir);
    assert_int_equal(run(args, e, sizeof e), 2);
    assert_string_equal(e, "render-frame: the camera's far plane (2) must lie beyond its near plane (5)\n");
}

/* Every PNG in dir decodes whole; returns how many there are. */
static int complete_frames(const char *d, const char *prefix)
{
    char cmd[512], line[512];
    snprintf(cmd, sizeof cmd, "ls '%s' | grep '^%s'", d, prefix);
    FILE *ls = popen(cmd, "r");
    int n = 0;
    while (ls && fgets(line, sizeof line, ls)) {
        line[strcspn(line, "\n")] = '\0';
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", d, line);
        int w, h;
        uint8_t *rgb;
        ff_error err;
        assert_int_equal(ff_image_load_rgb(path, &w, &h, &rgb, &err), 0);
        free(rgb);
        n++;
    }
    if (ls) pclose(ls);
    return n;
}

static int temporaries(const char *d)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "ls -A '%s' | grep -c 'tmp-' > '%s/count.txt'", d, dir);
    (void)!system(cmd);
    char path[256];
    snprintf(path, sizeof path, "%s/count.txt", dir);
    return read_number(path);
}

static void test_interrupted_sequence(void **state)
{
    (void)state;
    /* Ctrl-C in the middle of a long sequence: exit 130, the frames written
    ** so far complete, no temporary file left. */
    char cmd[16384], seq[128];
    snprintf(seq, sizeof seq, "%s/seq", dir);
    mkdir(seq, 0777);
    snprintf(cmd, sizeof cmd,
             "cd '%s' && { %s/%s scenes/solar_system.xml --size 640x360 --frames 2000 -q "
             "-o %s/f-%%04d.png & pid=$!; sleep 1.5; kill -INT $pid; wait $pid; echo $? > %s/rc.txt; }",
             cwd, cwd, tu_build("render-frame"), seq, dir);
    assert_int_equal(system(cmd), 0);
    char path[256];
    snprintf(path, sizeof path, "%s/rc.txt", dir);
    assert_int_equal(read_number(path), 130);
    const int frames = complete_frames(seq, "f-");
    print_message("interrupted after %d complete frames\n", frames);
    assert_true(frames >= 1 && frames < 2000);
    assert_int_equal(temporaries(seq), 0);
}

/* Every signal that would end the process, once or twice, in the middle
** of a sequence of frames that take long to encode: exit 128 + N, the
** frames written complete, no temporary file left. */
static void test_signals(void **state)
{
    (void)state;
    static const struct { const char *name; int number; int twice; } sigs[] = {
        { "HUP", 1, 0 }, { "QUIT", 3, 0 }, { "USR1", 10, 0 }, { "ALRM", 14, 0 },
        { "TERM", 15, 0 }, { "INT", 2, 1 },
    };
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++) {
        char cmd[16384], seq[128], path[256];
        snprintf(seq, sizeof seq, "%s/sig-%s", dir, sigs[k].name);
        mkdir(seq, 0777);
        snprintf(cmd, sizeof cmd,
                 "cd '%s' && { %s/%s scenes/solar_system.xml --size 1600x1200 --frames 500 -q "
                 "-o %s/f-%%04d.png 2> %s/stderr.txt & pid=$!; sleep 1.2; kill -%s $pid; %s "
                 "wait $pid; echo $? > %s/rc.txt; }",
                 cwd, cwd, tu_build("render-frame"), seq, seq, sigs[k].name,
                 sigs[k].twice ? "sleep 0.05; kill -INT $pid;" : "", seq);
        assert_int_equal(system(cmd), 0);
        snprintf(path, sizeof path, "%s/rc.txt", seq);
        const int rc = read_number(path);
        print_message("SIG%s%s: exit %d, %d complete frames\n", sigs[k].name,
                      sigs[k].twice ? " twice" : "", rc, complete_frames(seq, "f-"));
        /* 128 + N is also what a shell reports for a process the signal
        ** killed: the message shows it was caught and the program stopped. */
        assert_int_equal(rc, 128 + sigs[k].number);
        char text[512] = "", want[128];
        snprintf(path, sizeof path, "%s/stderr.txt", seq);
        FILE *fp = fopen(path, "r");
        assert_non_null(fp);
        size_t got = fread(text, 1, sizeof text - 1, fp);
        text[got] = '\0';
        fclose(fp);
        snprintf(want, sizeof want, "render-frame: SIG%s: stopped after ", sigs[k].name);
        assert_non_null(strstr(text, want));
        assert_int_equal(temporaries(seq), 0);
    }
}

static void test_full_disk(void **state)
{
    (void)state;
    char e[4096], args[1024];
    /* /dev/full: the write fails with the reason, exit 1. */
    assert_int_equal(run("scenes/lights.xml --size 16x16 -o /dev/full", e, sizeof e), 1);
    assert_string_equal(e, "render-frame: /dev/full: cannot write output file: No space left on device\n");
    /* A small file system that fills up during a sequence (needs root to
    ** mount; CI runs as root). The frame that did not fit leaves nothing;
    ** the ones before it are whole. */
    if (getuid() != 0) {
        print_message("not root: the tmpfs part is skipped\n");
        return;
    }
    char mnt[128], cmd[512];
    snprintf(mnt, sizeof mnt, "%s/small", dir);
    mkdir(mnt, 0777);
    snprintf(cmd, sizeof cmd, "mount -t tmpfs -o size=300k tmpfs '%s' 2>/dev/null", mnt);
    if (system(cmd) != 0) {
        print_message("cannot mount a tmpfs here: skipped\n");
        return;
    }
    snprintf(args, sizeof args, "scenes/textures.xml --size 200x150 --frames 40 -o %s/f-%%02d.ppm", mnt);
    const int rc = run(args, e, sizeof e);
    const int frames = complete_frames(mnt, "f-");
    const int temps = temporaries(mnt);
    snprintf(cmd, sizeof cmd, "umount '%s'", mnt);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(rc, 1);
    assert_non_null(strstr(e, "No space left on device"));
    print_message("full after %d frames\n", frames);
    assert_true(frames >= 1 && frames < 40);
    assert_int_equal(temps, 0);
}

/* A FIFO named as the scene, a model or a texture, or as an output that no
** process reads, is refused at once, never waited on; the same for the
** generator's patch file. */
static void test_fifos(void **state)
{
    (void)state;
    char e[4096], args[2048], path[256], expect[1024], d[128];
    snprintf(d, sizeof d, "%s/fifo", dir);
    assert_int_equal(mkdir(d, 0777), 0);
    const char *names[] = { "scene.xml", "m.3d", "t.png", "out.png", "teapot.patch" };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", d, names[i]);
        assert_int_equal(mkfifo(path, 0600), 0);
    }
    snprintf(args, sizeof args, "%s/ok.xml", d);
    FILE *fp = fopen(args, "w");
    fprintf(fp, "<world><group><models><model file='m.3d'/></models></group></world>\n");
    fclose(fp);
    snprintf(path, sizeof path, "%s/tex.xml", d);
    fp = fopen(path, "w");
    fprintf(fp, "<world><group><models><model file='%s/scenes/models/box.3d'><texture "
                "file='t.png'/></model></models></group></world>\n", cwd);
    fclose(fp);
    snprintf(args, sizeof args, "%s/scene.xml -o %s/x.png", d, d);
    assert_int_equal(run(args, e, sizeof e), 1);
    snprintf(expect, sizeof expect, "render-frame: %s/scene.xml: cannot read: not a regular file (a "
                                    "FIFO, device or socket)\n", d);
    assert_string_equal(e, expect);
    snprintf(args, sizeof args, "%s/ok.xml -o %s/x.png", d, d);
    assert_int_equal(run(args, e, sizeof e), 1);
    assert_non_null(strstr(e, "m.3d: cannot read: not a regular file (a FIFO, device or socket)\n"));
    snprintf(args, sizeof args, "%s/tex.xml -o %s/x.png", d, d);
    assert_int_equal(run(args, e, sizeof e), 1);
    assert_non_null(strstr(e, "/t.png: cannot read: not a regular file (a FIFO, device or socket)\n"));
    snprintf(args, sizeof args, "scenes/lights.xml --size 8x8 -o %s/out.png", d);
    assert_int_equal(run(args, e, sizeof e), 1);
    snprintf(expect, sizeof expect, "render-frame: %s/out.png: cannot open output file: a FIFO that "
                                    "no process is reading\n", d);
    assert_string_equal(e, expect);
    /* A FIFO whose reader reads nothing: the write waits, and Ctrl-C stops
    ** it (130, the interruption), not an I/O error. */
    char cmd2[16384];
    snprintf(cmd2, sizeof cmd2, "cd '%s' && rm -f %s/held.ppm && mkfifo %s/held.ppm && "
             "{ sleep 5 < %s/held.ppm & } && sleep 0.3 && { %s/%s scenes/lights.xml --size 800x600 "
             "-o %s/held.ppm 2> %s/held.txt & pid=$!; sleep 1; kill -INT $pid; wait $pid; "
             "echo $? > %s/held.rc; }", cwd, d, d, d, cwd, tu_build("render-frame"), d, d, d);
    assert_int_equal(system(cmd2), 0);
    snprintf(path, sizeof path, "%s/held.rc", d);
    assert_int_equal(read_number(path), 130);
    /* A folder as the scene says so. */
    snprintf(args, sizeof args, "%s -o %s/x.png", d, d);
    assert_int_equal(run(args, e, sizeof e), 1);
    snprintf(expect, sizeof expect, "render-frame: %s: cannot read: is a folder, not a file\n", d);
    assert_string_equal(e, expect);
    /* The generator's patch file. */
    char cmd[16384];
    snprintf(cmd, sizeof cmd, "timeout 10 %s/%s patch %s/teapot.patch 4 %s/t.3d 2>/dev/null; "
             "test $? -eq 1", cwd, tu_build("generator"), d, d);
    assert_int_equal(system(cmd), 0);
    snprintf(path, sizeof path, "%s/x.png", d);
    assert_false(tu_file_exists(path));
}

/* No file the user did not ask to replace is lost: without -o an existing
** file of the default name stays; no output may be one of the inputs. */
static void test_no_clobber(void **state)
{
    (void)state;
    char e[4096], args[2048], path[256], expect[1024], cmd[16384];
    snprintf(path, sizeof path, "%s/lights.png", dir);
    FILE *fp = fopen(path, "w");
    fputs("the teachers' screenshot", fp);
    fclose(fp);
    snprintf(cmd, sizeof cmd, "cd '%s' && %s/%s %s/scenes/lights.xml --size 8x8 2> stderr.txt; "
             "test $? -eq 1", dir, cwd, tu_build("render-frame"), cwd);
    assert_int_equal(system(cmd), 0);
    assert_int_equal(file_size(path), (long)strlen("the teachers' screenshot"));
    snprintf(path, sizeof path, "%s/stderr.txt", dir);
    fp = fopen(path, "r");
    assert_non_null(fp);
    assert_non_null(fgets(e, sizeof e, fp));
    fclose(fp);
    assert_string_equal(e, "render-frame: lights.png exists; not replacing it without -o (give -o "
                           "lights.png to replace it, or -o another name)\n");
    /* With -o it is replaced, as asked. */
    snprintf(args, sizeof args, "scenes/lights.xml --size 8x8 -o %s/lights.png", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(path, sizeof path, "%s/lights.png", dir);
    assert_int_equal(file_size(path) > 0 && file_size(path) != (long)strlen("the teachers' screenshot"), 1);
    /* The scene itself, however it is spelt, and a model. */
    snprintf(path, sizeof path, "%s/self.xml", dir);
    snprintf(cmd, sizeof cmd, "cp scenes/lights.xml '%s'", path);
    assert_int_equal(system(cmd), 0);
    const long before = file_size(path);
    snprintf(args, sizeof args, "%s --search scenes -o %s/./self.xml", path, dir);
    assert_int_equal(run(args, e, sizeof e), 1);
    snprintf(expect, sizeof expect, "render-frame: %s/./self.xml is the scene; not writing an image "
                                    "over it (choose another name with -o)\n", dir);
    assert_string_equal(e, expect);
    assert_int_equal(file_size(path), before);
    const long model = file_size("scenes/models/sphere.3d");
    assert_int_equal(run("scenes/lights.xml -o scenes/models/../models/sphere.3d", e, sizeof e), 1);
    assert_string_equal(e, "render-frame: scenes/models/../models/sphere.3d is a model of the "
                           "scene; not writing an image over it (choose another name with -o)\n");
    assert_int_equal(file_size("scenes/models/sphere.3d"), model);
}

/* GNU options: --opt=value, bundled short options, -oFILE, --, unambiguous
** abbreviations, repeated --search; options with no effect are errors. */
static void test_gnu_options(void **state)
{
    (void)state;
    char e[4096], args[2048], path[256];
    snprintf(args, sizeof args, "--size=24x16 -qv -o%s/g1.png --wire --thr=0 -- scenes/lights.xml", dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    assert_non_null(strstr(e, "frame 0: t = 0.0000 s"));
    snprintf(path, sizeof path, "%s/g1.png", dir);
    assert_true(tu_file_exists(path));
    assert_int_equal(run("scenes/lights.xml --s 8x8", e, sizeof e), 2);
    assert_non_null(strstr(e, "option '--s' is ambiguous: --size, --start, --step"));
    assert_int_equal(run("scenes/lights.xml --szie 8x8", e, sizeof e), 2);
    assert_string_equal(e, "render-frame: unknown option '--szie'; did you mean '--size'? (try --help)\n");
    assert_int_equal(run("scenes/lights.xml --fps 30", e, sizeof e), 2);
    assert_non_null(strstr(e, "--fps has no effect on a single frame"));
    snprintf(args, sizeof args, "scenes/lights.xml --quality 50 -o %s/q.png", dir);
    assert_int_equal(run(args, e, sizeof e), 2);
    assert_non_null(strstr(e, "--quality is for JPEG output"));
    snprintf(args, sizeof args, "scenes/lights.xml -o %s/q.gif", dir);
    assert_int_equal(run(args, e, sizeof e), 2);
    assert_non_null(strstr(e, "unknown image type"));
    /* Every format the name asks for, by its bytes. */
    static const struct { const char *ext; const char *magic; size_t n; } formats[] = {
        { "png", "\x89PNG", 4 }, { "PPM", "P6", 2 }, { "jpg", "\xff\xd8\xff", 3 },
        { "jpeg", "\xff\xd8\xff", 3 }, { "bmp", "BM", 2 }, { "pnm", "P6", 2 },
    };
    for (size_t i = 0; i < sizeof formats / sizeof formats[0]; i++) {
        snprintf(args, sizeof args, "scenes/lights.xml --size 16x8 -o %s/f.%s%s", dir, formats[i].ext,
                 formats[i].magic[1] == '\xd8' ? " --quality 80" : "");
        assert_int_equal(run(args, e, sizeof e), 0);
        snprintf(path, sizeof path, "%s/f.%s", dir, formats[i].ext);
        FILE *fp = fopen(path, "rb");
        char head[8] = "";
        assert_non_null(fp);
        assert_true(fread(head, 1, formats[i].n, fp) == formats[i].n);
        fclose(fp);
        assert_memory_equal(head, formats[i].magic, formats[i].n);
    }
    /* --search twice: the model is found in the second folder. */
    char sub[128], cmd[8192];
    snprintf(sub, sizeof sub, "%s/s2", dir);
    snprintf(cmd, sizeof cmd, "mkdir -p %s && %s/%s sphere 1 8 8 %s/only.3d && printf '<world><group>"
             "<models><model file=\"only.3d\"/></models></group></world>' > %s/find.xml", sub, cwd,
             tu_build("generator"), sub, dir);
    assert_int_equal(system(cmd), 0);
    snprintf(args, sizeof args, "%s/find.xml --size 8x8 --search /nonexistent -I %s -o %s/found.png",
             dir, sub, dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    /* --strict: a warning is an error. */
    snprintf(cmd, sizeof cmd, "printf '<world><group colour=\"red\"><models><model file=\"%s/"
             "scenes/models/box.3d\"/></models></group></world>' > %s/warn.xml", cwd, dir);
    assert_int_equal(system(cmd), 0);
    snprintf(args, sizeof args, "%s/warn.xml --size 8x8 -o %s/w.png", dir, dir);
    assert_int_equal(run(args, e, sizeof e), 0);
    snprintf(args, sizeof args, "%s/warn.xml --size 8x8 --strict -o %s/w2.png", dir, dir);
    assert_int_equal(run(args, e, sizeof e), 1);
    assert_non_null(strstr(e, "render-frame: error (--strict): "));
    assert_non_null(strstr(e, "unknown attribute 'colour' ignored"));
    snprintf(path, sizeof path, "%s/w2.png", dir);
    assert_false(tu_file_exists(path));
    assert_int_equal(run("scenes/lights.xml --strict --lenient", e, sizeof e), 2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_interrupted_sequence),
        cmocka_unit_test(test_signals),
        cmocka_unit_test(test_full_disk),
        cmocka_unit_test(test_usage),
        cmocka_unit_test(test_errors_leave_no_file),
        cmocka_unit_test(test_outputs),
        cmocka_unit_test(test_sequence_frames_are_pure),
        cmocka_unit_test(test_camera_override),
        cmocka_unit_test(test_fifos),
        cmocka_unit_test(test_no_clobber),
        cmocka_unit_test(test_gnu_options),
    };
    return cmocka_run_group_tests_name("render_frame_cli", tests, setup, teardown);
}
