/*
** cases.h: the conformance cases. Each is a short function that issues GL
** calls through an ff_gl; the conformance program runs it on our pipeline
** and on Mesa and compares the frames.
*/
#ifndef FF_CONFORMANCE_CASES_H
#define FF_CONFORMANCE_CASES_H

#include "ff_gl.h"

enum {
    CASE_KNOWN_DEVIATION = 1,   /* Mesa departs from the GL spec here: reported, not failed */
};

typedef struct conformance_case {
    const char *name;
    void (*draw)(const ff_gl *gl);
    int flags;
    const char *note;
} conformance_case;

extern const conformance_case conformance_cases[];
extern const int conformance_case_count;

#endif
