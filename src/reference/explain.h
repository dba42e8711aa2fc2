/*
** explain.h: a pixel's history, printed as the reference pipeline draws
** it (explain.c): every fragment that reaches the pixel, in order, with the
** numbers of every stage (ff_explain_pixel, render-frame --explain X,Y).
*/
#ifndef FF_REFERENCE_EXPLAIN_H
#define FF_REFERENCE_EXPLAIN_H

#include <stdio.h>
#include "reference.h"

typedef struct ff__explainer {
    FILE *out;
    char label[256];            /* what the draw calls draw now (ff_label) */
    unsigned long draw_call;    /* draw calls so far, this one's number */
    unsigned long fragments;    /* reported so far */
} ff__explainer;

/* An ff__probe's fn: prints the fragment; user is an ff__explainer. */
void ff__explain_fragment(void *user, const ff__fragment_trace *t);

#endif
