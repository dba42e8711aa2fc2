/*
** sha256.h: SHA-256 (FIPS 180-4), for the frame manifest's checksums
** (internal to the library and its programs).
*/
#ifndef FF_IO_SHA256_H
#define FF_IO_SHA256_H

#include <stddef.h>
#include <stdint.h>

typedef struct ff__sha256 {
    uint32_t h[8];
    uint64_t length;                /* bytes so far */
    uint8_t block[64];
    size_t used;                    /* bytes waiting in block */
} ff__sha256;

void ff__sha256_init(ff__sha256 *s);
void ff__sha256_add(ff__sha256 *s, const void *data, size_t n);
/* The digest as 64 lowercase hex digits and a NUL. */
void ff__sha256_hex(ff__sha256 *s, char out[65]);

/* The digest of a whole file into out; -1 if it cannot be read. */
int ff__sha256_file(const char *path, char out[65]);

#endif
