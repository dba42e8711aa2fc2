/*
** render-frame: renders a scene of the assignment's engine to an image, or
** a range of frames to a numbered sequence of images (see --help and
** doc/render-frame.1). A thin front end: options here, the frame plan in
** frames.c, everything else in the library (ff_scene.h, ff.h, ff_image.h).
*/
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <getopt.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "ff.h"
#include "ff_compare.h"
#include "ff_file.h"
#include "ff_gl.h"
#include "ff_image.h"
#include "ff_scene.h"
#include "../io/suggest.h"
#include "../io/text.h"
#include "frames.h"
#include "interrupt.h"
#include "writer.h"

/* In two parts: C compilers need only take string literals of 4095 bytes. */
static const char usage[] =
    "usage: render-frame [options] SCENE.xml\n"
    "\n"
    "Renders a scene (either XML dialect of the assignment: <world> or <scene>)\n"
    "as OpenGL 1.x fixed-function rendering would, without a GPU.\n"
    "\n"
    "output:\n"
    "  -o, --output FILE    .png, .ppm or .pnm, .jpg or .jpeg, .bmp, .tga (by the\n"
    "                       extension; none: PNG); '-' writes a PPM stream to standard\n"
    "                       output. Default: SCENE.png here (SCENE-####.png for a\n"
    "                       sequence), never replacing a file that exists. No output\n"
    "                       may be a file the scene is read from; missing folders\n"
    "                       are made\n"
    "      --quality Q      JPEG quality, 1 to 100 (default 90)\n"
    "      --png-level N    PNG compression, 1 (fastest, the default) to 9 (smallest);\n"
    "                       the bytes are the same on every run for a given level\n"
    "      --y4m            with -o -: a YUV4MPEG2 video stream that carries the frame\n"
    "                       rate (ffmpeg -i - out.mp4) instead of PPM frames\n"
    "      --size WxH       image size (default: the file's <window>, else 800x800)\n"
    "time (frame N is at time OFFSET + N / FPS; names hold N: %d, %04d or ####):\n"
    "  -t, --time T         the time of a single frame, or of the first of --frames\n"
    "                       (default 0)\n"
    "      --frames N       N frames from --time on\n"
    "      --start N, --end N, --step N\n"
    "                       frames N to M (inclusive), every step (default 1)\n"
    "      --frame N        frame N alone\n"
    "      --fps F          frames per second (default 25)\n"
    "      --time-offset T  the time of frame 0 (default 0)\n"
    "      --range A:B:S    frames at times A, A+S, ... up to B; frame N at time N*S\n"
    "farms:\n"
    "      --shard K/N      the K-th of N interleaved parts of the frames (1 <= K <= N)\n"
    "      --contiguous     with --shard: the K-th of N runs of consecutive frames\n"
    "      --skip-existing  leave out frames whose file exists (files are only ever\n"
    "                       there complete), e.g. to rerun a task that was killed\n"
    "      --manifest FILE  one line a frame: number, time, file, SHA-256, milliseconds\n"
    ;
static const char usage_more[] =
    "camera (overrides the file's; without any, the whole scene is framed):\n"
    "      --eye X,Y,Z --at X,Y,Z --up X,Y,Z --fov DEG --near N --far F\n"
    "look:\n"
    "      --axes, --no-axes  draw the X (red), Y (green), Z (blue) axes, or not\n"
    "      --wireframe      white edges, unlit, back faces culled (the assignment's look)\n"
    "      --background R,G,B  clear colour, each 0 to 1 (default 0,0,0)\n"
    "speed:\n"
    "      --threads N      threads that draw besides the one that reads the scene,\n"
    "                       which transforms and bins meanwhile, as llvmpipe's\n"
    "                       LP_NUM_THREADS (default: the number of cores); 0: all\n"
    "                       on one thread. At most as many at work at once as\n"
    "                       there are cores. The output is the same bytes for any N\n"
    "      --view NAME      a stage instead of the colour: depth, normals, uv, mip,\n"
    "                       overdraw, triangles, ambient, diffuse, specular,\n"
    "                       emission (drawn by the reference pipeline), tiles (the\n"
    "                       fast one's tiles and threads); the legend on standard\n"
    "                       error\n"
    "      --mistake NAME   draw as an engine with a classic mistake would:\n"
    "                       affine-texturing, normals-no-inverse-transpose,\n"
    "                       normals-not-renormalised, wrong-winding, no-depth-test,\n"
    "                       texture-not-flipped, no-mipmaps (doc/mistakes.md)\n"
    "      --explain X,Y    the history of pixel X,Y (from the top-left): every\n"
    "                       fragment that reached it, with the numbers of each\n"
    "                       stage, on standard output (drawn by the reference\n"
    "                       pipeline; standard error if the image goes there)\n"
    "      --reference      draw with the reference pipeline (src/reference/): one\n"
    "                       triangle and one pixel at a time, plain C, one thread;\n"
    "                       slow, and the same bytes\n"
    "files:\n"
    "  -I, --search DIR     another folder to look for models and textures in (may\n"
    "                       be given more than once; looked in in that order)\n"
    "      --lenient        recover from XML that is not well-formed (with a warning)\n"
    "      --strict         every warning and repair is an error: for graders who\n"
    "                       want clean files\n"
    "      --sandbox        for scenes nobody checked: read models and textures only\n"
    "                       from the scene's folder and --search, below them (no\n"
    "                       absolute names, no '..', no symbolic link leading out)\n"
    "      --max-texels N   the most texels all the scene's textures may hold\n"
    "                       (default 268435456: 1 GiB decoded)\n"
    "      --max-vertices N the most vertices all its models may hold (default 100000000)\n"
    "checking:\n"
    "      --check REF      compare the frame with the image REF under the project's\n"
    "                       rule (99.9 % of pixels within 2/255, mean below 0.5/255;\n"
    "                       ffcompare(1) has the other rules) and print one line of\n"
    "                       figures; the size defaults to REF's, and no image is\n"
    "                       written unless -o is given\n"
    "other:\n"
    "  -q, --quiet          no warnings, no progress\n"
    "  -v, --verbose        a line per frame: what was drawn and how long it took\n"
    "  -h, --help           this text\n"
    "  -V, --version        the version\n"
    "Long options may be shortened while they stay unambiguous, and take their\n"
    "value as --size=WxH or --size WxH.\n"
    "\n"
    "Exit status: 0 done, 1 an error in the scene or a file, 2 bad usage, 3 the\n"
    "frame does not match --check's reference, 128+N stopped by signal N (130:\n"
    "Ctrl-C; the frames written are complete, the one being made is not\n"
    "written). On an error no output file is written or left half-written.\n";

