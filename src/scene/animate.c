/*
** animate.c: the timed transforms of doc/scene-contract.md §4.
**
** A closed Catmull-Rom loop through n >= 4 points: the global parameter
** gt = fmod(t, T) / T in [0,1) falls in segment i = floor(gt n) at local
** u = gt n - i, between P[i] and P[i+1], shaped by P[i-1] and P[i+2]
** (indices modulo n), with the standard tension-1/2 basis:
**
**     p(u) = [u^3 u^2 u 1] M [P(i-1) P(i) P(i+1) P(i+2)]^T
**
**            [-0.5  1.5 -1.5  0.5]
**        M = [ 1.0 -2.5  2.0 -0.5]
**            [-0.5  0.0  0.5  0.0]
**            [ 0.0  1.0  0.0  0.0]
**
** Align builds its frame from the tangent and a fixed up vector Y0 = (0,1,0)
** at every frame, so that a frame is a pure function of t (the assignment's
** skeleton carries Y over from the previous frame instead).
*/
#include "ff_scene.h"

#include <math.h>
#include <string.h>

static const double M[4][4] = {
    { -0.5, 1.5, -1.5, 0.5 },
    { 1.0, -2.5, 2.0, -0.5 },
    { -0.5, 0.0, 0.5, 0.0 },
    { 0.0, 1.0, 0.0, 0.0 },
};

void ff_catmull_rom(const float *points, size_t n, double gt, double pos[3], double deriv[3])
{
    gt -= floor(gt);                        /* keep gt in [0,1) */
    const double x = gt * (double)n;
    size_t i = (size_t)x;
    if (i >= n) i = n - 1;
    const double u = x - (double)i;
    const size_t idx[4] = { (i + n - 1) % n, i, (i + 1) % n, (i + 2) % n };
    const double U[4] = { u * u * u, u * u, u, 1 }, dU[4] = { 3 * u * u, 2 * u, 1, 0 };
    for (int k = 0; k < 3; k++) {
        double p = 0, d = 0;
        for (int r = 0; r < 4; r++) {
            /* (U M)_j times P_j */
            double a = 0, b = 0;
            for (int j = 0; j < 4; j++) {
                a += U[j] * M[j][r];
                b += dU[j] * M[j][r];
            }
            const double P = points[3 * idx[r] + (size_t)k];
            p += a * P;
            d += b * P;
        }
        pos[k] = p;
        deriv[k] = d;
    }
}

static int normalize(double v[3])
{
    const double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 1e-12)) return 0;
    for (int k = 0; k < 3; k++) v[k] /= len;
    return 1;
}

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

int ff_align_matrix(const double d[3], float m[16])
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = m[5] = m[10] = m[15] = 1;
    double X[3] = { d[0], d[1], d[2] }, Z[3], Y[3];
    static const double Y0[3] = { 0, 1, 0 };
    if (!normalize(X)) return 0;
    cross(X, Y0, Z);
    if (!normalize(Z)) return 0;            /* tangent straight up or down */
    cross(Z, X, Y);
    normalize(Y);
    for (int k = 0; k < 3; k++) {
        m[k] = (float)X[k];
        m[4 + k] = (float)Y[k];
        m[8 + k] = (float)Z[k];
    }
    return 1;
}

double ff_timed_angle(double period, double t)
{
    return 360.0 * fmod(t, period) / period;
}
