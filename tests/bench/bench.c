/*
** bench: time per frame of fixed workloads, ours against Mesa's llvmpipe and
** softpipe, measured in the same run (`make bench`).
**
** usage: bench [--threads N] [--runs R] [--only NAME] [--quick] [--no-mesa]
**   --quick: no softpipe; --no-mesa: ours only (for profiling; the run is not kept).
**
** Every workload issues the same ff_gl calls to each renderer. Mesa runs in
** child processes of this program (`bench --serve`, one for llvmpipe and one
** for softpipe), since Mesa reads GALLIUM_DRIVER and LP_NUM_THREADS once,
** when it starts; llvmpipe gets the same thread count as we do: both count
** the threads that draw tiles, besides the one that makes the calls (which
** transforms and bins meanwhile; 0: all on that one). Ours never has more
** of its threads at work at once than there are processors (workers.c):
** on 2 cores at 2 threads, two of our three are at work at a time (as
** llvmpipe has its two drawing while its calling thread waits). A frame is
** timed from the first call to the pixels read back (glFinish for Mesa). The
** renderers take turns, the order swapped every round, so a neighbour that
** loads the machine for a while slows them alike. A turn is three frames,
** the third one timed; the median of R turns is reported (softpipe: turns
** of two frames, the second timed; 3 turns when its frame takes under a
** second, else 2). Results are kept in
** build/bench-results/last-tN.txt (N threads) and the previous run's
** figures for ours are shown beside the new. BENCH_ROUNDS=1 in the
** environment prints ours' time and processor time of every round.
*/
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* Frames a turn of ours and of llvmpipe, the last one timed. */
#define TURN_FRAMES 3

#ifndef FILL_LAYERS
#define FILL_LAYERS 8
#endif
#include "ff.h"
#include "ff_gl.h"
#include "ff_mesh.h"
#include "ff_scene.h"
#include "ff_shapes.h"
#include "../conformance/mesa_backend.h"

typedef struct workload {
    const char *name;
    int width, height;
    double time;                    /* scene workloads */
    int kind;                       /* WL_SOLAR, ... */
    const char *what;
    int layers;                     /* fragments drawn a pixel, for Mpix/s (0: 1) */
} workload;

enum { WL_SOLAR, WL_DENSE, WL_FILL, WL_MANY, WL_GOURAUD, WL_GOURAUD_UNLIT, WL_SPHERES20,
       WL_SPHERES3 };

static const workload workloads[] = {
    { "solar_t0", 1920, 1080, 0, WL_SOLAR, "Solar System, t = 0", 0 },
    { "solar_t12", 1920, 1080, 12, WL_SOLAR, "Solar System, t = 12", 0 },
    { "solar_t31", 1920, 1080, 31, WL_SOLAR, "Solar System, t = 31", 0 },
    { "dense", 1920, 1080, 0, WL_DENSE, "one lit sphere of 1 000 000 triangles", 0 },
    { "fill", 3840, 2160, 0, WL_FILL, "8 textured lit quads over the screen, 4 of them hidden", 0 },
    { "many", 1920, 1080, 0, WL_MANY, "10 000 small textured spheres", 0 },
    /* Untextured Gouraud fill: every fragment passes the depth test. */
    { "gouraud", 1280, 960, 0, WL_GOURAUD,
      "8 lit untextured quads over the screen, back to front, colour gradients", 8 },
    { "gouraud_unlit", 1280, 960, 0, WL_GOURAUD_UNLIT,
      "the same 8 quads unlit, one colour each", 8 },
    { "spheres20", 1920, 1080, 0, WL_SPHERES20, "20 lit untextured spheres of 100x100", 0 },
    { "spheres3", 1280, 960, 0, WL_SPHERES3, "3 lit untextured spheres of 20x10 (a small scene)", 0 },
};
enum { N_WORKLOADS = sizeof workloads / sizeof workloads[0] };

/* ---- shared inputs, made once per process ---------------------------------- */

static ff_scene solar;
static ff_mesh dense_sphere, small_sphere, sphere100, sphere20;
static uint8_t checker[256 * 256 * 4];