/* ---- options -------------------------------------------------------------- */

enum {
    OPT_SIZE = 256, OPT_FRAMES, OPT_FPS, OPT_RANGE, OPT_START, OPT_END, OPT_STEP, OPT_FRAME,
    OPT_OFFSET, OPT_SHARD, OPT_CONTIGUOUS, OPT_SKIP, OPT_MANIFEST, OPT_QUALITY, OPT_EYE, OPT_AT,
    OPT_UP, OPT_FOV, OPT_NEAR, OPT_FAR, OPT_AXES, OPT_NO_AXES, OPT_WIREFRAME, OPT_REFERENCE, OPT_EXPLAIN, OPT_VIEW, OPT_MISTAKE, OPT_BACKGROUND,
    OPT_THREADS, OPT_LENIENT, OPT_STRICT, OPT_SANDBOX, OPT_MAX_TEXELS, OPT_MAX_VERTICES, OPT_CHECK,
    OPT_PNG_LEVEL, OPT_Y4M,
};

static const struct option long_options[] = {
    { "output", required_argument, NULL, 'o' },      { "quality", required_argument, NULL, OPT_QUALITY },
    { "png-level", required_argument, NULL, OPT_PNG_LEVEL }, { "y4m", no_argument, NULL, OPT_Y4M },
    { "size", required_argument, NULL, OPT_SIZE },   { "time", required_argument, NULL, 't' },
    { "frames", required_argument, NULL, OPT_FRAMES }, { "start", required_argument, NULL, OPT_START },
    { "end", required_argument, NULL, OPT_END },     { "step", required_argument, NULL, OPT_STEP },
    { "frame", required_argument, NULL, OPT_FRAME }, { "fps", required_argument, NULL, OPT_FPS },
    { "time-offset", required_argument, NULL, OPT_OFFSET },
    { "range", required_argument, NULL, OPT_RANGE }, { "shard", required_argument, NULL, OPT_SHARD },
    { "contiguous", no_argument, NULL, OPT_CONTIGUOUS },
    { "skip-existing", no_argument, NULL, OPT_SKIP },
    { "manifest", required_argument, NULL, OPT_MANIFEST },
    { "eye", required_argument, NULL, OPT_EYE },     { "at", required_argument, NULL, OPT_AT },
    { "up", required_argument, NULL, OPT_UP },       { "fov", required_argument, NULL, OPT_FOV },
    { "near", required_argument, NULL, OPT_NEAR },   { "far", required_argument, NULL, OPT_FAR },
    { "axes", no_argument, NULL, OPT_AXES },         { "no-axes", no_argument, NULL, OPT_NO_AXES },
    { "wireframe", no_argument, NULL, OPT_WIREFRAME },
    { "reference", no_argument, NULL, OPT_REFERENCE },
    { "explain", required_argument, NULL, OPT_EXPLAIN },
    { "view", required_argument, NULL, OPT_VIEW },
    { "mistake", required_argument, NULL, OPT_MISTAKE },
    { "background", required_argument, NULL, OPT_BACKGROUND },
    { "threads", required_argument, NULL, OPT_THREADS },
    { "search", required_argument, NULL, 'I' },      { "lenient", no_argument, NULL, OPT_LENIENT },
    { "strict", no_argument, NULL, OPT_STRICT },     { "sandbox", no_argument, NULL, OPT_SANDBOX },
    { "max-texels", required_argument, NULL, OPT_MAX_TEXELS },
    { "max-vertices", required_argument, NULL, OPT_MAX_VERTICES },
    { "check", required_argument, NULL, OPT_CHECK }, { "quiet", no_argument, NULL, 'q' },
    { "verbose", no_argument, NULL, 'v' },           { "help", no_argument, NULL, 'h' },
    { "version", no_argument, NULL, 'V' },           { NULL, 0, NULL, 0 },
};

typedef struct options {
    const char *scene, *output, *check, *manifest;
    const char **search;
    size_t search_count;
    int width, height, quality, png_level, lenient, strict, sandbox, quiet, verbose, axes, wireframe, reference;
    int explain, explain_x, explain_y;
    ff_view view;
    ff_mistake mistake;
    int threads, threads_set, contiguous, skip_existing, y4m;
    unsigned long long max_texels, max_vertices;
    double time, fps, offset, range[3];
    long frames, start, end, step, frame, shard_k, shard_n;
    int have_time, have_frames, have_start, have_end, have_step, have_frame, have_fps, have_offset,
        have_range, have_shard;
    double eye[3], at[3], up[3], fov, znear, zfar;
    int have_eye, have_at, have_up, have_fov, have_near, have_far;
    float background[3];
} options;

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "render-frame: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, " (try --help)\n");
    return 2;
}

