/* variant_encode.c - one configuration's integer gradient encoder (A-bit phi and theta, M-bit magnitude), voxel packing, light codes.
 *
 * The conventions of src/encode.c at A bits: the library's CORDIC gives
 * theta = atan2(gy, gx) and phi = atan2(rho, gz) as 32-bit binary angles
 * (2^32 = 2 pi); theta rounds to the nearest of N = 2^A codes, phi takes the
 * bin [p, p+1) pi/N it falls in.  The z axis is coded exactly (phi 0 or N-1,
 * theta 0), and so are the only phi bin edges an integer vector can hit,
 * pi/4, pi/2 and 3 pi/4 (cos^2 phi rational), which are edges at every A.
 * The magnitude is |g| / 2^(mag_shift + 1) (g is the doubled gradient of
 * normalize.h), rounded, clamped to 1 .. 2^M - 1.
 */
#include "variant_config.h"
#include "../../src/cordic.h"

#define GRAD_LIMIT (1L << 25)
#define LIGHT_LIMIT (1L << 24)
#define MAG_SHIFT_MAX 24u

static uint32_t abs_u32(int32_t v) { return v < 0 ? 0u - (uint32_t)v : (uint32_t)v; }

static int32_t scale_up(int32_t v, int32_t s)
{
    uint32_t m = abs_u32(v) << s;
    return v < 0 ? -(int32_t)m : (int32_t)m;
}

/* round(len / 2^shift) clamped to 1 .. 2^M - 1. */
static uint32_t magnitude_code(uint32_t len, uint32_t shift)
{
    uint32_t code;
    if (shift == 0u)
        code = len;
    else if (shift >= 32u)
        code = 0u;
    else
        code = (len >> shift) + ((len >> (shift - 1u)) & 1u);
    if (code < 1u)
        code = 1u;
    return code > VSHV_MAG_MAX ? VSHV_MAG_MAX : code;
}

static uint32_t phi_bin(uint32_t brad)
{
    if (brad >= 0xC0000000u) /* a hair below 0 */
        return 0u;
    if (brad >= 0x80000000u) /* pi, or a hair above */
        return VSHV_N - 1u;
    return brad >> (31 - VSHV_A);
}

vsh_status VSHV_NAME(encode_gradient)(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude, uint32_t *phi,
                                      uint32_t *theta)
{
    uint32_t ax, ay, az, m, theta_brad, phi_brad, len;
    int32_t s, st, rho_k, len_k2, z;
    if (g == NULL || magnitude == NULL || phi == NULL || theta == NULL)
        return VSH_ERR_NULL;
    if (mag_shift > MAG_SHIFT_MAX)
        return VSH_ERR_RANGE;
    ax = abs_u32(g[0]);
    ay = abs_u32(g[1]);
    az = abs_u32(g[2]);
    if (ax > (uint32_t)GRAD_LIMIT || ay > (uint32_t)GRAD_LIMIT || az > (uint32_t)GRAD_LIMIT)
        return VSH_ERR_RANGE;
    if (ax == 0u && ay == 0u) {
        *theta = 0u;
        if (az == 0u) {
            *magnitude = 0u;
            *phi = 0u;
        } else {
            *magnitude = magnitude_code(az, mag_shift + 1u);
            *phi = g[2] > 0 ? 0u : VSHV_N - 1u;
            if (VSH_OPT_ZERO_CODE && g[2] > 0) /* code 0 is the zero gradient's (options.h), as in encode.c */
                *theta = 1u;
        }
        return VSH_OK;
    }
    /* theta's inputs scaled so the larger of |gx|, |gy| lies in [2^26, 2^27) */
    m = ax > ay ? ax : ay;
    for (st = 0; (m << st) < (1u << 26); ++st) {
    }
    theta_brad = vshi_cordic_atan2(scale_up(g[1], st), scale_up(g[0], st), &rho_k);
    /* phi: rho (K rho 2^st) and gz on one scale 2^s, the largest in [2^26, 2^27) */
    if (az > m)
        m = az;
    for (s = 0; (m << s) < (1u << 26); ++s) {
    }
    if (st > s)
        rho_k = (int32_t)(((uint32_t)rho_k + (1u << (st - s - 1))) >> (st - s));
    z = scale_up(g[2], s);
    z = (int32_t)(((int64_t)z * VSHI_CORDIC_GAIN_Q30 + ((int64_t)1 << 29)) >> 30);
    phi_brad = vshi_cordic_atan2(rho_k, z, &len_k2);

    *theta = ((theta_brad + (1u << (31 - VSHV_A))) >> (32 - VSHV_A)) & VSHV_CODE_MASK;
    *phi = phi_bin(phi_brad);
    if (g[2] == 0)
        *phi = VSHV_HALF;
    else if ((uint64_t)ax * ax + (uint64_t)ay * ay == (uint64_t)az * az)
        *phi = g[2] > 0 ? VSHV_N / 4u : 3u * VSHV_N / 4u;
    if (VSH_OPT_ZERO_CODE && *phi == 0u && *theta == 0u) /* the nearer phi-0 neighbour by azimuth */
        *theta = g[1] >= 0 ? 1u : VSHV_CODE_MASK;
    len = (uint32_t)(((int64_t)len_k2 * VSHI_CORDIC_INV_GAIN2_Q30 + ((int64_t)1 << 29)) >> 30); /* 2^s |g| */
    *magnitude = magnitude_code(len, (uint32_t)s + mag_shift + 1u);
    return VSH_OK;
}

uint32_t VSHV_NAME(pack)(uint32_t material, uint32_t magnitude, uint32_t phi, uint32_t theta)
{
    return ((material & 0xFFu) << 24) | ((magnitude & VSHV_MAG_MAX) << VSHV_MAG_SHIFT)
         | ((phi & VSHV_CODE_MASK) << VSHV_PHI_SHIFT) | (theta & VSHV_CODE_MASK);
}

vsh_status VSHV_NAME(light_from_vector)(int32_t x, int32_t y, int32_t z, uint32_t *phi, uint32_t *theta)
{
    int32_t g[3];
    uint32_t mag;
    if (phi == NULL || theta == NULL)
        return VSH_ERR_NULL;
    if (x < -LIGHT_LIMIT || x > LIGHT_LIMIT || y < -LIGHT_LIMIT || y > LIGHT_LIMIT || z < -LIGHT_LIMIT
        || z > LIGHT_LIMIT)
        return VSH_ERR_RANGE;
    if (x == 0 && y == 0 && z == 0)
        return VSH_ERR_ZERO;
    g[0] = x;
    g[1] = y;
    g[2] = z;
    return VSHV_NAME(encode_gradient)(g, 0u, &mag, phi, theta);
}
