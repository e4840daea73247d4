/* render_oracle.c - the renderer tests' double-precision reference (render_oracle.h). */
#include "support/render_oracle.h"

#include <math.h>
#include <stdlib.h>

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalise(double a[3])
{
    double l = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    a[0] /= l;
    a[1] /= l;
    a[2] /= l;
}

void ro_view_init(ro_view *v, const unsigned n[3], const unsigned spacing[3], const int dir[3], const int up[3],
                  unsigned w, unsigned h)
{
    double d[3], upv[3], xmax = 0, xmin = 0, ymax = 0, ymin = 0;
    for (int a = 0; a < 3; a++) {
        v->n[a] = n[a];
        v->s[a] = spacing[a];
        d[a] = dir[a];
        upv[a] = up[a];
        v->f[a] = dir[a];
    }
    v->w = w;
    v->h = h;
    normalise(v->f);
    cross(d, upv, v->r);
    normalise(v->r);
    cross(v->r, v->f, v->u);
    for (int a = 0; a < 3; a++) {
        double lo = -0.5 * v->s[a], hi = (n[a] - 0.5) * v->s[a];
        xmax += fmax(lo * v->r[a], hi * v->r[a]);
        xmin += fmin(lo * v->r[a], hi * v->r[a]);
        ymax += fmax(lo * v->u[a], hi * v->u[a]);
        ymin += fmin(lo * v->u[a], hi * v->u[a]);
    }
    v->lambda = fmax((xmax - xmin) / w, (ymax - ymin) / h);
    v->xc = 0.5 * (xmax + xmin);
    v->yc = 0.5 * (ymax + ymin);
    /* principal axis: exact integer comparison |d_a| s_b > |d_b| s_a, ties to the later axis */
    v->k = 2;
    for (int a = 1; a >= 0; a--)
        if ((long long)llabs(dir[a]) * spacing[v->k] > (long long)llabs(dir[v->k]) * spacing[a]) v->k = a;
    v->i = v->k == 0 ? 1 : 0;
    v->j = v->k == 2 ? 1 : 2;
    for (int a = 0; a < 3; a++) {
        v->shear[a] = a == v->k ? 0.0 : -((double)dir[a] / spacing[a]) / ((double)dir[v->k] / spacing[v->k]);
        v->trans[a] = v->shear[a] < 0 ? -v->shear[a] * (n[v->k] - 1.0) : 0.0;
    }
}

void ro_pixel_ray(const ro_view *v, double px, double py, double o[3], double d[3])
{
    double x = v->xc + (px + 0.5 - 0.5 * v->w) * v->lambda;
    double y = v->yc - (py + 0.5 - 0.5 * v->h) * v->lambda;
    for (int a = 0; a < 3; a++) {
        o[a] = (x * v->r[a] + y * v->u[a]) / v->s[a];
        d[a] = v->f[a] / v->s[a];
    }
}

void ro_ray_at_k(const ro_view *v, const double o[3], const double d[3], double c, double *xi, double *xj)
{
    double t = (c - o[v->k]) / d[v->k];
    *xi = o[v->i] + t * d[v->i];
    *xj = o[v->j] + t * d[v->j];
}

void ro_pixel_inter(const ro_view *v, double px, double py, double *pu, double *pv)
{
    double o[3], d[3], xi, xj;
    ro_pixel_ray(v, px, py, o, d);
    ro_ray_at_k(v, o, d, 0.0, &xi, &xj);
    *pu = xi + v->trans[v->i];
    *pv = xj + v->trans[v->j];
}

int ro_line_box(const double o[3], const double d[3], const double lo[3], const double hi[3])
{
    double t0 = -INFINITY, t1 = INFINITY;
    for (int a = 0; a < 3; a++) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return 0;
            continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        t0 = fmax(t0, fmin(ta, tb));
        t1 = fmin(t1, fmax(ta, tb));
    }
    return t0 <= t1;
}

double ro_alpha(uint32_t a8)
{
    return (double)(a8 + (a8 >> 7)) / 256.0;
}

void ro_over(double acc[3], double *a, const double c[3], double alpha)
{
    double t = 1.0 - *a;
    for (int ch = 0; ch < 3; ch++) acc[ch] += t * c[ch];
    *a += t * alpha;
}