/* Finite and representable as a float, as every number in a scene
** (text.h); a number too small to be one is refused too. */
static int parse_double(const char *s, double *out)
{
    double v;
    if (ff__string_double(s, 0, &v) != FF__NUMBER_OK) return -1;
    *out = v;
    return 0;
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
    return ff__string_long(s, lo, hi, out) == FF__NUMBER_OK ? 0 : -1;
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

/* One option and its value (optarg); 0, or the exit status of a usage error. */
static int take_option(options *o, int c, const char *v)
{
    double d;
    long n;
    switch (c) {
    case 'o': o->output = v; break;
    case OPT_QUALITY:
        if (parse_long(v, 1, 100, &n)) return usage_error("--quality '%s' must be from 1 to 100", v);
        o->quality = (int)n;
        break;
    case OPT_PNG_LEVEL:
        if (parse_long(v, 1, 9, &n)) return usage_error("--png-level '%s' must be from 1 to 9", v);
        o->png_level = (int)n;
        break;
    case OPT_SIZE: {
        char *x;
        const long w = strtol(v, &x, 10), h = (*x == 'x' || *x == 'X') ? strtol(x + 1, &x, 10) : 0;
        if (*x || w < 1 || h < 1 || w > FF_MAX_SIZE || h > FF_MAX_SIZE) {
            fprintf(stderr, "render-frame: --size '%s' must be WxH, each from 1 to %d\n", v, FF_MAX_SIZE);
            return 2;
        }
        if (w * h > FF_MAX_PIXELS) {
            fprintf(stderr, "render-frame: --size '%s' is %ld pixels; the limit is %d\n", v, w * h,
                    FF_MAX_PIXELS);
            return 2;
        }
        o->width = (int)w;
        o->height = (int)h;
        break;
    }
    case 't':
        if (parse_double(v, &o->time)) return usage_error("--time '%s' is not a number", v);
        o->have_time = 1;
        break;
    case OPT_FRAMES:
        if (parse_long(v, 1, FRAMES_MAX, &o->frames)) {
            fprintf(stderr, "render-frame: --frames '%s' must be a whole number from 1 to %ld\n", v,
                    FRAMES_MAX);
            return 2;
        }
        o->have_frames = 1;
        break;
    case OPT_START: case OPT_END: case OPT_STEP: case OPT_FRAME:
        if (parse_long(v, c == OPT_STEP ? 1 : -1000000000L, 1000000000L, &n))
            return usage_error(c == OPT_STEP ? "--step '%s' must be a whole number from 1"
                                             : "'%s' is not a frame number (a whole number)", v);
        if (c == OPT_START) { o->start = n; o->have_start = 1; }
        if (c == OPT_END) { o->end = n; o->have_end = 1; }
        if (c == OPT_STEP) { o->step = n; o->have_step = 1; }
        if (c == OPT_FRAME) { o->frame = n; o->have_frame = 1; }
        break;
    case OPT_FPS:
        if (parse_double(v, &o->fps) || !(o->fps > 0)) return usage_error("--fps '%s' must be a positive number", v);
        o->have_fps = 1;
        break;
    case OPT_OFFSET:
        if (parse_double(v, &o->offset)) return usage_error("--time-offset '%s' is not a number", v);
        o->have_offset = 1;
        break;
    case OPT_RANGE: {
        char buf[256];
        snprintf(buf, sizeof buf, "%s", v);
        char *save = NULL, *t1 = strtok_r(buf, ":", &save), *t2 = strtok_r(NULL, ":", &save);
        char *t3 = strtok_r(NULL, ":", &save);
        if (!t1 || !t2 || !t3 || strtok_r(NULL, ":", &save) || parse_double(t1, &o->range[0]) ||
            parse_double(t2, &o->range[1]) || parse_double(t3, &o->range[2]) ||
            !(o->range[2] > 0) || o->range[1] < o->range[0])
            return usage_error("--range '%s' must be START:END:STEP with STEP > 0 and END >= START", v);
        o->have_range = 1;
        break;
    }
    case OPT_SHARD: {
        char *x;
        errno = 0;
        o->shard_k = strtol(v, &x, 10);
        o->shard_n = *x == '/' ? strtol(x + 1, &x, 10) : 0;
        if (*x || errno || o->shard_n < 1 || o->shard_k < 1 || o->shard_k > o->shard_n ||
            o->shard_n > FRAMES_MAX)
            return usage_error("--shard '%s' must be K/N with 1 <= K <= N", v);
        o->have_shard = 1;
        break;
    }
    case OPT_CONTIGUOUS: o->contiguous = 1; break;
    case OPT_Y4M: o->y4m = 1; break;
    case OPT_SKIP: o->skip_existing = 1; break;
    case OPT_MANIFEST: o->manifest = v; break;
    case OPT_EYE: case OPT_AT: case OPT_UP: {
        double *dst = c == OPT_EYE ? o->eye : c == OPT_AT ? o->at : o->up;
        if (parse_vec3(v, dst)) return usage_error("'%s' needs X,Y,Z", v);
        if (c == OPT_EYE) o->have_eye = 1;
        else if (c == OPT_AT) o->have_at = 1;
        else o->have_up = 1;
        break;
    }
    case OPT_FOV: case OPT_NEAR: case OPT_FAR:
        if (parse_double(v, &d)) return usage_error("'%s' is not a number", v);
        if (c == OPT_FOV) {
            if (!(d > 0 && d < 180)) return usage_error("--fov '%s' must be between 0 and 180", v);
            o->fov = d;
            o->have_fov = 1;
        } else if (c == OPT_NEAR) {
            if (!(d > 0)) return usage_error("--near '%s' must be positive", v);
            o->znear = d;
            o->have_near = 1;
        } else {
            o->zfar = d;
            o->have_far = 1;
        }
        break;
    case OPT_AXES: o->axes = 1; break;
    case OPT_NO_AXES: o->axes = 0; break;
    case OPT_WIREFRAME: o->wireframe = 1; break;
    case OPT_REFERENCE: o->reference = 1; break;
    case OPT_VIEW:
        if ((o->view = ff_view_of(v)) == FF_VIEW_NONE)
            return usage_error("--view '%s' must be one of depth, normals, uv, mip, overdraw, triangles, "
                               "ambient, diffuse, specular, emission, tiles", v);
        break;
    case OPT_MISTAKE:
        if ((o->mistake = ff_mistake_of(v)) == FF_MISTAKE_NONE)
            return usage_error("--mistake '%s' must be one of affine-texturing, "
                               "normals-no-inverse-transpose, normals-not-renormalised, wrong-winding, "
                               "no-depth-test, texture-not-flipped, no-mipmaps", v);
        break;
    case OPT_EXPLAIN: {
        long x, y;
        char buf[64];
        const char *comma = strchr(v, ',');
        if (!comma || (size_t)(comma - v) >= sizeof buf) return usage_error("--explain '%s' needs X,Y", v);
        memcpy(buf, v, (size_t)(comma - v));
        buf[comma - v] = '\0';
        if (parse_long(buf, 0, FF_MAX_SIZE - 1, &x) || parse_long(comma + 1, 0, FF_MAX_SIZE - 1, &y))
            return usage_error("--explain '%s' needs X,Y, two whole numbers (pixels from the top-left)", v);
        o->explain = 1, o->explain_x = (int)x, o->explain_y = (int)y;
        break;
    }
    case OPT_BACKGROUND: {
        double col[3];
        if (parse_vec3(v, col) || col[0] < 0 || col[0] > 1 || col[1] < 0 || col[1] > 1 || col[2] < 0 ||
            col[2] > 1)
            return usage_error("--background '%s' needs R,G,B, each from 0 to 1", v);
        for (int k = 0; k < 3; k++) o->background[k] = (float)col[k];
        break;
    }
    case OPT_THREADS:
        if (parse_long(v, 0, 256, &n)) return usage_error("--threads '%s' must be a whole number from 0 to 256", v);
        o->threads = (int)n;
        o->threads_set = 1;
        break;
    case 'I': {
        const char **grown = realloc(o->search, (o->search_count + 1) * sizeof *grown);
        if (!grown) return usage_error("%s", "out of memory");
        o->search = grown;
        o->search[o->search_count++] = v;
        break;
    }
    case OPT_LENIENT: o->lenient = 1; break;
    case OPT_STRICT: o->strict = 1; break;
    case OPT_SANDBOX: o->sandbox = 1; break;
    case OPT_MAX_TEXELS: case OPT_MAX_VERTICES: {
        char *x;
        errno = 0;
        const unsigned long long m = strtoull(v, &x, 10);
        if (*x || x == v || v[0] == '-' || errno || m < 1)
            return usage_error("'%s' must be a whole number from 1", v);
        if (c == OPT_MAX_TEXELS) o->max_texels = m;
        else o->max_vertices = m;
        break;
    }
    case OPT_CHECK: o->check = v; break;
    case 'q': o->quiet = 1; break;
    case 'v': o->verbose = 1; break;
    default: return 2;
    }
    return 0;
}

/* Options that would change nothing are errors, never ignored. */
static int check_combinations(const options *o)
{
    const int span = o->have_start || o->have_end;
    if ((o->have_frames != 0) + (o->have_range != 0) + (span != 0) + (o->have_frame != 0) > 1)
        return usage_error("%s", "give one of --frames, --start/--end, --frame and --range");
    if (span && !(o->have_start && o->have_end)) return usage_error("%s", "--start and --end go together");
    if (o->have_step && !span) return usage_error("%s", "--step goes with --start and --end");
    if (o->have_fps && !(o->have_frames || span || o->have_frame || o->have_time))
        return usage_error("%s", "--fps has no effect on a single frame at time 0: give --frames, "
                                 "--start/--end, --frame or --time");
    if (o->have_range && (o->have_fps || o->have_offset || o->have_time))
        return usage_error("%s", "--range gives the times itself: --fps, --time and --time-offset have "
                                 "no effect with it");
    if (o->have_offset && !(o->have_frames || span || o->have_frame))
        return usage_error("%s", "--time-offset goes with --frames, --start/--end or --frame");
    if (o->have_time && (span || o->have_frame))
        return usage_error("%s", "--time with --start/--end or --frame: frame N is at --time-offset + N / fps");
    if (o->contiguous && !o->have_shard) return usage_error("%s", "--contiguous goes with --shard");
    if (o->lenient && o->strict) return usage_error("%s", "--lenient and --strict together");
    if (o->check && (o->have_frames || span || o->have_range || o->have_shard))
        return usage_error("%s", "--check compares one frame, not a sequence");
    return 0;
}

/* A long option getopt_long did not take: ambiguous (the ones it could
** be), or unknown (the one meant, if one is close). */
static int unknown_long(const char *arg)
{
    char name[64];
    const char *start = arg + 2, *eq = strchr(start, '=');
    const size_t len = eq ? (size_t)(eq - start) : strlen(start);
    snprintf(name, sizeof name, "%.*s", (int)(len < 63 ? len : 63), start);
    const char *names[sizeof long_options / sizeof long_options[0]];
    size_t n = 0, matches = 0;
    char list[512] = "";
    for (const struct option *lo = long_options; lo->name; lo++) {
        names[n++] = lo->name;
        if (len && !strncmp(lo->name, name, len)) {
            matches++;
            if (strlen(list) + strlen(lo->name) + 5 < sizeof list)
                strcat(strcat(strcat(list, matches > 1 ? ", --" : "--"), lo->name), "");
        }
    }
    if (matches > 1) {
        fprintf(stderr, "render-frame: option '--%s' is ambiguous: %s (try --help)\n", name, list);
        return 2;
    }
    const char *near = ff__suggest(name, names, n);
    if (near) fprintf(stderr, "render-frame: unknown option '--%s'; did you mean '--%s'? (try --help)\n",
                      name, near);
    else fprintf(stderr, "render-frame: unknown option '--%s' (try --help)\n", name);
    return 2;
}

static int parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    o->axes = -1;
    o->fps = 25;
    o->step = 1;
    opterr = 0;
    int c, rc;
    while ((c = getopt_long(argc, argv, ":o:t:I:qvhV", long_options, NULL)) != -1) {
        if (c == 'h') {
            fputs(usage, stdout);
            fputs(usage_more, stdout);
            exit(0);
        }
        if (c == 'V') {
            printf("render-frame %s\n", ff_version());
            exit(0);
        }
        if (c == ':') return usage_error("%s needs a value", argv[optind - 1]);
        if (c == '?') {
            if (optopt) {
                char opt[3] = { '-', (char)optopt, 0 };
                return usage_error("unknown option '%s'", opt);
            }
            return unknown_long(argv[optind - 1]);
        }
        if ((rc = take_option(o, c, optarg)) != 0) return rc;
    }
    if (optind >= argc) {
        fputs(usage, stderr);
        return 2;
    }
    if (optind + 1 < argc) return usage_error("more than one scene given ('%s')", argv[optind + 1]);
    o->scene = argv[optind];
    return check_combinations(o);
}

