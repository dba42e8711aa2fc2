/*
** writer.c: the frame writer threads (see writer.h).
**
** A ring of frame buffers (one more than the threads): the renderer fills
** them in turn, the threads take the full ones in turn, encode and write
** them. Each frame's manifest line is kept by its place in the sequence
** and written in that order at the end, whichever thread finished first.
*/
#define _POSIX_C_SOURCE 200809L
#include "writer.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "../io/sha256.h"

enum { SLOT_FREE, SLOT_FULL, SLOT_WRITING };

typedef struct slot {
    uint8_t *rgb;
    char name[4096];
    long number, index;             /* frame number; place among the frames handed over */
    double time, ms;
    int state, skipped;             /* skipped: only its manifest line */
} slot;

#define WRITER_MAX_THREADS 16

struct frame_writer {
    int width, height, thread_count, slot_count;
    ff_image_write_options options;
    FILE *manifest;
    pthread_t threads[WRITER_MAX_THREADS];
    pthread_mutex_t lock;
    pthread_cond_t changed;         /* a slot filled or freed, or quit */
    slot slots[WRITER_MAX_THREADS + 1];
    int next_fill, next_take;
    long handed;                    /* frames handed over so far */
    char **lines;                   /* manifest lines by index */
    long line_cap;
    int quit, failed;
    char error[1024];
};

/* Writes one frame; its manifest line into *line (malloc'd). */
static int write_slot(frame_writer *w, const slot *s, char **line, char *err, size_t size)
{
    ff_error e;
    *line = NULL;
    if (!s->skipped && ff_image_write_with(s->name, s->rgb, w->width, w->height, &w->options, &e) != 0) {
        snprintf(err, size, "%s", e.msg);
        return -1;
    }
    if (!w->manifest) return 0;
    char sha[65];
    if (ff__sha256_file(s->name, sha) != 0) {
        snprintf(err, size, "%.900s: cannot read it for the manifest", s->name);
        return -1;
    }
    char buf[4400];
    if (s->skipped) snprintf(buf, sizeof buf, "%ld\t%.6f\t%s\t%s\tskipped\n", s->number, s->time, s->name, sha);
    else snprintf(buf, sizeof buf, "%ld\t%.6f\t%s\t%s\t%.1f\n", s->number, s->time, s->name, sha, s->ms);
    *line = strdup(buf);
    if (!*line) {
        snprintf(err, size, "out of memory for the manifest");
        return -1;
    }
    return 0;
}

/* Keeps line at its index (with the lock held). */
static int keep_line(frame_writer *w, long index, char *line)
{
    if (index >= w->line_cap) {
        long cap = w->line_cap ? 2 * w->line_cap : 256;
        while (cap <= index) cap *= 2;
        char **grown = realloc(w->lines, (size_t)cap * sizeof *grown);
        if (!grown) return -1;
        memset(grown + w->line_cap, 0, (size_t)(cap - w->line_cap) * sizeof *grown);
        w->lines = grown;
        w->line_cap = cap;
    }
    w->lines[index] = line;
    return 0;
}

static void *writer_main(void *arg)
{
    frame_writer *w = arg;
    pthread_mutex_lock(&w->lock);
    for (;;) {
        slot *s = &w->slots[w->next_take];
        while (s->state != SLOT_FULL && !w->quit) {
            pthread_cond_wait(&w->changed, &w->lock);
            s = &w->slots[w->next_take];
        }
        if (s->state != SLOT_FULL) break;       /* quit, and nothing left */
        s->state = SLOT_WRITING;
        w->next_take = (w->next_take + 1) % w->slot_count;
        const int skip_all = w->failed;
        pthread_mutex_unlock(&w->lock);
        char err[1024] = "", *line = NULL;
        const int bad = !skip_all && write_slot(w, s, &line, err, sizeof err) != 0;
        pthread_mutex_lock(&w->lock);
        if (line && keep_line(w, s->index, line) != 0) {
            free(line);
            snprintf(err, sizeof err, "out of memory for the manifest");
        }
        if ((bad || err[0]) && !w->failed) {
            w->failed = 1;
            snprintf(w->error, sizeof w->error, "%s", err);
        }
        s->state = SLOT_FREE;
        pthread_cond_broadcast(&w->changed);
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

frame_writer *writer_start(int width, int height, int threads, const ff_image_write_options *options,
                           FILE *manifest)
{
    frame_writer *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->width = width;
    w->height = height;
    w->thread_count = threads < 1 ? 1 : threads > WRITER_MAX_THREADS ? WRITER_MAX_THREADS : threads;
    w->slot_count = w->thread_count + 1;
    if (options) w->options = *options;
    w->manifest = manifest;
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->changed, NULL);
    const size_t n = (size_t)width * (size_t)height * 3;
    int ok = 1;
    for (int i = 0; i < w->slot_count; i++) ok &= (w->slots[i].rgb = malloc(n)) != NULL;
    int started = 0;
    while (ok && started < w->thread_count &&
           pthread_create(&w->threads[started], NULL, writer_main, w) == 0)
        started++;
    if (!ok || started == 0) {
        for (int i = 0; i < w->slot_count; i++) free(w->slots[i].rgb);
        pthread_mutex_destroy(&w->lock);
        pthread_cond_destroy(&w->changed);
        free(w);
        return NULL;
    }
    w->thread_count = started;
    return w;
}

uint8_t *writer_buffer(frame_writer *w)
{
    pthread_mutex_lock(&w->lock);
    slot *s = &w->slots[w->next_fill];
    while (s->state != SLOT_FREE) pthread_cond_wait(&w->changed, &w->lock);
    pthread_mutex_unlock(&w->lock);
    return s->rgb;
}

static int hand_over(frame_writer *w, const char *name, long number, double time, double ms,
                     int skipped)
{
    pthread_mutex_lock(&w->lock);
    slot *s = &w->slots[w->next_fill];
    while (s->state != SLOT_FREE) pthread_cond_wait(&w->changed, &w->lock);
    snprintf(s->name, sizeof s->name, "%s", name);
    s->number = number;
    s->index = w->handed++;
    s->time = time;
    s->ms = ms;
    s->skipped = skipped;
    s->state = SLOT_FULL;
    w->next_fill = (w->next_fill + 1) % w->slot_count;
    const int failed = w->failed;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    return failed ? -1 : 0;
}

int writer_submit(frame_writer *w, const char *name, long number, double time, double ms)
{
    return hand_over(w, name, number, time, ms, 0);
}

int writer_skip(frame_writer *w, const char *name, long number, double time)
{
    return hand_over(w, name, number, time, 0, 1);
}

int writer_finish(frame_writer *w, char *err, size_t size)
{
    pthread_mutex_lock(&w->lock);
    w->quit = 1;
    pthread_cond_broadcast(&w->changed);
    pthread_mutex_unlock(&w->lock);
    for (int i = 0; i < w->thread_count; i++) pthread_join(w->threads[i], NULL);
    int failed = w->failed;
    if (failed) snprintf(err, size, "%s", w->error);
    for (long i = 0; i < w->line_cap; i++) {
        if (w->lines[i] && !failed && fputs(w->lines[i], w->manifest) < 0) {
            snprintf(err, size, "cannot write the manifest");
            failed = 1;
        }
        free(w->lines[i]);
    }
    free(w->lines);
    for (int i = 0; i < w->slot_count; i++) free(w->slots[i].rgb);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->changed);
    free(w);
    return failed ? -1 : 0;
}
