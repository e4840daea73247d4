/* trig.c - integer-only cosine, cos(k pi/512) in Q2.30, for building tables.
 *
 * The argument is reduced exactly by the cosine's symmetries (even, period
 * 1024, cos(pi - x) = -cos x) to a quarter wave r in [0, 256], where
 * x = r pi/512 is evaluated by Taylor polynomials in Q30: cos x for
 * r <= 128 (x <= pi/4, terms through x^12), sin(pi/2 - x) above (terms
 * through x^11).  Truncation is below 2^-33 in both; the Horner steps round
 * to nearest, so the result is within a few Q30 LSB (tests/test_trig.c
 * measures it).  Uses 32x32->64-bit products (one `mult` each on MIPS I).
 */
#include "volshade/tables.h"
#include "internal.h"

#define PI_512_Q36 421657428 /* round(pi/512 * 2^36) */

static const int32_t cos_coef_q30[7] = { /* (-1)^i / (2i)!, Q30 */
    1073741824, -536870912, 44739243, -1491308, 26631, -296, 2
};
static const int32_t sin_coef_q30[6] = { /* (-1)^i / (2i+1)!, Q30 */
    1073741824, -178956971, 8947849, -213044, 2959, -27
};

/* x = r pi/512 in Q30, r in [0, 128]. */
static int32_t angle_q30(uint32_t r)
{
    return (int32_t)(((int64_t)r * PI_512_Q36 + 32) >> 6);
}

static int32_t cos_poly_q30(int32_t x)
{
    int32_t z = vshi_mul_q30(x, x);
    int32_t acc = cos_coef_q30[6];
    int i;
    for (i = 5; i >= 0; --i)
        acc = cos_coef_q30[i] + vshi_mul_q30(z, acc);
    return acc;
}

static int32_t sin_poly_q30(int32_t x)
{
    int32_t z = vshi_mul_q30(x, x);
    int32_t acc = sin_coef_q30[5];
    int i;
    for (i = 4; i >= 0; --i)
        acc = sin_coef_q30[i] + vshi_mul_q30(z, acc);
    return vshi_mul_q30(x, acc);
}

/* cos(r pi/512), r in [0, 256]. */
static int32_t quarter_wave_q30(uint32_t r)
{
    if (r <= 128u)
        return cos_poly_q30(angle_q30(r));
    return sin_poly_q30(angle_q30(256u - r));
}

int32_t vsh_cos_q30(int32_t k)
{
    uint32_t r = (uint32_t)k & 1023u; /* exact for negative k: mod 2^32 */
    if (r > 512u)
        r = 1024u - r;
    if (r > 256u)
        return -quarter_wave_q30(512u - r);
    return quarter_wave_q30(r);
}