static void prepare(void)
{
    ff_error err;
    if (ff_scene_load(&solar, "scenes/solar_system.xml", NULL, &err) != 0) {
        fprintf(stderr, "bench: %s (run from the project folder after make)\n", err.msg);
        exit(1);
    }
    ff_mesh_init(&dense_sphere, 1);
    ff_shape_sphere(&dense_sphere, 1, 1000, 501, NULL);        /* 6 000 000 vertices */
    ff_mesh_init(&small_sphere, 1);
    ff_shape_sphere(&small_sphere, 1, 12, 8, NULL);
    ff_mesh_init(&sphere100, 1);
    ff_shape_sphere(&sphere100, 1, 100, 100, NULL);
    ff_mesh_init(&sphere20, 1);
    ff_shape_sphere(&sphere20, 1, 20, 10, NULL);
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            uint8_t *t = checker + 4 * (y * 256 + x);
            const int c = ((x >> 4) + (y >> 4)) & 1;
            t[0] = (uint8_t)(c ? 230 : 40);
            t[1] = (uint8_t)x;
            t[2] = (uint8_t)y;
            t[3] = 255;
        }
}

static size_t triangles_of(const workload *w)
{
    size_t models, tris;
    switch (w->kind) {
    case WL_SOLAR: ff_scene_count(&solar, &models, &tris); return tris;
    case WL_DENSE: return dense_sphere.count / 3;
    case WL_FILL: return 16;
    case WL_GOURAUD: case WL_GOURAUD_UNLIT: return 16;
    case WL_SPHERES20: return 20 * (sphere100.count / 3);
    case WL_SPHERES3: return 3 * (sphere20.count / 3);
    default: return 10000 * (small_sphere.count / 3);
    }
}

static void frame_setup(const ff_gl *gl, double ex, double ey, double ez)
{
    void *s = gl->self;
    gl->clear_color(s, 0, 0, 0, 1);
    gl->clear(s);
    gl->enable(s, FF_DEPTH_TEST, 1);
    gl->enable(s, FF_CULL_FACE, 1);
    gl->enable(s, FF_NORMALIZE, 1);
    gl->matrix_mode(s, FF_PROJECTION);
    gl->load_identity(s);
    gl->perspective(s, 60, (double)gl->width / gl->height, 1, 1000);
    gl->matrix_mode(s, FF_MODELVIEW);
    gl->load_identity(s);
    gl->look_at(s, ex, ey, ez, 0, 0, 0, 0, 1, 0);
    const float pos[4] = { 2, 3, 4, 0 }, white[4] = { 1, 1, 1, 1 }, black[4] = { 0, 0, 0, 1 };
    gl->enable(s, FF_LIGHTING, 1);
    gl->enable(s, FF_LIGHT0, 1);
    gl->light(s, 0, FF_POSITION, pos);
    gl->light(s, 0, FF_DIFFUSE, white);
    gl->light(s, 0, FF_SPECULAR, white);
    gl->light(s, 0, FF_AMBIENT, black);
    const float spec[4] = { 0.5f, 0.5f, 0.5f, 1 }, shin = 30;
    gl->material(s, FF_SPECULAR, spec);
    gl->material(s, FF_SHININESS, &shin);
}

typedef struct prepared {
    ff_scene_textures solar_tex;
    unsigned checker_id;
} prepared;

static void upload(const ff_gl *gl, prepared *p)
{
    ff_error err;
    if (ff_scene_upload(&solar, gl, &p->solar_tex, &err) != 0) {
        fprintf(stderr, "bench: %s\n", err.msg);
        exit(1);
    }
    p->checker_id = gl->texture_create(gl->self, 256, 256, checker);
}

