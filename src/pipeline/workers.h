/*
** workers.h: a small pool of threads that run numbered items of one job.
**
** ff_workers_run(w, job, ctx, n) calls job(ctx, i) once for every i in
** [0, n), on the pool's threads and the caller's, and returns when all are
** done. Which thread runs which item is not fixed, so a job must give the
** same result whoever runs it: the rasteriser's items are disjoint tiles.
*/
#ifndef FF_WORKERS_H
#define FF_WORKERS_H

typedef struct ff_workers ff_workers;
typedef void (*ff_job_fn)(void *ctx, int item);

/* A pool of `threads` - 1 threads (the caller is the last one); NULL if
** threads <= 1 or the threads cannot be started, and then ff_workers_run
** runs everything on the caller. */
ff_workers *ff_workers_create(int threads);
void ff_workers_run(ff_workers *w, ff_job_fn job, void *ctx, int items);
void ff_workers_destroy(ff_workers *w);

#endif
