/*
** suggest.h: "did you mean ...?" for a misspelt name (internal to the
** library and its programs).
*/
#ifndef FF_IO_SUGGEST_H
#define FF_IO_SUGGEST_H

#include <stddef.h>

/* The candidate closest to word, ignoring case, if it is at most two edits
** away (an insertion, a deletion, a substitution or a swap of neighbours
** each count one) and closer than any other; else NULL. */
const char *ff__suggest(const char *word, const char *const *candidates, size_t count);

#endif
