/*
** test_vec4_portable.c: test_vec4 with the portable code of vec4.h and
** filter.h, the code machines without SSE2 run (see test_vec4.c).
*/
#undef __SSE2__
#include "test_vec4.c"
