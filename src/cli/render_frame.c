/*
** render-frame: renders a scene of the assignment's engine to an image, or a
** range of times to a numbered sequence of images (see --help and
** doc/render-frame.1). A thin front end: options here, everything else in
** the library (ff_scene.h, ff.h, ff_image.h).
*/
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "ff.h"
#include "ff_compare.h"
#include "ff_gl.h"
#include "ff_image.h"
#include "ff_scene.h"
#include "interrupt.h"

#define MAX_FRAMES 1000000L

static const char usage[] =
    "usage: render-frame SCENE.xml [options]\n"
    "\n"
    "Renders a scene (either XML dialect of the assignment: <world> or <scene>)\n"
    "as OpenGL 1.x fixed-function rendering would, without a GPU.\n"
    "\n"
    "output:\n"
    "  -o FILE              PNG, or PPM if FILE ends in .ppm; '-' writes PPM to\n"
    "                       standard output. Default: SCENE.png in this folder,\n"
    "                       never replacing a file that exists. No output may be\n"
    "                       a file the scene is read from\n"
    "  --size WxH           image size (default: the file's <window>, else 800x800)\n"
    "time:\n"
    "  --time T             the time in seconds (default 0)\n"
    "  --frames N --fps F   N frames from --time on, 1/F seconds apart (default 25 fps)\n"
    "  --range A:B:S        frames at times A, A+S, ... up to B (inclusive)\n"
    "                       For sequences FILE holds one %%d (e.g. out/frame-%%04d.png);\n"
    "                       with -o - the frames are one PPM stream.\n"
    "camera (overrides the file's; without any, the whole scene is framed):\n"
    "  --eye X,Y,Z --at X,Y,Z --up X,Y,Z --fov DEG --near N --far F\n"
    "look:\n"
    "  --axes, --no-axes    draw the X (red), Y (green), Z (blue) axes, or not\n"
    "  --wireframe          white edges, unlit, back faces culled (the assignment's look)\n"
    "  --background R,G,B   clear colour, each 0 to 1 (default 0,0,0)\n"
    "speed:\n"
    "  --threads N          threads that draw besides the one that reads the scene,\n"
    "                       which transforms and bins meanwhile, as llvmpipe's\n"
    "                       LP_NUM_THREADS (default: the number of cores); 0: all\n"
    "                       on one thread. At most as many at work at once as\n"
    "                       there are cores. The output is the same bytes for any N\n"
    "files:\n"
    "  --search DIR         another folder to look for models and textures in\n"
    "  --lenient            recover from XML that is not well-formed (with a warning)\n"
    "  --sandbox            for scenes nobody checked: read models and textures only\n"
    "                       from the scene's folder and --search, below them (no\n"
    "                       absolute names, no '..', no symbolic link leading out)\n"
    "  --max-texels N       the most texels all the scene's textures may hold\n"
    "                       (default 268435456: 1 GiB decoded)\n"
    "  --max-vertices N     the most vertices all its models may hold (default 100000000)\n"
    "checking:\n"
    "  --check REF          compare the frame with the image REF under the project's\n"
    "                       rule (99.9 %% of pixels within 2/255, mean below 0.5/255;\n"
    "                       ffcompare(1) has the other rules) and print one line of\n"
    "                       figures; the size defaults to REF's, and no image is\n"
    "                       written unless -o is given\n"
    "other:\n"
    "  -q, --quiet          no warnings, no progress\n"
    "  -v, --verbose        a line per frame: what was drawn and how long it took\n"
    "  -h, --help           this text;  --version  the version\n"
    "\n"
    "Exit status: 0 done, 1 an error in the scene or a file, 2 bad usage, 3 the\n"
    "frame does not match --check's reference, 128+N stopped by signal N (130:\n"
    "Ctrl-C; the frames written are complete, the one being made is not\n"
    "written). On an error no output file is written or left half-written.\n";


static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "render-frame: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (try --help)\n");
    return 2;
}

static int parse_double(const char *s, double *out)
{
    char *end;
    errno = 0;
    const double v = strtod(s, &end);
    /* Finite and representable as a float, as every number in a scene. */
    if (end == s || *end || errno == ERANGE || !isfinite(v) || !isfinite((float)v)) return -1;
    *out = v;
    return 0;
}

