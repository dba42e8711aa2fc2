/*
** ff_math.h: 4x4 matrices exactly as OpenGL and GLU build them.
**
** Matrices are column-major, m[col * 4 + row], as GL stores them. Every
** builder post-multiplies (C = C * T: the call written last acts first on a
** vertex), and each reproduces the arithmetic of Mesa or libGLU so that our
** matrices equal theirs bit for bit (doc/pipeline.md §1):
**   - products in float, (i,j) = ((a_i0 b_0j + a_i1 b_1j) + a_i2 b_2j) + a_i3 b_3j;
**   - rotate as Mesa's _math_matrix_rotate (axis cases, 1e-4 threshold);
**   - perspective computed in double and stored as float (gluPerspective);
**   - look-at computed in float (gluLookAt), then a translate.
*/
#ifndef FF_MATH_H
#define FF_MATH_H

#ifdef __cplusplus
extern "C" {
#endif

/* pi in double, for the degrees GL takes and the circles the shapes make. */
#define FF_PI 3.14159265358979323846

typedef struct ff_mat4 {
    float m[16];
} ff_mat4;

void ff_mat4_identity(ff_mat4 *a);
/* r = a * b (r may alias a or b). */
void ff_mat4_mul(ff_mat4 *r, const ff_mat4 *a, const ff_mat4 *b);
void ff_mat4_translate(ff_mat4 *a, float x, float y, float z);
void ff_mat4_scale(ff_mat4 *a, float x, float y, float z);
void ff_mat4_rotate(ff_mat4 *a, float degrees, float x, float y, float z);
void ff_mat4_perspective(ff_mat4 *a, double fovy, double aspect, double znear, double zfar);
void ff_mat4_look_at(ff_mat4 *a, double ex, double ey, double ez, double cx, double cy,
                     double cz, double ux, double uy, double uz);

/* out = a * (x, y, z, w), each row summed left to right. */
void ff_mat4_apply(const ff_mat4 *a, const float in[4], float out[4]);

/* The normal matrix: the transpose of the inverse of a's upper-left 3x3, in
** float, stored column-major in n[9]. Returns 0 if the 3x3 is singular (the
** normals then become zero, as GL leaves them undefined). */
int ff_mat4_normal_matrix(const ff_mat4 *a, float n[9]);

#ifdef __cplusplus
}
#endif

#endif
