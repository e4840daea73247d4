/* oracle.h - the tests' independent double-precision (libm) reference: code directions, N.L, encoders, shading. */
#ifndef ORACLE_H
#define ORACLE_H

#include <stdint.h>

#define OR_PI 3.14159265358979323846
/* One phi code step (pi/256); a theta code step is 2 * OR_U. */
#define OR_U (OR_PI / 256.0)

/* ---- code directions (voxel.h) ------------------------------------------ */

/* The unit vector a (phi, theta) code stands for: phi at the bin centre
 * (p + 1/2) pi/256, theta at t 2pi/256. */
void or_code_dir(uint32_t phi, uint32_t theta, double v[3]);

/* All 65,536 code directions, indexed [normal_code * 3 + axis] with
 * normal_code = (phi << 8) | theta.  Built once, never freed. */
const double *or_dir_table(void);

double or_dot3(const double a[3], const double b[3]);
/* Angle between two non-zero vectors, radians (atan2 form: accurate near 0). */
double or_angle(const double a[3], const double b[3]);

/* ---- the nearest-code encoder (voxel.h's definition) --------------------- */

/* Codes of a non-zero direction, with how far (in code steps) the exact
 * angle is from the nearest bin boundary; a mismatch with a library encoder
 * that sits closer to a boundary than its numerical precision is not an
 * error.  phi_margin / theta_margin are INFINITY where the code is certain
 * (exact ties resolved by integer arithmetic, or theta at a pole, where
 * theta_free is set: every theta is equally near). */
typedef struct or_code {
    uint32_t phi, theta;
    double phi_pos;      /* polar angle in phi code steps, [0, 256] */
    double theta_pos;    /* azimuth in theta code steps, (-128, 128] */
    double phi_margin;   /* distance to the nearest interior phi boundary */
    double theta_margin; /* distance to the nearest theta boundary */
    int theta_free;      /* x = y = 0 */
} or_code;

void or_encode(double x, double y, double z, or_code *c);
/* Integer vector: as or_encode, and the exact phi ties (z = 0, z^2 = x^2 + y^2,
 * the poles) are resolved exactly: half-open bins put a tie in the upper bin. */
void or_encode_int(int64_t x, int64_t y, int64_t z, or_code *c);

/* A voxel normal's code under VSH_OPT_ZERO_CODE = 1 (options.h): when c is
 * code 0 (phi 0, theta 0), theta becomes 1 if y >= 0 (the side of the
 * azimuth; the +z axis too), else 255; the margins stay (at theta_pos
 * +-1/2 both codes agree with the rule).  Under 0 it leaves c alone.  For
 * gradients only: lights keep code 0. */
void or_reserve_zero_code(int64_t y, or_code *c);

/* |a - b| for phi codes, and the circular distance for theta codes. */
uint32_t or_phi_diff(uint32_t a, uint32_t b);
uint32_t or_theta_diff(uint32_t a, uint32_t b);

/* Exact magnitude code of a gradient (normalize.h): round(|g| / 2^(shift+1)),
 * >= 1 for a non-zero gradient, saturating at 255.  *alt is set to another
 * acceptable code when |g| / 2^(shift+1) is exactly a .5 tie, else to the
 * same code. */
uint32_t or_magnitude_code(const int32_t g[3], uint32_t shift, uint32_t *alt);

/* normalize.h's gradient at (x, y, z) of a volume given as samples f (x
 * fastest, dimensions n), in int64: w_a (f(a+1) - f(a-1)) inside, w_a 2
 * (f(a+1) - f(a)) and w_a 2 (f(a) - f(a-1)) at the two borders, 0 along an
 * axis of size 1. */
void or_gradient(const int32_t *f, const uint32_t n[3], const uint32_t w[3], uint32_t x, uint32_t y, uint32_t z,
                 int64_t g[3]);

/* ---- trigonometry and tables (tables.h) ---------------------------------- */

/* 2^30 cos(k pi / 512), k reduced modulo 1024 before the libm call. */
double or_cos_q30(int64_t k);
/* 2^14 cos(k pi/256) cos^2(d pi/256), k reduced mod 512 and d mod 256. */
double or_entry(int64_t k, int64_t d);
/* round half away from zero */
int32_t or_round(double v);
/* Distance from v to the nearest x.5 (0 means an exact tie). */
double or_tie_distance(double v);

/* ---- shading -------------------------------------------------------------- */

/* N.L of two codes, double. */
double or_code_nl(uint32_t nphi, uint32_t ntheta, uint32_t lphi, uint32_t ltheta);
/* Nearest of the 2^bits + 1 levels, round half up: floor(nl 2^bits + 1/2). */
uint32_t or_level(double nl, unsigned bits);
/* material.h: round(min(1, ka/2^15 + kd/2^15 * level/2^bits) * colour), in
 * double (exact: every term is a short dyadic fraction). */
uint32_t or_channel_level(uint32_t ka, uint32_t kd, uint32_t level, unsigned bits, uint32_t colour);
/* min(1, ka/2^15 + kd/2^15 * nl) * colour, before rounding (nl in [0, 1]). */
double or_channel_real(uint32_t ka, uint32_t kd, double nl, uint32_t colour);

#endif /* ORACLE_H */
