/*
** workers.c: the thread pool (see workers.h). POSIX threads; items are
** claimed from an atomic counter, so a thread that finishes early takes the
** next item instead of waiting.
**
** A job is done when all its items are claimed and no thread is inside it
** any more (`busy`, changed under the lock; atomic, so that a caller
** waiting awake can read it without the lock). A thread copies the job's
** function and argument under the lock when it joins, so the record can be
** reused as soon as the job is done.
*/
#define _POSIX_C_SOURCE 200809L
#include "workers.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

typedef struct pool_job {
    ff_job_fn fn;
    void *ctx;
    int items;
    atomic_int next;            /* the next item to claim */
    atomic_int busy;            /* threads inside the job (changed under the lock) */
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
    atomic_uint begun;          /* jobs begun so far */
    /* The pool and the caller have a processor each (cores > threads): then
    ** a thread waits awake a while before it sleeps, and the pool takes the
    ** background job first (thread_main). */
    int processor_each;
};

/* How long a thread out of work stays awake for the next job, and a
** caller for the end of the job it waits for (finish), when the pool and
** the caller have a processor each. A thread woken from sleep is
** often put on the processor of the thread that woke it, beside it, and
** kept there while it is warm in that processor's caches, even with another
** processor idle: then a frame is drawn on one processor (seen in make
** bench for rounds on end after another renderer's turn). Awake, it keeps
** its own. Not done when threads outnumber processors: there the wait
** would take time from a thread with work. */
#define SPIN_MICROSECONDS 300

static double now_us(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e6 + (double)t.tv_nsec * 1e-3;
}

static inline void cpu_relax(void)
{
#if defined(__SSE2__)
    _mm_pause();
#endif
}

/* One turn of a wait awake (cpu_relax); false once `until` has passed
** (the clock read every 64 turns: it costs more than a turn). */
static inline int spinning(unsigned turn, double until)
{
    cpu_relax();
    return (turn & 63) != 0 || now_us() <= until;
}

/* Waits for a job to be begun, awake for a while, then asleep; with the
** lock held. */
static void wait_for_work(ff_workers *w)
{
    const unsigned seen = atomic_load(&w->begun);
    if (w->processor_each) {
        pthread_mutex_unlock(&w->lock);
        const double until = now_us() + SPIN_MICROSECONDS;
        for (unsigned turn = 1; atomic_load(&w->begun) == seen && spinning(turn, until); turn++) {
        }
        pthread_mutex_lock(&w->lock);
    }
    if (atomic_load(&w->begun) == seen && !w->quit) pthread_cond_wait(&w->wake, &w->lock);
}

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

/* Takes part in j and returns once it is done; with the lock held. The
** threads still inside it are waited for awake a while first, when the
** caller has a processor of its own: woken from sleep, it would lose tens
** of microseconds a wait (60 to 200 seen here, on a virtual machine), and
** a frame waits so two or three times. */
static void finish(ff_workers *w, pool_job *j)
{
    take_part(w, j);
    if (w->processor_each && atomic_load(&j->busy) > 0) {
        pthread_mutex_unlock(&w->lock);
        const double until = now_us() + SPIN_MICROSECONDS;
        for (unsigned turn = 1; atomic_load(&j->busy) > 0 && spinning(turn, until); turn++) {
        }
        pthread_mutex_lock(&w->lock);
    }
    while (j->busy > 0) pthread_cond_wait(&w->finished, &w->lock);
    j->active = 0;
}

static void *thread_main(void *arg)
{
    ff_workers *w = arg;
    /* Which job first. When the pool and the caller have a processor each,
    ** the background one: the next flush waits for it, and the caller does
    ** its own job meanwhile. When threads outnumber processors, the
    ** caller's: the caller waits for it, and it is the thread that feeds
    ** the others (it transforms, sets up and bins), so processor time it
    ** loses to drawing threads is lost by the whole frame. */
    pool_job *first = w->processor_each ? &w->background : &w->caller;
    pool_job *second = w->processor_each ? &w->caller : &w->background;
    pthread_mutex_lock(&w->lock);
    while (!w->quit) {
        if (claimable(first)) take_part(w, first);
        else if (claimable(second)) take_part(w, second);
        else wait_for_work(w);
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
    atomic_init(&w->background.busy, 0);
    atomic_init(&w->caller.busy, 0);
    atomic_init(&w->begun, 0);
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    w->processor_each = cores > threads;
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
    atomic_fetch_add(&w->begun, 1);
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
    atomic_fetch_add(&w->begun, 1);     /* a thread awake sees it at once */
    pthread_cond_broadcast(&w->wake);
    pthread_mutex_unlock(&w->lock);
    for (int i = 0; i < w->count; i++) pthread_join(w->threads[i], NULL);
    pthread_mutex_destroy(&w->lock);
    pthread_cond_destroy(&w->wake);
    pthread_cond_destroy(&w->finished);
    free(w->threads);
    free(w);
}
