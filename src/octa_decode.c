/* octa_decode.c - octahedral code -> exact integer vector -> correctly rounded Q1.14 unit vector (octa.h). */
#include "volshade/octa.h"
#include "internal.h"
#include "octa_internal.h"

static int32_t grid_value(uint32_t byte)
{
    byte &= 0xFFu;
    return byte == 0u ? -VSH_OCTA_STEPS : (int32_t)byte - 128;
}

static int32_t abs_i32(int32_t v) { return v < 0 ? -v : v; }

void vshi_octa_vector(uint32_t code16, int32_t c[3])
{
    int32_t su = grid_value(code16 >> 8);
    int32_t sv = grid_value(code16);
    int32_t t = VSH_OCTA_STEPS - abs_i32(su) - abs_i32(sv);
    if (t >= 0) {
        c[0] = su;
        c[1] = sv;
    } else { /* lower hemisphere: |su| + |sv| > 127, so neither is 0 */
        int32_t x = VSH_OCTA_STEPS - abs_i32(sv);
        int32_t y = VSH_OCTA_STEPS - abs_i32(su);
        c[0] = su < 0 ? -x : x;
        c[1] = sv < 0 ? -y : y;
    }
    c[2] = t;
}

uint32_t vshi_octa_inv_len_q31(uint32_t s2)
{
    /* invariant: lo^2 s2 <= 2^62 < hi^2 s2 (true for 5,376 <= s2 <= 16,129) */
    uint32_t lo = 1u << 24, hi = 1u << 25;
    const uint64_t limit = (uint64_t)1 << 62;
    while (hi - lo > 1u) {
        uint32_t mid = lo + ((hi - lo) >> 1);
        uint64_t sq = (uint64_t)mid * mid; /* < 2^50 */
        uint64_t prod = (uint64_t)(uint32_t)(sq >> 32) * s2;
        prod = (prod << 32) + (uint64_t)(uint32_t)sq * s2; /* sq * s2 < 2^64 */
        if (prod <= limit)
            lo = mid;
        else
            hi = mid;
    }
    return lo;
}

/* round(2^14 a / sqrt(s2)) half up for 0 <= a <= sqrt(s2), exactly: k =
 * floor(2^15 a / sqrt(s2)) is the largest k with k^2 s2 <= 2^30 a^2 (both
 * below 2^45), found from the estimate a * w / 2^16 (at most 2 below it). */
static int32_t unit_component(uint32_t a, uint32_t s2, uint32_t w)
{
    uint64_t target = ((uint64_t)a * a) << 30;
    uint32_t k = (a * w) >> 16; /* a w < 2^32 */
    while ((uint64_t)(k + 1u) * (k + 1u) * s2 <= target)
        ++k;
    return (int32_t)((k + 1u) >> 1);
}

void vsh_octa_decode_q14(uint32_t code16, int32_t n[3])
{
    int32_t c[3];
    uint32_t s2, w;
    int i;
    if (n == NULL)
        return;
    vshi_octa_vector(code16, c);
    s2 = (uint32_t)(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    w = vshi_octa_inv_len_q31(s2);
    for (i = 0; i < 3; ++i) {
        int32_t m = unit_component((uint32_t)abs_i32(c[i]), s2, w);
        n[i] = c[i] < 0 ? -m : m;
    }
}
