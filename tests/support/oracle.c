/* oracle.c - the tests' double-precision reference, written from the header contracts with libm only. */
#include "support/oracle.h"

#include "volshade/options.h"

#include <math.h>
#include <stdlib.h>

void or_code_dir(uint32_t phi, uint32_t theta, double v[3])
{
    double p = ((double)phi + 0.5) * OR_U;
    double t = (double)theta * 2.0 * OR_U;
    v[0] = sin(p) * cos(t);
    v[1] = sin(p) * sin(t);
    v[2] = cos(p);
}

const double *or_dir_table(void)
{
    static double *table;
    if (table == NULL) {
        table = malloc(65536u * 3u * sizeof *table);
        if (table == NULL) abort();
        for (uint32_t c = 0; c < 65536u; c++) or_code_dir(c >> 8, c & 0xFFu, &table[c * 3u]);
    }
    return table;
}

double or_dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double or_angle(const double a[3], const double b[3])
{
    double cx = a[1] * b[2] - a[2] * b[1];
    double cy = a[2] * b[0] - a[0] * b[2];
    double cz = a[0] * b[1] - a[1] * b[0];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), or_dot3(a, b));
}

static double nearest_boundary_margin(double pos, double lo, double hi)
{
    double b = nearbyint(pos);
    if (b < lo) b = lo;
    if (b > hi) b = hi;
    return fabs(pos - b);
}

void or_encode(double x, double y, double z, or_code *c)
{
    double rxy = hypot(x, y);
    c->phi_pos = atan2(rxy, z) / OR_U;
    double p = floor(c->phi_pos);
    c->phi = p > 255.0 ? 255u : (uint32_t)p;
    /* interior boundaries are 1 .. 255; 0 and 256 are the poles */
    c->phi_margin = nearest_boundary_margin(c->phi_pos, 1.0, 255.0);
    if (x == 0.0 && y == 0.0) {
        c->theta_free = 1;
        c->theta = 0;
        c->theta_pos = 0.0;
        c->theta_margin = INFINITY;
        return;
    }
    c->theta_free = 0;
    c->theta_pos = atan2(y, x) / (2.0 * OR_U);
    double t = floor(c->theta_pos + 0.5);
    c->theta = (uint32_t)(((int32_t)t % 256 + 256) % 256);
    /* bins are [t - 1/2, t + 1/2): boundaries at half-integers */
    c->theta_margin = fabs(c->theta_pos + 0.5 - nearbyint(c->theta_pos + 0.5));
}

void or_encode_int(int64_t x, int64_t y, int64_t z, or_code *c)
{
    or_encode((double)x, (double)y, (double)z, c);
    int64_t rr = x * x + y * y;
    if (rr == 0) {
        c->phi = z > 0 ? 0u : 255u;
        c->phi_margin = INFINITY;
    } else if (z == 0) {
        c->phi = 128u;
        c->phi_margin = INFINITY;
    } else if (z * z == rr) {
        c->phi = z > 0 ? 64u : 192u;
        c->phi_margin = INFINITY;
    }
    /* Theta ties cannot occur for integer x, y: tan((2t+1) pi/256) is
     * irrational for every t (it would have to be 0 or +-1), so the double
     * margin is meaningful down to its rounding error. */
}

uint32_t or_phi_diff(uint32_t a, uint32_t b)
{
    return a > b ? a - b : b - a;
}

uint32_t or_theta_diff(uint32_t a, uint32_t b)
{
    uint32_t d = (a - b) & 0xFFu;
    return d > 128u ? 256u - d : d;
}