/* ---- the frames and their files ------------------------------------------------ */

/* Frame numbers from the options: 0 and a message, else the plan. */
static int plan_frames(const options *o, frame_plan *p, int *sequence)
{
    memset(p, 0, sizeof *p);
    p->fps = o->fps;
    p->offset = o->offset;
    char why[256];
    long first = 0, last = 0, step = 1;
    *sequence = o->have_frames || o->have_start || o->have_range;
    if (o->have_range) {
        /* Frame N at time N * S: chunks of one range never share a number. */
        p->range_step = o->range[2];
        const double a = o->range[0] / o->range[2];
        first = (long)llround(a);
        const long count = (long)floor((o->range[1] - o->range[0]) / o->range[2] + 1e-9) + 1;
        if (fabs(a - (double)first) > 1e-6 || count > FRAMES_MAX) {
            fprintf(stderr, "render-frame: --range: %s\n",
                    count > FRAMES_MAX ? "too many frames (the limit is 1000000)"
                                       : "START must be a whole number of STEPs (frame N is at N * STEP)");
            return 2;
        }
        last = first + count - 1;
    } else if (o->have_start) {
        first = o->start;
        last = o->end;
        step = o->step;
    } else if (o->have_frame) {
        first = last = o->frame;
    } else {
        /* --time T (with --frames N: the first of N): the frame at T. */
        const double n = (o->time - o->offset) * o->fps;
        first = (long)llround(n);
        const int on_grid = fabs(n - (double)first) < 1e-6 && fabs(n) < 1e15;
        if (!on_grid && o->have_frames) {
            fprintf(stderr, "render-frame: --time %g is not the time of a frame at %g fps (one every %g s "
                            "from --time-offset %g)\n", o->time, o->fps, 1 / o->fps, o->offset);
            return 2;
        }
        if (!on_grid) {
            /* A lone frame off the grid: its own time, numbered 0. */
            p->fps = 0;
            p->offset = o->time;
            first = 0;
        }
        last = first + (o->have_frames ? o->frames - 1 : 0);
    }
    if (frames_span(p, first, last, step, why, sizeof why) != 0) {
        fprintf(stderr, "render-frame: %s\n", why);
        return 2;
    }
    if (o->have_shard) frames_shard(p, o->shard_k, o->shard_n, o->contiguous);
    return 0;
}

