/* octa_encode.c - gradient -> magnitude code and octahedral code, and the octa normalization walk (octa.h). */
#include "volshade/octa.h"
#include "volshade/voxel.h"
#include "internal.h"
#include "normalize_internal.h"

#define GRAD_LIMIT (1UL << 25)

static uint32_t abs_u32(int32_t v) { return v < 0 ? 0u - (uint32_t)v : (uint32_t)v; }

/* floor(sqrt(x)) for x < 2^18, digit by digit (9 steps, no multiplication). */
static uint32_t isqrt_small(uint32_t x)
{
    uint32_t root = 0u, bit = 1u << 16;
    while (bit != 0u) {
        if (x >= root + bit) {
            x -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return root;
}

/* round(|g| / 2^k) half up, k = mag_shift + 1, clamped to 1..255, exactly:
 * with F = floor(4 |g|^2 / 2^2k), floor(2 |g| / 2^k) = isqrt(F) and the code
 * is (isqrt(F) + 1) >> 1.  4 |g|^2 < 2^54 (components <= 2^25). */
static uint32_t magnitude_code(uint32_t ax, uint32_t ay, uint32_t az, uint32_t mag_shift)
{
    uint64_t four_sq = ((uint64_t)ax * ax + (uint64_t)ay * ay + (uint64_t)az * az) << 2;
    uint64_t f = four_sq >> (2u * (mag_shift + 1u));
    uint32_t code;
    if (f >= 511u * 511u) /* isqrt(F) >= 511: the code is 256 or more */
        return 255u;
    code = (isqrt_small((uint32_t)f) + 1u) >> 1;
    return code < 1u ? 1u : code;
}

/* round(127 a / len) half up, for a <= len, 0 < len < 2^27, exactly in uint32:
 * 7 binary digits of a / len give 128 a = f len + r (0 <= r < len), then
 * 127 a = f len + (r - a) is brought back to a remainder in [0, len). */
static uint32_t grid_round(uint32_t a, uint32_t len)
{
    uint32_t r = a, f = 0u, q, rem;
    int i;
    if (a >= len)
        return (uint32_t)VSH_OCTA_STEPS;
    for (i = 0; i < 7; ++i) {
        r <<= 1; /* r < 2 len < 2^28 */
        f <<= 1;
        if (r >= len) {
            r -= len;
            f |= 1u;
        }
    }
    if (r >= a) {
        q = f;
        rem = r - a;
    } else { /* then f >= 1 */
        q = f - 1u;
        rem = r + len - a;
    }
    return q + (2u * rem >= len ? 1u : 0u);
}

vsh_status vsh_octa_encode_gradient(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude,
                                    uint32_t *code16)
{
    uint32_t ax, ay, az, len, su, sv, u, v;
    if (g == NULL || magnitude == NULL || code16 == NULL)
        return VSH_ERR_NULL;
    if (mag_shift > VSH_MAG_SHIFT_MAX)
        return VSH_ERR_RANGE;
    ax = abs_u32(g[0]);
    ay = abs_u32(g[1]);
    az = abs_u32(g[2]);
    if (ax > (uint32_t)GRAD_LIMIT || ay > (uint32_t)GRAD_LIMIT || az > (uint32_t)GRAD_LIMIT)
        return VSH_ERR_RANGE;
    if ((ax | ay | az) == 0u) {
        *magnitude = 0u;
        *code16 = VSH_OCTA_ZERO_CODE;
        return VSH_OK;
    }
    len = ax + ay + az; /* <= 3 * 2^25 < 2^27 */
    if (g[2] >= 0) {
        su = grid_round(ax, len);
        sv = grid_round(ay, len);
    } else { /* folded: (1 - |p_y|, 1 - |p_x|) */
        su = grid_round(len - ay, len);
        sv = grid_round(len - ax, len);
    }
    u = g[0] < 0 ? 128u - su : 128u + su; /* sgn 0 = +1 */
    v = g[1] < 0 ? 128u - sv : 128u + sv;
    *magnitude = magnitude_code(ax, ay, az, mag_shift);
    *code16 = (u << 8) | v;
    return VSH_OK;
}

/* The octa code through the normalization walk's encoder slot: its high and
 * low bytes go where phi and theta would, which is bits 15-8 and 7-0. */
static vsh_status octa_encoder(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude, uint32_t *high,
                               uint32_t *low)
{
    uint32_t code = 0u;
    vsh_status st = vsh_octa_encode_gradient(g, mag_shift, magnitude, &code);
    *high = code >> 8;
    *low = code & 0xFFu;
    return st;
}

vsh_status vsh_octa_normalize_slab(const vsh_volume *volume, const vsh_normalize_params *params,
                                   uint32_t z_begin, uint32_t z_end, uint32_t *out, size_t out_count)
{
    return vshi_normalize_slab_with(volume, params, z_begin, z_end, out, out_count, octa_encoder);
}

vsh_status vsh_octa_normalize(const vsh_volume *volume, const vsh_normalize_params *params,
                              uint32_t *out, size_t out_count)
{
    if (volume == NULL)
        return VSH_ERR_NULL;
    if (volume->nz == 0u)
        return VSH_ERR_RANGE;
    return vsh_octa_normalize_slab(volume, params, 0u, volume->nz, out, out_count);
}
