/*
** workers.h: a small pool of threads that run numbered items of a job.
**
** A job is a function called once for every item i in [0, n). Which thread
** runs which item is not fixed, so a job must give the same result whoever
** runs it: the rasteriser's items are disjoint tiles, the vertex stage's
** chunks have buffers of their own.
**
** Two jobs can be under way at once, as in llvmpipe: one in the background
** (the tiles of a flush, drawn while the caller goes on transforming and
** setting up the next triangles) and one the caller waits for. The pool's
** threads take the background job's items first, then the caller's.
**
** However many threads the pool has, no more of them and the caller are
** awake at once than there are processors (workers.c says why): the
** caller counts as one whenever it is not asleep, and a pool larger than
** the processors less one takes turns.
*/
#ifndef FF_WORKERS_H
#define FF_WORKERS_H

typedef struct ff_workers ff_workers;
typedef void (*ff_job_fn)(void *ctx, int item);

/* A pool of `threads` threads besides the caller's, of which `processors`,
** the caller included, may be awake at once (< 1: the processors online);
** NULL if threads < 1 or none can be started, and then every job runs on
** the caller, at once. */
ff_workers *ff__workers_create(int threads, int processors);
void ff__workers_destroy(ff_workers *w);

/* Runs the job on the pool and the caller; returns when every item is done. */
void ff__workers_run(ff_workers *w, ff_job_fn job, void *ctx, int items);

/* Starts the job in the background, on the pool only, and returns. One
** background job at a time: the previous one is waited for first. ctx must
** stay valid, and what the job reads unchanged, until ff__workers_wait. */
void ff__workers_start(ff_workers *w, ff_job_fn job, void *ctx, int items);
/* Returns when the background job (if any) is done; the caller takes its
** items that no thread has begun, rather than sit idle. */
void ff__workers_wait(ff_workers *w);

#endif
