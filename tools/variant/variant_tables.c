/* variant_tables.c - one configuration's table entries, the table builder of every layout, and the LUT builder.
 *
 * E(k, d) = round(2^Q cos(k pi/N) cos^2(d pi/N)), N = 2^A: the cosines in
 * Q2.30 from vsh_cos_q30 (cos(j pi/512)), the square and the product in
 * 64 bits (table building only: never per voxel), rounded half away from
 * zero so that E(N - k, d) = -E(k, d) exactly and the quarter layout's sign
 * fold gives the same bits as the unfolded layouts.  |E| <= 2^Q.
 */
#include "variant_config.h"
#include "variant_index.h"
#include "volshade/tables.h"

#define COS_PI_1024_Q30 1073736771 /* round(2^30 cos(pi/1024)) */
#define SIN_PI_1024_Q30 3294193    /* round(2^30 sin(pi/1024)) */

static int32_t mul_q30(int32_t a, int32_t b)
{
    return (int32_t)(((int64_t)a * (int64_t)b + ((int64_t)1 << 29)) >> 30);
}

#if VSHV_A > 9
/* cos(r pi/1024) for r in [0, 512]: even r is the library's cosine; odd r is
 * one angle-addition step from r - 1. */
static int32_t cos_1024_quarter(uint32_t r)
{
    int32_t j = (int32_t)(r >> 1);
    if ((r & 1u) == 0u)
        return vsh_cos_q30(j);
    return mul_q30(vsh_cos_q30(j), COS_PI_1024_Q30) - mul_q30(vsh_cos_q30(256 - j), SIN_PI_1024_Q30);
}
#endif

/* cos(k pi/N) in Q2.30 for any integer k: exactly even, 2N-periodic and odd
 * about N/2, whatever A. */
static int32_t cos_pi_over_n(int32_t k)
{
#if VSHV_A <= 9
    return vsh_cos_q30((int32_t)(((uint32_t)k & (2u * VSHV_N - 1u)) << (9 - VSHV_A)));
#else
    uint32_t r = (uint32_t)k & 2047u; /* reduce by the symmetries, then evaluate once */
    if (r > 1024u)
        r = 2048u - r;
    if (r > 512u)
        return -cos_1024_quarter(1024u - r);
    return cos_1024_quarter(r);
#endif
}

int32_t VSHV_NAME(entry)(int32_t k, int32_t d)
{
    int32_t c = cos_pi_over_n(k);
    int32_t h = cos_pi_over_n((int32_t)((uint32_t)d & VSHV_CODE_MASK));
    int32_t h2 = mul_q30(h, h);
    int64_t prod = (int64_t)c * (int64_t)h2; /* Q60, |prod| <= 2^60 */
    const int shift = 60 - VSHV_Q;
    if (prod >= 0)
        return (int32_t)((prod + ((int64_t)1 << (shift - 1))) >> shift);
    return (int32_t)(-((-prod + ((int64_t)1 << (shift - 1))) >> shift));
}

static size_t entries_of(vshv_layout layout)
{
    switch (layout) {
    case VSHV_LAYOUT_PAPER768: return (size_t)2u * 3u * VSHV_N * VSHV_N;
    case VSHV_LAYOUT_PAPER128: return (size_t)(VSHV_N + 1u) * VSHV_N;
    case VSHV_LAYOUT_QUARTER: return (size_t)(VSHV_HALF + 1u) * (VSHV_HALF + 1u);
    case VSHV_LAYOUT_LUT: return (size_t)VSHV_N * VSHV_N;
    }
    return 0;
}

size_t VSHV_NAME(table_bytes)(vshv_layout layout)
{
    return entries_of(layout) * sizeof(vshv_entry);
}

static void fill_rows(vshv_entry *out, int32_t k_first, uint32_t rows, uint32_t cols, int32_t d_shift)
{
    uint32_t r, c;
    for (r = 0; r < rows; ++r)
        for (c = 0; c < cols; ++c)
            *out++ = (vshv_entry)VSHV_NAME(entry)(k_first + (int32_t)r, (int32_t)c + d_shift);
}

vsh_status VSHV_NAME(tables_build)(vshv_layout layout, void *buf, size_t bytes)
{
    vshv_entry *t = (vshv_entry *)buf;
    if (buf == NULL)
        return VSH_ERR_NULL;
    if (layout < VSHV_LAYOUT_PAPER768 || layout > VSHV_LAYOUT_QUARTER)
        return VSH_ERR_LAYOUT;
    if (bytes < VSHV_NAME(table_bytes)(layout))
        return VSH_ERR_SIZE;
    if (!VSHV_IS_ALIGNED(buf, sizeof(vshv_entry)))
        return VSH_ERR_ALIGN;
    switch (layout) {
    case VSHV_LAYOUT_PAPER768: /* F rows, then G rows; row r stands for k = r - N */
        fill_rows(t, -(int32_t)VSHV_N, 3u * VSHV_N, VSHV_N, 0);
        fill_rows(t + (size_t)3u * VSHV_N * VSHV_N, -(int32_t)VSHV_N, 3u * VSHV_N, VSHV_N, (int32_t)VSHV_HALF);
        break;
    case VSHV_LAYOUT_PAPER128: fill_rows(t, 0, VSHV_N + 1u, VSHV_N, 0); break;
    case VSHV_LAYOUT_QUARTER: fill_rows(t, 0, VSHV_HALF + 1u, VSHV_HALF + 1u, 0); break;
    case VSHV_LAYOUT_LUT: break;
    }
    return VSH_OK;
}

vsh_status VSHV_NAME(lut_build)(vshv_layout from, const void *tables, uint32_t pl, uint32_t tl, void *lut,
                                size_t bytes)
{
    vshv_entry *out = (vshv_entry *)lut;
    const vshv_entry *t = (const vshv_entry *)tables;
    uint32_t p, th;
    if (tables == NULL || lut == NULL)
        return VSH_ERR_NULL;
    if (from < VSHV_LAYOUT_PAPER768 || from > VSHV_LAYOUT_QUARTER)
        return VSH_ERR_LAYOUT;
    if (pl >= VSHV_N || tl >= VSHV_N)
        return VSH_ERR_RANGE;
    if (bytes < VSHV_NAME(table_bytes)(VSHV_LAYOUT_LUT))
        return VSH_ERR_SIZE;
    if (!VSHV_IS_ALIGNED(lut, sizeof(vshv_entry)) || !VSHV_IS_ALIGNED(tables, sizeof(vshv_entry)))
        return VSH_ERR_ALIGN;
    for (p = 0; p < VSHV_N; ++p)
        for (th = 0; th < VSHV_N; ++th)
            *out++ = (vshv_entry)vshv_clamp(vshv_nl_layout(from, t, pl, tl, p, th));
    return VSH_OK;
}