static void draw(const workload *w, const ff_gl *gl, const prepared *p)
{
    void *s = gl->self;
    switch (w->kind) {
    case WL_SOLAR: {
        ff_frame f;
        memset(&f, 0, sizeof f);
        f.time = w->time;
        f.width = w->width;
        f.height = w->height;
        ff_scene_default_camera(&solar, f.time, (double)w->width / w->height, &f.camera);
        ff_scene_draw(&solar, gl, &p->solar_tex, &f);
        break;
    }
    case WL_DENSE:
        frame_setup(gl, 0, 0.5, 2.4);
        gl->draw_triangles(s, dense_sphere.count, dense_sphere.pos, dense_sphere.nrm, dense_sphere.uv);
        break;
    case WL_FILL: {
        frame_setup(gl, 0, 0, 1.2);
        gl->bind_texture(s, p->checker_id);
        gl->enable(s, FF_TEXTURE_2D, 1);
        /* Quads facing the eye, covering the view; drawn so that half of
        ** them land behind ones already drawn (fail the depth test) and
        ** half in front (drawn over): each nearer than any before it, then
        ** one behind all before it. */
        static const float depth[8] = { -1.0f, -1.2f, -0.8f, -1.4f, -0.6f, -1.6f, -0.4f, -1.8f };
        for (int i = 0; i < FILL_LAYERS; i++) {
            const float z = depth[i], e = 2.2f * (1.2f - z);
            const float pos[18] = { -e, -e, z, e, -e, z, e, e, z, -e, -e, z, e, e, z, -e, e, z };
            const float nrm[18] = { 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
            const float uv[12] = { 0, 0, 6, 0, 6, 6, 0, 0, 6, 6, 0, 6 };
            gl->draw_triangles(s, 6, pos, nrm, uv);
        }
        gl->enable(s, FF_TEXTURE_2D, 0);
        break;
    }
    case WL_GOURAUD:
    case WL_GOURAUD_UNLIT: {
        frame_setup(gl, 0, 0, 1.2);
        const int lit = w->kind == WL_GOURAUD;
        gl->enable(s, FF_LIGHTING, lit);
        /* Quads facing the eye, each nearer than the one before and as
        ** large as the view at its depth: every fragment passes. Lit, each
        ** corner's normal leans another way, so the colour is a gradient
        ** over the quad; unlit, each quad has one colour. */
        for (int i = 0; i < 8; i++) {
            const float z = -1.8f + 0.2f * (float)i, e = 0.8f * (1.2f - z);
            const float pos[18] = { -e, -e, z, e, -e, z, e, e, z, -e, -e, z, e, e, z, -e, e, z };
            const float nrm[18] = { -0.5f, -0.4f, 1, 0.6f, -0.3f, 1, 0.4f, 0.6f, 1,
                                    -0.5f, -0.4f, 1, 0.4f, 0.6f, 1, -0.6f, 0.5f, 1 };
            const float diffuse[4] = { 0.3f + 0.08f * (float)i, 0.9f - 0.1f * (float)i, 0.5f, 1 };
            if (lit) gl->material(s, FF_DIFFUSE, diffuse);
            else gl->color(s, diffuse[0], diffuse[1], diffuse[2], 1);
            gl->draw_triangles(s, 6, pos, nrm, NULL);
        }
        gl->enable(s, FF_LIGHTING, 1);
        break;
    }
    case WL_SPHERES20:
    case WL_SPHERES3: {
        const int many = w->kind == WL_SPHERES20;
        const ff_mesh *m = many ? &sphere100 : &sphere20;
        frame_setup(gl, 0, 0, many ? 9 : 4);
        const int n = many ? 20 : 3, across = many ? 5 : 3;
        for (int i = 0; i < n; i++) {
            gl->push_matrix(s);
            gl->translate(s, ((float)(i % across) - (float)(across - 1) / 2) * 2.2f,
                          ((float)(i / across) - (float)((n - 1) / across) / 2) * 2.2f, 0);
            gl->draw_triangles(s, m->count, m->pos, m->nrm, NULL);
            gl->pop_matrix(s);
        }
        break;
    }
    default:
        frame_setup(gl, 0, 40, 160);
        gl->bind_texture(s, p->checker_id);
        gl->enable(s, FF_TEXTURE_2D, 1);
        for (int i = 0; i < 100; i++)
            for (int j = 0; j < 100; j++) {
                gl->push_matrix(s);
                gl->translate(s, (float)(i - 50) * 2.2f, 0, (float)(j - 50) * 2.2f);
                gl->draw_triangles(s, small_sphere.count, small_sphere.pos, small_sphere.nrm,
                                   small_sphere.uv);
                gl->pop_matrix(s);
            }
        gl->enable(s, FF_TEXTURE_2D, 0);
    }
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One frame, drawn and read back: its milliseconds, and the processor time
** the process spent on it, all threads together, in *cpu_ms. */
static double time_frame(const workload *w, const ff_gl *gl, const prepared *p, uint8_t *rgb,
                         double *cpu_ms)
{
    const double t0 = now(), c0 = cpu_now();
    draw(w, gl, p);
    gl->read_rgb(gl->self, rgb);
    *cpu_ms = 1000 * (cpu_now() - c0);
    return 1000 * (now() - t0);
}

/* The last of `frames` frames (the ones before it warm the caches). */
static double time_frames(const workload *w, const ff_gl *gl, const prepared *p, uint8_t *rgb,
                          int frames, double *cpu_ms)
{
    double ms = 0;
    for (int f = 0; f < frames; f++) ms = time_frame(w, gl, p, rgb, cpu_ms);
    return ms;
}

/* The median of t[0..n-1] (sorted in place); of an even count, the mean of
** the middle two (not the upper one, which for softpipe's two turns would
** be the slower, in our favour). */
static double median(double *t, int n)
{
    qsort(t, (size_t)n, sizeof t[0], cmp_double);
    return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

/* ---- the Mesa side, in a child process --------------------------------------- */

/* `bench --serve`: reads requests "NAME FRAMES" from stdin, one a line, and
** answers each with the milliseconds and processor milliseconds of the
** last of FRAMES frames of the workload. A workload's context is made (with a warm-up frame, not timed)
** when its name first comes, and kept until another name comes. */
static int serve(void)
{
    prepare();
    char name[64];
    int frames;
    double cpu = 0;
    const workload *current = NULL;
    mesa_backend *b = NULL;
    ff_gl gl;
    prepared p;
    uint8_t *rgb = NULL;
    while (scanf("%63s %d", name, &frames) == 2) {
        const workload *w = NULL;
        for (int i = 0; i < N_WORKLOADS; i++)
            if (!strcmp(name, workloads[i].name)) w = &workloads[i];
        if (!w) return 1;
        if (w != current) {
            if (b) {
                ff_scene_textures_free(&p.solar_tex);
                mesa_backend_destroy(b);
                free(rgb);
            }
            if (!(b = mesa_backend_create(w->width, w->height, &gl))) return 1;
            upload(&gl, &p);
            rgb = malloc((size_t)w->width * (size_t)w->height * 3);
            if (!rgb) return 1;
            current = w;
            time_frame(w, &gl, &p, rgb, &cpu);      /* warm-up */
        }
        const double ms = time_frames(w, &gl, &p, rgb, frames, &cpu);
        printf("%.3f %.3f\n", ms, cpu);
        fflush(stdout);
    }
    return 0;
}

/* A Mesa renderer in a child process (`bench --serve` under GALLIUM_DRIVER
** and LP_NUM_THREADS), asked for one frame at a time. */
typedef struct mesa_child {
    const char *driver;
    pid_t pid;
    FILE *to, *from;
} mesa_child;

static int mesa_start(mesa_child *c, const char *self, const char *driver, int threads)
{
    int down[2], up[2];
    c->driver = driver;
    c->pid = -1;
    if (pipe(down) != 0) return -1;
    if (pipe(up) != 0) {
        close(down[0]);
        close(down[1]);
        return -1;
    }
    /* The parent's ends are closed in every child (the other renderer's
    ** too), or a child would never see the end of its input. */
    fcntl(down[1], F_SETFD, FD_CLOEXEC);
    fcntl(up[0], F_SETFD, FD_CLOEXEC);
    const pid_t pid = fork();
    if (pid == 0) {
        char n[16];
        snprintf(n, sizeof n, "%d", threads);
        setenv("GALLIUM_DRIVER", driver, 1);
        setenv("LP_NUM_THREADS", n, 1);
        dup2(down[0], 0);
        dup2(up[1], 1);
        close(down[0]), close(down[1]), close(up[0]), close(up[1]);
        execl(self, self, "--serve", (char *)NULL);
        _exit(127);
    }
    close(down[0]);
    close(up[1]);
    if (pid < 0) {
        close(down[1]);
        close(up[0]);
        return -1;
    }
    c->pid = pid;
    c->to = fdopen(down[1], "w");
    c->from = fdopen(up[0], "r");
    return c->to && c->from ? 0 : -1;
}

/* The last of `frames` frames of w on the child (its processor time in
** *cpu_ms); -1 when it cannot answer (and then never again). */
static double mesa_frames(mesa_child *c, const workload *w, int frames, double *cpu_ms)
{
    double ms;
    if (c->pid < 0) return -1;
    if (fprintf(c->to, "%s %d\n", w->name, frames) < 0 || fflush(c->to) != 0 ||
        fscanf(c->from, "%lf %lf", &ms, cpu_ms) != 2) {
        fprintf(stderr, "bench: %s gave no answer; its figures are left out\n", c->driver);
        c->pid = -1;
        return -1;
    }
    return ms;
}

static void mesa_stop(mesa_child *c)
{
    if (c->to) fclose(c->to);
    if (c->from) fclose(c->from);
    if (c->pid > 0) waitpid(c->pid, NULL, 0);
}

int main(int argc, char **argv)
{
    int threads = (int)sysconf(_SC_NPROCESSORS_ONLN), runs = 9, quick = 0, no_mesa = 0;
    const char *only = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--threads") && i + 1 < argc) threads = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--runs") && i + 1 < argc) runs = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
        else if (!strcmp(argv[i], "--serve")) return serve();
        else if (!strcmp(argv[i], "--quick")) quick = 1;
        else if (!strcmp(argv[i], "--no-mesa")) no_mesa = 1;
        else {
            const int help = !strcmp(argv[i], "--help");
            fprintf(help ? stdout : stderr,
                    "usage: bench [--threads N] [--runs R] [--only NAME] [--quick] [--no-mesa]\n"
                    "  frames of fixed workloads, ours and Mesa's taken in turn; medians in ms\n"
                    "  --threads N  ours and llvmpipe (LP_NUM_THREADS): threads that draw besides\n"
                    "               the calling one (0: none); default: the cores\n"
                    "  --runs R     turns per renderer and workload (default 9; softpipe 3 when\n"
                    "               its frame takes under a second, else 2)\n"
                    "  --only NAME  one workload: solar_t0 solar_t12 solar_t31 dense fill many\n"
                    "               gouraud gouraud_unlit spheres20 spheres3\n"
                    "  --quick      no softpipe; --no-mesa: ours only (profiling; not kept)\n");
            return help ? 0 : 2;
        }
    }
    if (runs < 1) runs = 1;
    if (runs > 64) runs = 64;
    if (threads < 0) threads = 0;

    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) return 1;
    self[n] = '\0';
    mesa_child lp_child = { "llvmpipe", -1, NULL, NULL }, sp_child = { "softpipe", -1, NULL, NULL };
    if (!no_mesa && mesa_start(&lp_child, self, "llvmpipe", threads) != 0)
        fprintf(stderr, "bench: cannot start llvmpipe\n");
    if (!quick && !no_mesa && mesa_start(&sp_child, self, "softpipe", 1) != 0)
        fprintf(stderr, "bench: cannot start softpipe\n");

    prepare();
    double ours[N_WORKLOADS] = { 0 }, lp[N_WORKLOADS] = { 0 }, sp[N_WORKLOADS] = { 0 };
    double ours_cpu[N_WORKLOADS] = { 0 }, lp_cpu[N_WORKLOADS] = { 0 };
    for (int i = 0; i < N_WORKLOADS; i++) {
        const workload *w = &workloads[i];
        if (only && strcmp(only, w->name)) continue;
        ff_context *ctx;
        ff_error err;
        if (ff_context_create(&ctx, w->width, w->height, &err) != 0) return 1;
        ff_set_threads(ctx, threads);
        ff_gl gl;
        ff_gl_ours(&gl, ctx);
        prepared p;
        upload(&gl, &p);
        uint8_t *rgb = malloc((size_t)w->width * (size_t)w->height * 3);
        if (!rgb) return 1;
        double cpu;
        time_frame(w, &gl, &p, rgb, &cpu);          /* warm-up */
        /* The renderers take turns, the order swapped every round, so that
        ** a machine busier for a while slows them alike. A turn is
        ** TURN_FRAMES frames, the last timed: a frame sequence's frames find
        ** the buffers in the caches and the threads awake, which the other
        ** renderer's turn has taken (a short frame here reaches its steady
        ** time at the third, ours and llvmpipe's alike). softpipe: two
        ** frames a turn (it takes seconds). */
        double t_ours[64], c_ours[64], t_lp[64], c_lp[64], t_sp[64];
        int n_lp = 0, n_sp = 0;
        for (int r = 0; r < runs; r++) {
            double ms;
            if (r & 1) t_ours[r] = time_frames(w, &gl, &p, rgb, TURN_FRAMES, &c_ours[r]);
            if ((ms = mesa_frames(&lp_child, w, TURN_FRAMES, &c_lp[n_lp])) >= 0) t_lp[n_lp++] = ms;
            if (!(r & 1)) t_ours[r] = time_frames(w, &gl, &p, rgb, TURN_FRAMES, &c_ours[r]);
            /* softpipe takes up to seconds a frame: fewer turns. */
            const int sp_turns = n_sp > 0 && t_sp[0] < 1000 ? 3 : 2;
            if (r < sp_turns && (ms = mesa_frames(&sp_child, w, 2, &cpu)) >= 0)
                t_sp[n_sp++] = ms;
            if (getenv("BENCH_ROUNDS"))     /* each round's figures of ours, for diagnosis */
                fprintf(stderr, "%s round %d: ours %.2f ms, cpu %.2f\n", w->name, r, t_ours[r],
                        c_ours[r]);
        }
        ours[i] = median(t_ours, runs);
        ours_cpu[i] = median(c_ours, runs);
        if (n_lp) lp[i] = median(t_lp, n_lp), lp_cpu[i] = median(c_lp, n_lp);
        if (n_sp) sp[i] = median(t_sp, n_sp);
        free(rgb);
        ff_scene_textures_free(&p.solar_tex);
        ff_context_destroy(ctx);
    }
    mesa_stop(&lp_child);
    mesa_stop(&sp_child);

    /* The previous run, for comparison. */
    /* Each workload's line of the previous run is kept whole, so that a run
    ** of some workloads (--only) leaves the others' figures in the file. */
    double prev[N_WORKLOADS] = { 0 };
    char prev_line[N_WORKLOADS][256] = { { 0 } };
    mkdir("build/bench-results", 0777);
    char last_path[64];
    snprintf(last_path, sizeof last_path, "build/bench-results/last-t%d.txt", threads);
    FILE *pf = fopen(last_path, "r");
    char line[256];
    while (pf && fgets(line, sizeof line, pf)) {
        char key[64];
        double v;
        if (sscanf(line, "%63s %lf", key, &v) != 2) continue;
        for (int i = 0; i < N_WORKLOADS; i++)
            if (!strcmp(key, workloads[i].name)) {
                prev[i] = v;
                snprintf(prev_line[i], sizeof prev_line[i], "%s", line);
            }
    }
    if (pf) fclose(pf);

    printf("threads: %d (ours: --threads %d, llvmpipe: LP_NUM_THREADS=%d); softpipe is "
           "single-threaded\n"
           "(cpu: processor ms per frame, all the process's threads; ours and llvmpipe draw on\n"
           " that many threads besides the one that makes the calls, which bins meanwhile;\n"
           " ours has at most as many at work at once as there are cores)\n",
           threads, threads, threads);
    printf("%-13s %8s %7s %9s %7s %9s %9s %9s %9s %8s %10s\n", "workload", "ours ms", "cpu",
           "llvmpipe", "cpu", "softpipe", "/llvmpipe", "/softpipe", "Mtri/s", "Mpix/s", "last ours");
    /* A run without Mesa (profiling, often under valgrind) is not kept. */
    FILE *out = no_mesa ? NULL : fopen(last_path, "w");
    if (!out && !no_mesa) fprintf(stderr, "bench: cannot write %s: this run is not kept\n", last_path);
    for (int i = 0; i < N_WORKLOADS; i++) {
        const workload *w = &workloads[i];
        if (only && strcmp(only, w->name)) {
            if (out && prev_line[i][0]) fputs(prev_line[i], out);
            continue;
        }
        const double tris = (double)triangles_of(w);
        const double pix = (double)w->width * w->height * (w->layers ? w->layers : 1);
        char last[32] = "-";
        if (prev[i] > 0) snprintf(last, sizeof last, "%.1f", prev[i]);
        printf("%-13s %8.1f %7.1f %9.1f %7.1f %9.1f %9.3f %9.4f %9.3g %8.1f %10s\n", w->name,
               ours[i], ours_cpu[i], lp[i], lp_cpu[i], sp[i], lp[i] > 0 ? ours[i] / lp[i] : 0,
               sp[i] > 0 ? ours[i] / sp[i] : 0, tris / ours[i] / 1000, pix / ours[i] / 1000, last);
        if (out)
            fprintf(out, "%s %.3f cpu %.3f llvmpipe %.3f cpu %.3f softpipe %.3f threads %d\n", w->name,
                    ours[i], ours_cpu[i], lp[i], lp_cpu[i], sp[i], threads);
    }
    if (out) fclose(out);
    return 0;
}
