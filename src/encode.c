/* encode.c - integer-only gradient encoder: magnitude, phi and theta codes.
 *
 * Each CORDIC works on inputs scaled by a power of two (an exact left shift)
 * so the larger lies in [2^26, 2^27):
 *   theta = atan2(gy, gx)                 CORDIC on (gx, gy), giving also K rho
 *   phi   = atan2(rho, gz) = atan2(K rho, K gz)   CORDIC, giving K^2 |g|
 * (rho brought to the scale of gz by a rounded right shift).
 * and the codes follow voxel.h: theta rounds to the nearest of 256, phi
 * takes the bin it falls in.  A gradient along the z axis (rho = 0) is coded
 * exactly: phi 0 or 255, theta 0, and so are the three phi bin edges an
 * integer vector can hit.  Binary angles are kept in uint32.
 * With VSH_OPT_ZERO_CODE = 1 vsh_encode_gradient keeps normal code 0 (phi 0,
 * theta 0) for the zero gradient alone: a gradient that would get it takes
 * theta 1 or 255, the side its azimuth lies on (the +z axis: theta 1).  Lights
 * and view directions (light.c) stay on the whole grid: vshi_encode_direction
 * with reserve_zero 0.
 */
#include "volshade/normalize.h"
#include "cordic.h"
#include "internal.h"

#define GRAD_LIMIT (1L << 25)

static uint32_t abs_u32(int32_t v) { return v < 0 ? 0u - (uint32_t)v : (uint32_t)v; }

/* round(len / 2^shift), with len < 2^31; 0 when the shift empties it. */
static uint32_t round_shift(uint32_t len, uint32_t shift)
{
    if (shift == 0u)
        return len;
    if (shift >= 32u)
        return 0u;
    return (len >> shift) + ((len >> (shift - 1u)) & 1u);
}

static uint32_t magnitude_code(uint32_t doubled_len, int32_t scale_shift, uint32_t mag_shift)
{
    /* doubled_len = 2^s |g|; the code is |g| / 2^(mag_shift + 1) */
    uint32_t code = round_shift(doubled_len, (uint32_t)scale_shift + mag_shift + 1u);
    if (code < 1u)
        code = 1u;
    if (code > 255u)
        code = 255u;
    return code;
}

static int32_t scale_up(int32_t v, int32_t s)
{
    uint32_t m = abs_u32(v) << s;
    return v < 0 ? -(int32_t)m : (int32_t)m;
}

/* phi code from a binary angle in [0, pi]; a hair outside by rounding clamps. */
static uint32_t phi_code(uint32_t brad)
{
    if (brad >= 0xC0000000u) /* slightly below 0 */
        return 0u;
    if (brad >= 0x80000000u) /* pi, or slightly above */
        return 255u;
    return brad >> 23;
}

vsh_status vsh_encode_gradient(const int32_t g[3], uint32_t mag_shift,
                               uint32_t *magnitude, uint32_t *phi, uint32_t *theta)
{
    return vshi_encode_direction(g, mag_shift, magnitude, phi, theta, VSH_OPT_ZERO_CODE);
}

vsh_status vshi_encode_direction(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude, uint32_t *phi,
                                 uint32_t *theta, int reserve_zero)
{
    uint32_t ax, ay, az, m;
    int32_t s, st, x, y, z, rho_k, len_k2;
    uint32_t theta_brad, phi_brad;

    if (g == NULL || magnitude == NULL || phi == NULL || theta == NULL)
        return VSH_ERR_NULL;
    if (mag_shift > VSH_MAG_SHIFT_MAX)
        return VSH_ERR_RANGE;
    ax = abs_u32(g[0]);
    ay = abs_u32(g[1]);
    az = abs_u32(g[2]);
    if (ax > (uint32_t)GRAD_LIMIT || ay > (uint32_t)GRAD_LIMIT || az > (uint32_t)GRAD_LIMIT)
        return VSH_ERR_RANGE;

    if (ax == 0u && ay == 0u) {
        if (az == 0u) { /* zero gradient: the reserved code */
            *magnitude = 0u;
            *phi = 0u;
            *theta = 0u;
            return VSH_OK;
        }
        *magnitude = magnitude_code(az, 0, mag_shift);
        *phi = g[2] > 0 ? 0u : 255u;
        *theta = (reserve_zero && g[2] > 0) ? 1u : 0u; /* code 0 reserved: any phi-0 code is as near */
        return VSH_OK;
    }

    /* theta: scale (gx, gy) by 2^st so the larger lies in [2^26, 2^27) - its
     * precision must not depend on gz */
    m = ax > ay ? ax : ay;
    for (st = 0; (m << st) < (1u << 26); ++st) {
    }
    x = scale_up(g[0], st);
    y = scale_up(g[1], st);
    theta_brad = vshi_cordic_atan2(y, x, &rho_k); /* rho_k = K rho 2^st < 2^28.3 */

    /* phi: rho and gz on a common scale 2^s, s <= st, the largest in [2^26, 2^27) */
    if (az > m)
        m = az;
    for (s = 0; (m << s) < (1u << 26); ++s) {
    }
    if (st > s)
        rho_k = (int32_t)(((uint32_t)rho_k + (1u << (st - s - 1))) >> (st - s));
    z = scale_up(g[2], s);
    z = (int32_t)(((int64_t)z * VSHI_CORDIC_GAIN_Q30 + ((int64_t)1 << 29)) >> 30); /* K gz 2^s */
    phi_brad = vshi_cordic_atan2(rho_k, z, &len_k2);          /* len_k2 = K^2 |g| 2^s */

    *theta = ((theta_brad + (1u << 23)) >> 24) & 255u;
    *phi = phi_code(phi_brad);
    /* The only directions of an integer vector that fall exactly on a phi bin
     * edge are phi = pi/4, pi/2 and 3pi/4 (cos^2 phi rational); take them
     * exactly, as the bins are half-open [p, p+1). */
    if (g[2] == 0)
        *phi = 128u;
    else if ((uint64_t)ax * ax + (uint64_t)ay * ay == (uint64_t)az * az)
        *phi = g[2] > 0 ? 64u : 192u;
    if (reserve_zero && *phi == 0u && *theta == 0u) /* code 0 is reserved: the nearer neighbour by azimuth */
        *theta = g[1] >= 0 ? 1u : 255u; /* exact: the sign of gy, as the float encoder */
    {
        uint32_t len = (uint32_t)(((int64_t)len_k2 * VSHI_CORDIC_INV_GAIN2_Q30 + ((int64_t)1 << 29)) >> 30);
        *magnitude = magnitude_code(len, s, mag_shift);
    }
    return VSH_OK;
}