static int parse_vec3(const char *s, double out[3])
{
    char buf[256];
    if (strlen(s) >= sizeof buf) return -1;
    strcpy(buf, s);
    char *save = NULL, *tok = strtok_r(buf, ",", &save);
    for (int k = 0; k < 3; k++) {
        if (!tok || parse_double(tok, &out[k])) return -1;
        tok = strtok_r(NULL, ",", &save);
    }
    return tok ? -1 : 0;
}

/* A pattern for frame files must hold exactly one integer conversion:
** %d, %Nd or %0Nd (%% for a percent sign). */
static int check_pattern(const char *p)
{
    int conversions = 0;
    for (const char *c = p; *c; c++) {
        if (*c != '%') continue;
        if (c[1] == '%') { c++; continue; }
        c++;
        while (*c >= '0' && *c <= '9') c++;
        if (*c != 'd') return -1;
        conversions++;
    }
    return conversions == 1 ? 0 : -1;
}

typedef struct options {
    const char *scene, *output, *search, *check;
    int width, height, lenient, quiet, verbose, axes, wireframe, threads, threads_set, sandbox;
    unsigned long long max_texels, max_vertices;
    double time, fps, range[3];
    long frames;
    int have_range, have_frames;
    double eye[3], at[3], up[3], fov, znear, zfar;
    int have_eye, have_at, have_up, have_fov, have_near, have_far;
    float background[3];
} options;

