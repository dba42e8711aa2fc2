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
**
** At most `processors` of the pool's threads and the caller are awake at
** once (`awake`): working in a job, or waiting awake for one. The caller
** counts whenever it is not asleep, since it is then doing its own work
** (transforming, binning) or drawing. A pool thread takes a place before it
** joins a job and gives it up when it leaves, or between two items when the
** caller has woken and the count is over. Why: with more threads than
** processors, the system shares them out in slices of milliseconds, longer
** than a whole frame here, so a thread put off a processor in the middle of
** a tile, or the caller put off in the middle of binning, holds up every
** other thread for its slice (on 2 processors, a Solar System frame took
** 2.9 ms with 3 threads, against 2.5 with 2: medians of eleven make bench
** runs).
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
    pthread_cond_t wake;        /* a job has items to claim, a place is free, or quit */
    pthread_cond_t finished;    /* a thread left a job */
    int quit;
    pool_job background, caller;
    atomic_uint begun;          /* jobs begun so far */
    int processors;             /* threads that may be awake at once, the caller included */
    atomic_int awake;           /* threads awake now, the caller included (see above) */
};

/* How long a thread out of work stays awake for the next job, and a
** caller for the end of the job it waits for (finish). A thread woken from
** sleep is often put on the processor of the thread that woke it, beside
** it, and kept there while it is warm in that processor's caches, even
** with another processor idle: then a frame is drawn on one processor
** (seen in make bench for rounds on end after another renderer's turn).
** Awake, it keeps its own. Woken from sleep, a waiting caller also loses
** tens of microseconds (60 to 200 seen here, on a virtual machine), and a
** frame waits so two or three times. Only a thread that holds a place
** waits awake, so the wait never takes a processor from a thread with
** work. */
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

/* Takes a place among the awake threads, if one is free. */
static int take_place(ff_workers *w)
{
    int n = atomic_load(&w->awake);
    while (n < w->processors)
        if (atomic_compare_exchange_weak(&w->awake, &n, n + 1)) return 1;
    return 0;
}

/* Gives up a place if more threads are awake than processors (the caller
** has woken); true if it did. */
static int yield_place(ff_workers *w)
{
    int n = atomic_load(&w->awake);
    while (n > w->processors)
        if (atomic_compare_exchange_weak(&w->awake, &n, n - 1)) return 1;
    return 0;
}

static int claimable(pool_job *j)
{
    return j->active && atomic_load(&j->next) < j->items;
}

/* Waits for a job to be begun or a place to be freed, with the lock held:
** awake for a while if there is no work and a place is free, then asleep. */
static void wait_for_work(ff_workers *w, int work_waiting)
{
    const unsigned seen = atomic_load(&w->begun);
    if (!work_waiting && take_place(w)) {
        pthread_mutex_unlock(&w->lock);
        const double until = now_us() + SPIN_MICROSECONDS;
        for (unsigned turn = 1; atomic_load(&w->begun) == seen &&
                                atomic_load(&w->awake) <= w->processors && spinning(turn, until);
             turn++) {
        }
        atomic_fetch_sub(&w->awake, 1);
        pthread_mutex_lock(&w->lock);
    }
    if (atomic_load(&w->begun) == seen && !w->quit) pthread_cond_wait(&w->wake, &w->lock);
}

/* Runs items of j until none is left to claim, or until the pool thread
** running it gives up its place (pool: it holds one). Called with the lock
** not held, after joining (busy counted). True if the thread still holds
** its place. */
static int drain(ff_workers *w, pool_job *j, ff_job_fn fn, void *ctx, int items, int pool)
{
    for (;;) {
        if (pool && yield_place(w)) return 0;
        const int i = atomic_fetch_add(&j->next, 1);
        if (i >= items) return 1;
        fn(ctx, i);
    }
}

/* Joins j, runs what is left of it (or as much as its place allows) and
** leaves; with the lock held. A pool thread holds a place on entry and
** has given it up on return. */
static void take_part(ff_workers *w, pool_job *j, int pool)
{
    j->busy++;
    const ff_job_fn fn = j->fn;
    void *ctx = j->ctx;
    const int items = j->items;
    pthread_mutex_unlock(&w->lock);
    const int placed = drain(w, j, fn, ctx, items, pool);
    pthread_mutex_lock(&w->lock);
    if (pool && placed) atomic_fetch_sub(&w->awake, 1);
    if (--j->busy == 0) pthread_cond_broadcast(&w->finished);
}

/* The caller takes part in j and returns once it is done; with the lock
** held. The threads still inside it are waited for awake a while first
** (unless more threads are awake than processors), then asleep, and asleep
** the caller's place is free for a pool thread to take the other job. */
static void finish(ff_workers *w, pool_job *j)
{
    take_part(w, j, 0);
    if (atomic_load(&j->busy) > 0 && atomic_load(&w->awake) <= w->processors) {
        pthread_mutex_unlock(&w->lock);
        const double until = now_us() + SPIN_MICROSECONDS;
        for (unsigned turn = 1; atomic_load(&j->busy) > 0 && spinning(turn, until); turn++) {
        }
        pthread_mutex_lock(&w->lock);
    }
    while (j->busy > 0) {
        atomic_fetch_sub(&w->awake, 1);
        pthread_cond_signal(&w->wake);        /* a thread for the other job, if any */
        pthread_cond_wait(&w->finished, &w->lock);
        atomic_fetch_add(&w->awake, 1);
    }
    j->active = 0;
}

static void *thread_main(void *arg)
{
    ff_workers *w = arg;
    /* The background job first: the next flush waits for it, and the
    ** caller does its own job meanwhile. */
    pthread_mutex_lock(&w->lock);
    while (!w->quit) {
        pool_job *j = claimable(&w->background) ? &w->background
                      : claimable(&w->caller)   ? &w->caller
                                                : NULL;
        if (j && take_place(w)) take_part(w, j, 1);
        else wait_for_work(w, j != NULL);
    }
    pthread_mutex_unlock(&w->lock);
    return NULL;
}

ff_workers *ff__workers_create(int threads, int processors)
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
    if (processors < 1) processors = (int)sysconf(_SC_NPROCESSORS_ONLN);
    w->processors = processors < 1 ? 1 : processors;
    atomic_init(&w->awake, 1);          /* the caller */
    for (int i = 0; i < threads; i++) {
        if (pthread_create(&w->threads[i], NULL, thread_main, w) != 0) break;
        w->count++;
    }
    if (w->count == 0) {
        ff__workers_destroy(w);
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
    /* Threads waiting awake see `begun` change; of those asleep, as many
    ** are woken as there are free places (waking more would only have them
    ** take a processor from a thread at work, to find no place and sleep). */
    for (int free = w->processors - atomic_load(&w->awake); free > 0; free--)
        pthread_cond_signal(&w->wake);
}

void ff__workers_run(ff_workers *w, ff_job_fn job, void *ctx, int items)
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

void ff__workers_start(ff_workers *w, ff_job_fn job, void *ctx, int items)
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

void ff__workers_wait(ff_workers *w)
{
    if (!w) return;
    pthread_mutex_lock(&w->lock);
    if (w->background.active) finish(w, &w->background);
    pthread_mutex_unlock(&w->lock);
}

void ff__workers_destroy(ff_workers *w)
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