uint32_t or_magnitude_code(const int32_t g[3], uint32_t shift, uint32_t *alt)
{
    long double s = (long double)((int64_t)g[0] * g[0] + (int64_t)g[1] * g[1] + (int64_t)g[2] * g[2]);
    if (s == 0.0L) {
        *alt = 0;
        return 0;
    }
    long double d2 = ldexpl(1.0L, 2 * (int)(shift + 1u)); /* (2^(shift+1))^2 */
    long double s4 = 4.0L * s;
    /* m = round(sqrt(s) / D): the largest m with (2m - 1)^2 D^2 <= 4 s,
     * decided exactly (every operand is an integer times a power of two
     * below 2^64, so long double holds it exactly). */
    long double m = floorl(sqrtl(s) / sqrtl(d2) + 0.5L);
    while ((2.0L * m + 1.0L) * (2.0L * m + 1.0L) * d2 <= s4) m += 1.0L;
    while (m > 0.0L && (2.0L * m - 1.0L) * (2.0L * m - 1.0L) * d2 > s4) m -= 1.0L;
    long double other = m;
    if ((2.0L * m - 1.0L) * (2.0L * m - 1.0L) * d2 == s4) other = m - 1.0L; /* exact .5 tie */
    uint32_t code = m > 255.0L ? 255u : (m < 1.0L ? 1u : (uint32_t)m);
    *alt = other > 255.0L ? 255u : (other < 1.0L ? 1u : (uint32_t)other);
    return code;
}

void or_gradient(const int32_t *f, const uint32_t n[3], const uint32_t w[3], uint32_t x, uint32_t y, uint32_t z,
                 int64_t g[3])
{
    const uint32_t p[3] = {x, y, z};
    const int64_t stride[3] = {1, (int64_t)n[0], (int64_t)n[0] * (int64_t)n[1]};
    int64_t at = (int64_t)x + (int64_t)y * stride[1] + (int64_t)z * stride[2];
    for (int a = 0; a < 3; a++) {
        if (n[a] == 1u) {
            g[a] = 0;
        } else if (p[a] == 0u) {
            g[a] = (int64_t)w[a] * 2 * ((int64_t)f[at + stride[a]] - f[at]);
        } else if (p[a] == n[a] - 1u) {
            g[a] = (int64_t)w[a] * 2 * ((int64_t)f[at] - f[at - stride[a]]);
        } else {
            g[a] = (int64_t)w[a] * ((int64_t)f[at + stride[a]] - f[at - stride[a]]);
        }
    }
}

double or_cos_q30(int64_t k)
{
    int64_t r = ((k % 1024) + 1024) % 1024;
    return ldexp(cos((double)r * (OR_PI / 512.0)), 30);
}

double or_entry(int64_t k, int64_t d)
{
    int64_t kr = ((k % 512) + 512) % 512;
    int64_t dr = ((d % 256) + 256) % 256;
    double c = cos((double)kr * OR_U);
    double cd = cos((double)dr * OR_U);
    return 16384.0 * c * cd * cd;
}

int32_t or_round(double v)
{
    return (int32_t)(v < 0 ? -floor(-v + 0.5) : floor(v + 0.5));
}

double or_tie_distance(double v)
{
    double a = fabs(v);
    return fabs(a - floor(a) - 0.5);
}

double or_code_nl(uint32_t nphi, uint32_t ntheta, uint32_t lphi, uint32_t ltheta)
{
    double n[3], l[3];
    or_code_dir(nphi, ntheta, n);
    or_code_dir(lphi, ltheta, l);
    return or_dot3(n, l);
}

uint32_t or_level(double nl, unsigned bits)
{
    return (uint32_t)floor(ldexp(nl, (int)bits) + 0.5);
}

uint32_t or_channel_level(uint32_t ka, uint32_t kd, uint32_t level, unsigned bits, uint32_t colour)
{
    double i = (double)ka / 32768.0 + (double)kd / 32768.0 * ldexp((double)level, -(int)bits);
    if (i > 1.0) i = 1.0;
    return (uint32_t)round(i * (double)colour);
}

double or_channel_real(uint32_t ka, uint32_t kd, double nl, uint32_t colour)
{
    double i = (double)ka / 32768.0 + (double)kd / 32768.0 * nl;
    if (i > 1.0) i = 1.0;
    return i * (double)colour;
}

void or_reserve_zero_code(int64_t y, or_code *c)
{
    if (!VSH_OPT_ZERO_CODE || c->phi != 0u || c->theta != 0u)
        return;
    c->theta = y >= 0 ? 1u : 255u; /* exact: either neighbour rounds the same side as the rule */
}
