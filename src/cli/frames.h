/*
** frames.h: which frames a render-frame run makes, and their file names
** (internal to the programs; see doc/render-frame.1, "FRAMES").
**
** A sequence is a range of frame numbers at a frame rate: frame N is the
** frame at time OFFSET + N / FPS, whichever run renders it, and its file
** name is the pattern with N in it. So three runs that each render a part
** of one animation write three parts of one numbered sequence, never over
** each other's files, and a part can be made again alone.
*/
#ifndef FF_CLI_FRAMES_H
#define FF_CLI_FRAMES_H

#include <stddef.h>

/* The most frames one run plans. */
#define FRAMES_MAX 1000000L

typedef struct frame_plan {
    long *numbers;                  /* in the order they are rendered */
    long count;
    double fps, offset;             /* frame N is at offset + N / fps ... */
    double range_step;              /* ... or, for a --range, at range_step * N */
} frame_plan;

/* The time of frame number n. */
double frames_time(const frame_plan *p, long n);

/* Frames first to last (inclusive) every step. -1 with a message in why
** if they are more than FRAMES_MAX or none. */
int frames_span(frame_plan *p, long first, long last, long step, char *why, size_t size);

/* Keeps the k-th (1-based) of n shards of the plan: every n-th frame from
** the k-th (interleaved), or the k-th of n runs of consecutive frames as
** equal as they can be (contiguous). A shard may be empty. */
void frames_shard(frame_plan *p, long k, long n, int contiguous);

void frames_free(frame_plan *p);

/* A file name pattern holds one frame number: printf's %d, %Nd or %0Nd
** (with %% for a percent sign), or a run of # (Blender's: as many digits,
** zero-padded). Returns 1 if it holds one, 0 if none (a plain name), -1 if
** it is malformed (two numbers, another conversion, or a width over 32),
** with the reason in why. */
int frames_pattern(const char *pattern, char *why, size_t size);

/* The name of frame n; -1 if it does not fit in size. */
int frames_name(const char *pattern, long n, char *out, size_t size);

#endif