static int parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    o->axes = -1;
    o->fps = 25;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEED() do { if (!v) return usage_error("%s needs a value", a); i++; } while (0)
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            exit(0);
        } else if (!strcmp(a, "--version")) {
            printf("render-frame %s\n", ff_version());
            exit(0);
        } else if (!strcmp(a, "-o")) {
            NEED();
            o->output = v;
        } else if (!strcmp(a, "--size")) {
            NEED();
            char *x;
            long w = strtol(v, &x, 10), h = (*x == 'x' || *x == 'X') ? strtol(x + 1, &x, 10) : 0;
            if (*x || w < 1 || h < 1 || w > FF_MAX_SIZE || h > FF_MAX_SIZE) {
                fprintf(stderr, "render-frame: --size '%s' must be WxH, each from 1 to %d\n", v,
                        FF_MAX_SIZE);
                return 2;
            }
            if (w * h > FF_MAX_PIXELS) {
                fprintf(stderr, "render-frame: --size '%s' is %ld pixels; the limit is %d\n", v,
                        w * h, FF_MAX_PIXELS);
                return 2;
            }
            o->width = (int)w;
            o->height = (int)h;
        } else if (!strcmp(a, "--time")) {
            NEED();
            if (parse_double(v, &o->time)) return usage_error("--time '%s' is not a number", v);
        } else if (!strcmp(a, "--frames")) {
            NEED();
            char *x;
            errno = 0;
            o->frames = strtol(v, &x, 10);
            if (*x || errno || o->frames < 1 || o->frames > MAX_FRAMES) {
                fprintf(stderr, "render-frame: --frames '%s' must be a whole number from 1 to "
                                "%ld\n", v, MAX_FRAMES);
                return 2;
            }
            o->have_frames = 1;
        } else if (!strcmp(a, "--fps")) {
            NEED();
            if (parse_double(v, &o->fps) || !(o->fps > 0))
                return usage_error("--fps '%s' must be a positive number", v);
        } else if (!strcmp(a, "--range")) {
            NEED();
            char buf[256];
            snprintf(buf, sizeof buf, "%s", v);
            char *save = NULL, *t1 = strtok_r(buf, ":", &save), *t2 = strtok_r(NULL, ":", &save);
            char *t3 = strtok_r(NULL, ":", &save);
            if (!t1 || !t2 || !t3 || strtok_r(NULL, ":", &save) || parse_double(t1, &o->range[0]) ||
                parse_double(t2, &o->range[1]) || parse_double(t3, &o->range[2]) ||
                !(o->range[2] > 0) || o->range[1] < o->range[0])
                return usage_error("--range '%s' must be START:END:STEP with STEP > 0 and END >= START", v);
            const double n = floor((o->range[1] - o->range[0]) / o->range[2] + 1e-9) + 1;
            if (n > MAX_FRAMES) {
                fprintf(stderr, "render-frame: --range '%s' makes %.0f frames; the limit is %ld\n",
                        v, n, MAX_FRAMES);
                return 2;
            }
            o->frames = (long)n;
            o->have_range = 1;
        } else if (!strcmp(a, "--eye") || !strcmp(a, "--at") || !strcmp(a, "--up")) {
            NEED();
            double *dst = a[2] == 'e' ? o->eye : a[2] == 'a' ? o->at : o->up;
            if (parse_vec3(v, dst)) return usage_error("'%s' needs X,Y,Z", a);
            if (a[2] == 'e') o->have_eye = 1;
            else if (a[2] == 'a') o->have_at = 1;
            else o->have_up = 1;
        } else if (!strcmp(a, "--fov") || !strcmp(a, "--near") || !strcmp(a, "--far")) {
            NEED();
            double d;
            if (parse_double(v, &d)) return usage_error("'%s' needs a number", a);
            if (a[2] == 'f' && a[3] == 'o') {
                if (!(d > 0 && d < 180)) return usage_error("--fov '%s' must be between 0 and 180", v);
                o->fov = d;
                o->have_fov = 1;
            } else if (a[2] == 'n') {
                if (!(d > 0)) return usage_error("--near '%s' must be positive", v);
                o->znear = d;
                o->have_near = 1;
            } else {
                o->zfar = d;
                o->have_far = 1;
            }
        } else if (!strcmp(a, "--axes")) {
            o->axes = 1;
        } else if (!strcmp(a, "--no-axes")) {
            o->axes = 0;
        } else if (!strcmp(a, "--wireframe")) {
            o->wireframe = 1;
        } else if (!strcmp(a, "--background")) {
            NEED();
            double c[3];
            if (parse_vec3(v, c) || c[0] < 0 || c[0] > 1 || c[1] < 0 || c[1] > 1 || c[2] < 0 || c[2] > 1)
                return usage_error("--background '%s' needs R,G,B, each from 0 to 1", v);
            for (int k = 0; k < 3; k++) o->background[k] = (float)c[k];
        } else if (!strcmp(a, "--threads")) {
            NEED();
            char *x;
            const long n = strtol(v, &x, 10);
            if (*x || x == v || n < 0 || n > 256)
                return usage_error("--threads '%s' must be a whole number from 0 to 256", v);
            o->threads = (int)n;
            o->threads_set = 1;
        } else if (!strcmp(a, "--search")) {
            NEED();
            o->search = v;
        } else if (!strcmp(a, "--check")) {
            NEED();
            o->check = v;
        } else if (!strcmp(a, "--max-texels") || !strcmp(a, "--max-vertices")) {
            NEED();
            char *x;
            errno = 0;
            const unsigned long long n = strtoull(v, &x, 10);
            if (*x || x == v || v[0] == '-' || errno || n < 1)
                return usage_error("'%s' needs a whole number from 1", a);
            if (a[6] == 't') o->max_texels = n;
            else o->max_vertices = n;
        } else if (!strcmp(a, "--sandbox")) {
            o->sandbox = 1;
        } else if (!strcmp(a, "--lenient")) {
            o->lenient = 1;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            o->quiet = 1;
        } else if (!strcmp(a, "-v") || !strcmp(a, "--verbose")) {
            o->verbose = 1;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (!o->scene) {
            o->scene = a;
        } else {
            return usage_error("more than one scene given ('%s')", a);
        }
#undef NEED
    }
    if (!o->scene) {
        fputs(usage, stderr);
        return 2;
    }
    if (o->have_frames && o->have_range) return usage_error("%s", "--frames and --range together");
    if (!o->have_frames && !o->have_range) o->frames = 1;
    if (o->check && o->frames > 1)
        return usage_error("%s", "--check compares one frame, not a sequence");
    return 0;
}

