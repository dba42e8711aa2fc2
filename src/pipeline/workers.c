/*
** workers.c: the thread pool (see workers.h). POSIX threads; items are
** claimed from an atomic counter, so a thread that finishes early takes the
** next item instead of waiting.
*/
#include "workers.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>

struct ff_workers {
    int count;                  /* threads in the pool (the caller not counted) */
    pthread_t *threads;
    pthread_mutex_t lock;
    pthread_cond_t start, finished;
    unsigned long generation;   /* bumped for every job */
    int quit;
    /* The job under way. */
    ff_job_fn job;
    void *ctx;
    int items;
    atomic_int next;
    int busy;                   /* pool threads still inside the job */
};

static void drain(ff_workers *w)
{
    for (;;) {
        const int i = atomic_fetch_add(&w->next, 1);
        if (i >= w->items) return;
        w->job(w->ctx, i);
    }
}

static void *thread_main(void *arg)
{
    ff_workers *w = arg;
    unsigned long seen = 0;
    pthread_mutex_lock(&w->lock);
    for (;;) {
        while (!w->quit && w->generation == seen) pthread_cond_wait(&w->start, &w->lock);
        if (w->quit) break;
        seen = w->generation;
        pthread_mutex_unlock(&w->lock);
        drain(w);
        pthread_mutex_lock(&w->lock);
        if (--w->busy == 0) pthread_cond_signal(&w->finished);
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

ff_workers *ff_workers_create(int threads)
{
    if (threads <= 1) return NULL;
    ff_workers *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->threads = calloc((size_t)threads - 1, sizeof *w->threads);
    if (!w->threads) {
        free(w);
        return NULL;
    }
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->start, NULL);
    pthread_cond_init(&w->finished, NULL);
    atomic_init(&w->next, 0);
    for (int i = 0; i < threads - 1; i++) {
        if (pthread_create(&w->threads[i], NULL, thread_main, w) != 0) break;
        w->count++;
    }
    if (w->count == 0) {
        ff_workers_destroy(w);
        return NULL;
    }
    return w;
}

void ff_workers_run(ff_workers *w, ff_job_fn job, void *ctx, int items)
{
    if (!w || items <= 1) {
        for (int i = 0; i < items; i++) job(ctx, i);
        return;
    }
    pthread_mutex_lock(&w->lock);
    w->job = job;
    w->ctx = ctx;
    w->items = items;
    atomic_store(&w->next, 0);
    w->busy = w->count;
    w->generation++;
    pthread_cond_broadcast(&w->start);
    pthread_mutex_unlock(&w->lock);
    drain(w);                   /* the caller works too */
    pthread_mutex_lock(&w->lock);
    while (w->busy > 0) pthread_cond_wait(&w->finished, &w->lock);
    pthread_mutex_unlock(&w->lock);
}

void ff_workers_destroy(ff_workers *w)
{
    if (!w) return;
    pthread_mutex_lock(&w->lock);
    w->quit = 1;
    pthread_cond_broadcast(&w->start);
    pthread_mutex_unlock(&w->lock);
    for (int i = 0; i < w->count; i++) pthread_join(w->threads[i], NULL);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->start);
    pthread_cond_destroy(&w->finished);
    free(w->threads);
    free(w);
}
