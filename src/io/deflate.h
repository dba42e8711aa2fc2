/*
** deflate.h: a zlib stream made at memory speed for rendered frames
** (internal to the library; the PNG writer's level 1, see png.h).
**
** A frame's rows, Up filtered, are mostly runs of one byte (the black
** sky, the unchanged parts of a row below another). This coder knows one
** trick: a run of three or more equal bytes becomes copies of the byte
** before it (length up to 258, distance 1); every other byte is a
** literal. Everything goes in one block with the fixed Huffman codes of
** RFC 1951 section 3.2.6, so there is no table to build and nothing to
** search: the bytes out depend on the bytes in and nothing else (not the
** zlib version, not the machine; doc/matching.md). The Adler-32 of the
** zlib trailer is summed as it goes, a run in one step.
**
** Any inflater reads the stream (tests/test_deflate.c reads it back with
** zlib). It is larger than zlib's: a run of 258 bytes costs 13 bits, a
** literal 8 or 9.
*/
#ifndef FF_IO_DEFLATE_H
#define FF_IO_DEFLATE_H

#include <stddef.h>
#include <stdint.h>

/* The most bytes ff__deflate_runs writes for n bytes in: a literal is at
** most 9 bits; the zlib header, the block's header and end code, the
** Adler-32 and the bit writer's last word come on top. */
#define FF__DEFLATE_RUNS_BOUND(n) ((n) + (n) / 8 + 32)

/* Compresses in[0..n) into a zlib stream (RFC 1950) in out, which holds
** at least FF__DEFLATE_RUNS_BOUND(n) bytes; returns the stream's size. */
size_t ff__deflate_runs(const uint8_t *in, size_t n, uint8_t *out);

#endif