static double time_of(const frame_plan *p, long n)
{
    return p->fps == 0 ? p->offset : frames_time(p, n);
}

/* Default output: the scene's name with .png (or -####.png), in this folder. */
static void default_output(const char *scene, int sequence, char *out, size_t size)
{
    const char *base = strrchr(scene, '/');
    base = base ? base + 1 : scene;
    const char *dot = strrchr(base, '.');
    const int len = dot ? (int)(dot - base) : (int)strlen(base);
    snprintf(out, size, sequence ? "%.*s-####.png" : "%.*s.png", len, base);
}

/* The files the scene was read from, by device and inode (however their
** names are spelt), each with what it is; stat'ed once for all frames. */
typedef struct input_file {
    dev_t dev;
    ino_t ino;
    const char *kind;
} input_file;

static input_file *scene_inputs(const ff_scene *scene, size_t *count)
{
    input_file *in = malloc((1 + scene->mesh_count + scene->texture_count) * sizeof *in);
    size_t n = 0;
    struct stat st;
    if (!in) return NULL;
    if (stat(scene->path, &st) == 0) in[n++] = (input_file){ st.st_dev, st.st_ino, "the scene" };
    for (size_t i = 0; i < scene->mesh_count; i++)
        if (stat(scene->mesh_paths[i], &st) == 0)
            in[n++] = (input_file){ st.st_dev, st.st_ino, "a model of the scene" };
    for (size_t i = 0; i < scene->texture_count; i++)
        if (scene->textures[i].path && stat(scene->textures[i].path, &st) == 0)
            in[n++] = (input_file){ st.st_dev, st.st_ino, "a texture of the scene" };
    *count = n;
    return in;
}

