/*
** writer.h: frames encoded and written on a thread of their own, in order,
** while the next frame renders (internal to render-frame).
**
** Encoding a PNG costs about as much as rendering the frame; done after
** each frame on the rendering thread, it would double a sequence's time.
** The writer's threads encode and write the frames handed over while the
** renderer draws the next one into another buffer; each file is written
** whole or not at all (ff_image_write), and the manifest's lines come out
** in the order the frames were handed over, whichever thread was first.
*/
#ifndef FF_CLI_WRITER_H
#define FF_CLI_WRITER_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "ff_image.h"

typedef struct frame_writer frame_writer;

/* A writer for width x height frames with `threads` threads (1 to 16);
** manifest may be NULL. NULL if it cannot be made (out of memory, or no
** thread). */
frame_writer *writer_start(int width, int height, int threads, const ff_image_write_options *options,
                           FILE *manifest);

/* The buffer to render the next frame into (waits until it is free). */
uint8_t *writer_buffer(frame_writer *w);

/* Hands the buffer from writer_buffer over, to be written to name. -1 if
** an earlier frame could not be written (writer_finish says why). */
int writer_submit(frame_writer *w, const char *name, long number, double time, double ms);

/* A frame whose file is already there (--skip-existing): its manifest line,
** in its place among the others (the file is read for its checksum). */
int writer_skip(frame_writer *w, const char *name, long number, double time);

/* Waits for every frame handed over, ends the thread and frees the writer.
** 0, or -1 with the first failure's message in err. */
int writer_finish(frame_writer *w, char *err, size_t size);

#endif
