/*
** exactmath.h: floorf and rintf for the per-pixel loops, without a call into
** libm (on x86-64's SSE2 baseline the compiler cannot inline either).
**
** Both give exactly what the C library gives, for every input they accept:
** they are not approximations, so the pixels do not change.
*/
#ifndef FF_EXACTMATH_H
#define FF_EXACTMATH_H

#include <math.h>

/* floorf(x): truncation corrects by one below zero. Floats of magnitude
** 2^23 or more are whole numbers already (and NaN passes through); so are
** both zeros (truncation would make -0 into +0). */
static inline float ff_floorf(float x)
{
    if (!(fabsf(x) < 8388608.0f) || x == 0.0f) return x;
    const float t = (float)(int)x;
    return t > x ? t - 1.0f : t;
}

/* rintf(x) for |x| < 2^22, rounding half to even in the default rounding
** mode: adding 1.5 * 2^23 moves x into [2^23, 2^24), where the float's last
** bit is 1, so the addition itself rounds the fraction away; subtracting
** gives the rounded value back. Both steps are exact IEEE operations. One
** difference: a zero result is always +0 (rintf(-0.3) is -0); every caller
** turns the result into an integer, where the two zeros are one. */
static inline float ff_rint_small(float x)
{
    return (x + 12582912.0f) - 12582912.0f;
}

#endif