/* What the existing file st is among the inputs, or NULL. */
static const char *input_kind(const input_file *in, size_t n, const struct stat *st)
{
    for (size_t i = 0; i < n; i++)
        if (in[i].dev == st->st_dev && in[i].ino == st->st_ino) return in[i].kind;
    return NULL;
}

/* Makes the folders above a file, as mkdir -p. */
static int make_folders(const char *file)
{
    char dir[4096];
    const char *slash = strrchr(file, '/');
    if (!slash || slash == file) return 0;
    const size_t n = (size_t)(slash - file);
    if (n >= sizeof dir) return -1;
    memcpy(dir, file, n);
    dir[n] = '\0';
    for (char *p = dir + 1;; p++) {
        const int end = *p == '\0';
        if (*p == '/' || end) {
            *p = '\0';
            struct stat st;
            if (mkdir(dir, 0777) != 0 && errno != EEXIST) return -1;
            if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
                errno = ENOTDIR;
                return -1;
            }
            if (end) break;
            *p = '/';
        }
    }
    return 0;
}

/* ---- checking ------------------------------------------------------------------- */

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

/* ---- the run --------------------------------------------------------------------- */

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void progress(long done, long total, double elapsed)
{
    const int width = 30, filled = total ? (int)(width * done / total) : width;
    fprintf(stderr, "\r[%.*s%*s] %ld/%ld frames, %.2f s/frame ", filled,
            "##############################", width - filled, "", done, total,
            done ? elapsed / (double)done : 0.0);
    if (done == total) fputc('\n', stderr);
}

/* What main holds, freed in one place. */
typedef struct run {
    options o;
    frame_plan plan;
    ff_scene scene;
    int scene_loaded;
    ff_context *ctx;
    ff_scene_textures tex;
    int tex_loaded;
    uint8_t *rgb, *ref;
    ff_out manifest;
    frame_writer *writer;
} run;

static int finish(run *r, int rc)
{
    char why[1024];
    if (r->writer && writer_finish(r->writer, why, sizeof why) != 0 && rc == 0) {
        fprintf(stderr, "render-frame: %s\n", why);
        rc = 1;
    }
    r->writer = NULL;
    if (r->manifest.fp) ff_out_abort(&r->manifest);
    free(r->rgb);
    free(r->ref);
    if (r->tex_loaded) ff_scene_textures_free(&r->tex);
    if (r->ctx) ff_context_destroy(r->ctx);
    if (r->scene_loaded) ff_scene_free(&r->scene);
    frames_free(&r->plan);
    free(r->o.search);
    return rc;
}

/* Every frame's file name is valid and may be written (see --help); the
** ones to skip (--skip-existing) are marked -1 in *skip. */
static int check_outputs(run *r, const char *pattern, int numbered, unsigned char *skip)
{
    const options *o = &r->o;
    size_t inputs_n = 0;
    input_file *inputs = scene_inputs(&r->scene, &inputs_n);
    if (!inputs) {
        fprintf(stderr, "render-frame: out of memory\n");
        return 1;
    }
    int rc = 0;
    for (long i = 0; i < r->plan.count && rc == 0; i++) {
        char name[4096];
        struct stat st;
        if (frames_name(pattern, r->plan.numbers[i], name, sizeof name) != 0) {
            fprintf(stderr, "render-frame: -o %s: the file name is too long\n", pattern);
            rc = 2;
            break;
        }
        const int there = stat(name, &st) == 0;
        const char *kind = there ? input_kind(inputs, inputs_n, &st) : NULL;
        skip[i] = o->skip_existing && there;
        if (kind) {
            fprintf(stderr, "render-frame: %s is %s; not writing an image over it (choose "
                            "another name with -o)\n", name, kind);
            rc = 1;
        } else if (!o->output && !skip[i] && there) {
            fprintf(stderr, "render-frame: %s exists; not replacing it without -o (give -o %s "
                            "to replace it, or -o another name)\n", name, name);
            rc = 1;
        }
        if (!numbered) break;
    }
    free(inputs);
    if (rc) return rc;
    if (ff_image_format_of(pattern) < 0) {
        fprintf(stderr, "render-frame: -o %s: unknown image type (names end in .png, .ppm, .pnm, "
                        ".jpg, .jpeg, .bmp or .tga)\n", pattern);
        return 2;
    }
    if (o->quality && ff_image_format_of(pattern) != FF_IMAGE_JPEG)
        return usage_error("%s", "--quality is for JPEG output (a name ending in .jpg or .jpeg)");
    if (o->png_level && ff_image_format_of(pattern) != FF_IMAGE_PNG)
        return usage_error("%s", "--png-level is for PNG output");
    return 0;
}

