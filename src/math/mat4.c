/*
** mat4.c: GL and GLU matrix builders (see ff_math.h, doc/pipeline.md §1).
**
** The arithmetic is written out in the order Mesa and libGLU use, in float
** unless they use double, so that the matrices agree with theirs bit for bit.
** The sine and cosine are computed in double and rounded once to float: that
** is the correctly rounded float on any C library whose double sin and cos
** are, so a rotation does not depend on which libm is installed.
*/
#include "ff_math.h"

#include <math.h>
#include <string.h>


void ff_mat4_identity(ff_mat4 *a)
{
    memset(a, 0, sizeof *a);
    a->m[0] = a->m[5] = a->m[10] = a->m[15] = 1.0f;
}

void ff_mat4_mul(ff_mat4 *r, const ff_mat4 *a, const ff_mat4 *b)
{
    ff_mat4 t;
    for (int i = 0; i < 4; i++) {          /* row */
        const float ai0 = a->m[i], ai1 = a->m[4 + i], ai2 = a->m[8 + i], ai3 = a->m[12 + i];
        for (int j = 0; j < 4; j++) {      /* column */
            const float *bj = b->m + 4 * j;
            t.m[4 * j + i] = ai0 * bj[0] + ai1 * bj[1] + ai2 * bj[2] + ai3 * bj[3];
        }
    }
    *r = t;
}

void ff_mat4_translate(ff_mat4 *a, float x, float y, float z)
{
    float *m = a->m;
    /* Only column 3 changes (Mesa _math_matrix_translate). */
    m[12] = m[0] * x + m[4] * y + m[8] * z + m[12];
    m[13] = m[1] * x + m[5] * y + m[9] * z + m[13];
    m[14] = m[2] * x + m[6] * y + m[10] * z + m[14];
    m[15] = m[3] * x + m[7] * y + m[11] * z + m[15];
}

void ff_mat4_scale(ff_mat4 *a, float x, float y, float z)
{
    float *m = a->m;
    for (int r = 0; r < 4; r++) {
        m[r] *= x;
        m[4 + r] *= y;
        m[8 + r] *= z;
    }
}

void ff_mat4_rotate(ff_mat4 *a, float degrees, float x, float y, float z)
{
    /* Mesa passes angle * M_PI / 180.0 (a double expression) to sinf. */
    const float rad = (float)((double)degrees * FF_PI / 180.0);
    const float s0 = (float)sin((double)rad), c = (float)cos((double)rad);
    ff_mat4 r;
    ff_mat4_identity(&r);
    float *M = r.m;
#define M_(row, col) M[(col) * 4 + (row)]
    if (x == 0.0f && y == 0.0f) {           /* about z */
        float s = z < 0.0f ? -s0 : s0;
        if (z == 0.0f) return;              /* zero axis: no rotation */
        M_(0, 0) = c; M_(1, 1) = c; M_(0, 1) = -s; M_(1, 0) = s;
    } else if (x == 0.0f && z == 0.0f) {    /* about y */
        float s = y < 0.0f ? -s0 : s0;
        M_(0, 0) = c; M_(2, 2) = c; M_(0, 2) = s; M_(2, 0) = -s;
    } else if (y == 0.0f && z == 0.0f) {    /* about x */
        float s = x < 0.0f ? -s0 : s0;
        M_(1, 1) = c; M_(2, 2) = c; M_(1, 2) = -s; M_(2, 1) = s;
    } else {
        const float mag = sqrtf(x * x + y * y + z * z);
        if (mag <= 1.0e-4f) return;         /* Mesa: a tiny axis is a no-op */
        x /= mag; y /= mag; z /= mag;
        /* R = c I + (1 - c) u u^T + s [u]x: counter-clockwise seen from the
        ** tip of the axis (right-handed). */
        const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
        const float xs = x * s0, ys = y * s0, zs = z * s0, one_c = 1.0f - c;
        M_(0, 0) = (one_c * xx) + c;  M_(0, 1) = (one_c * xy) - zs; M_(0, 2) = (one_c * zx) + ys;
        M_(1, 0) = (one_c * xy) + zs; M_(1, 1) = (one_c * yy) + c;  M_(1, 2) = (one_c * yz) - xs;
        M_(2, 0) = (one_c * zx) - ys; M_(2, 1) = (one_c * yz) + xs; M_(2, 2) = (one_c * zz) + c;
    }
#undef M_
    ff_mat4_mul(a, a, &r);
}

