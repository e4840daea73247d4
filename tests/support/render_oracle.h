/* render_oracle.h - the renderer tests' double-precision reference: camera, pixel rays, ray/box, the over operator. */
#ifndef RENDER_ORACLE_H
#define RENDER_ORACLE_H

#include <stdint.h>

/* render.h's camera and fit, in double, from its own definition: f = dir /
 * |dir|, r = (dir x up) / |.|, u = r x f; the cell box [-1/2, n - 1/2] s of
 * each axis projected on (r, u) and fitted into w x h, centred, one scale;
 * pixel (px, py) centred at (px + 1/2, py + 1/2), row 0 at the top. */
typedef struct ro_view {
    unsigned n[3], w, h;
    double s[3];           /* spacing */
    double f[3], r[3], u[3];
    double lambda;         /* world units per output pixel */
    double xc, yc;         /* screen centre of the box */
    int k, i, j;           /* principal axis (largest |dir_a| / s_a, ties to the later axis), slice axes */
    double shear[3];       /* shear[i], shear[j] = -v_a / v_k in voxel-index units */
    double trans[3];       /* max(0, -shear) (n_k - 1) */
} ro_view;

void ro_view_init(ro_view *v, const unsigned n[3], const unsigned spacing[3], const int dir[3], const int up[3],
                  unsigned w, unsigned h);

/* The ray of pixel centre (px + 1/2, py + 1/2) in voxel-index coordinates:
 * a point o and the direction d (world direction / spacing). */
void ro_pixel_ray(const ro_view *v, double px, double py, double o[3], double d[3]);

/* Where that ray crosses the plane index_k = c: the index coordinates along
 * axes i and j. */
void ro_ray_at_k(const ro_view *v, const double o[3], const double d[3], double c, double *xi, double *xj);

/* The pixel's intermediate-image position (render.h): the ray at k = 0 plus
 * the translation. */
void ro_pixel_inter(const ro_view *v, double px, double py, double *pu, double *pv);

/* Does the line o + t d (any t) meet the closed box [lo, hi]? (slab method) */
int ro_line_box(const double o[3], const double d[3], const double lo[3], const double hi[3]);

/* Opacity render.h gives alpha a of an RGBA8 word: (a + (a >> 7)) / 256. */
double ro_alpha(uint32_t a8);

/* The over operator, front to back, on one ray: adds a sample of opacity
 * alpha and associated (opacity-weighted) colour c[3] (levels 0..255) to the
 * accumulated colour acc[3] and opacity *a. */
void ro_over(double acc[3], double *a, const double c[3], double alpha);

#endif /* RENDER_ORACLE_H */