int main(int argc, char **argv)
{
    cli_catch_signals();
#if defined(__GLIBC__)
    /* Encoding a frame allocates and frees buffers of the frame's size
    ** (stb_image_write's, zlib's); above glibc's default threshold each is
    ** mapped and unmapped, and every page faulted in again, a frame after
    ** a frame. Kept in the heap they are reused. */
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
    run r;
    memset(&r, 0, sizeof r);
    options *o = &r.o;
    int rc = parse_args(argc, argv, o);
    if (rc) return finish(&r, rc);
    int sequence;
    if ((rc = plan_frames(o, &r.plan, &sequence)) != 0) return finish(&r, rc);

    /* --check: the reference first, so that its size is the frame's. */
    int ref_w = 0, ref_h = 0;
    ff_error err;
    if (o->check && ff_image_load_rgb(o->check, &ref_w, &ref_h, &r.ref, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        return finish(&r, 1);
    }
    if (o->check && !o->width) {
        o->width = ref_w;
        o->height = ref_h;
    }
    char default_name[1024];
    const char *output = o->output;
    if (!output && !o->check) {
        default_output(o->scene, sequence, default_name, sizeof default_name);
        output = default_name;
    }
    const int to_stdout = output && !strcmp(output, "-");
    char why[256];
    const int numbered = output && !to_stdout ? frames_pattern(output, why, sizeof why) : 0;
    if (numbered < 0) {
        fprintf(stderr, "render-frame: -o '%s': %s\n", output, why);
        return finish(&r, 2);
    }
    if (output && !to_stdout && r.plan.count > 1 && !numbered) {
        fprintf(stderr, "render-frame: -o '%s': a sequence of %ld frames needs a numbered name, "
                        "e.g. frame-%%04d.png or frame-####.png\n", output, r.plan.count);
        return finish(&r, 2);
    }
    if (to_stdout && isatty(STDOUT_FILENO)) {
        fprintf(stderr, "render-frame: -o - would write binary PPM to a terminal; redirect it\n");
        return finish(&r, 2);
    }
    if (o->y4m && !to_stdout)
        return finish(&r, usage_error("%s", "--y4m is a stream on standard output: give -o -"));
    if (o->manifest && (to_stdout || !output))
        return finish(&r, usage_error("%s", "--manifest lists frame files: give -o with a file name"));

    ff_load_options lo = { .lenient = o->lenient, .search_dirs = o->search,
                           .search_count = o->search_count, .sandbox = o->sandbox,
                           .max_texels = o->max_texels, .max_vertices = o->max_vertices };
    if (ff_scene_load(&r.scene, o->scene, &lo, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        return finish(&r, 1);
    }
    r.scene_loaded = 1;
    if (o->strict && r.scene.warning_count) {
        for (size_t i = 0; i < r.scene.warning_count; i++)
            fprintf(stderr, "render-frame: error (--strict): %s\n", r.scene.warnings[i]);
        return finish(&r, 1);
    }
    if (!o->quiet)
        for (size_t i = 0; i < r.scene.warning_count; i++)
            fprintf(stderr, "render-frame: warning: %s\n", r.scene.warnings[i]);
    unsigned char *skip = calloc((size_t)(r.plan.count ? r.plan.count : 1), 1);
    if (!skip) return finish(&r, 1);
    if (output && !to_stdout && (rc = check_outputs(&r, output, numbered, skip)) != 0) {
        free(skip);
        return finish(&r, rc);
    }
    if (o->manifest && make_folders(o->manifest) != 0) {
        fprintf(stderr, "render-frame: %s: cannot make its folder: %s\n", o->manifest, strerror(errno));
        free(skip);
        return finish(&r, 1);
    }
    if (o->manifest && ff_out_open(&r.manifest, o->manifest, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        free(skip);
        return finish(&r, 1);
    }
    const int W = o->width ? o->width : r.scene.width ? r.scene.width : 800;
    const int H = o->width ? o->height : r.scene.height ? r.scene.height : 800;
    if (ff_context_create(&r.ctx, W, H, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        free(skip);
        return finish(&r, 1);
    }
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    ff_set_threads(r.ctx, o->threads_set ? o->threads : (int)(cores > 0 ? (cores < 64 ? cores : 64) : 1));
    ff_set_reference(r.ctx, o->reference);
    ff_set_mistake(r.ctx, o->mistake);
    if (o->view != FF_VIEW_NONE && ff_set_view(r.ctx, o->view, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        free(skip);
        return finish(&r, 1);
    }
    if (o->explain) {
        if (o->explain_x >= W || o->explain_y >= H) {
            fprintf(stderr, "render-frame: --explain %d,%d is outside the %dx%d frame\n", o->explain_x,
                    o->explain_y, W, H);
            free(skip);
            return finish(&r, 2);
        }
        ff_explain_pixel(r.ctx, o->explain_x, o->explain_y, to_stdout ? stderr : stdout);
    }
    ff_gl gl;
    ff_gl_ours(&gl, r.ctx);
    if (ff_scene_upload(&r.scene, &gl, &r.tex, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        free(skip);
        return finish(&r, 1);
    }
    r.tex_loaded = 1;
    const ff_image_write_options wo = { .jpeg_quality = o->quality, .png_level = o->png_level };
    /* Frames to files are encoded and written on a thread of their own
    ** (writer.h), while the next one renders. */
    /* A FIFO or a device as the output is written on this thread: a signal
    ** comes here (Linux gives a process's signal to its first thread), and
    ** must be able to interrupt a write that a reader holds up. */
    struct stat ost;
    const int direct = output && !to_stdout && numbered == 0 && stat(output, &ost) == 0 &&
                       !S_ISREG(ost.st_mode);
    const int to_files = output && !to_stdout && !direct;
    const int drawing = o->threads_set ? o->threads : (int)(cores > 0 ? (cores < 64 ? cores : 64) : 1);
    if (to_files) r.writer = writer_start(W, H, drawing > 0 ? drawing : 1, &wo, r.manifest.fp);
    r.rgb = to_files ? NULL : malloc((size_t)W * (size_t)H * 3);
    if (to_files ? !r.writer : !r.rgb) {
        fprintf(stderr, "render-frame: out of memory for a %dx%d frame\n", W, H);
        free(skip);
        return finish(&r, 1);
    }
    const int show_progress = r.plan.count > 1 && !o->quiet && isatty(STDERR_FILENO);
    size_t models, tris;
    ff_scene_count(&r.scene, &models, &tris);
    const double start = now();
    long done = 0, skipped = 0;
    for (long i = 0; i < r.plan.count && !cli_interrupted(); i++) {
        const long number = r.plan.numbers[i];
        char name[4096] = "";
        if (output && !to_stdout) frames_name(output, number, name, sizeof name);
        const double t = time_of(&r.plan, number);
        if (skip[i]) {
            /* Already there, and so complete (files are written whole). */
            if (r.writer && writer_skip(r.writer, name, number, t) != 0) {
                rc = 1;
                break;
            }
            skipped++;
            continue;
        }
        ff_frame f;
        memset(&f, 0, sizeof f);
        f.time = t;
        f.width = W;
        f.height = H;
        f.axes = o->axes >= 0 ? o->axes : r.scene.axes > 0;
        f.wireframe = o->wireframe;
        memcpy(f.background, o->background, sizeof f.background);
        ff_scene_default_camera(&r.scene, f.time, (double)W / H, &f.camera);
        if (o->have_eye) memcpy(f.camera.position, o->eye, sizeof o->eye);
        if (o->have_at) memcpy(f.camera.look_at, o->at, sizeof o->at);
        if (o->have_up) memcpy(f.camera.up, o->up, sizeof o->up);
        if (o->have_fov) f.camera.fov = o->fov;
        if (o->have_near) f.camera.znear = o->znear;
        if (o->have_far) f.camera.zfar = o->zfar;
        if (!(f.camera.zfar > f.camera.znear)) {
            fprintf(stderr, "render-frame: the camera's far plane (%g) must lie beyond its near "
                            "plane (%g)\n", f.camera.zfar, f.camera.znear);
            rc = 2;
            break;
        }
        uint8_t *rgb = to_files ? writer_buffer(r.writer) : r.rgb;
        const double t0 = now();
        ff_scene_draw(&r.scene, &gl, &r.tex, &f);
        ff_read_rgb(r.ctx, rgb);
        const double t1 = now();
        if (o->view != FF_VIEW_NONE && !o->quiet) {
            char legend[512];
            ff_view_legend(r.ctx, legend, sizeof legend);
            fprintf(stderr, "render-frame: frame %ld: %s\n", number, legend);
        }
        if (cli_interrupted()) break;       /* an interrupted frame is not written */
        if (r.ref) rc = check_frame(o, rgb, W, H, r.ref, ref_w, ref_h);
        if (!output) {
            /* --check without -o: nothing to write. */
        } else if (to_stdout) {
            const int bad = o->y4m ? (done == 0 && ff_image_write_y4m_header(stdout, W, H, r.plan.fps ? r.plan.fps : o->fps) != 0) ||
                                         ff_image_write_y4m_frame(stdout, rgb, W, H) != 0
                                   : ff_image_write_ppm_stream(stdout, rgb, W, H) != 0;
            if (bad || fflush(stdout) != 0) {
                if (!cli_interrupted()) fprintf(stderr, "render-frame: standard output: write error\n");
                rc = 1;
                break;
            }
        } else if (direct) {
            if (ff_image_write_with(name, rgb, W, H, &wo, &err) != 0) {
                if (!cli_interrupted()) fprintf(stderr, "render-frame: %s\n", err.msg);
                rc = 1;
                break;
            }
        } else {
            if (make_folders(name) != 0) {
                fprintf(stderr, "render-frame: %s: cannot make its folder: %s\n", name, strerror(errno));
                rc = 1;
                break;
            }
            if (writer_submit(r.writer, name, number, t, 1000 * (t1 - t0)) != 0) {
                rc = 1;             /* an earlier frame failed: finish says which */
                break;
            }
        }
        done++;
        if (o->verbose)
            fprintf(stderr, "render-frame: frame %ld: t = %.4f s, %zu models, %zu triangles, "
                            "%dx%d, %.1f ms\n", number, f.time, models, tris, W, H, 1000 * (t1 - t0));
        if (show_progress) progress(done + skipped, r.plan.count, now() - start);
    }
    free(skip);
    if (o->verbose && skipped)
        fprintf(stderr, "render-frame: %ld frames already there, skipped\n", skipped);
    /* Every frame handed over written, then the manifest, whole, for what
    ** this run did. */
    char why_w[1024];
    if (r.writer && writer_finish(r.writer, why_w, sizeof why_w) != 0) {
        if (!cli_interrupted()) fprintf(stderr, "render-frame: %s\n", why_w);
        rc = 1;
    }
    r.writer = NULL;
    /* A signal ends the run however it ended: a write it interrupted failed
    ** (and left nothing), the frames before it are complete. */
    if (cli_interrupted()) {
        fprintf(stderr, "\nrender-frame: %s: stopped after %ld of %ld frames (those are "
                        "complete)\n", cli_signal_name(cli_interrupted()), done + skipped, r.plan.count);
        rc = 128 + cli_interrupted();
    }
    if (r.manifest.fp && (rc == 0 || rc == 3) && ff_out_commit(&r.manifest, &err) != 0) {
        fprintf(stderr, "render-frame: %s\n", err.msg);
        rc = 1;
    }
    return finish(&r, rc);
}