/* Default output: the scene's name with .png (or -%04d.png), in this folder. */
static void default_output(const char *scene, int sequence, char *out, size_t size)
{
    const char *base = strrchr(scene, '/');
    base = base ? base + 1 : scene;
    const char *dot = strrchr(base, '.');
    const int len = dot ? (int)(dot - base) : (int)strlen(base);
    snprintf(out, size, sequence ? "%.*s-%%04d.png" : "%.*s.png", len, base);
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(long done, long total, double elapsed)
{
    const int width = 30, filled = (int)(width * done / total);
    fprintf(stderr, "\r[%.*s%*s] %ld/%ld frames, %.2f s/frame ", filled,
            "##############################", width - filled, "", done, total,
            done ? elapsed / (double)done : 0.0);
    if (done == total) fputc('\n', stderr);
}

/* Whether path names a file the scene was read from (the same file by
** device and inode, however it is spelt): its kind, or NULL. */
static const char *input_kind(const ff_scene *scene, const char *path)
{
    struct stat out, in;
    if (stat(path, &out) != 0) return NULL;
    if (stat(scene->path, &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
        return "the scene";
    for (size_t i = 0; i < scene->mesh_count; i++)
        if (stat(scene->mesh_paths[i], &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            return "a model of the scene";
    for (size_t i = 0; i < scene->texture_count; i++)
        if (scene->textures[i].path && stat(scene->textures[i].path, &in) == 0 &&
            in.st_dev == out.st_dev && in.st_ino == out.st_ino)
            return "a texture of the scene";
    return NULL;
}

/* Before anything is drawn: no output file may be one the scene was read
** from, and without -o no existing file is replaced (the default name is a
** guess; in the assignment's folders it is the teachers' screenshot). */
static int check_outputs(const options *o, const ff_scene *scene, const char *output, int sequence)
{
    for (long i = 0; i < (sequence ? o->frames : 1); i++) {
        char name[4096];
        if (sequence) snprintf(name, sizeof name, output, (int)i);
        else snprintf(name, sizeof name, "%s", output);
        const char *kind = input_kind(scene, name);
        if (kind) {
            fprintf(stderr, "render-frame: %s is %s; not writing an image over it (choose "
                            "another name with -o)\n", name, kind);
            return 1;
        }
        struct stat st;
        if (!o->output && stat(name, &st) == 0) {
            fprintf(stderr, "render-frame: %s exists; not replacing it without -o (give -o %s "
                            "to replace it, or -o another name)\n", name, name);
            return 1;
        }
    }
    return 0;
}

/* --check: the frame against the reference, one line on standard output;
** 0 when the project's rule holds, 3 when not. */
static int check_frame(const options *o, const uint8_t *rgb, int w, int h, const uint8_t *ref,
                       int ref_w, int ref_h)
{
    const ff_compare_rule rule = FF_COMPARE_RULE_PROJECT;
    if (w > ref_w || h > ref_h) {
        printf("differ: sizes %dx%d and %dx%d cannot be compared  %s %s\n", w, h, ref_w, ref_h,
               o->scene, o->check);
        return 3;
    }
    ff_compare_stats st;
    ff_compare_rgb(rgb, w, h, ref, ref_w, 0, 0, rule.tolerance, &st);
    char line[512];
    ff_compare_describe(&rule, &st, line, sizeof line);
    printf("%s  %s %s\n", line, o->scene, o->check);
    return ff_compare_holds(&rule, &st) ? 0 : 3;
}

int main(int argc, char **argv)
{
    cli_catch_signals();
    options o;
    int rc = parse_args(argc, argv, &o);
    if (rc) return rc;
    const int sequence = o.frames > 1;
    char default_name[1024];
    const char *output = o.output;
    /* --check: the reference first, so that its size is the frame's. */
    int ref_w = 0, ref_h = 0;
    uint8_t *ref = NULL;
    ff_error err;
    if (o.check && ff_image_load_rgb(o.check, &ref_w, &ref_h, &ref, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        return 1;
    }
    if (o.check && !o.width) {
        o.width = ref_w;
        o.height = ref_h;
    }
    if (!output && !o.check) {
        default_output(o.scene, sequence, default_name, sizeof default_name);
        output = default_name;
    }
    const int to_stdout = output && !strcmp(output, "-");
    if (sequence && !to_stdout && check_pattern(output) != 0) {
        fprintf(stderr, "render-frame: -o '%s': a sequence of %ld frames needs a file name with "
                        "one %%d in it, e.g. frame-%%04d.png\n", output, o.frames);
        free(ref);
        return 2;
    }
    if (to_stdout && isatty(STDOUT_FILENO)) {
        fprintf(stderr, "render-frame: -o - would write binary PPM to a terminal; redirect it\n");
        free(ref);
        return 2;
    }

    ff_scene scene;
    ff_load_options lo = { .lenient = o.lenient, .search_dir = o.search, .sandbox = o.sandbox,
                           .max_texels = o.max_texels, .max_vertices = o.max_vertices };
    if (ff_scene_load(&scene, o.scene, &lo, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        free(ref);
        return 1;
    }
    if (!o.quiet)
        for (size_t i = 0; i < scene.warning_count; i++)
            fprintf(stderr, "render-frame: warning: %s\n", scene.warnings[i]);
    if (output && !to_stdout && check_outputs(&o, &scene, output, sequence) != 0) {
        ff_scene_free(&scene);
        free(ref);
        return 1;
    }
    const int W = o.width ? o.width : scene.width ? scene.width : 800;
    const int H = o.width ? o.height : scene.height ? scene.height : 800;

    ff_context *ctx;
    if (ff_context_create(&ctx, W, H, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        ff_scene_free(&scene);
        free(ref);
        return 1;
    }
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    ff_set_threads(ctx, o.threads_set ? o.threads : (int)(cores > 0 ? (cores < 64 ? cores : 64) : 1));
    ff_gl gl;
    ff_gl_ours(&gl, ctx);
    ff_scene_textures tex;
    if (ff_scene_upload(&scene, &gl, &tex, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        ff_context_destroy(ctx);
        ff_scene_free(&scene);
        free(ref);
        return 1;
    }
    uint8_t *rgb = malloc((size_t)W * (size_t)H * 3);
    if (!rgb) {
        fprintf(stderr, "render-frame: out of memory for a %dx%d frame\n", W, H);
        ff_scene_textures_free(&tex);
        ff_context_destroy(ctx);
        ff_scene_free(&scene);
        free(ref);
        return 1;
    }
    const int show_progress = sequence && !o.quiet && isatty(STDERR_FILENO);
    size_t models, tris;
    ff_scene_count(&scene, &models, &tris);
    const double start = now();
    long done = 0;
    rc = 0;
    for (long i = 0; i < o.frames && !cli_interrupted(); i++) {
        ff_frame f;
        memset(&f, 0, sizeof f);
        f.time = o.have_range ? o.range[0] + (double)i * o.range[2] : o.time + (double)i / o.fps;
        f.width = W;
        f.height = H;
        f.axes = o.axes >= 0 ? o.axes : scene.axes > 0;
        f.wireframe = o.wireframe;
        memcpy(f.background, o.background, sizeof f.background);
        ff_scene_default_camera(&scene, f.time, (double)W / H, &f.camera);
        if (o.have_eye) memcpy(f.camera.position, o.eye, sizeof o.eye);
        if (o.have_at) memcpy(f.camera.look_at, o.at, sizeof o.at);
        if (o.have_up) memcpy(f.camera.up, o.up, sizeof o.up);
        if (o.have_fov) f.camera.fov = o.fov;
        if (o.have_near) f.camera.znear = o.znear;
        if (o.have_far) f.camera.zfar = o.zfar;
        if (!(f.camera.zfar > f.camera.znear)) {
            fprintf(stderr, "render-frame: the camera's far plane (%g) must lie beyond its near "
                            "plane (%g)\n", f.camera.zfar, f.camera.znear);
            rc = 2;
            break;
        }
        const double t0 = now();
        ff_scene_draw(&scene, &gl, &tex, &f);
        ff_read_rgb(ctx, rgb);
        const double t1 = now();
        if (cli_interrupted()) break;       /* an interrupted frame is not written */
        if (ref) {
            rc = check_frame(&o, rgb, W, H, ref, ref_w, ref_h);
        }
        if (!output) {
            /* --check without -o: nothing to write. */
        } else if (to_stdout) {
            if (ff_image_write_ppm_stream(stdout, rgb, W, H) != 0 || fflush(stdout) != 0) {
                fprintf(stderr, "render-frame: standard output: write error\n");
                rc = 1;
                break;
            }
        } else {
            char name[4096];
            if (sequence) snprintf(name, sizeof name, output, (int)i);
            else snprintf(name, sizeof name, "%s", output);
            if (ff_image_write(name, rgb, W, H, &err) != 0) {
                fprintf(stderr, "render-frame: %s\n", err.msg);
                rc = 1;
                break;
            }
        }
        done++;
        if (o.verbose)
            fprintf(stderr, "render-frame: frame %ld: t = %.4f s, %zu models, %zu triangles, "
                            "%dx%d, %.1f ms\n", i, f.time, models, tris, W, H, 1000 * (t1 - t0));
        if (show_progress) progress(done, o.frames, now() - start);
    }
    if (cli_interrupted() && rc == 0) {
        fprintf(stderr, "\nrender-frame: %s: stopped after %ld of %ld frames (those are "
                        "complete)\n", cli_signal_name(cli_interrupted()), done, o.frames);
        rc = 128 + cli_interrupted();
    }
    free(rgb);
    free(ref);
    ff_scene_textures_free(&tex);
    ff_context_destroy(ctx);
    ff_scene_free(&scene);
    return rc;
}