void ff_mat4_perspective(ff_mat4 *a, double fovy, double aspect, double znear, double zfar)
{
    /* gluPerspective: in double, handed to GL as doubles, stored as floats. */
    const double radians = fovy / 2 * FF_PI / 180;
    const double dz = zfar - znear, sine = sin(radians);
    if (dz == 0 || sine == 0 || aspect == 0) return;
    const double cot = cos(radians) / sine;
    ff_mat4 p;
    memset(&p, 0, sizeof p);
    p.m[0] = (float)(cot / aspect);
    p.m[5] = (float)cot;
    p.m[10] = (float)(-(zfar + znear) / dz);
    p.m[11] = -1.0f;
    p.m[14] = (float)(-2 * znear * zfar / dz);
    ff_mat4_mul(a, a, &p);
}

/* libGLU's normalize: the sum in float, its square root through double. */
static void glu_normalize(float v[3])
{
    float r = (float)sqrt((double)(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    if (r == 0.0f) return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

static void cross_f(const float a[3], const float b[3], float c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

void ff_mat4_look_at(ff_mat4 *a, double ex, double ey, double ez, double cx, double cy,
                     double cz, double ux, double uy, double uz)
{
    float f[3] = { (float)(cx - ex), (float)(cy - ey), (float)(cz - ez) };
    float up[3] = { (float)ux, (float)uy, (float)uz }, s[3], u[3];
    glu_normalize(f);
    cross_f(f, up, s);          /* side = forward x up */
    glu_normalize(s);
    cross_f(s, f, u);           /* up = side x forward */
    ff_mat4 m;
    ff_mat4_identity(&m);
    /* Rows of the 3x3 are s, u, -f. */
    m.m[0] = s[0]; m.m[4] = s[1]; m.m[8] = s[2];
    m.m[1] = u[0]; m.m[5] = u[1]; m.m[9] = u[2];
    m.m[2] = -f[0]; m.m[6] = -f[1]; m.m[10] = -f[2];
    ff_mat4_mul(a, a, &m);
    /* glTranslated: Mesa converts the doubles to float. */
    ff_mat4_translate(a, (float)-ex, (float)-ey, (float)-ez);
}

void ff_mat4_apply(const ff_mat4 *a, const float in[4], float out[4])
{
    const float *m = a->m;
    float r[4];
    for (int i = 0; i < 4; i++)
        r[i] = m[i] * in[0] + m[4 + i] * in[1] + m[8 + i] * in[2] + m[12 + i] * in[3];
    memcpy(out, r, sizeof r);
}

int ff_mat4_normal_matrix(const ff_mat4 *a, float n[9])
{
    const float *m = a->m;
    /* A is the upper-left 3x3: A(r,c) = m[4c + r]. inverse(A)^T equals the
    ** cofactor matrix C of A over det(A); C(r,c) = (-1)^(r+c) minor(r,c). */
    const float C00 = m[5] * m[10] - m[9] * m[6];
    const float C01 = m[9] * m[2] - m[1] * m[10];
    const float C02 = m[1] * m[6] - m[5] * m[2];
    const float C10 = m[8] * m[6] - m[4] * m[10];
    const float C11 = m[0] * m[10] - m[8] * m[2];
    const float C12 = m[4] * m[2] - m[0] * m[6];
    const float C20 = m[4] * m[9] - m[8] * m[5];
    const float C21 = m[8] * m[1] - m[0] * m[9];
    const float C22 = m[0] * m[5] - m[4] * m[1];
    const float det = m[0] * C00 + m[4] * C01 + m[8] * C02;   /* along row 0 */
    if (det == 0.0f || !isfinite(det)) {
        memset(n, 0, 9 * sizeof *n);
        return 0;
    }
    const float inv = 1.0f / det;
    /* Column-major: n[3c + r] = C(r,c) / det, so n_eye = N * n. */
    n[0] = C00 * inv; n[3] = C01 * inv; n[6] = C02 * inv;
    n[1] = C10 * inv; n[4] = C11 * inv; n[7] = C12 * inv;
    n[2] = C20 * inv; n[5] = C21 * inv; n[8] = C22 * inv;
    return 1;
}
