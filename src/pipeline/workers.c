/*
** workers.c: the thread pool (see workers.h). POSIX threads; items are
** claimed from an atomic counter, so a thread that finishes early takes the
** next item instead of waiting.
**
** A job is done when all its items are claimed and no thread is inside it
** any more (`busy`, counted under the lock). A thread copies the job's
** function and argument under the lock when it joins, so the record can be
** reused as soon as the job is done.
*/
#include "workers.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>

typedef struct pool_job {
    ff_job_fn fn;
    void *ctx;
    int items;
    atomic_int next;            /* the next item to claim */
    int busy;                   /* threads inside the job (the lock guards it) */
    int active;                 /* started and not yet waited for */
} pool_job;

struct ff_workers {
    int count;                  /* threads in the pool (the caller not counted) */
    pthread_t *threads;
    pthread_mutex_t lock;
    pthread_cond_t wake;        /* a job has items to claim, or quit */
    pthread_cond_t finished;    /* a thread left a job */
    int quit;
    pool_job background, caller;
};

static int claimable(pool_job *j)
{
    return j->active && atomic_load(&j->next) < j->items;
}

/* Runs items of j until none is left to claim. Called with the lock not held,
** after joining (busy counted). */
static void drain(pool_job *j, ff_job_fn fn, void *ctx, int items)
{
    for (;;) {
        const int i = atomic_fetch_add(&j->next, 1);
        if (i >= items) return;
        fn(ctx, i);
    }
}

/* Joins j, runs what is left of it and leaves; with the lock held. */
static void take_part(ff_workers *w, pool_job *j)
{
    j->busy++;
    const ff_job_fn fn = j->fn;
    void *ctx = j->ctx;
    const int items = j->items;
    pthread_mutex_unlock(&w->lock);
    drain(j, fn, ctx, items);
    pthread_mutex_lock(&w->lock);
    if (--j->busy == 0) pthread_cond_broadcast(&w->finished);
}

/* Takes part in j and returns once it is done; with the lock held. */
static void finish(ff_workers *w, pool_job *j)
{
    take_part(w, j);
    while (j->busy > 0) pthread_cond_wait(&w->finished, &w->lock);
    j->active = 0;
}

static void *thread_main(void *arg)
{
    ff_workers *w = arg;
    pthread_mutex_lock(&w->lock);
    while (!w->quit) {
        /* The background job first: the next flush waits for it. */
        if (claimable(&w->background)) take_part(w, &w->background);
        else if (claimable(&w->caller)) take_part(w, &w->caller);
        else pthread_cond_wait(&w->wake, &w->lock);
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

ff_workers *ff_workers_create(int threads)
{
    if (threads < 1) return NULL;
    ff_workers *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->threads = calloc((size_t)threads, sizeof *w->threads);
    if (!w->threads) {
        free(w);
        return NULL;
    }
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->wake, NULL);
    pthread_cond_init(&w->finished, NULL);
    atomic_init(&w->background.next, 0);
    atomic_init(&w->caller.next, 0);
    for (int i = 0; i < threads; i++) {
        if (pthread_create(&w->threads[i], NULL, thread_main, w) != 0) break;
        w->count++;
    }
    if (w->count == 0) {
        ff_workers_destroy(w);
        return NULL;
    }
    return w;
}

/* Makes j the job fn(ctx, 0 .. items - 1) and wakes the pool; with the lock held. */
static void begin(ff_workers *w, pool_job *j, ff_job_fn fn, void *ctx, int items)
{
    j->fn = fn;
    j->ctx = ctx;
    j->items = items;
    atomic_store(&j->next, 0);
    j->active = 1;
    pthread_cond_broadcast(&w->wake);
}

void ff_workers_run(ff_workers *w, ff_job_fn job, void *ctx, int items)
{
    if (!w || items <= 1) {
        for (int i = 0; i < items; i++) job(ctx, i);
        return;
    }
    pthread_mutex_lock(&w->lock);
    begin(w, &w->caller, job, ctx, items);
    finish(w, &w->caller);
    pthread_mutex_unlock(&w->lock);
}

void ff_workers_start(ff_workers *w, ff_job_fn job, void *ctx, int items)
{
    if (!w) {
        for (int i = 0; i < items; i++) job(ctx, i);
        return;
    }
    pthread_mutex_lock(&w->lock);
    if (w->background.active) finish(w, &w->background);
    begin(w, &w->background, job, ctx, items);
    pthread_mutex_unlock(&w->lock);
}

void ff_workers_wait(ff_workers *w)
{
    if (!w) return;
    pthread_mutex_lock(&w->lock);
    if (w->background.active) finish(w, &w->background);
    pthread_mutex_unlock(&w->lock);
}

void ff_workers_destroy(ff_workers *w)
{
    if (!w) return;
    pthread_mutex_lock(&w->lock);
    if (w->background.active) finish(w, &w->background);
    w->quit = 1;
    pthread_cond_broadcast(&w->wake);
    pthread_mutex_unlock(&w->lock);
    for (int i = 0; i < w->count; i++) pthread_join(w->threads[i], NULL);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->wake);
    pthread_cond_destroy(&w->finished);
    free(w->threads);
    free(w);
}
